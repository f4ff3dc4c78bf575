//! What the back end refuses, it refuses clearly: a "not supported yet" error that names the
//! construct and, for a variable, the variable and where it is first written.

use rsl_codegen::{EmitError, EmitOptions, emit_unit};
use rsl_frontend::diag::{RenderStyle, render};
use rsl_frontend::driver;
use rsl_frontend::preprocess::{FsLoader, Options};

/// The rendered refusal of the only unit of `text`.
fn refusal(text: &str) -> String {
    let lowered = driver::on_compiler_stack(|| {
        driver::lower_text("refused.sl", text.to_string(), &Options::default(), &mut FsLoader)
    });
    assert!(!lowered.has_errors(), "the front end rejects the test shader");
    let unit = &lowered.module.as_ref().expect("IR").units[0];
    match emit_unit(unit, "refused.sl", &EmitOptions::default()) {
        Err(e @ EmitError::Unsupported { .. }) => {
            render(&lowered.files, &e.to_diagnostic(&lowered.map), RenderStyle::Short)
        }
        Err(e) => panic!("not a clean refusal: {e}"),
        Ok(_) => panic!("the unit was emitted"),
    }
}

#[test]
fn a_varying_string_variable_is_named_at_its_first_write() {
    // `cat` receives each light's category inside illuminance, so it stays varying.
    let text = "surface vs()\n{\n    string cat = \"\";\n    \
                illuminance(P, \"light:__category\", cat) {\n        \
                if (cat != \"\") Ci += Cl;\n    }\n}\n";
    let msg = refusal(text);
    assert!(msg.contains("refused.sl:3:12:"), "{msg}");
    assert!(msg.contains("not supported yet: varying string values"), "{msg}");
    assert!(msg.contains("the string variable `cat` is varying"), "{msg}");
}

#[test]
fn a_varying_matrix_variable_is_named_too() {
    let text = "surface vm()\n{\n    matrix m = 1;\n    if (u > 0.5)\n        m = 2;\n    \
                Ci = comp(m, 0, 0);\n}\n";
    let msg = refusal(text);
    assert!(msg.contains("not supported yet: varying matrix values"), "{msg}");
    assert!(msg.contains("the matrix variable `m` is varying"), "{msg}");
    assert!(msg.contains("refused.sl:3:12:"), "{msg}");
}

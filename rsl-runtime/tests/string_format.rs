//! `format` / `printf` conversions and `concat`, with the expected text worked out from the C
//! printf rules and the documented triple / matrix form.

use rsl_runtime::glam::vec3;
use rsl_runtime::ops::matrix::{from_scalar, translation};
use rsl_runtime::ops::string::{FormatArg, FormatError, concat, format};

use FormatArg::{Float, Matrix, Str, Triple};

/// Formats and asserts that no error was reported.
#[track_caller]
fn ok(fmt: &str, args: &[FormatArg<'_>]) -> String {
    let (s, e) = format(fmt, args);
    assert_eq!(e, None, "unexpected error for {fmt:?}");
    s
}

#[test]
fn float_fixed() {
    assert_eq!(ok("%f", &[Float(1.5)]), "1.500000");
    assert_eq!(ok("%5.2f", &[Float(1.23456)]), " 1.23");
    assert_eq!(ok("%.0f", &[Float(2.6)]), "3");
    assert_eq!(ok("%#.0f", &[Float(3.0)]), "3.");
    assert_eq!(ok("%+.1f", &[Float(2.26)]), "+2.3");
    assert_eq!(ok("% .1f", &[Float(2.26)]), " 2.3");
    assert_eq!(ok("%05.1f", &[Float(2.5)]), "002.5");
    assert_eq!(ok("%05.1f", &[Float(-2.5)]), "-02.5");
    assert_eq!(ok("%-7.2f|", &[Float(-1.0)]), "-1.00  |");
    assert_eq!(ok("%.3f", &[Float(-0.0001)]), "-0.000");
    assert_eq!(ok("%.2f", &[Float(1e10)]), "10000000000.00");
}

#[test]
fn float_exponential_and_general() {
    assert_eq!(ok("%e", &[Float(1234.5)]), "1.234500e+03");
    assert_eq!(ok("%.2e", &[Float(0.000123)]), "1.23e-04");
    assert_eq!(ok("%E", &[Float(0.0)]), "0.000000E+00");
    assert_eq!(ok("%.1e", &[Float(9.96)]), "1.0e+01");
    assert_eq!(ok("%10.2e|", &[Float(-5.0)]), " -5.00e+00|");
    assert_eq!(ok("%g", &[Float(0.0001)]), "0.0001");
    assert_eq!(ok("%g", &[Float(0.00001)]), "1e-05");
    assert_eq!(ok("%g", &[Float(123456.0)]), "123456");
    assert_eq!(ok("%g", &[Float(1234567.0)]), "1.23457e+06");
    assert_eq!(ok("%g", &[Float(100.0)]), "100");
    assert_eq!(ok("%g", &[Float(0.5)]), "0.5");
    assert_eq!(ok("%g", &[Float(0.0)]), "0");
    assert_eq!(ok("%.3g", &[Float(1.23456)]), "1.23");
    assert_eq!(ok("%.0g", &[Float(7.0)]), "7");
    assert_eq!(ok("%#g", &[Float(1.0)]), "1.00000");
    assert_eq!(ok("%G", &[Float(1e-10)]), "1E-10");
    // Rounding up crosses into the next exponent: 999999.5 -> 1e+06 at 6 digits.
    assert_eq!(ok("%g", &[Float(999999.5)]), "1e+06");
}

#[test]
fn non_finite_floats() {
    assert_eq!(ok("%f", &[Float(f32::NAN)]), "nan");
    assert_eq!(ok("%F", &[Float(f32::INFINITY)]), "INF");
    assert_eq!(ok("%5.1f", &[Float(f32::NEG_INFINITY)]), " -inf");
    // The 0 flag does not pad non-finite values with zeros.
    assert_eq!(ok("%06f", &[Float(f32::INFINITY)]), "   inf");
    assert_eq!(ok("%e", &[Float(f32::NAN)]), "nan");
    assert_eq!(ok("%d", &[Float(f32::INFINITY)]), "inf");
}

#[test]
fn integers_truncate() {
    assert_eq!(ok("%d", &[Float(7.9)]), "7");
    assert_eq!(ok("%d", &[Float(-7.9)]), "-7");
    assert_eq!(ok("%d", &[Float(-0.5)]), "0");
    assert_eq!(ok("%i", &[Float(42.0)]), "42");
    assert_eq!(ok("%03d", &[Float(7.0)]), "007");
    assert_eq!(ok("%03d", &[Float(-7.0)]), "-07");
    assert_eq!(ok("%+d", &[Float(3.0)]), "+3");
    assert_eq!(ok("%5d|", &[Float(42.0)]), "   42|");
    assert_eq!(ok("%-5d|", &[Float(42.0)]), "42   |");
    assert_eq!(ok("%.3d", &[Float(5.0)]), "005");
    // A precision disables the 0 flag, as in C.
    assert_eq!(ok("%06.3d", &[Float(5.0)]), "   005");
    assert_eq!(ok("%.0d|", &[Float(0.0)]), "|");
    assert_eq!(ok("%d", &[Float(16777216.0)]), "16777216");
}

#[test]
fn triples_per_component() {
    let p = Triple(vec3(1.0, 2.0, 3.0));
    assert_eq!(ok("%p", &[p]), "1.000000,2.000000,3.000000");
    assert_eq!(ok("%.0p", &[p]), "1,2,3");
    assert_eq!(ok("%n", &[Triple(vec3(0.0, 0.0, -1.0))]), "0.000000,0.000000,-1.000000");
    assert_eq!(ok("%5.1c", &[Triple(vec3(0.5, 0.26, 1.0))]), "  0.5,  0.3,  1.0");
    assert_eq!(ok("%-4.1c|", &[Triple(vec3(0.5, 0.26, 1.0))]), "0.5 ,0.3 ,1.0 |");
    assert_eq!(ok("%+.0p", &[Triple(vec3(1.0, -2.0, 0.0))]), "+1,-2,+0");
}

#[test]
fn matrices_row_major() {
    assert_eq!(ok("%.0m", &[Matrix(from_scalar(1.0))]), "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1");
    // The translation is row 3.
    assert_eq!(
        ok("%.0m", &[Matrix(translation(vec3(1.0, 2.0, 3.0)))]),
        "1,0,0,0,0,1,0,0,0,0,1,0,1,2,3,1"
    );
    let (s, _) = format("%m", &[Matrix(from_scalar(2.0))]);
    assert!(s.starts_with("2.000000,0.000000,"));
    assert_eq!(s.split(',').count(), 16);
}

#[test]
fn strings_and_percent() {
    assert_eq!(ok("%s", &[Str("hi")]), "hi");
    assert_eq!(ok("%-8s|", &[Str("ab")]), "ab      |");
    assert_eq!(ok("%5s|", &[Str("ab")]), "   ab|");
    assert_eq!(ok("%.2s", &[Str("hello")]), "he");
    assert_eq!(ok("%05s", &[Str("ab")]), "   ab");
    assert_eq!(ok("%%", &[]), "%");
    assert_eq!(ok("100%% of %s", &[Str("it")]), "100% of it");
    assert_eq!(ok("", &[]), "");
    assert_eq!(ok("plain text", &[]), "plain text");
    // Multi-byte text passes through; widths count characters.
    assert_eq!(ok("é%3sü", &[Str("ß")]), "é  ßü");
}

#[test]
fn mixed_conversions() {
    let s = ok(
        "P=%.1p k=%d name=%s %g%%",
        &[Triple(vec3(0.5, 0.25, 1.0)), Float(3.7), Str("plastic"), Float(50.0)],
    );
    assert_eq!(s, "P=0.5,0.2,1.0 k=3 name=plastic 50%");
}

#[test]
fn too_few_arguments() {
    let (s, e) = format("%f and %5.2f", &[Float(1.0)]);
    assert_eq!(s, "1.000000 and %5.2f");
    assert_eq!(e, Some(FormatError::MissingArgument { spec: "%5.2f".into() }));
}

#[test]
fn type_mismatch_prints_the_natural_form() {
    let (s, e) = format("[%f]", &[Str("x")]);
    assert_eq!(s, "[x]");
    assert_eq!(e, Some(FormatError::TypeMismatch { spec: "%f".into(), index: 0, found: "string" }));
    let (s, e) = format("%s", &[Float(2.0)]);
    assert_eq!(s, "2.000000");
    assert!(matches!(e, Some(FormatError::TypeMismatch { found: "float", .. })));
    let (s, e) = format("%.1d", &[Triple(vec3(1.0, 2.0, 3.0))]);
    assert_eq!(s, "1.0,2.0,3.0");
    assert!(matches!(e, Some(FormatError::TypeMismatch { found: "triple", .. })));
    let (s, e) = format("%p", &[Float(1.0)]);
    assert_eq!(s, "1.000000");
    assert!(e.is_some());
    let (s, e) = format("%c %f", &[Matrix(from_scalar(0.0)), Float(1.0)]);
    assert!(s.ends_with(",0.000000 1.000000"));
    assert!(matches!(e, Some(FormatError::TypeMismatch { index: 0, .. })));
}

#[test]
fn bad_conversions_are_copied_through() {
    let (s, e) = format("a %q b", &[]);
    assert_eq!(s, "a %q b");
    assert_eq!(e, Some(FormatError::UnknownConversion("%q".into())));
    let (s, e) = format("50%", &[]);
    assert_eq!(s, "50%");
    assert_eq!(e, Some(FormatError::IncompleteConversion));
    let (s, e) = format("x %-5.", &[Float(1.0)]);
    assert_eq!(s, "x %-5.");
    assert_eq!(e, Some(FormatError::IncompleteConversion));
    // The argument was not used, but the first error is what is reported.
    let (s, e) = format("%f", &[Float(1.0), Float(2.0)]);
    assert_eq!(s, "1.000000");
    assert_eq!(e, Some(FormatError::ExtraArguments { used: 1, given: 2 }));
    let (_, e) = format("%q %f", &[]);
    assert_eq!(e, Some(FormatError::UnknownConversion("%q".into())));
}

#[test]
fn huge_widths_are_clamped() {
    let s = ok("%99999999999f", &[Float(1.0)]);
    assert_eq!(s.len(), 512);
    assert!(s.ends_with(" 1.000000"));
    let s = ok("%.99999999f", &[Float(1.0)]);
    assert_eq!(s.len(), 2 + 512);
}

#[test]
fn errors_display() {
    let e = FormatError::TypeMismatch { spec: "%f".into(), index: 1, found: "string" };
    assert_eq!(e.to_string(), "argument 2 is a string, which \"%f\" cannot print");
}

#[test]
fn concat_joins() {
    assert_eq!(concat(&["a", "bc", "", "d"]), "abcd");
    assert_eq!(concat(&[]), "");
}

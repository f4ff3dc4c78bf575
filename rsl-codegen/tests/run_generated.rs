//! Compiles the committed outputs of tests/out/ and runs them on the TESTGRID grid, checking
//! per-point values worked out by hand (or by a plain scalar reading of the RSL).

use rsl_runtime::context::{ShadeCtx, WarnOnce};
use rsl_runtime::glam::Vec3;
use rsl_runtime::grid::Grid;
use rsl_runtime::shader::{Shader, SurfaceShader};

mod straight {
    include!("out/straight.rs");
}

#[track_caller]
fn close3(a: Vec3, b: Vec3) {
    assert!((a - b).abs().max_element() <= 1e-5, "{a} != {b}");
}

fn run_surface(s: &dyn SurfaceShader, nu: usize, nv: usize) -> Grid {
    let mut g = Grid::test_grid(nu, nv);
    let warnings = WarnOnce::default();
    let mut ctx = ShadeCtx::standalone().with_warnings(&warnings);
    s.surface(&mut g, &mut ctx);
    g
}

#[test]
fn straight_line_code_on_every_point() {
    // 5 x 3 = 15 points: one full gang and a tail of 7.
    let sh = straight::Straight::default();
    assert_eq!(sh.Kd, 0.5);
    let g = run_surface(&sh, 5, 3);
    for k in 0..g.len() {
        // h = s * (Kd * 2) + t; Ci = tint * h.
        let h = g.s[k] * 1.0 + g.t[k];
        close3(g.ci.get(k), Vec3::new(1.0, 0.5, 0.25) * h);
        close3(g.oi.get(k), Vec3::ONE);
    }
    let mut sh = sh;
    sh.set_param("Kd", &rsl_runtime::value::Value::Float(1.0)).unwrap();
    assert!(sh.set_param("Kd", &rsl_runtime::value::Value::String("x".into())).is_err());
    assert!(sh.set_param("nope", &rsl_runtime::value::Value::Float(1.0)).is_err());
    let g = run_surface(&sh, 2, 2);
    // k = 3 is (1, 1): s = t = 1, h = 1*2 + 1 = 3.
    close3(g.ci.get(3), Vec3::new(3.0, 1.5, 0.75));
    assert_eq!(straight::INFO.params[1].name, "tint");
}

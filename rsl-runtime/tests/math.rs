//! RSL math shadeops: hand-computed values, the documented special cases, and filterstep
//! against numerical integration of its kernels.

use rsl_runtime::glam::Vec3;
use rsl_runtime::ops::math::{self as m, Filter};
use std::f32::consts::{E, FRAC_PI_2, FRAC_PI_4, FRAC_PI_6, PI};

fn close(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol
}

macro_rules! assert_close {
    ($a:expr, $b:expr, $tol:expr) => {{
        let (a, b) = ($a, $b);
        assert!(close(a, b, $tol), "{} = {a}, expected {b}", stringify!($a));
    }};
}

#[test]
fn angles_and_trigonometry() {
    assert_close!(m::radians(180.0), PI, 1e-6);
    assert_close!(m::degrees(FRAC_PI_2), 90.0, 1e-5);
    assert_close!(m::sin(FRAC_PI_6), 0.5, 2e-7);
    assert_close!(m::cos(PI / 3.0), 0.5, 2e-7);
    assert_close!(m::tan(FRAC_PI_4), 1.0, 4e-7);
    assert_close!(m::tan(-FRAC_PI_4), -1.0, 4e-7);
    assert_close!(m::sin(-7.5 * PI), 1.0, 1e-6); // sin(-7.5π) = sin(π/2)
    assert_eq!(m::sin(f32::INFINITY), 0.0);
    assert_eq!(m::cos(f32::NEG_INFINITY), 1.0);
    assert_eq!(m::tan(f32::INFINITY), 0.0);
    assert_close!(m::asin(0.5), FRAC_PI_6, 3e-7);
    assert_close!(m::asin(2.0), FRAC_PI_2, 3e-7);
    assert_close!(m::acos(-3.0), PI, 3e-7);
    assert_close!(m::acos(0.5), PI / 3.0, 3e-7);
    assert_close!(m::atan(1.0), FRAC_PI_4, 3e-7);
    assert_close!(m::atan(f32::INFINITY), FRAC_PI_2, 3e-7);
    // y first
    assert_close!(m::atan2(1.0, 0.0), FRAC_PI_2, 3e-7);
    assert_close!(m::atan2(0.0, -1.0), PI, 3e-7);
    assert_close!(m::atan2(-1.0, 0.0), -FRAC_PI_2, 3e-7);
    assert_close!(m::atan2(1.0, 1.0), FRAC_PI_4, 3e-7);
    assert_eq!(m::atan2(0.0, 0.0), 0.0);
}

#[test]
fn powers_and_logs() {
    assert_eq!(m::pow(-2.0, 3.0), -8.0);
    assert_eq!(m::pow(-2.0, -2.0), 0.25);
    assert_eq!(m::pow(-8.0, 1.0 / 3.0), 0.0);
    assert_eq!(m::pow(-0.5, 2.5), 0.0);
    assert_close!(m::pow(2.0, 10.0), 1024.0, 1e-3);
    assert_close!(m::pow(9.0, 0.5), 3.0, 1e-6);
    assert_close!(m::pow(0.5, 2.2), 0.217_637_64, 2e-7);
    assert_eq!(m::pow(0.0, -1.0), f32::INFINITY);
    assert_eq!(m::pow(0.0, 0.0), 1.0);
    assert_eq!(m::pow(0.0, 2.0), 0.0);
    assert_close!(m::exp(1.0), E, 1e-6);
    assert_eq!(m::exp(0.0), 1.0);
    assert_eq!(m::sqrt(9.0), 3.0);
    assert_eq!(m::sqrt(-4.0), 0.0);
    assert_eq!(m::sqrt(-0.0), 0.0);
    assert_eq!(m::inversesqrt(4.0), 0.5);
    assert_eq!(m::inversesqrt(0.0), f32::INFINITY);
    assert_eq!(m::inversesqrt(-0.0), f32::INFINITY);
    assert_eq!(m::inversesqrt(-1.0), f32::INFINITY);
    assert_eq!(m::inversesqrt(f32::INFINITY), 0.0);
    assert_close!(m::log(E), 1.0, 2e-7);
    assert_eq!(m::log(1.0), 0.0);
    // log(2^-149) = -149·ln 2
    let floor_log = -149.0 * std::f32::consts::LN_2;
    assert_close!(m::log(0.0), floor_log, 1e-4);
    assert_close!(m::log(-5.0), floor_log, 1e-4);
    assert_close!(m::log(f32::NEG_INFINITY), floor_log, 1e-4);
    assert!(m::log(0.0) < m::log(1e-44));
    assert_close!(m::log_base(8.0, 2.0), 3.0, 1e-6);
    assert_close!(m::log_base(100.0, 10.0), 2.0, 1e-6);
    assert_close!(m::log_base(0.25, 0.5), 2.0, 1e-6);
    assert_eq!(m::log_base(5.0, 1.0), 0.0);
    assert_eq!(m::log_base(1.0, 1.0), 0.0);
    assert_eq!(m::log_base(f32::INFINITY, f32::INFINITY), 0.0);
    assert_eq!(m::log_base(f32::INFINITY, 2.0), f32::INFINITY);
}

#[test]
fn modulo_is_floored() {
    assert_eq!(m::modulo(-1.0, 3.0), 2.0);
    assert_eq!(m::modulo(5.5, 2.0), 1.5);
    assert_eq!(m::modulo(-5.5, 2.0), 0.5);
    assert_eq!(m::modulo(6.0, 3.0), 0.0);
    assert_eq!(m::modulo(-6.0, 3.0), 0.0);
    assert_eq!(m::modulo(1.0, -3.0), -2.0);
    assert_eq!(m::modulo(-1.0, -3.0), -1.0);
    // the exact value 1 - 1e-10 rounds to 1 = b; the result stays below b
    assert_eq!(m::modulo(-1e-10, 1.0), 0.999_999_94);
    assert_eq!(m::modulo(1e-10, -1.0), -0.999_999_94);
    for (a, b) in [
        (1.0, 0.0),
        (-1.0, -0.0),
        (f32::INFINITY, 2.0),
        (2.0, f32::INFINITY),
        (-2.0, f32::NEG_INFINITY),
    ] {
        assert_eq!(m::modulo(a, b), 0.0, "mod({a}, {b})");
    }
}

#[test]
fn modulo_stays_in_range_and_matches_f64() {
    let bs = [0.3f32, 1.0, 2.5, 7.0, 1e-3, -0.3, -1.0, -7.0];
    for b in bs {
        for i in -20_000..20_000 {
            let a = i as f32 * 0.013_7 + 1e-4;
            let r = m::modulo(a, b);
            if b > 0.0 {
                assert!((0.0..b).contains(&r), "mod({a}, {b}) = {r}");
            } else {
                assert!(r <= 0.0 && r > b, "mod({a}, {b}) = {r}");
            }
            let (a64, b64) = (a as f64, b as f64);
            let want = a64 - b64 * (a64 / b64).floor();
            // allow for the rounding of a and of b·q, and the wrap at b itself
            let tol = 2.5e-7 * a.abs().max(b.abs()) as f64;
            let diff = (r as f64 - want).abs();
            assert!(diff <= tol || (b64.abs() - diff).abs() <= tol, "mod({a}, {b})");
        }
    }
}

#[test]
fn sign_and_rounding() {
    assert_eq!(m::sign(-3.0), -1.0);
    assert_eq!(m::sign(2.0), 1.0);
    assert_eq!(m::sign(0.0), 0.0);
    assert_eq!(m::sign(-0.0), 0.0);
    assert_eq!(m::sign(f32::NEG_INFINITY), -1.0);
    assert_eq!(m::sign(1e-45), 1.0);
    assert_eq!(m::abs(-2.5), 2.5);
    assert_eq!(m::floor(-0.5), -1.0);
    assert_eq!(m::floor(2.0), 2.0);
    assert_eq!(m::ceil(-0.5), 0.0);
    assert_eq!(m::ceil(1.2), 2.0);
    assert_eq!(m::round(2.5), 3.0);
    assert_eq!(m::round(-2.5), -3.0);
    assert_eq!(m::round(1.4), 1.0);
    assert_eq!(m::round(-1.6), -2.0);
}

#[test]
fn min_max_clamp() {
    assert_eq!(m::min(1.0, -2.0), -2.0);
    assert_eq!(m::max(1.0, -2.0), 1.0);
    assert_eq!(m::min(f32::NAN, 3.0), 3.0);
    assert_eq!(m::clamp(5.0, 0.0, 1.0), 1.0);
    assert_eq!(m::clamp(-5.0, 0.0, 1.0), 0.0);
    assert_eq!(m::clamp(0.25, 0.0, 1.0), 0.25);
    assert_eq!(m::clamp(0.5, 1.0, 0.0), 0.0); // lo > hi: hi
    assert_eq!(m::clamp(f32::NAN, 0.0, 1.0), 0.0);
    let a = Vec3::new(1.0, -2.0, 3.0);
    let b = Vec3::new(0.0, 5.0, 3.5);
    assert_eq!(m::vmin(a, b), Vec3::new(0.0, -2.0, 3.0));
    assert_eq!(m::vmax(a, b), Vec3::new(1.0, 5.0, 3.5));
    let c = m::vclamp(Vec3::new(-1.0, 0.5, 9.0), Vec3::ZERO, Vec3::new(1.0, 1.0, 2.0));
    assert_eq!(c, Vec3::new(0.0, 0.5, 2.0));
    // lo > hi in one component must not panic (glam's Vec3::clamp asserts)
    assert_eq!(m::vclamp(Vec3::ONE, Vec3::splat(2.0), Vec3::ZERO), Vec3::ZERO);
}

#[test]
fn mix_variants() {
    assert_eq!(m::mix(2.0, 4.0, 0.25), 2.5);
    assert_eq!(m::mix(0.1, 0.7, 0.0), 0.1);
    assert_eq!(m::mix(0.1, 0.7, 1.0), 0.7);
    assert_eq!(m::mix(1.0, 3.0, 2.0), 5.0); // extrapolates
    let (x, y) = (Vec3::new(0.0, 1.0, 2.0), Vec3::new(4.0, 1.0, -2.0));
    assert_eq!(m::vmix(x, y, 0.5), Vec3::new(2.0, 1.0, 0.0));
    let alpha = Vec3::new(0.5, 0.25, 1.0);
    let r = m::vmix_each(Vec3::ZERO, Vec3::new(1.0, 2.0, 4.0), alpha);
    assert_eq!(r, Vec3::new(0.5, 0.5, 4.0));
}

#[test]
fn step_and_smoothstep() {
    assert_eq!(m::step(0.5, 0.4), 0.0);
    assert_eq!(m::step(0.5, 0.5), 1.0);
    assert_eq!(m::step(0.5, 0.6), 1.0);
    assert_eq!(m::smoothstep(0.0, 1.0, 0.5), 0.5);
    assert_eq!(m::smoothstep(0.0, 1.0, 0.25), 0.156_25); // 1/16·(3 − 1/2)
    assert_eq!(m::smoothstep(2.0, 4.0, 3.0), 0.5);
    assert_eq!(m::smoothstep(0.0, 1.0, -1.0), 0.0);
    assert_eq!(m::smoothstep(0.0, 1.0, 1.0), 1.0);
    assert_eq!(m::smoothstep(0.0, 1.0, 7.0), 1.0);
    assert_close!(m::smoothstep(-1.0, 1.0, 0.5), 0.843_75, 1e-7); // u = 3/4
    // min == max: a step at min
    assert_eq!(m::smoothstep(1.0, 1.0, 0.99), 0.0);
    assert_eq!(m::smoothstep(1.0, 1.0, 1.0), 1.0);
    assert_eq!(m::smoothstep(1.0, 1.0, 2.0), 1.0);
    // reversed edges: a step at the first one
    assert_eq!(m::smoothstep(2.0, 1.0, 1.5), 0.0);
    assert_eq!(m::smoothstep(2.0, 1.0, 2.0), 1.0);
    assert_eq!(m::smoothstep(f32::NEG_INFINITY, f32::INFINITY, 0.0), 0.5);
    assert_eq!(m::smoothstep(f32::NEG_INFINITY, 5.0, f32::NEG_INFINITY), 0.0);
    assert_eq!(m::smoothstep(0.0, f32::INFINITY, f32::INFINITY), 1.0);
    assert_eq!(m::smoothstep(0.0, f32::INFINITY, 1e30), 0.0);
    // monotonic and symmetric: s(x) + s(1 − x) = 1
    let mut last = 0.0;
    for i in 0..=1000 {
        let x = i as f32 / 1000.0;
        let s = m::smoothstep(0.0, 1.0, x);
        assert!(s >= last);
        assert_close!(s + m::smoothstep(0.0, 1.0, 1.0 - x), 1.0, 3e-7);
        last = s;
    }
}

/// Special non-NaN inputs for the "no NaN from non-NaN input" rule.
const SPECIAL: [f32; 20] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    2.0,
    -2.0,
    3.0,
    1e-45,
    -1e-45,
    1e-38,
    1e10,
    -1e10,
    3.4e38,
    -3.4e38,
    f32::INFINITY,
    f32::NEG_INFINITY,
    1.0 / 3.0,
    -2.5,
];

type Unary = (&'static str, fn(f32) -> f32);
type Binary = (&'static str, fn(f32, f32) -> f32);
type Ternary = (&'static str, fn(f32, f32, f32) -> f32);

const UNARY: [Unary; 17] = [
    ("radians", m::radians),
    ("degrees", m::degrees),
    ("sin", m::sin),
    ("cos", m::cos),
    ("tan", m::tan),
    ("asin", m::asin),
    ("acos", m::acos),
    ("atan", m::atan),
    ("exp", m::exp),
    ("sqrt", m::sqrt),
    ("inversesqrt", m::inversesqrt),
    ("log", m::log),
    ("abs", m::abs),
    ("sign", m::sign),
    ("floor", m::floor),
    ("ceil", m::ceil),
    ("round", m::round),
];
const BINARY: [Binary; 5] = [
    ("atan2", m::atan2),
    ("pow", m::pow),
    ("log_base", m::log_base),
    ("modulo", m::modulo),
    ("step", m::step),
];
const TERNARY: [Ternary; 1] = [("smoothstep", m::smoothstep)];

#[test]
fn no_nan_from_non_nan_input_and_nan_propagates() {
    for (name, f) in UNARY {
        assert!(f(f32::NAN).is_nan(), "{name}(NaN)");
        for a in SPECIAL {
            assert!(!f(a).is_nan(), "{name}({a})");
        }
    }
    for (name, f) in BINARY {
        for a in SPECIAL {
            assert!(f(a, f32::NAN).is_nan() && f(f32::NAN, a).is_nan(), "{name} NaN, {a}");
            for b in SPECIAL {
                assert!(!f(a, b).is_nan(), "{name}({a}, {b})");
            }
        }
    }
    for (name, f) in TERNARY {
        for a in SPECIAL {
            for b in SPECIAL {
                assert!(f(a, b, f32::NAN).is_nan() && f(f32::NAN, a, b).is_nan(), "{name}");
                for c in SPECIAL {
                    assert!(!f(a, b, c).is_nan(), "{name}({a}, {b}, {c})");
                }
            }
        }
    }
    for a in SPECIAL {
        for b in SPECIAL {
            for c in SPECIAL {
                assert!(!m::clamp(a, b, c).is_nan());
                for filter in FILTERS {
                    assert!(!m::filterstep(a, b, c, filter).is_nan(), "filterstep({a},{b},{c})");
                    assert!(!m::filterstep_range(a, b, c, filter).is_nan());
                }
            }
        }
    }
}

const FILTERS: [Filter; 4] = [Filter::Box, Filter::Triangle, Filter::CatmullRom, Filter::Gaussian];

#[test]
fn filter_names() {
    assert_eq!(Filter::default(), Filter::CatmullRom);
    assert_eq!(Filter::from_name("box"), Some(Filter::Box));
    assert_eq!(Filter::from_name("Triangle"), Some(Filter::Triangle));
    assert_eq!(Filter::from_name("CATMULL-ROM"), Some(Filter::CatmullRom));
    assert_eq!(Filter::from_name("gaussian"), Some(Filter::Gaussian));
    assert_eq!(Filter::from_name("sinc"), None);
    assert_eq!(Filter::from_name(""), None);
}

#[test]
fn filterstep_width_zero_is_step() {
    for f in FILTERS {
        assert_eq!(m::filterstep(0.5, 0.4, 0.0, f), 0.0);
        assert_eq!(m::filterstep(0.5, 0.5, 0.0, f), 1.0);
        assert_eq!(m::filterstep(0.5, 0.6, -0.0, f), 1.0);
        assert_eq!(m::filterstep_range(0.5, 0.6, 0.6, f), 1.0);
    }
}

#[test]
fn filterstep_common_properties() {
    for f in FILTERS {
        for (edge, w) in [(0.0f32, 1.0f32), (3.0, 0.25), (-2.0, 8.0)] {
            assert_eq!(m::filterstep(edge, edge, w, f), 0.5, "{f:?} at the edge");
            // 0 and 1 outside the support, exactly
            assert_eq!(m::filterstep(edge, edge - 0.5 * w, w, f), 0.0);
            assert_eq!(m::filterstep(edge, edge + 0.5 * w, w, f), 1.0);
            assert_eq!(m::filterstep(edge, edge - w, w, f), 0.0);
            assert_eq!(m::filterstep(edge, edge + 7.0 * w, w, f), 1.0);
            // negative widths are the same as positive ones
            assert_eq!(
                m::filterstep(edge, edge + 0.1 * w, -w, f),
                m::filterstep(edge, edge + 0.1 * w, w, f)
            );
            // the kernels are symmetric: F(edge + d) + F(edge − d) = 1
            for i in 0..=128 {
                let d = i as f32 / 128.0 * w; // edge ± d is exact

                let sum = m::filterstep(edge, edge + d, w, f) + m::filterstep(edge, edge - d, w, f);
                assert_close!(sum, 1.0, 3e-7);
            }
        }
    }
}

#[test]
fn filterstep_box_and_triangle_by_hand() {
    // box: a linear ramp, (x − edge)/w + 1/2
    assert_eq!(m::filterstep(0.0, 0.25, 1.0, Filter::Box), 0.75);
    assert_close!(m::filterstep(1.0, 0.9, 0.4, Filter::Box), 0.25, 1e-6);
    // triangle with half width h: 1 − (1 − d/h)²/2 above the edge
    assert_eq!(m::filterstep(0.0, 0.25, 1.0, Filter::Triangle), 0.875);
    assert_eq!(m::filterstep(0.0, -0.25, 1.0, Filter::Triangle), 0.125);
    assert_close!(m::filterstep(0.0, 0.1, 1.0, Filter::Triangle), 0.68, 1e-6);
    // the two-value form is the interval's midpoint and length
    // three quarters of [-0.25, 0.75] lie above the edge
    assert_eq!(m::filterstep_range(0.0, -0.25, 0.75, Filter::Box), 0.75);
    assert_eq!(m::filterstep_range(0.0, 0.75, -0.25, Filter::Box), 0.75);
    assert_eq!(m::filterstep_range(0.0, 0.0, 0.5, Filter::Box), 1.0);
    assert_eq!(
        m::filterstep_range(0.2, -0.3, 1.1, Filter::Gaussian),
        m::filterstep(0.2, 0.4, 1.4, Filter::Gaussian)
    );
}

/// The RenderMan Catmull–Rom filter on [-2, 2].
fn catmull_rom_kernel(u: f64) -> f64 {
    let a = u.abs();
    if a < 1.0 {
        1.5 * a * a * a - 2.5 * a * a + 1.0
    } else if a < 2.0 {
        -0.5 * a * a * a + 2.5 * a * a - 4.0 * a + 2.0
    } else {
        0.0
    }
}

/// ∫ from lo to hi of f by Simpson's rule with n (even) panels.
fn simpson(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    let inner: f64 =
        (1..n).map(|i| f(lo + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    (f(lo) + inner + f(hi)) * h / 3.0
}

#[test]
fn filterstep_catmull_rom_and_gaussian_match_integration() {
    let total_cr = simpson(catmull_rom_kernel, -2.0, 0.0, 2000) * 2.0;
    assert!((total_cr - 1.0).abs() < 1e-9, "the kernel integrates to 1");
    let gauss = |z: f64| (-2.0 * z * z).exp();
    let total_g = simpson(gauss, -1.0, 1.0, 4000);
    let (edge, w) = (0.3f32, 0.8f32);
    for i in 0..=200 {
        let x = edge - 0.5 * w + w * (i as f32 / 200.0);
        let z = ((x - edge) as f64 / (0.5 * w as f64)).clamp(-1.0, 1.0);
        // Catmull–Rom: u = 2z on [-2, 2]; Simpson is exact on each cubic piece when the panel
        // boundaries include u = ±1, so integrate piecewise.
        let u = 2.0 * z;
        let mut want = simpson(catmull_rom_kernel, -2.0, u.min(-1.0), 1000);
        if u > -1.0 {
            want += simpson(catmull_rom_kernel, -1.0, u.min(1.0), 1000);
        }
        if u > 1.0 {
            want += simpson(catmull_rom_kernel, 1.0, u, 1000);
        }
        let got = m::filterstep(edge, x, w, Filter::CatmullRom) as f64;
        assert!((got - want).abs() < 1e-6, "catmull-rom at z = {z}: {got} vs {want}");
        let want = simpson(gauss, -1.0, z, 2000) / total_g;
        let got = m::filterstep(edge, x, w, Filter::Gaussian) as f64;
        assert!((got - want).abs() < 1e-6, "gaussian at z = {z}: {got} vs {want}");
    }
}

#[test]
fn filterstep_catmull_rom_overshoot_and_monotonic_others() {
    // G(1) = 3/8 − 5/6 + 1 = 13/24: the step reaches 1/2 ± 13/24 at a quarter width off the edge
    assert_close!(m::filterstep(0.0, 0.25, 1.0, Filter::CatmullRom), 1.0 + 1.0 / 24.0, 1e-6);
    assert_close!(m::filterstep(0.0, -0.25, 1.0, Filter::CatmullRom), -1.0 / 24.0, 1e-6);
    // at z = 1/4 (u = 1/2): 1/2 + 3/128 − 5/48 + 1/2
    let want = 0.5 + 3.0 / 128.0 - 5.0 / 48.0 + 0.5;
    assert_close!(m::filterstep(0.0, 0.125, 1.0, Filter::CatmullRom), want, 1e-6);
    for f in [Filter::Box, Filter::Triangle, Filter::Gaussian] {
        let mut last = 0.0;
        for i in 0..=2000 {
            let v = m::filterstep(1.0, i as f32 / 1000.0, 1.0, f);
            assert!(v >= last && (0.0..=1.0).contains(&v), "{f:?}");
            last = v;
        }
    }
}

#[test]
fn filterstep_nan_and_infinities() {
    for f in FILTERS {
        assert!(m::filterstep(f32::NAN, 0.0, 1.0, f).is_nan());
        assert!(m::filterstep(0.0, f32::NAN, 1.0, f).is_nan());
        assert!(m::filterstep(0.0, 0.0, f32::NAN, f).is_nan());
        assert!(m::filterstep_range(0.0, f32::NAN, 1.0, f).is_nan());
        assert!(m::filterstep_range(0.0, 1.0, f32::NAN, f).is_nan());
        let inf = f32::INFINITY;
        assert_eq!(m::filterstep_range(0.0, inf, inf, f), 1.0);
        assert_eq!(m::filterstep_range(0.0, -inf, -inf, f), 0.0);
        assert_eq!(m::filterstep_range(1.0, -inf, inf, f), 0.5);
        assert_eq!(m::filterstep(0.0, 1.0, f32::INFINITY, f), 0.5);
        assert_eq!(m::filterstep(f32::INFINITY, f32::INFINITY, 1.0, f), 0.5);
        assert_eq!(m::filterstep(0.0, f32::INFINITY, 1.0, f), 1.0);
        assert_eq!(m::filterstep(0.0, f32::NEG_INFINITY, 1.0, f), 0.0);
    }
}

//! The fast math functions against `std` (and f64 references) over dense sweeps and extremes.

mod common;

use common::Bits;
use rsl_runtime::ops::fastmath as fm;

const SPECIALS: [f32; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    1.5,
    -2.5,
    1e-45,
    -1e-45,
    1e-38,
    3.4e38,
    -3.4e38,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

/// Same value, or both NaN; zeros must agree in sign.
fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// Every float pattern class: a sweep of random bit patterns, a fine grid near zero, specials.
fn rounding_inputs() -> Vec<f32> {
    let mut v: Vec<f32> = SPECIALS.to_vec();
    let mut bits = Bits(1);
    v.extend((0..200_000).map(|_| f32::from_bits(bits.next())));
    v.extend((-40_000..40_000).map(|i| i as f32 / 64.0));
    v.extend((-2000..2000).map(|i| i as f32 * 0.25 + 1e-3));
    // around 2^22 and 2^23, where the rounding trick changes regime
    for base in [4_194_304.0f32, 8_388_608.0, 16_777_216.0] {
        for s in [-1.0, 1.0] {
            let mut x = base * s;
            for _ in 0..8 {
                v.push(x);
                x = f32::from_bits(x.to_bits() - 1);
            }
        }
    }
    v
}

#[test]
fn floor_ceil_trunc_round_are_exact() {
    for x in rounding_inputs() {
        assert!(same(fm::floor(x), x.floor()), "floor({x:e})");
        assert!(same(fm::ceil(x), x.ceil()), "ceil({x:e})");
        assert!(same(fm::trunc(x), x.trunc()), "trunc({x:e})");
        assert!(same(fm::round(x), x.round()), "round({x:e})");
    }
}

#[test]
fn round_halves_go_away_from_zero() {
    assert_eq!(fm::round(0.5), 1.0);
    assert_eq!(fm::round(-0.5), -1.0);
    assert_eq!(fm::round(2.5), 3.0);
    assert_eq!(fm::round(-2.5), -3.0);
    // the largest float below 0.5 must not round up (a naive floor(x + 0.5) does)
    assert_eq!(fm::round(0.499_999_97), 0.0);
}

#[test]
fn fract_is_in_unit_interval() {
    for x in rounding_inputs() {
        let f = fm::fract(x);
        if x.is_nan() {
            assert!(f.is_nan());
            continue;
        }
        assert!((0.0..1.0).contains(&f), "fract({x:e}) = {f}");
        if x.is_finite() {
            let want = x - x.floor();
            assert!(f == want || (want == 1.0 && f == 0.999_999_94), "fract({x:e})");
        } else {
            assert_eq!(f, 0.0);
        }
    }
    assert_eq!(fm::fract(-0.25), 0.75);
    assert_eq!(fm::fract(-1e-10), 0.999_999_94);
}

/// Largest absolute error of `f` against `reference` over `xs`.
fn max_abs_err(xs: impl Iterator<Item = f32>, f: fn(f32) -> f32, reference: fn(f64) -> f64) -> f64 {
    xs.map(|x| (f(x) as f64 - reference(x as f64)).abs()).fold(0.0, f64::max)
}

fn sweep(lo: f32, hi: f32, n: usize) -> impl Iterator<Item = f32> {
    (0..=n).map(move |i| lo + (hi - lo) * (i as f32 / n as f32))
}

#[test]
fn sin_cos_absolute_error() {
    let small = || sweep(-10.0, 10.0, 400_000);
    let mid = || sweep(-1e4, 1e4, 1_000_000);
    let mut bits = Bits(7);
    let wide: Vec<f32> = (0..300_000).map(|_| bits.uniform(-1e5, 1e5)).collect();
    for (name, f, r) in
        [("sin", fm::sin as fn(f32) -> f32, f64::sin as fn(f64) -> f64), ("cos", fm::cos, f64::cos)]
    {
        let e1 = max_abs_err(small(), f, r);
        let e2 = max_abs_err(mid(), f, r);
        let e3 = max_abs_err(wide.iter().copied(), f, r);
        assert!(e1 <= 2e-7, "{name} on [-10,10]: {e1:e}");
        assert!(e2 <= 2e-7, "{name} on [-1e4,1e4]: {e2:e}");
        assert!(e3 <= 2e-7, "{name} on [-1e5,1e5]: {e3:e}");
        let e4 = max_abs_err([-1e5f32, 1e5, -102_900.0, 102_900.0].into_iter(), f, r);
        assert!(e4 <= 2e-7, "{name} at the ends of the accurate range: {e4:e}");
    }
}

#[test]
fn sincos_agrees_with_sin_and_cos() {
    for x in sweep(-50.0, 50.0, 10_000) {
        assert_eq!(fm::sincos(x), (fm::sin(x), fm::cos(x)));
    }
}

#[test]
fn sin_cos_extremes() {
    assert!(same(fm::sin(0.0), 0.0));
    assert!(same(fm::sin(-0.0), -0.0));
    assert_eq!(fm::cos(0.0), 1.0);
    assert_eq!(fm::cos(-0.0), 1.0);
    assert_eq!(fm::sin(1e-30), 1e-30);
    assert_eq!(fm::sin(1e-45), 1e-45);
    for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        assert!(fm::sin(x).is_nan() && fm::cos(x).is_nan());
    }
    // huge arguments: no accuracy promised, but a value in [-1, 1]
    let mut bits = Bits(3);
    for _ in 0..100_000 {
        let x = f32::from_bits(bits.next() & 0x7FFF_FFFF);
        if !x.is_finite() || x < 1e5 {
            continue;
        }
        for v in [fm::sin(x), fm::cos(x), fm::sin(-x), fm::cos(-x)] {
            assert!((-1.0..=1.0).contains(&v), "sin/cos({x:e}) = {v}");
        }
    }
}

/// Largest relative error against an f64 reference, over normal results.
fn max_rel_err(xs: impl Iterator<Item = f32>, f: fn(f32) -> f32, reference: fn(f64) -> f64) -> f64 {
    xs.map(|x| {
        let want = reference(x as f64);
        ((f(x) as f64 - want) / want).abs()
    })
    .fold(0.0, f64::max)
}

#[test]
fn exp_relative_error() {
    let e = max_rel_err(sweep(-87.3, 88.7, 2_000_000), fm::exp, f64::exp);
    assert!(e <= 2e-7, "exp: {e:e}");
    let e = max_rel_err(sweep(-1.0, 1.0, 200_000), fm::exp, f64::exp);
    assert!(e <= 2e-7, "exp near 0: {e:e}");
}

#[test]
fn exp2_relative_error() {
    let e = max_rel_err(sweep(-125.9, 127.9, 2_000_000), fm::exp2, f64::exp2);
    assert!(e <= 2e-7, "exp2: {e:e}");
    // integers are exact
    for k in -149..=127 {
        assert_eq!(fm::exp2(k as f32) as f64, 2f64.powi(k), "exp2({k})");
    }
}

#[test]
fn exp_subnormal_and_overflow() {
    // In the subnormal range the result is within one subnormal step (2^-149) of the truth.
    let step = 2f64.powi(-149);
    for x in sweep(-103.9, -87.4, 100_000) {
        let got = fm::exp(x) as f64;
        assert!((got - (x as f64).exp()).abs() <= step, "exp({x})");
    }
    for x in sweep(-149.9, -126.1, 100_000) {
        let got = fm::exp2(x) as f64;
        assert!((got - (x as f64).exp2()).abs() <= step, "exp2({x})");
    }
    assert_eq!(fm::exp(-104.0), 0.0);
    assert_eq!(fm::exp(-1000.0), 0.0);
    assert_eq!(fm::exp(88.8), f32::INFINITY);
    assert_eq!(fm::exp(1000.0), f32::INFINITY);
    assert_eq!(fm::exp2(128.0), f32::INFINITY);
    assert_eq!(fm::exp2(-151.0), 0.0);
    assert_eq!(fm::exp(0.0), 1.0);
    assert_eq!(fm::exp(-0.0), 1.0);
    assert_eq!(fm::exp2(0.0), 1.0);
    assert_eq!(fm::exp(f32::INFINITY), f32::INFINITY);
    assert_eq!(fm::exp(f32::NEG_INFINITY), 0.0);
    assert_eq!(fm::exp2(f32::NEG_INFINITY), 0.0);
    assert!(fm::exp(f32::NAN).is_nan() && fm::exp2(f32::NAN).is_nan());
    assert_eq!(fm::exp(1e-30), 1.0);
}

/// Positive finite floats of every magnitude (normal and subnormal).
fn positive_floats() -> Vec<f32> {
    let mut bits = Bits(11);
    let mut v: Vec<f32> = (0..500_000)
        .map(|_| f32::from_bits(bits.next() % 0x7F80_0000))
        .filter(|x| *x > 0.0)
        .collect();
    v.extend(sweep(0.01, 100.0, 500_000));
    v.extend([f32::MIN_POSITIVE, 1e-45, f32::MAX, 1.0]);
    v
}

#[test]
fn log_relative_error() {
    let xs = positive_floats();
    let away_from_one = || xs.iter().copied().filter(|x| (x - 1.0).abs() > 0.01);
    let e = max_rel_err(away_from_one(), fm::log, f64::ln);
    assert!(e <= 3e-7, "log: {e:e}");
    let e = max_rel_err(away_from_one(), fm::log2, f64::log2);
    assert!(e <= 3e-7, "log2: {e:e}");
    // Near 1 the value is small: check the absolute error and the relative one separately.
    let near = || sweep(0.5, 2.0, 1_000_000);
    assert!(max_abs_err(near(), fm::log, f64::ln) <= 1e-7);
    assert!(max_abs_err(near(), fm::log2, f64::log2) <= 1.5e-7);
    let close = || sweep(0.99, 1.01, 100_000).filter(|x| *x != 1.0);
    let e = max_rel_err(close(), fm::log, f64::ln);
    assert!(e <= 3e-7, "log near 1: {e:e}");
}

#[test]
fn log_extremes() {
    assert_eq!(fm::log(1.0), 0.0);
    assert_eq!(fm::log2(1.0), 0.0);
    assert_eq!(fm::log2(1024.0), 10.0);
    assert_eq!(fm::log2(0.125), -3.0);
    assert_eq!(fm::log2(1e-45), -149.0);
    for x in [0.0, -0.0] {
        assert_eq!(fm::log(x), f32::NEG_INFINITY);
        assert_eq!(fm::log2(x), f32::NEG_INFINITY);
    }
    assert_eq!(fm::log(f32::INFINITY), f32::INFINITY);
    for x in [-1.0, -1e-45, f32::NEG_INFINITY, f32::NAN] {
        assert!(fm::log(x).is_nan() && fm::log2(x).is_nan(), "log({x})");
    }
}

#[test]
fn pow_relative_error_in_shading_ranges() {
    let mut bits = Bits(5);
    for _ in 0..1_000_000 {
        let x = bits.uniform(0.0, 4.0);
        let y = bits.uniform(-8.0, 64.0);
        let want = (x as f64).powf(y as f64);
        if x == 0.0 || !(1e-37..=1e37).contains(&want) {
            continue;
        }
        let rel = ((fm::pow(x, y) as f64 - want) / want).abs();
        let t = (y as f64 * (x as f64).log2()).abs();
        assert!(rel <= 3e-7 * (1.0 + t), "pow({x}, {y}): {rel:e}");
    }
    for (x, y) in [(2.0f32, 0.5f32), (0.5, 2.2), (10.0, 3.0), (0.9, 100.0), (3.0, -2.0)] {
        let want = (x as f64).powf(y as f64);
        assert!(((fm::pow(x, y) as f64 - want) / want).abs() <= 2e-6, "pow({x},{y})");
    }
}

#[test]
fn pow_special_cases_match_std() {
    let xs = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        2.0,
        -2.0,
        0.5,
        -0.5,
        -8.0,
        1e-45,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ];
    let ys = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        2.0,
        -2.0,
        3.0,
        -3.0,
        0.5,
        -0.5,
        1.0 / 3.0,
        1e10,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ];
    for x in xs {
        for y in ys {
            let got = fm::pow(x, y);
            let want = x.powf(y);
            let ok = same(got, want)
                || (want.is_finite() && want != 0.0 && ((got - want) / want).abs() <= 1e-6);
            assert!(ok, "pow({x}, {y}) = {got}, std {want}");
        }
    }
}

#[test]
fn atan_relative_error() {
    let mut bits = Bits(13);
    let mut xs: Vec<f32> = sweep(-20.0, 20.0, 1_000_000).collect();
    xs.extend((0..300_000).map(|_| f32::from_bits(bits.next() & 0xFF7F_FFFF)));
    let e = max_rel_err(xs.iter().copied().filter(|x| *x != 0.0), fm::atan, f64::atan);
    assert!(e <= 3e-7, "atan: {e:e}");
    assert!(same(fm::atan(0.0), 0.0) && same(fm::atan(-0.0), -0.0));
    assert_eq!(fm::atan(f32::INFINITY), std::f32::consts::FRAC_PI_2);
    assert_eq!(fm::atan(f32::NEG_INFINITY), -std::f32::consts::FRAC_PI_2);
    assert!(fm::atan(f32::NAN).is_nan());
}

#[test]
fn atan2_error_and_quadrants() {
    let mut bits = Bits(17);
    let mut worst = 0.0f64;
    for _ in 0..1_000_000 {
        let (y, x) = (bits.uniform(-10.0, 10.0), bits.uniform(-10.0, 10.0));
        let want = (y as f64).atan2(x as f64);
        let err = ((fm::atan2(y, x) as f64 - want) / want).abs();
        worst = worst.max(err);
    }
    assert!(worst <= 3e-7, "atan2: {worst:e}");
    let inf = f32::INFINITY;
    let cases = [0.0, -0.0, 1.0, -1.0, 1e-45, -1e-45, 3e38, -3e38, inf, -inf, 0.5, -2.0];
    for y in cases {
        for x in cases {
            let (got, want) = (fm::atan2(y, x), y.atan2(x));
            let ok = same(got, want) || ((got - want) / want).abs() <= 3e-7;
            assert!(ok, "atan2({y}, {x}) = {got}, std {want}");
        }
        assert!(fm::atan2(y, f32::NAN).is_nan() && fm::atan2(f32::NAN, y).is_nan());
    }
}

#[test]
fn asin_acos_absolute_error() {
    let xs = || sweep(-1.0, 1.0, 2_000_000);
    let e = max_abs_err(xs(), fm::asin, f64::asin);
    assert!(e <= 2.5e-7, "asin: {e:e}");
    let e = max_abs_err(xs(), fm::acos, f64::acos);
    assert!(e <= 3.5e-7, "acos: {e:e}");
    // relative accuracy where the values are small
    let e = max_rel_err(sweep(1e-6, 0.01, 100_000), fm::asin, f64::asin);
    assert!(e <= 3e-7, "asin near 0: {e:e}");
    let near_one = || sweep(0.999, 1.0, 100_000).filter(|x| *x < 1.0);
    let e = max_rel_err(near_one(), fm::acos, f64::acos);
    assert!(e <= 3e-7, "acos near 1: {e:e}");
    assert_eq!(fm::asin(1.0), std::f32::consts::FRAC_PI_2);
    assert_eq!(fm::asin(-1.0), -std::f32::consts::FRAC_PI_2);
    assert_eq!(fm::acos(1.0), 0.0);
    assert_eq!(fm::acos(-1.0), std::f32::consts::PI);
    assert!(same(fm::asin(-0.0), -0.0));
    for x in [1.0001, -2.0, f32::INFINITY, f32::NAN] {
        assert!(fm::asin(x).is_nan() && fm::acos(x).is_nan(), "{x}");
    }
}

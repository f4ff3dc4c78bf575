//! noise, pnoise and cellnoise: range, lattice values, continuity, periodicity, cells,
//! statistics and channel independence.

mod common;

use common::{Bits, correlation, mean_var};
use rsl_runtime::glam::Vec3;
use rsl_runtime::ops::noise as n;

/// A sample point in up to four dimensions.
type P4 = (Vec3, f32);
/// A named float noise of a sample point.
type FloatNoise = (&'static str, Box<dyn Fn(P4) -> f32>);
/// A named Vec3 noise of a sample point.
type VectorNoise = (&'static str, Box<dyn Fn(P4) -> Vec3>);

fn sample(b: &mut Bits, lo: f32, hi: f32) -> P4 {
    (b.point(lo, hi), b.uniform(lo, hi))
}

/// Every float-valued gradient noise, as a function of a 4-D point (extra coordinates unused).
/// The periodic ones get periods that are long against the sampled ranges of the statistical
/// tests (with a period of 5 a sample would only ever see 5 gradients).
fn float_noises() -> Vec<FloatNoise> {
    vec![
        ("noise1", Box::new(|(p, _): P4| n::noise1(p.x))),
        ("noise2", Box::new(|(p, _): P4| n::noise2(p.x, p.y))),
        ("noise3", Box::new(|(p, _): P4| n::noise3(p))),
        ("noise4", Box::new(|(p, t): P4| n::noise4(p, t))),
        ("pnoise1", Box::new(|(p, _): P4| n::pnoise1(p.x, 501.0))),
        ("pnoise2", Box::new(|(p, _): P4| n::pnoise2(p.x, p.y, 203.0, 307.0))),
        ("pnoise3", Box::new(|(p, _): P4| n::pnoise3(p, Vec3::new(32.0, 64.0, 96.0)))),
        ("pnoise4", Box::new(|(p, t): P4| n::pnoise4(p, t, Vec3::splat(30.0), 20.0))),
    ]
}

/// Every Vec3-valued gradient noise.
fn vector_noises() -> Vec<VectorNoise> {
    vec![
        ("vnoise1", Box::new(|(p, _): P4| n::vnoise1(p.x))),
        ("vnoise2", Box::new(|(p, _): P4| n::vnoise2(p.x, p.y))),
        ("vnoise3", Box::new(|(p, _): P4| n::vnoise3(p))),
        ("vnoise4", Box::new(|(p, t): P4| n::vnoise4(p, t))),
        ("vpnoise1", Box::new(|(p, _): P4| n::vpnoise1(p.x, 501.0))),
        ("vpnoise2", Box::new(|(p, _): P4| n::vpnoise2(p.x, p.y, 203.0, 307.0))),
        ("vpnoise3", Box::new(|(p, _): P4| n::vpnoise3(p, Vec3::new(32.0, 64.0, 96.0)))),
        ("vpnoise4", Box::new(|(p, t): P4| n::vpnoise4(p, t, Vec3::splat(30.0), 20.0))),
    ]
}

/// Every float cell noise, with the number of dimensions it reads.
fn cell_noises() -> Vec<(FloatNoise, usize)> {
    vec![
        (("cellnoise1", Box::new(|(p, _): P4| n::cellnoise1(p.x))), 1),
        (("cellnoise2", Box::new(|(p, _): P4| n::cellnoise2(p.x, p.y))), 2),
        (("cellnoise3", Box::new(|(p, _): P4| n::cellnoise3(p))), 3),
        (("cellnoise4", Box::new(|(p, t): P4| n::cellnoise4(p, t))), 4),
    ]
}

fn vcell_noises() -> Vec<VectorNoise> {
    vec![
        ("vcellnoise1", Box::new(|(p, _): P4| n::vcellnoise1(p.x))),
        ("vcellnoise2", Box::new(|(p, _): P4| n::vcellnoise2(p.x, p.y))),
        ("vcellnoise3", Box::new(|(p, _): P4| n::vcellnoise3(p))),
        ("vcellnoise4", Box::new(|(p, t): P4| n::vcellnoise4(p, t))),
    ]
}

#[test]
fn gradient_noise_stays_in_unit_interval() {
    let mut b = Bits(1);
    let pts: Vec<P4> = (0..100_000).map(|_| sample(&mut b, -300.0, 300.0)).collect();
    for (name, f) in float_noises() {
        for &p in &pts {
            let v = f(p);
            assert!((0.0..=1.0).contains(&v), "{name}{p:?} = {v}");
        }
    }
    for (name, f) in vector_noises() {
        for &p in pts.iter().take(30_000) {
            let v = f(p);
            assert!(v.cmpge(Vec3::ZERO).all() && v.cmple(Vec3::ONE).all(), "{name}{p:?}");
        }
    }
}

#[test]
fn half_at_lattice_points() {
    for i in -6..=6 {
        for j in -3..=3 {
            let (x, y) = (i as f32, j as f32 * 7.0);
            let p = (Vec3::new(x, y, (i * j) as f32), (j - i) as f32);
            for (name, f) in float_noises() {
                assert_eq!(f(p), 0.5, "{name}{p:?}");
            }
            for (name, f) in vector_noises() {
                assert_eq!(f(p), Vec3::splat(0.5), "{name}{p:?}");
            }
        }
    }
}

#[test]
fn continuity() {
    // The noise has bounded derivatives, so a step of 1e-3 moves it by well under 1e-2; across
    // cell boundaries too (points are sampled on both sides of integers).
    let mut b = Bits(2);
    let eps = 1e-3;
    for _ in 0..20_000 {
        let mut p = sample(&mut b, -50.0, 50.0);
        if b.next() % 4 == 0 {
            p.0.x = p.0.x.round() - 0.5 * eps; // straddle a lattice plane
        }
        let q = (p.0 + Vec3::new(eps, 0.7 * eps, -0.4 * eps), p.1 + 0.5 * eps);
        for (name, f) in float_noises() {
            let d = (f(p) - f(q)).abs();
            assert!(d < 1e-2, "{name} jumps by {d} near {p:?}");
        }
    }
}

#[test]
fn periodicity() {
    let mut b = Bits(3);
    // multiples of 2^-10, so that x + k·period is exact and the fraction does not move
    let q = |v: f32| (v * 1024.0).round() / 1024.0;
    for _ in 0..5_000 {
        let (p, t) = sample(&mut b, -20.0, 20.0);
        let (p, t) = (Vec3::new(q(p.x), q(p.y), q(p.z)), q(t));
        let per = Vec3::new(
            (b.next() % 8 + 1) as f32,
            (b.next() % 8 + 1) as f32,
            (b.next() % 8 + 1) as f32,
        );
        let tp = (b.next() % 5 + 1) as f32;
        let k = [-2.0, -1.0, 1.0, 3.0][(b.next() % 4) as usize];
        let close = |a: f32, c: f32| (a - c).abs() <= 1e-6;
        assert!(close(n::pnoise1(p.x + k * per.x, per.x), n::pnoise1(p.x, per.x)));
        assert!(close(
            n::pnoise2(p.x + k * per.x, p.y - k * per.y, per.x, per.y),
            n::pnoise2(p.x, p.y, per.x, per.y)
        ));
        let shifted = p + k * per * Vec3::new(1.0, -1.0, 1.0);
        assert!(close(n::pnoise3(shifted, per), n::pnoise3(p, per)));
        assert!(close(n::pnoise4(shifted, t + k * tp, per, tp), n::pnoise4(p, t, per, tp)));
        let dv = n::vpnoise3(shifted, per) - n::vpnoise3(p, per);
        assert!(dv.abs().max_element() <= 1e-6);
        let dv = n::vpnoise4(shifted, t - k * tp, per, tp) - n::vpnoise4(p, t, per, tp);
        assert!(dv.abs().max_element() <= 1e-6);
        let dv = n::vpnoise1(p.x + k * per.x, per.x) - n::vpnoise1(p.x, per.x);
        assert!(dv.abs().max_element() <= 1e-6);
        let dv =
            n::vpnoise2(p.x, p.y + k * per.y, per.x, per.y) - n::vpnoise2(p.x, p.y, per.x, per.y);
        assert!(dv.abs().max_element() <= 1e-6);
    }
}

#[test]
fn period_rounding_and_non_periodic_dimensions() {
    let mut b = Bits(4);
    for _ in 0..2_000 {
        let (p, t) = sample(&mut b, -10.0, 10.0);
        // periods are rounded with floor(p + 0.5)
        assert_eq!(n::pnoise1(p.x, 2.6), n::pnoise1(p.x, 3.0));
        assert_eq!(n::pnoise1(p.x, 3.49), n::pnoise1(p.x, 3.0));
        assert_eq!(n::pnoise1(p.x, 2.5), n::pnoise1(p.x, 3.0));
        // a period that rounds below 1 means "not periodic": plain noise
        for none in [0.0, -3.0, 0.4, f32::NAN] {
            assert_eq!(n::pnoise1(p.x, none), n::noise1(p.x));
            assert_eq!(n::pnoise3(p, Vec3::splat(none)), n::noise3(p));
            assert_eq!(n::pnoise4(p, t, Vec3::splat(none), none), n::noise4(p, t));
            assert_eq!(n::vpnoise2(p.x, p.y, none, none), n::vnoise2(p.x, p.y));
        }
        // periodic in x only
        let v = n::pnoise2(p.x, p.y, 4.0, 0.0);
        assert!((n::pnoise2(p.x + 4.0, p.y, 4.0, 0.0) - v).abs() <= 1e-6);
    }
    // ... and not periodic in y: shifting y by 4 changes the value somewhere
    let moved = (0..200)
        .map(|i| (i as f32 * 0.37, i as f32 * 0.21 + 0.5))
        .filter(|&(x, y)| {
            (n::pnoise2(x, y + 4.0, 4.0, 0.0) - n::pnoise2(x, y, 4.0, 0.0)).abs() > 1e-3
        })
        .count();
    assert!(moved > 150, "only {moved} of 200 moved");
}

#[test]
fn statistics_of_gradient_noise() {
    let mut b = Bits(5);
    let pts: Vec<P4> = (0..100_000).map(|_| sample(&mut b, -500.0, 500.0)).collect();
    for (name, f) in float_noises() {
        let v: Vec<f64> = pts.iter().map(|&p| f(p) as f64).collect();
        let (mean, var) = mean_var(&v);
        assert!((mean - 0.5).abs() < 0.01, "{name} mean {mean}");
        let sd = var.sqrt();
        assert!((0.07..0.2).contains(&sd), "{name} spread {sd}");
        let (lo, hi) = v.iter().fold((1.0f64, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
        assert!(lo < 0.25 && hi > 0.75, "{name} range [{lo}, {hi}]");
    }
}

#[test]
fn vector_channels_are_decorrelated() {
    let mut b = Bits(6);
    let pts: Vec<P4> = (0..40_000).map(|_| sample(&mut b, -200.0, 200.0)).collect();
    let check = |name: &str, vals: Vec<Vec3>| {
        let ch: Vec<Vec<f64>> =
            (0..3).map(|c| vals.iter().map(|v| v[c] as f64).collect()).collect();
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let r = correlation(&ch[i], &ch[j]);
            assert!(r.abs() < 0.1, "{name}: channels {i},{j} correlate {r}");
        }
        for (c, values) in ch.iter().enumerate() {
            let (mean, var) = mean_var(values);
            assert!((mean - 0.5).abs() < 0.02 && var.sqrt() > 0.05, "{name}[{c}]");
        }
    };
    for (name, f) in vector_noises() {
        check(name, pts.iter().map(|&p| f(p)).collect());
    }
    // cells are wide: spread the points over many of them (also in 1-D)
    let cells: Vec<P4> = (0..40_000).map(|_| sample(&mut b, -1e6, 1e6)).collect();
    for (name, f) in vcell_noises() {
        check(name, cells.iter().map(|&p| f(p)).collect());
    }
}

#[test]
fn cellnoise_is_constant_in_cells_and_uses_floor() {
    let mut b = Bits(7);
    for _ in 0..5_000 {
        let corner = Vec3::new(
            b.uniform(-100.0, 100.0).floor(),
            b.uniform(-100.0, 100.0).floor(),
            b.uniform(-100.0, 100.0).floor(),
        );
        let ct = b.uniform(-100.0, 100.0).floor();
        let inside = |b: &mut Bits| -> P4 {
            let o = Vec3::new(b.uniform(0.0, 0.999), b.uniform(0.0, 0.999), b.uniform(0.0, 0.999));
            (corner + o, ct + b.uniform(0.0, 0.999))
        };
        let (p, q) = (inside(&mut b), inside(&mut b));
        for ((name, f), _) in cell_noises() {
            assert_eq!(f(p), f(q), "{name} differs inside the cell at {corner}");
            assert_eq!(f((corner, ct)), f(p), "{name}: the cell includes its lower corner");
        }
        for (name, f) in vcell_noises() {
            assert_eq!(f(p), f(q), "{name}");
        }
    }
    // negative inputs: -0.5 and -1.0 are in cell -1, 0.0 and 0.5 in cell 0
    assert_eq!(n::cellnoise1(-0.5), n::cellnoise1(-1.0));
    assert_eq!(n::cellnoise1(-0.001), n::cellnoise1(-0.999));
    assert_eq!(n::cellnoise1(0.0), n::cellnoise1(0.999));
    assert_eq!(n::cellnoise1(-0.0), n::cellnoise1(0.5));
    assert_ne!(n::cellnoise1(-0.5), n::cellnoise1(0.5));
    assert_eq!(
        n::cellnoise3(Vec3::new(-0.2, -3.5, 2.1)),
        n::cellnoise3(Vec3::new(-0.9, -3.9, 2.9))
    );
}

#[test]
fn cellnoise_changes_across_cells() {
    for ((name, f), dims) in cell_noises() {
        let mut same = 0;
        let mut total = 0;
        for i in -500..500 {
            let base: P4 = (Vec3::new(i as f32 + 0.5, 0.5 * i as f32 + 0.25, 7.5), -2.5);
            for axis in 0..dims {
                let mut next = base;
                match axis {
                    0 => next.0.x += 1.0,
                    1 => next.0.y += 1.0,
                    2 => next.0.z += 1.0,
                    _ => next.1 += 1.0,
                }
                total += 1;
                if f(base) == f(next) {
                    same += 1;
                }
            }
        }
        // 24-bit values: an accidental tie is very unlikely
        assert!(same <= 1, "{name}: {same} of {total} neighbours equal");
    }
}

#[test]
fn cellnoise_is_uniform_and_independent() {
    for ((name, f), _) in cell_noises() {
        let vals: Vec<f64> = (0..100_000)
            .map(|i| {
                // x alone already makes every cell distinct, so the 1-D version is fair too
                let x = (i - 50_000) as f32 + 0.5;
                f((Vec3::new(x, (i % 7) as f32, (i % 11) as f32), (i % 13) as f32)) as f64
            })
            .collect();
        assert!(vals.iter().all(|v| (0.0..1.0).contains(v)), "{name}");
        let (mean, var) = mean_var(&vals);
        assert!((mean - 0.5).abs() < 0.005, "{name} mean {mean}");
        assert!((var - 1.0 / 12.0).abs() < 0.002, "{name} variance {var}");
        let mut bins = [0usize; 10];
        for v in &vals {
            bins[(v * 10.0) as usize] += 1;
        }
        for (k, count) in bins.iter().enumerate() {
            assert!((*count as f64 / 1e5 - 0.1).abs() < 0.006, "{name} bin {k}: {count}");
        }
        // neighbouring cells along x are uncorrelated
        let r = correlation(&vals[..vals.len() - 1], &vals[1..]);
        assert!(r.abs() < 0.02, "{name}: neighbour correlation {r}");
    }
}

#[test]
fn bad_input_gives_values_in_range() {
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 3.4e38, -3.4e38, 1e-45];
    for &x in &bad {
        for &y in &bad {
            let p = (Vec3::new(x, y, x), y);
            for (name, f) in float_noises() {
                let v = f(p);
                assert!((0.0..=1.0).contains(&v), "{name}({x}, {y}) = {v}");
            }
            for ((name, f), _) in cell_noises() {
                let v = f(p);
                assert!((0.0..1.0).contains(&v), "{name}({x}, {y}) = {v}");
            }
            assert!(n::vnoise3(p.0).is_finite() && n::vcellnoise4(p.0, y).is_finite());
        }
    }
    // NaN and infinite coordinates behave like lattice points
    assert_eq!(n::noise1(f32::NAN), 0.5);
    assert_eq!(n::noise1(f32::INFINITY), 0.5);
    assert_eq!(n::noise3(Vec3::new(f32::NAN, 2.0, -1.0)), 0.5);
    assert_eq!(n::pnoise1(f32::NAN, 4.0), 0.5);
}

#[test]
fn first_vector_channel_is_the_float_noise() {
    let mut b = Bits(8);
    for _ in 0..2_000 {
        let (p, t) = sample(&mut b, -30.0, 30.0);
        assert_eq!(n::vnoise1(p.x).x, n::noise1(p.x));
        assert_eq!(n::vnoise2(p.x, p.y).x, n::noise2(p.x, p.y));
        assert_eq!(n::vnoise3(p).x, n::noise3(p));
        assert_eq!(n::vnoise4(p, t).x, n::noise4(p, t));
        assert_eq!(n::vcellnoise3(p).x, n::cellnoise3(p));
    }
}

#[test]
fn cells_stay_distinct_at_large_coordinates() {
    // past 2^22 the cell id is no longer an integer conversion; cells must still be exact
    for base in [4_194_300.0f32, 5e6, 1e7, -1e7, 3e9] {
        let step = (base.abs() * f32::EPSILON).max(1.0); // the float spacing there, at least 1
        let mut last = f32::NAN;
        for k in 0..50 {
            let x = base + k as f32 * step;
            let v = n::cellnoise1(x);
            assert_ne!(v, last, "cellnoise1({x}) repeats its neighbour");
            last = v;
            if step == 1.0 && x.abs() < 8e6 {
                assert_eq!(n::cellnoise1(x + 0.5), v, "{x} + 0.5 is in the same cell");
            }
        }
    }
}

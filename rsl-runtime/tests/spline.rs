//! spline: basis names, hand-computed values for every basis, the basis matrices of the
//! RenderMan specification, knot-count checks and bad input.

use rsl_runtime::glam::Vec3;
use rsl_runtime::ops::spline::{Basis, SplineError, spline, spline_checked};

const ALL: [Basis; 6] =
    [Basis::CatmullRom, Basis::Bezier, Basis::BSpline, Basis::Hermite, Basis::Linear, Basis::Power];

fn close(a: f32, b: f32) -> bool {
    (a - b).abs() <= 1e-5 * (1.0 + b.abs())
}

macro_rules! assert_close {
    ($a:expr, $b:expr) => {{
        let (a, b): (f32, f32) = ($a, $b);
        assert!(close(a, b), "{} = {a}, expected {b}", stringify!($a));
    }};
}

#[test]
fn basis_names() {
    assert_eq!(Basis::default(), Basis::CatmullRom);
    for (name, b) in [
        ("catmull-rom", Basis::CatmullRom),
        ("Catmull-Rom", Basis::CatmullRom),
        ("bezier", Basis::Bezier),
        ("BEZIER", Basis::Bezier),
        ("bspline", Basis::BSpline),
        ("b-spline", Basis::BSpline),
        ("B-Spline", Basis::BSpline),
        ("hermite", Basis::Hermite),
        ("linear", Basis::Linear),
        ("power", Basis::Power),
    ] {
        assert_eq!(Basis::from_name(name), Some(b), "{name}");
        assert_eq!(Basis::parse(name), Ok(b));
    }
    for bad in ["", "cubic", "catmullrom ", "bsplines"] {
        assert_eq!(Basis::from_name(bad), None);
        assert_eq!(Basis::parse(bad), Err(SplineError::UnknownBasis(bad.to_string())));
    }
    for b in ALL {
        assert_eq!(Basis::from_name(b.name()), Some(b));
    }
}

/// The basis matrices as RenderMan's specification lists them (rows applied to [t³ t² t 1]).
fn matrix(b: Basis) -> [[f32; 4]; 4] {
    let scale = |m: [[f32; 4]; 4], s: f32| m.map(|r| r.map(|v| v * s));
    match b {
        Basis::CatmullRom => scale(
            [
                [-1.0, 3.0, -3.0, 1.0],
                [2.0, -5.0, 4.0, -1.0],
                [-1.0, 0.0, 1.0, 0.0],
                [0.0, 2.0, 0.0, 0.0],
            ],
            0.5,
        ),
        Basis::BSpline => scale(
            [
                [-1.0, 3.0, -3.0, 1.0],
                [3.0, -6.0, 3.0, 0.0],
                [-3.0, 0.0, 3.0, 0.0],
                [1.0, 4.0, 1.0, 0.0],
            ],
            1.0 / 6.0,
        ),
        Basis::Bezier => [
            [-1.0, 3.0, -3.0, 1.0],
            [3.0, -6.0, 3.0, 0.0],
            [-3.0, 3.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ],
        Basis::Hermite => [
            [2.0, 1.0, -2.0, 1.0],
            [-3.0, -2.0, 3.0, -1.0],
            [0.0, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ],
        Basis::Linear => [[0.0; 4], [0.0; 4], [0.0, -1.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0]],
        Basis::Power => {
            [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
        }
    }
}

#[test]
fn four_knots_follow_the_specification_matrices() {
    // With four knots there is one segment and t = value; knot j alone gives weight j.
    for b in ALL {
        let m = matrix(b);
        for i in 0..=20 {
            let t = i as f32 / 20.0;
            let tv = [t * t * t, t * t, t, 1.0];
            for j in 0..4 {
                let mut knots = [0.0f32; 4];
                knots[j] = 1.0;
                let want: f32 = (0..4).map(|r| tv[r] * m[r][j]).sum();
                assert_close!(spline(b, t, &knots), want);
            }
        }
    }
}

#[test]
fn catmull_rom_hits_the_inner_knots() {
    for n in [4usize, 5, 7, 10] {
        let knots: Vec<f32> = (0..n).map(|i| (i * i) as f32 + 0.5 * i as f32).collect();
        assert_eq!(spline(Basis::CatmullRom, 0.0, &knots), knots[1], "n = {n}");
        assert_close!(spline(Basis::CatmullRom, 1.0, &knots), knots[n - 2]);
        // and every knot in between at the segment boundaries
        let nseg = n - 3;
        for k in 0..=nseg {
            assert_close!(spline(Basis::CatmullRom, k as f32 / nseg as f32, &knots), knots[k + 1]);
        }
    }
}

#[test]
fn catmull_rom_segment_midpoints() {
    // at t = 1/2 the weights are (-1, 9, 9, -1)/16
    let k = [1.0, 2.0, 4.0, 8.0];
    assert_close!(spline(Basis::CatmullRom, 0.5, &k), 45.0 / 16.0);
    let k6 = [0.0, 1.0, 3.0, -2.0, 5.0, 4.0];
    // three segments; value 1/2 is the middle of segment 1 (knots 1..4)
    let want = (-1.0 + 9.0 * 3.0 + 9.0 * -2.0 - 5.0) / 16.0;
    assert_close!(spline(Basis::CatmullRom, 0.5, &k6), want);
    // value 1/6 is the middle of segment 0
    let want = (-0.0 + 9.0 * 1.0 + 9.0 * 3.0 + 2.0) / 16.0;
    assert_close!(spline(Basis::CatmullRom, 1.0 / 6.0, &k6), want);
}

#[test]
fn linear_interpolates_the_inner_knots() {
    // first and last knots are present but unused
    let k = [99.0, 0.0, 10.0, 20.0, 30.0, -99.0];
    assert_eq!(spline(Basis::Linear, 0.0, &k), 0.0);
    assert_close!(spline(Basis::Linear, 1.0 / 6.0, &k), 5.0);
    assert_close!(spline(Basis::Linear, 1.0 / 3.0, &k), 10.0);
    assert_close!(spline(Basis::Linear, 0.5, &k), 15.0);
    assert_close!(spline(Basis::Linear, 0.9, &k), 27.0);
    assert_close!(spline(Basis::Linear, 1.0, &k), 30.0);
}

#[test]
fn bezier_endpoints_and_midpoints() {
    let p = [1.0, 5.0, -2.0, 3.0];
    assert_eq!(spline(Basis::Bezier, 0.0, &p), 1.0);
    assert_eq!(spline(Basis::Bezier, 1.0, &p), 3.0);
    assert_close!(spline(Basis::Bezier, 0.5, &p), (1.0 + 15.0 - 6.0 + 3.0) / 8.0);
    // seven knots: two segments sharing p3
    let p7 = [1.0, 5.0, -2.0, 3.0, 0.0, 8.0, 4.0];
    assert_eq!(spline(Basis::Bezier, 0.0, &p7), 1.0);
    assert_close!(spline(Basis::Bezier, 0.5, &p7), 3.0);
    assert_close!(spline(Basis::Bezier, 1.0, &p7), 4.0);
    assert_close!(spline(Basis::Bezier, 0.25, &p7), 13.0 / 8.0);
    assert_close!(spline(Basis::Bezier, 0.75, &p7), (3.0 + 0.0 + 24.0 + 4.0) / 8.0);
}

#[test]
fn bspline_values() {
    let p = [1.0, 2.0, 6.0, 3.0];
    assert_close!(spline(Basis::BSpline, 0.0, &p), (1.0 + 8.0 + 6.0) / 6.0);
    assert_close!(spline(Basis::BSpline, 1.0, &p), (2.0 + 24.0 + 3.0) / 6.0);
    // t = 1/2: weights (1, 23, 23, 1)/48
    assert_close!(spline(Basis::BSpline, 0.5, &p), (1.0 + 46.0 + 138.0 + 3.0) / 48.0);
    // a B-spline of constant knots is that constant (the weights sum to 1)
    assert_close!(spline(Basis::BSpline, 0.37, &[2.5; 9]), 2.5);
}

#[test]
fn hermite_endpoints_and_tangents() {
    let (p0, t0, p1, t1) = (1.0f32, 4.0f32, 3.0f32, -2.0f32);
    let k = [p0, t0, p1, t1];
    assert_eq!(spline(Basis::Hermite, 0.0, &k), p0);
    assert_eq!(spline(Basis::Hermite, 1.0, &k), p1);
    // derivative with respect to t (one segment, so t = value) at both ends
    let h = 1e-3;
    let d0 = (spline(Basis::Hermite, h, &k) - p0) / h;
    let d1 = (p1 - spline(Basis::Hermite, 1.0 - h, &k)) / h;
    assert!((d0 - t0).abs() < 1e-2, "tangent at 0: {d0}");
    assert!((d1 - t1).abs() < 1e-2, "tangent at 1: {d1}");
    // midpoint: (P0 + P1)/2 + (T0 − T1)/8
    assert_close!(spline(Basis::Hermite, 0.5, &k), 2.0 + 6.0 / 8.0);
    // six knots: two segments, the middle point P1 at value 1/2
    let k6 = [p0, t0, p1, t1, 7.0, 0.0];
    assert_close!(spline(Basis::Hermite, 0.5, &k6), p1);
    assert_close!(spline(Basis::Hermite, 1.0, &k6), 7.0);
}

#[test]
fn power_basis() {
    let (a, b, c, d) = (2.0, -1.0, 0.5, 3.0);
    for t in [0.0f32, 0.25, 0.5, 1.0] {
        assert_close!(
            spline(Basis::Power, t, &[a, b, c, d]),
            a * t * t * t + b * t * t + c * t + d
        );
    }
}

#[test]
fn value_is_clamped() {
    let k = [1.0, 2.0, 4.0, 8.0, 3.0];
    for b in ALL {
        assert_eq!(spline(b, -3.0, &k), spline(b, 0.0, &k));
        assert_eq!(spline(b, 7.0, &k), spline(b, 1.0, &k));
        assert_eq!(spline(b, f32::NEG_INFINITY, &k), spline(b, 0.0, &k));
        assert_eq!(spline(b, f32::INFINITY, &k), spline(b, 1.0, &k));
        assert!(spline(b, f32::NAN, &k).is_nan());
    }
}

#[test]
fn vec3_knots_work_per_component() {
    let knots: Vec<Vec3> =
        (0..7).map(|i| Vec3::new(i as f32, (i * i) as f32, 10.0 - i as f32)).collect();
    for b in ALL {
        for v in [0.0f32, 0.1, 0.33, 0.5, 0.8, 1.0] {
            let got = spline(b, v, &knots);
            for c in 0..3 {
                let comp: Vec<f32> = knots.iter().map(|k| k[c]).collect();
                assert_eq!(got[c], spline(b, v, &comp), "{b} at {v}");
            }
        }
    }
}

#[test]
fn knot_count_rules() {
    for b in ALL {
        for n in 0..4 {
            assert_eq!(b.check(n), Err(SplineError::TooFewKnots { basis: b, count: n }));
        }
        assert_eq!(b.check(4), Ok(()));
    }
    for n in 4..40 {
        for b in [Basis::CatmullRom, Basis::BSpline, Basis::Linear] {
            assert_eq!(b.check(n), Ok(()));
        }
        let bez = Basis::Bezier.check(n);
        assert_eq!(bez.is_ok(), n % 3 == 1, "bezier with {n}");
        let her = Basis::Hermite.check(n);
        assert_eq!(her.is_ok(), n % 2 == 0, "hermite with {n}");
        let pow = Basis::Power.check(n);
        assert_eq!(pow.is_ok(), n % 4 == 0, "power with {n}");
    }
    assert_eq!(
        Basis::Bezier.check(6),
        Err(SplineError::UnusedKnots { basis: Basis::Bezier, count: 6, unused: 2 })
    );
    assert_eq!(Basis::Bezier.segments(6), 1);
    assert_eq!(Basis::Bezier.segments(7), 2);
    assert_eq!(Basis::Hermite.segments(8), 3);
    assert_eq!(Basis::CatmullRom.segments(4), 1);
    let msg = Basis::Hermite.check(5).unwrap_err().to_string();
    assert!(msg.contains("hermite") && msg.contains("2k+2"), "{msg}");
    let msg = Basis::Linear.check(2).unwrap_err().to_string();
    assert!(msg.contains("at least 4") && msg.contains('2'), "{msg}");
}

#[test]
fn wrong_counts_give_defined_values() {
    // no knots: zero
    for b in ALL {
        assert_eq!(spline::<f32>(b, 0.5, &[]), 0.0);
        assert_eq!(spline::<Vec3>(b, 0.5, &[]), Vec3::ZERO);
    }
    // one knot: the window is that knot four times; bases whose weights sum to 1 give it back
    for b in [Basis::CatmullRom, Basis::Bezier, Basis::BSpline, Basis::Linear] {
        assert_close!(spline(b, 0.3, &[4.0]), 4.0);
    }
    // three knots: padded to [a, b, c, c]
    let k3 = [1.0, 2.0, 6.0];
    assert_eq!(spline(Basis::CatmullRom, 0.0, &k3), 2.0);
    assert_close!(spline(Basis::CatmullRom, 1.0, &k3), 6.0);
    assert_eq!(
        spline(Basis::CatmullRom, 0.4, &k3),
        spline(Basis::CatmullRom, 0.4, &[1.0, 2.0, 6.0, 6.0])
    );
    // bezier with 6 knots: one segment, the last two knots ignored
    let k6 = [1.0, 5.0, -2.0, 3.0, 100.0, 200.0];
    assert_close!(spline(Basis::Bezier, 1.0, &k6), 3.0);
    let (v, err) = spline_checked(Basis::Bezier, 1.0, &k6);
    assert_close!(v, 3.0);
    assert!(matches!(err, Some(SplineError::UnusedKnots { unused: 2, .. })));
    let (v, err) = spline_checked(Basis::Bezier, 0.5, &k6[..4]);
    assert_close!(v, 1.625);
    assert_eq!(err, None);
}

#[test]
fn long_knot_lists() {
    let knots: Vec<f32> = (0..1000).map(|i| (i as f32 * 0.1).sin()).collect();
    for b in ALL {
        for i in 0..=1000 {
            assert!(spline(b, i as f32 / 1000.0, &knots).is_finite());
        }
    }
    // catmull-rom is continuous across its 997 segments
    let mut last = spline(Basis::CatmullRom, 0.0, &knots);
    for i in 1..=100_000 {
        let v = spline(Basis::CatmullRom, i as f32 / 100_000.0, &knots);
        assert!((v - last).abs() < 0.01, "jump at {i}");
        last = v;
    }
}

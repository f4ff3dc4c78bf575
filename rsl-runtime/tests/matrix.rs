//! RSL matrices: element order, products, inverse, builders and transforms, against
//! hand-multiplied matrices.

use core::f32::consts::FRAC_PI_2;
use rsl_runtime::glam::{Mat4, Vec3, vec3};
use rsl_runtime::ops::matrix::{
    MatrixError, comp, determinant, div, equal, from_rsl, from_scalar, inverse, mul, normal_matrix,
    rotate, rotation, scalar_div, scale, scaling, setcomp, to_rsl, transform_normal,
    transform_point, transform_vector, translate, translation,
};

#[track_caller]
fn close3(a: Vec3, b: Vec3, tol: f32) {
    assert!((a - b).abs().max_element() <= tol, "{a} != {b}");
}

#[track_caller]
fn close_rsl(m: Mat4, expect: [f32; 16], tol: f32) {
    let got = to_rsl(m);
    for k in 0..16 {
        assert!(
            (got[k] - expect[k]).abs() <= tol,
            "element [{}][{}]: {} != {}\n got {got:?}",
            k / 4,
            k % 4,
            got[k],
            expect[k]
        );
    }
}

const IDENTITY: [f32; 16] =
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

fn counting() -> [f32; 16] {
    core::array::from_fn(|k| k as f32 + 1.0)
}

#[test]
fn rsl_elements_are_row_major() {
    let vals = counting();
    let m = from_rsl(vals);
    assert_eq!(to_rsl(m), vals);
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(comp(m, r as f32, c as f32), (vals[4 * r + c], None));
        }
    }
    // Indices are rounded down.
    assert_eq!(comp(m, 2.9, 1.5), (vals[9], None));
    assert_eq!(to_rsl(from_scalar(1.0)), IDENTITY);
    assert_eq!(to_rsl(from_scalar(0.0)), [0.0; 16]);
}

#[test]
fn translation_sits_in_row_three() {
    let m = translate(from_scalar(1.0), vec3(4.0, 5.0, 6.0));
    assert_eq!(comp(m, 3.0, 0.0), (4.0, None));
    assert_eq!(comp(m, 3.0, 1.0), (5.0, None));
    assert_eq!(comp(m, 3.0, 2.0), (6.0, None));
    assert_eq!(comp(m, 0.0, 3.0), (0.0, None));
    assert_eq!(
        to_rsl(m),
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 4.0, 5.0, 6.0, 1.0]
    );
}

#[test]
fn out_of_range_components() {
    let m = from_rsl(counting());
    for (r, c) in [(4.0, 0.0), (0.0, 4.0), (-0.5, 0.0), (f32::NAN, 1.0), (1.0, f32::INFINITY)] {
        let (v, e) = comp(m, r, c);
        assert_eq!(v, 0.0);
        assert!(matches!(e, Some(MatrixError::IndexOutOfRange { .. })), "({r}, {c})");
    }
    let mut n = m;
    assert_eq!(setcomp(&mut n, 1.0, 2.0, -7.0), None);
    assert_eq!(comp(n, 1.0, 2.0), (-7.0, None));
    assert_eq!(to_rsl(n)[6], -7.0);
    let before = n;
    assert_eq!(
        setcomp(&mut n, 0.0, 4.0, 1.0),
        Some(MatrixError::IndexOutOfRange { row: 0.0, col: 4.0 })
    );
    assert_eq!(n, before);
}

#[test]
fn product_applies_the_left_matrix_first() {
    // A = [[1,2,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], B = [[1,0,0,0],[3,1,0,0],[0,0,1,0],...].
    // By hand: row 0 of A*B = 1*(1,0,0,0) + 2*(3,1,0,0) = (7,2,0,0); row 1 = (3,1,0,0).
    let mut a = IDENTITY;
    a[1] = 2.0;
    let mut b = IDENTITY;
    b[4] = 3.0;
    let ab = mul(from_rsl(a), from_rsl(b));
    let mut expect = IDENTITY;
    expect[0] = 7.0;
    expect[1] = 2.0;
    expect[4] = 3.0;
    expect[5] = 1.0;
    assert_eq!(to_rsl(ab), expect);
    // And B*A: row 0 = (1,2,0,0), row 1 = 3*(1,2,0,0) + (0,1,0,0) = (3,7,0,0).
    let mut expect_ba = IDENTITY;
    expect_ba[1] = 2.0;
    expect_ba[4] = 3.0;
    expect_ba[5] = 7.0;
    assert_eq!(to_rsl(mul(from_rsl(b), from_rsl(a))), expect_ba);
    // p * (A*B) = (p*A)*B.
    let p = vec3(1.0, -2.0, 0.5);
    let (ma, mb) = (from_rsl(a), from_rsl(b));
    close3(transform_point(ab, p), transform_point(mb, transform_point(ma, p)), 1e-6);
}

#[test]
fn builders_compose_like_ri_calls() {
    // translate then rotate: result = R * T (row vectors), so a point is rotated about z by
    // 90 degrees, then moved by (1,0,0). R rows: (0,1,0,0), (-1,0,0,0), (0,0,1,0), (0,0,0,1);
    // R * T by hand = R with row 3 = (1,0,0,1).
    let m = rotate(translate(from_scalar(1.0), vec3(1.0, 0.0, 0.0)), FRAC_PI_2, Vec3::Z);
    close_rsl(
        m,
        [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0],
        1e-6,
    );
    close3(transform_point(m, vec3(1.0, 0.0, 0.0)), vec3(1.0, 1.0, 0.0), 1e-6);

    // translate then scale: S * T = diag(2,3,4,1) with row 3 = (1,2,3,1).
    let m = scale(translate(from_scalar(1.0), vec3(1.0, 2.0, 3.0)), vec3(2.0, 3.0, 4.0));
    assert_eq!(
        to_rsl(m),
        [2.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 1.0, 2.0, 3.0, 1.0]
    );
    assert_eq!(transform_point(m, Vec3::ONE), vec3(3.0, 5.0, 7.0));

    // scale then translate: T * S = diag(2,3,4,1) with row 3 = (1,2,3)*S = (2,6,12,1).
    let m = translate(scaling(vec3(2.0, 3.0, 4.0)), vec3(1.0, 2.0, 3.0));
    assert_eq!(
        to_rsl(m),
        [2.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 2.0, 6.0, 12.0, 1.0]
    );
    assert_eq!(transform_point(m, Vec3::ONE), vec3(4.0, 9.0, 16.0));

    // Builders on the identity are the plain matrices.
    assert_eq!(translate(Mat4::IDENTITY, Vec3::ONE), translation(Vec3::ONE));
    assert_eq!(scale(Mat4::IDENTITY, Vec3::ONE * 2.0), scaling(Vec3::ONE * 2.0));
}

#[test]
fn rotations_follow_the_right_hand_rule_in_radians() {
    let q = FRAC_PI_2;
    close3(transform_point(rotation(q, Vec3::Z), Vec3::X), Vec3::Y, 1e-6);
    close3(transform_point(rotation(q, Vec3::X), Vec3::Y), Vec3::Z, 1e-6);
    close3(transform_point(rotation(q, Vec3::Y), Vec3::Z), Vec3::X, 1e-6);
    // The axis need not be unit length.
    close3(transform_point(rotation(q, vec3(0.0, 0.0, 5.0)), Vec3::X), Vec3::Y, 1e-6);
    // pi radians, not degrees.
    close3(
        transform_point(rotate(Mat4::IDENTITY, core::f32::consts::PI, Vec3::Z), Vec3::X),
        -Vec3::X,
        1e-6,
    );
    // Aqsis' element formula for axis (x,y,z) = (0,0,1): R01 = t*x*y + s*z = sin.
    let a = 0.3f32;
    let (got, _) = comp(rotation(a, Vec3::Z), 0.0, 1.0);
    assert!((got - a.sin()).abs() < 1e-6);
    // A zero axis is no rotation.
    assert_eq!(rotation(1.0, Vec3::ZERO), Mat4::IDENTITY);
}

#[test]
fn translation_moves_points_but_not_vectors() {
    let m = translation(vec3(1.0, 2.0, 3.0));
    assert_eq!(transform_point(m, vec3(1.0, 1.0, 1.0)), vec3(2.0, 3.0, 4.0));
    assert_eq!(transform_vector(m, vec3(1.0, 1.0, 1.0)), vec3(1.0, 1.0, 1.0));
    let (n, e) = transform_normal(m, vec3(0.0, 0.0, 1.0));
    assert_eq!((n, e), (vec3(0.0, 0.0, 1.0), None));
}

#[test]
fn points_get_the_homogeneous_divide() {
    // Column 3 = (0,0,1,0): w = z. Row-major RSL elements.
    let mut e = IDENTITY;
    e[11] = 1.0;
    e[15] = 0.0;
    let m = from_rsl(e);
    assert_eq!(transform_point(m, vec3(2.0, 4.0, 2.0)), vec3(1.0, 2.0, 1.0));
    // w = 0 (z = 0 here) is guarded: the undivided coordinates come back, no inf/NaN.
    assert_eq!(transform_point(m, vec3(3.0, 5.0, 0.0)), vec3(3.0, 5.0, 0.0));
    // Vectors are not divided.
    assert_eq!(transform_vector(m, vec3(2.0, 4.0, 2.0)), vec3(2.0, 4.0, 2.0));
}

#[test]
fn normals_stay_perpendicular_under_non_uniform_scale() {
    // A tangent and a normal of a 45-degree plane.
    let t = vec3(1.0, 1.0, 0.0);
    let n = vec3(1.0, -1.0, 0.0);
    let m = rotate(scaling(vec3(2.0, 1.0, 0.5)), 0.7, vec3(1.0, 2.0, 3.0));
    let t2 = transform_vector(m, t);
    let (n2, err) = transform_normal(m, n);
    assert_eq!(err, None);
    assert!(t2.dot(n2).abs() < 1e-5, "{}", t2.dot(n2));
    // Treating the normal as a vector would not be perpendicular.
    assert!(t2.dot(transform_vector(m, n)).abs() > 0.5);
    // By hand: scaling x by 2 divides the normal's x by 2.
    let (n3, _) = transform_normal(scaling(vec3(2.0, 1.0, 1.0)), n);
    close3(n3, vec3(0.5, -1.0, 0.0), 1e-7);
}

#[test]
fn singular_normal_matrix_is_the_cofactor_matrix() {
    // Flattening z: a normal of the plane z = 0 still maps to the z axis.
    let (nm, err) = normal_matrix(scaling(vec3(2.0, 3.0, 0.0)));
    assert_eq!(err, Some(MatrixError::Singular));
    // Cofactors of diag(2,3,0): diag(0, 0, 6).
    close3(nm * vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 6.0), 1e-6);
    close3(nm * vec3(1.0, 0.0, 0.0), Vec3::ZERO, 1e-6);
}

#[test]
fn inverse_times_matrix_is_identity() {
    let m = rotate(
        translate(scaling(vec3(2.0, -3.0, 0.5)), vec3(1.0, -4.0, 2.5)),
        0.8,
        vec3(0.3, -1.0, 0.2),
    );
    let mut e = to_rsl(m);
    e[3] = 0.1; // a projective element too
    let m = from_rsl(e);
    let (inv, err) = inverse(m);
    assert_eq!(err, None);
    close_rsl(mul(inv, m), IDENTITY, 1e-5);
    close_rsl(mul(m, inv), IDENTITY, 1e-5);
    let (q, err) = div(m, m);
    assert_eq!(err, None);
    close_rsl(q, IDENTITY, 1e-5);
    let (r, err) = scalar_div(1.0, m);
    assert_eq!(err, None);
    assert_eq!(r, inv);
}

#[test]
fn division_by_hand() {
    // 2 / scale(2,2,2) = 2 * diag(.5,.5,.5,1) = diag(1,1,1,2).
    let (m, err) = scalar_div(2.0, scaling(Vec3::splat(2.0)));
    assert_eq!(err, None);
    let mut expect = IDENTITY;
    expect[15] = 2.0;
    assert_eq!(to_rsl(m), expect);
    // T(1,2,3) / T(1,0,0) = T(0,2,3).
    let (m, _) = div(translation(vec3(1.0, 2.0, 3.0)), translation(Vec3::X));
    assert_eq!(transform_point(m, Vec3::ZERO), vec3(0.0, 2.0, 3.0));
}

#[test]
fn singular_inverse_is_identity_with_an_error() {
    for m in [
        from_scalar(0.0),
        scaling(vec3(1.0, 0.0, 1.0)),
        from_rsl([1.0; 16]),
        from_rsl([f32::NAN; 16]),
    ] {
        assert_eq!(inverse(m), (Mat4::IDENTITY, Some(MatrixError::Singular)));
    }
    let a = translation(Vec3::ONE);
    assert_eq!(div(a, from_scalar(0.0)), (a, Some(MatrixError::Singular)));
    assert_eq!(scalar_div(3.0, from_scalar(0.0)), (from_scalar(3.0), Some(MatrixError::Singular)));
}

#[test]
fn determinants_of_known_matrices() {
    assert_eq!(determinant(scaling(vec3(2.0, 3.0, 4.0))), 24.0);
    assert_eq!(determinant(translation(vec3(5.0, 6.0, 7.0))), 1.0);
    assert!((determinant(rotation(0.4, vec3(1.0, 1.0, 0.0))) - 1.0).abs() < 1e-6);
    // Upper triangular: the product of the diagonal, 1*5*8*10.
    let tri = [1.0, 2.0, 3.0, 4.0, 0.0, 5.0, 6.0, 7.0, 0.0, 0.0, 8.0, 9.0, 0.0, 0.0, 0.0, 10.0];
    assert_eq!(determinant(from_rsl(tri)), 400.0);
    // Swapping two rows of the identity negates it.
    let mut swap = IDENTITY;
    swap[0] = 0.0;
    swap[1] = 1.0;
    swap[4] = 1.0;
    swap[5] = 0.0;
    assert_eq!(determinant(from_rsl(swap)), -1.0);
    assert_eq!(determinant(from_rsl(counting())), 0.0);
}

#[test]
fn equality_is_elementwise() {
    let a = from_rsl(counting());
    assert!(equal(a, from_rsl(counting())));
    let mut b = counting();
    b[7] += 1.0;
    assert!(!equal(a, from_rsl(b)));
    let nan = from_rsl([f32::NAN; 16]);
    assert!(!equal(nan, nan));
}

//! Per-light lighting terms, against hand computations.

use rsl_runtime::glam::{Vec3, vec3};
use rsl_runtime::ops::lighting::{
    SPECULAR_EXPONENT_SCALE, diffuse_term, phong_reflection, phong_term, phong_term_with,
    specular_exponent, specular_term, specularbrdf,
};

#[track_caller]
fn close3(a: Vec3, b: Vec3, tol: f32) {
    assert!((a - b).abs().max_element() <= tol, "{a} != {b}");
}

#[track_caller]
fn close(a: f32, b: f32, tol: f32) {
    assert!((a - b).abs() <= tol, "{a} != {b}");
}

const S60: f32 = 0.866_025_4; // sin 60 degrees

#[test]
fn diffuse_is_cl_times_the_cosine() {
    let cl = vec3(1.0, 0.5, 0.25);
    // Overhead light, L not normalized.
    close3(diffuse_term(cl, vec3(0.0, 0.0, 2.0), Vec3::Z), cl, 1e-7);
    // 60 degrees off the normal: cos = 1/2.
    close3(diffuse_term(cl, vec3(S60, 0.0, 0.5) * 7.0, Vec3::Z), cl * 0.5, 1e-6);
    // Grazing and zero L.
    close3(diffuse_term(cl, Vec3::X, Vec3::Z), Vec3::ZERO, 1e-7);
    assert_eq!(diffuse_term(cl, Vec3::ZERO, Vec3::Z), Vec3::ZERO);
}

#[test]
fn specular_exponent_is_eight_over_roughness() {
    assert_eq!(SPECULAR_EXPONENT_SCALE, 8.0);
    close(specular_exponent(0.1), 80.0, 1e-4);
    assert_eq!(specular_exponent(0.5), 16.0);
    // Zero, negative and NaN roughness are raised to the minimum: a finite exponent.
    for r in [0.0, -1.0, f32::NAN] {
        assert_eq!(specular_exponent(r), 8e6);
    }
}

#[test]
fn specularbrdf_by_hand() {
    let n = Vec3::Z;
    let v = Vec3::Z;
    // L along V: H = N, N.H = 1.
    assert_eq!(specularbrdf(vec3(0.0, 0.0, 3.0), n, v, 0.2), 1.0);
    // L at 60 degrees: H is at 30 degrees, N.H = cos 30 and (cos^2 30)^8 = 0.75^8 with
    // roughness 0.5 (exponent 16).
    let l = vec3(S60, 0.0, 0.5) * 4.0;
    close(specularbrdf(l, n, v, 0.5), 0.75f32.powi(8), 1e-6);
    // Roughness 0.25 (exponent 32): 0.75^16.
    close(specularbrdf(l, n, v, 0.25), 0.75f32.powi(16), 1e-6);
    // L opposite V: H = 0, no highlight; L below the horizon: N.H < 0 -> 0.
    assert_eq!(specularbrdf(-v, n, v, 0.3), 0.0);
    assert_eq!(specularbrdf(vec3(0.0, 0.0, -1.0), n, vec3(0.1, 0.0, -1.0).normalize(), 0.3), 0.0);
    // Zero roughness stays finite: a pin-point highlight.
    assert_eq!(specularbrdf(v, n, v, 0.0), 1.0);
    assert_eq!(specularbrdf(l, n, v, 0.0), 0.0);
}

#[test]
fn specular_term_scales_cl() {
    let cl = vec3(2.0, 1.0, 0.5);
    let l = vec3(S60, 0.0, 0.5);
    close3(specular_term(cl, l, Vec3::Z, Vec3::Z, 0.5), cl * 0.75f32.powi(8), 1e-6);
}

#[test]
fn phong_by_hand() {
    let cl = vec3(1.0, 0.5, 0.25);
    // V along N: R = N. L at 60 degrees: R.Ln = 1/2, size 2 -> 1/4.
    close3(phong_term(cl, vec3(S60, 0.0, 0.5), Vec3::Z, Vec3::Z, 2.0), cl * 0.25, 1e-6);
    // V at 60 degrees on one side, L mirrored on the other: R = Ln, full highlight. Inputs
    // need not be unit length.
    let v = vec3(S60, 0.0, 0.5) * 3.0;
    let l = vec3(-S60, 0.0, 0.5) * 5.0;
    let n = Vec3::Z * 2.0;
    close3(phong_reflection(n, v), vec3(-S60, 0.0, 0.5), 1e-6);
    close3(phong_term(cl, l, n, v, 20.0), cl, 1e-5);
    // The light along V instead: R.Ln = cos 120 < 0 -> 0.
    assert_eq!(phong_term(cl, v, n, v, 20.0), Vec3::ZERO);
    let r = phong_reflection(n, v);
    assert_eq!(phong_term_with(cl, l, r, 20.0), phong_term(cl, l, n, v, 20.0));
}

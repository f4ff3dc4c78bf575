//! Colour spaces and colour components, against hand-computed values.

use rsl_runtime::glam::{Vec3, vec3};
use rsl_runtime::ops::color::{
    ColorSpace, ComponentIndexError, comp, ctransform, from_rgb, setcomp, to_rgb,
};

const ALL: [ColorSpace; 6] = [
    ColorSpace::Rgb,
    ColorSpace::Hsv,
    ColorSpace::Hsl,
    ColorSpace::Xyz,
    ColorSpace::XyY,
    ColorSpace::Yiq,
];

#[track_caller]
fn close(a: Vec3, b: Vec3, tol: f32) {
    assert!((a - b).abs().max_element() <= tol, "{a} != {b} (tol {tol})");
}

#[test]
fn names_are_case_insensitive_with_aliases() {
    let cases = [
        ("rgb", ColorSpace::Rgb),
        ("RGB", ColorSpace::Rgb),
        ("hsv", ColorSpace::Hsv),
        ("HSL", ColorSpace::Hsl),
        ("xyz", ColorSpace::Xyz),
        ("XYZ", ColorSpace::Xyz),
        ("cie", ColorSpace::Xyz),
        ("xyY", ColorSpace::XyY),
        ("xyy", ColorSpace::XyY),
        ("YIQ", ColorSpace::Yiq),
        ("yiq", ColorSpace::Yiq),
    ];
    for (name, space) in cases {
        assert_eq!(ColorSpace::from_name(name), Some(space), "{name}");
    }
    assert_eq!(ColorSpace::from_name("lab"), None);
    assert_eq!(ColorSpace::from_name(""), None);
    assert_eq!(ColorSpace::from_name("rgb "), None);
    let err = ColorSpace::lookup("lab").unwrap_err();
    assert_eq!(err.to_string(), "unknown colour space \"lab\"");
    for s in ALL {
        assert_eq!(ColorSpace::from_name(s.name()), Some(s));
    }
}

#[test]
fn hsv_of_primaries_secondaries_and_greys() {
    let cases = [
        (vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 1.0)),
        (vec3(1.0, 1.0, 0.0), vec3(1.0 / 6.0, 1.0, 1.0)),
        (vec3(0.0, 1.0, 0.0), vec3(1.0 / 3.0, 1.0, 1.0)),
        (vec3(0.0, 1.0, 1.0), vec3(0.5, 1.0, 1.0)),
        (vec3(0.0, 0.0, 1.0), vec3(2.0 / 3.0, 1.0, 1.0)),
        (vec3(1.0, 0.0, 1.0), vec3(5.0 / 6.0, 1.0, 1.0)),
        // max .75, min .25: s = .5/.75; blue is the max: h = (4 + (.5-.25)/.5)/6 = .75.
        (vec3(0.5, 0.25, 0.75), vec3(0.75, 2.0 / 3.0, 0.75)),
        // Dark red: max .5, min 0 -> s = 1, h = 0.
        (vec3(0.5, 0.0, 0.0), vec3(0.0, 1.0, 0.5)),
        // Greys have no hue: h = 0, s = 0, v = the grey.
        (vec3(0.5, 0.5, 0.5), vec3(0.0, 0.0, 0.5)),
        (vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0)),
        (vec3(1.0, 1.0, 1.0), vec3(0.0, 0.0, 1.0)),
    ];
    for (rgb, hsv) in cases {
        close(from_rgb(ColorSpace::Hsv, rgb), hsv, 1e-6);
        close(to_rgb(ColorSpace::Hsv, hsv), rgb, 1e-6);
    }
}

#[test]
fn hsv_hue_wraps() {
    // h = .25: sector 1 (yellow to green), f = .5, so r = q = v(1 - s f) = .5.
    let expect = vec3(0.5, 1.0, 0.0);
    for h in [0.25, 1.25, -0.75, 3.25] {
        close(to_rgb(ColorSpace::Hsv, vec3(h, 1.0, 1.0)), expect, 1e-6);
    }
    // Hue 1 is hue 0.
    close(to_rgb(ColorSpace::Hsv, vec3(1.0, 1.0, 1.0)), vec3(1.0, 0.0, 0.0), 1e-6);
}

#[test]
fn hue_stays_below_one() {
    // (g - b)/d is a tiny negative number here; h must not round up to 1.
    for c in [vec3(1.0, 0.0, 1e-8), vec3(1.0, 0.0, 1e-7), vec3(0.9, 0.1, 0.1 + 1e-8)] {
        for space in [ColorSpace::Hsv, ColorSpace::Hsl] {
            let h = from_rgb(space, c).x;
            assert!((0.0..1.0).contains(&h), "{space:?} hue of {c} is {h}");
        }
    }
}

#[test]
fn hsl_by_hand() {
    let cases = [
        // max .75, min .25: l = .5, s = .5/(2 - 1) = .5, h = .75 as for hsv.
        (vec3(0.5, 0.25, 0.75), vec3(0.75, 0.5, 0.5)),
        (vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.5)),
        (vec3(0.0, 1.0, 1.0), vec3(0.5, 1.0, 0.5)),
        // max .4, min .2: l = .3 < .5, s = .2/.6, green max: h = 2/6.
        (vec3(0.2, 0.4, 0.2), vec3(1.0 / 3.0, 1.0 / 3.0, 0.3)),
        // max 1, min .8: l = .9, s = .2/(2 - 1.8) = 1, h = (4 + (.8 - .9)/.2)/6 = 7/12.
        (vec3(0.8, 0.9, 1.0), vec3(7.0 / 12.0, 1.0, 0.9)),
        (vec3(0.2, 0.2, 0.2), vec3(0.0, 0.0, 0.2)),
        (vec3(1.0, 1.0, 1.0), vec3(0.0, 0.0, 1.0)),
        (vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0)),
    ];
    for (rgb, hsl) in cases {
        close(from_rgb(ColorSpace::Hsl, rgb), hsl, 1e-6);
        close(to_rgb(ColorSpace::Hsl, hsl), rgb, 1e-6);
    }
}

#[test]
fn xyz_of_white_is_the_row_sums() {
    let white = from_rgb(ColorSpace::Xyz, Vec3::ONE);
    let sums = vec3(
        0.412453 + 0.357580 + 0.180423,
        0.212671 + 0.715160 + 0.072169,
        0.019334 + 0.119193 + 0.950227,
    );
    close(white, sums, 1e-6);
    close(white, vec3(0.950456, 1.0, 1.088754), 1e-6);
    // The primaries are the columns.
    close(from_rgb(ColorSpace::Xyz, vec3(1.0, 0.0, 0.0)), vec3(0.412453, 0.212671, 0.019334), 1e-7);
    close(from_rgb(ColorSpace::Xyz, vec3(0.0, 0.0, 1.0)), vec3(0.180423, 0.072169, 0.950227), 1e-7);
}

#[test]
fn xyz_inverse_agrees_with_the_published_matrix() {
    // Columns of the published inverse: R = 3.240479X - 1.537150Y - 0.498535Z, ...
    let published = [
        vec3(3.240479, -0.969256, 0.055648),
        vec3(-1.53715, 1.875992, -0.204043),
        vec3(-0.498535, 0.041556, 1.057311),
    ];
    for (k, col) in published.into_iter().enumerate() {
        let mut e = Vec3::ZERO;
        e[k] = 1.0;
        close(to_rgb(ColorSpace::Xyz, e), col, 5e-6);
    }
}

#[test]
fn xyy_of_white_is_the_d65_white_point() {
    let w = from_rgb(ColorSpace::XyY, Vec3::ONE);
    // D65 chromaticity (0.3127, 0.3290), luminance 1.
    close(w, vec3(0.3127, 0.3290, 1.0), 1e-4);
    // Black: the zero sum gives x = y = 0, and back.
    assert_eq!(from_rgb(ColorSpace::XyY, Vec3::ZERO), Vec3::ZERO);
    assert_eq!(to_rgb(ColorSpace::XyY, Vec3::ZERO), Vec3::ZERO);
    // y = 0 on the way back gives X = Z = 0: only the Y column of the inverse remains.
    close(to_rgb(ColorSpace::XyY, vec3(0.3, 0.0, 1.0)), vec3(-1.537151, 1.87599, -0.204041), 1e-5);
}

#[test]
fn yiq_by_hand() {
    close(from_rgb(ColorSpace::Yiq, Vec3::ONE), vec3(1.0, 0.0, 0.0), 1e-6);
    close(from_rgb(ColorSpace::Yiq, vec3(1.0, 0.0, 0.0)), vec3(0.299, 0.596, 0.212), 1e-7);
    close(from_rgb(ColorSpace::Yiq, vec3(0.0, 1.0, 0.0)), vec3(0.587, -0.275, -0.523), 1e-7);
    // The inverse is close to the published R = Y + 0.956I + 0.620Q, G = Y - 0.272I - 0.647Q,
    // B = Y - 1.108I + 1.705Q.
    close(to_rgb(ColorSpace::Yiq, vec3(1.0, 0.0, 0.0)), Vec3::ONE, 1e-6);
    close(to_rgb(ColorSpace::Yiq, vec3(0.0, 1.0, 0.0)), vec3(0.956, -0.272, -1.108), 1e-3);
    close(to_rgb(ColorSpace::Yiq, vec3(0.0, 0.0, 1.0)), vec3(0.620, -0.647, 1.705), 1e-3);
}

#[test]
fn every_space_round_trips_over_a_grid() {
    let steps = [0.0, 0.1, 0.25, 0.5, 0.6, 0.9, 1.0];
    for &r in &steps {
        for &g in &steps {
            for &b in &steps {
                let c = vec3(r, g, b);
                for space in ALL {
                    let back = to_rgb(space, from_rgb(space, c));
                    close(back, c, 1e-5);
                    let via =
                        ctransform(space, ColorSpace::Rgb, ctransform(ColorSpace::Rgb, space, c));
                    close(via, c, 1e-5);
                }
            }
        }
    }
}

#[test]
fn out_of_gamut_values_round_trip_in_the_linear_spaces_and_hsv() {
    for c in [vec3(-0.2, 0.5, 1.5), vec3(2.0, -1.0, 0.3), vec3(-0.5, -0.25, -0.1)] {
        for space in [ColorSpace::Xyz, ColorSpace::XyY, ColorSpace::Yiq, ColorSpace::Hsv] {
            close(to_rgb(space, from_rgb(space, c)), c, 1e-5);
        }
    }
}

#[test]
fn ctransform_between_non_rgb_spaces() {
    // hsv red -> hsl red.
    close(
        ctransform(ColorSpace::Hsv, ColorSpace::Hsl, vec3(0.0, 1.0, 1.0)),
        vec3(0.0, 1.0, 0.5),
        1e-6,
    );
    // hsv (1/3, .5, 1) is rgb (.5, 1, .5): hsl l = .75, s = .5/(2 - 1.5) = 1.
    close(
        ctransform(ColorSpace::Hsv, ColorSpace::Hsl, vec3(1.0 / 3.0, 0.5, 1.0)),
        vec3(1.0 / 3.0, 1.0, 0.75),
        1e-6,
    );
    let c = vec3(0.3, 0.6, 0.9);
    assert_eq!(ctransform(ColorSpace::Yiq, ColorSpace::Yiq, c), c);
}

#[test]
fn color_components() {
    let c = vec3(0.1, 0.2, 0.3);
    assert_eq!(comp(c, 0.0), (0.1, None));
    assert_eq!(comp(c, 1.0), (0.2, None));
    assert_eq!(comp(c, 2.7), (0.3, None));
    for bad in [3.0, -0.5, f32::NAN, f32::INFINITY] {
        let (v, e) = comp(c, bad);
        assert_eq!(v, 0.0);
        assert!(e.is_some(), "{bad}");
    }
    assert_eq!(comp(c, 3.0).1, Some(ComponentIndexError(3.0)));
    let mut d = c;
    assert_eq!(setcomp(&mut d, 1.0, 5.0), None);
    assert_eq!(d, vec3(0.1, 5.0, 0.3));
    assert!(setcomp(&mut d, -1.0, 7.0).is_some());
    assert_eq!(d, vec3(0.1, 5.0, 0.3));
}

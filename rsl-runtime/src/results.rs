//! The check generated code runs when a shader has finished a grid: a result (a global the
//! shader type produces, or an output parameter) that holds NaN or an infinity at some point
//! warns once per shader and result. The values are kept as computed; the warning is what tells
//! a renderer's user that a division by zero or a NaN reached the picture. Checking results
//! once per grid costs a pass over a few arrays, where checking every operation would slow
//! every fused loop.

use crate::context::ShadeCtx;
use crate::grid::{Grid, Triples};
use crate::value::Value;

/// How many of `a` are NaN or infinite, and the first such position.
fn bad_floats(a: &[f32]) -> (usize, Option<usize>) {
    if !any_bad(a) {
        return (0, None);
    }
    let n = a.iter().filter(|x| !x.is_finite()).count();
    (n, a.iter().position(|x| !x.is_finite()))
}

/// Whether any of `a` is NaN or infinite, with integer operations only (they vectorize on
/// every x86-64): a magnitude whose exponent bits are all ones (inf, NaN) carries into the
/// top bit when one is added to its exponent; no finite magnitude does.
fn any_bad(a: &[f32]) -> bool {
    let carry =
        a.iter().fold(0u32, |acc, x| acc | (x.to_bits() & 0x7fff_ffff).wrapping_add(1 << 23));
    carry & (1 << 31) != 0
}

/// The same for triples: points with a non-finite component.
fn bad_triples(t: &Triples) -> (usize, Option<usize>) {
    let bad = |k: usize| !(t.x[k].is_finite() && t.y[k].is_finite() && t.z[k].is_finite());
    if !(any_bad(&t.x) || any_bad(&t.y) || any_bad(&t.z)) {
        return (0, None);
    }
    let len = t.x.len().min(t.y.len()).min(t.z.len());
    let n = (0..len).filter(|&k| bad(k)).count();
    (n, (0..len).find(|&k| bad(k)))
}

fn report(
    ctx: &ShadeCtx,
    site: &str,
    what: &str,
    total: usize,
    (n, first): (usize, Option<usize>),
) {
    if let (true, Some(k)) = (n > 0, first) {
        ctx.warn_once_about(site, what, || {
            format!(
                "{what} is NaN or infinite at {n} of {total} points (the first is point {k}); \
                 the values are kept"
            )
        });
    }
}

/// Checks the grid globals named in `globals` ("Ci", "Oi", "P", "N", "alpha"; other names are
/// ignored) and every output parameter recorded in `g.outputs`, warning once per `site` (the
/// shader) and result.
pub fn check(ctx: &ShadeCtx, site: &str, g: &Grid, globals: &[&str]) {
    let total = g.len();
    for &name in globals {
        let found = match name {
            "Ci" => bad_triples(&g.ci),
            "Oi" => bad_triples(&g.oi),
            "P" => bad_triples(&g.p),
            "N" => bad_triples(&g.n),
            "alpha" => bad_floats(&[g.alpha]),
            _ => (0, None),
        };
        let total = if name == "alpha" { 1 } else { total };
        report(ctx, site, name, total, found);
    }
    for (name, value) in &g.outputs {
        let (found, total) = match value {
            Value::Float(f) => (bad_floats(&[*f]), 1),
            Value::Triple(t) => (bad_floats(&t.to_array()), 1),
            Value::VaryingFloat(a) => (bad_floats(a), a.len()),
            Value::VaryingTriple(t) => (bad_triples(t), t.len()),
            Value::FloatArray(a) => (bad_floats(a), a.len()),
            _ => continue,
        };
        report(ctx, site, &format!("output parameter {name}"), total, found);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_finds_non_finite_values() {
        assert_eq!(bad_floats(&[1.0, 2.0]), (0, None));
        assert_eq!(bad_floats(&[1.0, f32::NAN, f32::INFINITY]), (2, Some(1)));
        // the edges of the finite range are finite; either infinity and any NaN are not
        assert!(!any_bad(&[f32::MAX, f32::MIN, -0.0, f32::MIN_POSITIVE / 4.0]));
        assert!(any_bad(&[0.0, f32::NEG_INFINITY]) && any_bad(&[-f32::NAN]));
        let t = Triples {
            x: vec![0.0, 0.0, f32::NEG_INFINITY],
            y: vec![0.0, f32::NAN, 0.0],
            z: vec![0.0, f32::NAN, 0.0],
        };
        // points 1 and 2 are bad (point 1 in two components: still one point)
        assert_eq!(bad_triples(&t), (2, Some(1)));
    }
}

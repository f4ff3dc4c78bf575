//! Small gang helpers shared by the ceilings.

use rsl_runtime::gang::{Lanes, Lanes3, Mask};

/// The gang width of the ceilings (the generated code's too).
pub const W: usize = rsl_runtime::gang::WIDTH;

/// `normalize` over a gang, branch-free (a zero vector stays zero).
#[inline(always)]
pub fn normalize(v: Lanes3<W>) -> Lanes3<W> {
    let l2 = v.dot(v);
    let inv = Lanes::from_fn(|l| if l2.0[l] > 0.0 { 1.0 / l2.0[l].sqrt() } else { 0.0 });
    v * inv
}

/// The gangs of a grid of `n` points: (first index, mask of the points that exist).
pub fn gangs(n: usize) -> impl Iterator<Item = (usize, Mask<W>)> {
    (0..n.div_ceil(W)).map(move |gi| (gi * W, Mask::first(n - gi * W)))
}

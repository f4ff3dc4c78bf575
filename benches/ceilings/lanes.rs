//! Small gang helpers shared by the ceilings.

use rsl_runtime::gang::{Lanes3, Mask};

/// The gang width of the ceilings (the generated code's too).
pub const W: usize = rsl_runtime::gang::WIDTH;

/// `normalize` over a gang (a zero vector stays zero): the runtime's gang form.
#[inline(always)]
pub fn normalize(v: Lanes3<W>) -> Lanes3<W> {
    v.normalize()
}

/// The gangs of a grid of `n` points: (first index, mask of the points that exist).
pub fn gangs(n: usize) -> impl Iterator<Item = (usize, Mask<W>)> {
    (0..n.div_ceil(W)).map(move |gi| (gi * W, Mask::first(n - gi * W)))
}

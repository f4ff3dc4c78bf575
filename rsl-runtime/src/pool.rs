//! A small per-thread pool of `f32` buffers for the light grids and light results a surface
//! makes for every grid it shades: reusing them saves the allocator's work, and the page
//! faults of memory it gives back to the system and takes again, at each grid.

use std::cell::RefCell;

use glam::Vec3;

use crate::grid::Triples;

/// The most buffers kept per thread (the two-light case uses about 40 per grid).
const MAX_KEPT: usize = 96;

thread_local! {
    static FREE: RefCell<Vec<Vec<f32>>> = const { RefCell::new(Vec::new()) };
}

/// A buffer of `n` copies of `x`, reused from the pool when one is free.
pub(crate) fn filled(n: usize, x: f32) -> Vec<f32> {
    let mut v = FREE.with(|f| f.borrow_mut().pop()).unwrap_or_default();
    v.clear();
    v.resize(n, x);
    v
}

/// A copy of `src` in a buffer from the pool.
pub(crate) fn copy(src: &[f32]) -> Vec<f32> {
    let mut v = FREE.with(|f| f.borrow_mut().pop()).unwrap_or_default();
    v.clear();
    v.extend_from_slice(src);
    v
}

/// [`filled`] for the three components.
pub(crate) fn splat(n: usize, x: Vec3) -> Triples {
    Triples { x: filled(n, x.x), y: filled(n, x.y), z: filled(n, x.z) }
}

/// [`copy`] for the three components.
pub(crate) fn copy3(src: &Triples) -> Triples {
    Triples { x: copy(&src.x), y: copy(&src.y), z: copy(&src.z) }
}

/// Gives `v` back to the pool (dropped if the pool is full or `v` holds no memory).
pub(crate) fn give(v: Vec<f32>) {
    if v.capacity() == 0 {
        return;
    }
    FREE.with(|f| {
        let mut f = f.borrow_mut();
        if f.len() < MAX_KEPT {
            f.push(v);
        }
    });
}

/// [`give`] for the three components.
pub(crate) fn give3(t: Triples) {
    give(t.x);
    give(t.y);
    give(t.z);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reused_buffers_hold_only_the_new_values() {
        give(vec![7.0; 10]);
        let v = filled(3, 1.5);
        assert_eq!(v, vec![1.5; 3]);
        give(v);
        let c = copy(&[1.0, 2.0]);
        assert_eq!(c, vec![1.0, 2.0]);
        let t = copy3(&Triples { x: vec![1.0], y: vec![2.0], z: vec![3.0] });
        assert_eq!(t.get(0), Vec3::new(1.0, 2.0, 3.0));
        give3(t);
        assert_eq!(splat(2, Vec3::X).get(1), Vec3::X);
    }

    #[test]
    fn the_pool_keeps_at_most_max_kept_buffers() {
        for _ in 0..MAX_KEPT + 10 {
            give(vec![0.0; 4]);
        }
        assert_eq!(FREE.with(|f| f.borrow().len()), MAX_KEPT);
        give(Vec::new());
        assert_eq!(FREE.with(|f| f.borrow().len()), MAX_KEPT);
    }
}

//! The shadeop library: plain functions over scalars and glam values, one file per domain.
//! Generated code calls these inside its per-point loops, so the hot ones are small,
//! `#[inline(always)]` where a call would keep a lane loop scalar, and free of branches and table lookups where that matters for vectorization.

pub mod color;
pub mod fastmath;
pub mod geometry;
pub mod lighting;
pub mod math;
pub mod matrix;
pub mod noise;
pub mod random;
pub mod spline;
pub mod string;

//! Gangs: `W` shading points processed together, ispc style. Generated code keeps every varying
//! value of a fused loop in these types, so it lives in registers, and every operation is a
//! loop over the lanes that LLVM turns into vector instructions. Varying control flow is a
//! [`Mask`]: assignments under a mask keep the old value in inactive lanes ([`Lanes::select`]).
//!
//! Shadeops are written per point (see [`crate::ops`]); [`Lanes::map`] and friends apply them
//! lane by lane, and because the hot ones are small, inlined and branch-free, the lane loop
//! still vectorizes.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use glam::Vec3;

use crate::grid::Triples;

/// The gang width the code generator uses.
pub const WIDTH: usize = 8;

/// A varying float over a gang.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const W: usize>(pub [f32; W]);

/// A varying triple (color, point, vector, normal) over a gang, one array per component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes3<const W: usize> {
    pub x: [f32; W],
    pub y: [f32; W],
    pub z: [f32; W],
}

/// Which lanes of a gang are active.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mask<const W: usize>(pub [bool; W]);

impl<const W: usize> Mask<W> {
    pub const ALL: Mask<W> = Mask([true; W]);
    pub const NONE: Mask<W> = Mask([false; W]);

    /// The lanes for which `f(lane)` holds.
    #[inline]
    pub fn from_fn(f: impl FnMut(usize) -> bool) -> Mask<W> {
        Mask(std::array::from_fn(f))
    }

    /// The first `n` lanes (all of them when `n >= W`): the mask of a gang at the grid's tail.
    #[inline]
    pub fn first(n: usize) -> Mask<W> {
        Mask(std::array::from_fn(|l| l < n))
    }

    #[inline]
    pub fn any(self) -> bool {
        self.0.iter().any(|&b| b)
    }

    #[inline]
    pub fn all(self) -> bool {
        self.0.iter().all(|&b| b)
    }

    #[inline]
    pub fn none(self) -> bool {
        !self.any()
    }

    /// `self & !other`
    #[inline]
    pub fn and_not(self, other: Mask<W>) -> Mask<W> {
        Mask(std::array::from_fn(|l| self.0[l] && !other.0[l]))
    }

    /// 1.0 where set, 0.0 elsewhere (a relation used as a value).
    #[inline]
    pub fn to_float(self) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| if self.0[l] { 1.0 } else { 0.0 }))
    }
}

impl<const W: usize> BitAnd for Mask<W> {
    type Output = Mask<W>;
    #[inline]
    fn bitand(self, o: Mask<W>) -> Mask<W> {
        Mask(std::array::from_fn(|l| self.0[l] & o.0[l]))
    }
}

impl<const W: usize> BitOr for Mask<W> {
    type Output = Mask<W>;
    #[inline]
    fn bitor(self, o: Mask<W>) -> Mask<W> {
        Mask(std::array::from_fn(|l| self.0[l] | o.0[l]))
    }
}

impl<const W: usize> Not for Mask<W> {
    type Output = Mask<W>;
    #[inline]
    fn not(self) -> Mask<W> {
        Mask(std::array::from_fn(|l| !self.0[l]))
    }
}

impl<const W: usize> Lanes<W> {
    #[inline]
    pub fn splat(v: f32) -> Lanes<W> {
        Lanes([v; W])
    }

    /// Loads lanes `base..base+W` of `src`; lanes past its end are 0.
    #[inline]
    pub fn load(src: &[f32], base: usize) -> Lanes<W> {
        match src.get(base..base + W) {
            Some(s) => Lanes(std::array::from_fn(|l| s[l])),
            None => Lanes(std::array::from_fn(|l| src.get(base + l).copied().unwrap_or(0.0))),
        }
    }

    /// Stores the lanes set in `m` to `dst[base..]` (lanes past its end are dropped).
    #[inline(always)]
    pub fn store(self, dst: &mut [f32], base: usize, m: Mask<W>) {
        if let Some(d) = dst.get_mut(base..base + W) {
            for l in 0..W {
                d[l] = if m.0[l] { self.0[l] } else { d[l] };
            }
            return;
        }
        self.store_tail(dst, base, m);
    }

    /// [`Lanes::store`] for a gang that runs past the end of `dst` (out of line: it is rare).
    #[cold]
    #[inline(never)]
    fn store_tail(self, dst: &mut [f32], base: usize, m: Mask<W>) {
        for l in 0..W {
            if m.0[l] {
                if let Some(d) = dst.get_mut(base + l) {
                    *d = self.0[l];
                }
            }
        }
    }

    /// `m ? self : other`, lane by lane.
    #[inline]
    pub fn select(m: Mask<W>, a: Lanes<W>, b: Lanes<W>) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| if m.0[l] { a.0[l] } else { b.0[l] }))
    }

    #[inline]
    pub fn map(self, f: impl Fn(f32) -> f32) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| f(self.0[l])))
    }

    #[inline]
    pub fn zip(self, o: Lanes<W>, f: impl Fn(f32, f32) -> f32) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| f(self.0[l], o.0[l])))
    }

    #[inline]
    pub fn cmp(self, o: Lanes<W>, f: impl Fn(f32, f32) -> bool) -> Mask<W> {
        Mask(std::array::from_fn(|l| f(self.0[l], o.0[l])))
    }

    #[inline]
    pub fn from_fn(f: impl FnMut(usize) -> f32) -> Lanes<W> {
        Lanes(std::array::from_fn(f))
    }
}

impl<const W: usize> Lanes3<W> {
    #[inline]
    pub fn splat(v: Vec3) -> Lanes3<W> {
        Lanes3 { x: [v.x; W], y: [v.y; W], z: [v.z; W] }
    }

    #[inline]
    pub fn from_floats(x: Lanes<W>, y: Lanes<W>, z: Lanes<W>) -> Lanes3<W> {
        Lanes3 { x: x.0, y: y.0, z: z.0 }
    }

    #[inline]
    pub fn load(src: &Triples, base: usize) -> Lanes3<W> {
        Lanes3 {
            x: Lanes::<W>::load(&src.x, base).0,
            y: Lanes::<W>::load(&src.y, base).0,
            z: Lanes::<W>::load(&src.z, base).0,
        }
    }

    #[inline(always)]
    pub fn store(self, dst: &mut Triples, base: usize, m: Mask<W>) {
        Lanes(self.x).store(&mut dst.x, base, m);
        Lanes(self.y).store(&mut dst.y, base, m);
        Lanes(self.z).store(&mut dst.z, base, m);
    }

    #[inline]
    pub fn lane(&self, l: usize) -> Vec3 {
        Vec3::new(self.x[l], self.y[l], self.z[l])
    }

    #[inline]
    pub fn set_lane(&mut self, l: usize, v: Vec3) {
        self.x[l] = v.x;
        self.y[l] = v.y;
        self.z[l] = v.z;
    }

    #[inline]
    pub fn from_fn(mut f: impl FnMut(usize) -> Vec3) -> Lanes3<W> {
        let mut out = Lanes3::splat(Vec3::ZERO);
        for l in 0..W {
            out.set_lane(l, f(l));
        }
        out
    }

    #[inline]
    pub fn select(m: Mask<W>, a: Lanes3<W>, b: Lanes3<W>) -> Lanes3<W> {
        Lanes3 {
            x: Lanes::select(m, Lanes(a.x), Lanes(b.x)).0,
            y: Lanes::select(m, Lanes(a.y), Lanes(b.y)).0,
            z: Lanes::select(m, Lanes(a.z), Lanes(b.z)).0,
        }
    }

    #[inline]
    pub fn map(self, f: impl Fn(Vec3) -> Vec3) -> Lanes3<W> {
        Lanes3::from_fn(|l| f(self.lane(l)))
    }

    #[inline]
    pub fn component(self, i: usize) -> Lanes<W> {
        match i {
            0 => Lanes(self.x),
            1 => Lanes(self.y),
            _ => Lanes(self.z),
        }
    }

    /// The dot product in every lane.
    #[inline]
    pub fn dot(self, o: Lanes3<W>) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| self.x[l] * o.x[l] + self.y[l] * o.y[l] + self.z[l] * o.z[l]))
    }

    /// The cross product in every lane.
    #[inline]
    pub fn cross(self, o: Lanes3<W>) -> Lanes3<W> {
        Lanes3::from_fn(|l| self.lane(l).cross(o.lane(l)))
    }
}

macro_rules! lanes_binop {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const W: usize> $trait for Lanes<W> {
            type Output = Lanes<W>;
            #[inline]
            fn $method(self, o: Lanes<W>) -> Lanes<W> {
                Lanes(std::array::from_fn(|l| self.0[l] $op o.0[l]))
            }
        }
        impl<const W: usize> $trait<f32> for Lanes<W> {
            type Output = Lanes<W>;
            #[inline]
            fn $method(self, o: f32) -> Lanes<W> {
                Lanes(std::array::from_fn(|l| self.0[l] $op o))
            }
        }
        impl<const W: usize> $trait<Lanes<W>> for f32 {
            type Output = Lanes<W>;
            #[inline]
            fn $method(self, o: Lanes<W>) -> Lanes<W> {
                Lanes(std::array::from_fn(|l| self $op o.0[l]))
            }
        }
        impl<const W: usize> $trait for Lanes3<W> {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Lanes3<W>) -> Lanes3<W> {
                Lanes3 {
                    x: std::array::from_fn(|l| self.x[l] $op o.x[l]),
                    y: std::array::from_fn(|l| self.y[l] $op o.y[l]),
                    z: std::array::from_fn(|l| self.z[l] $op o.z[l]),
                }
            }
        }
        impl<const W: usize> $trait<Vec3> for Lanes3<W> {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Vec3) -> Lanes3<W> {
                self $op Lanes3::splat(o)
            }
        }
        impl<const W: usize> $trait<Lanes3<W>> for Vec3 {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Lanes3<W>) -> Lanes3<W> {
                Lanes3::splat(self) $op o
            }
        }
        impl<const W: usize> $trait<Lanes<W>> for Lanes3<W> {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Lanes<W>) -> Lanes3<W> {
                Lanes3 {
                    x: std::array::from_fn(|l| self.x[l] $op o.0[l]),
                    y: std::array::from_fn(|l| self.y[l] $op o.0[l]),
                    z: std::array::from_fn(|l| self.z[l] $op o.0[l]),
                }
            }
        }
        impl<const W: usize> $trait<Lanes3<W>> for Lanes<W> {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Lanes3<W>) -> Lanes3<W> {
                Lanes3 {
                    x: std::array::from_fn(|l| self.0[l] $op o.x[l]),
                    y: std::array::from_fn(|l| self.0[l] $op o.y[l]),
                    z: std::array::from_fn(|l| self.0[l] $op o.z[l]),
                }
            }
        }
        impl<const W: usize> $trait<f32> for Lanes3<W> {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: f32) -> Lanes3<W> {
                self $op Lanes::splat(o)
            }
        }
        impl<const W: usize> $trait<Lanes3<W>> for f32 {
            type Output = Lanes3<W>;
            #[inline]
            fn $method(self, o: Lanes3<W>) -> Lanes3<W> {
                Lanes::splat(self) $op o
            }
        }
    };
}

lanes_binop!(Add, add, +);
lanes_binop!(Sub, sub, -);
lanes_binop!(Mul, mul, *);
lanes_binop!(Div, div, /);

impl<const W: usize> Neg for Lanes<W> {
    type Output = Lanes<W>;
    #[inline]
    fn neg(self) -> Lanes<W> {
        Lanes(std::array::from_fn(|l| -self.0[l]))
    }
}

impl<const W: usize> Neg for Lanes3<W> {
    type Output = Lanes3<W>;
    #[inline]
    fn neg(self) -> Lanes3<W> {
        Lanes3 {
            x: std::array::from_fn(|l| -self.x[l]),
            y: std::array::from_fn(|l| -self.y[l]),
            z: std::array::from_fn(|l| -self.z[l]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_per_lane_and_mixes_with_uniforms() {
        let a = Lanes::<4>([1.0, 2.0, 3.0, 4.0]);
        assert_eq!((a * 2.0 + 1.0).0, [3.0, 5.0, 7.0, 9.0]);
        assert_eq!((10.0 - a).0, [9.0, 8.0, 7.0, 6.0]);
        let v = Lanes3::<4>::splat(Vec3::new(1.0, 2.0, 3.0)) * a;
        assert_eq!(v.lane(3), Vec3::new(4.0, 8.0, 12.0));
        let d = v.dot(Lanes3::splat(Vec3::X));
        assert_eq!(d.0, [1.0, 2.0, 3.0, 4.0]);
        let c = Lanes3::<4>::splat(Vec3::X).cross(Lanes3::splat(Vec3::Y));
        assert_eq!(c.lane(0), Vec3::Z);
    }

    #[test]
    fn masks_select_and_guard_the_tail() {
        let m = Mask::<4>::first(3);
        assert_eq!(m.0, [true, true, true, false]);
        assert!(m.any() && !m.all());
        let a = Lanes::<4>::splat(1.0);
        let b = Lanes::<4>::splat(2.0);
        let gt = Lanes([0.0, 5.0, 0.0, 5.0]).cmp(Lanes::splat(1.0), |x, y| x > y);
        assert_eq!(Lanes::select(gt, a, b).0, [2.0, 1.0, 2.0, 1.0]);
        assert_eq!((gt & m).0, [false, true, false, false]);
        assert_eq!(m.and_not(gt).0, [true, false, true, false]);
        // Loading past the end gives zeros; storing past the end writes nothing.
        let src = [1.0, 2.0, 3.0];
        let l = Lanes::<4>::load(&src, 0);
        assert_eq!(l.0, [1.0, 2.0, 3.0, 0.0]);
        let mut dst = [0.0; 3];
        Lanes::<4>::splat(7.0).store(&mut dst, 0, Mask::ALL);
        assert_eq!(dst, [7.0; 3]);
        let mut dst = [0.0; 3];
        Lanes::<4>::splat(7.0).store(&mut dst, 0, gt);
        assert_eq!(dst, [0.0, 7.0, 0.0]);
    }
}

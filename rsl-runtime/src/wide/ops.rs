//! Arithmetic on grid-wide values, point by point, mixing freely with uniform `f32` / `Vec3`.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use glam::Vec3;

use super::{Wide, Wide3, WideMask};

fn zip(a: &[f32], b: &[f32], f: impl Fn(f32, f32) -> f32) -> Vec<f32> {
    a.iter().zip(b).map(|(&x, &y)| f(x, y)).collect()
}

macro_rules! wide_binop {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Wide {
            type Output = Wide;
            fn $method(self, o: Wide) -> Wide {
                Wide(zip(&self.0, &o.0, |x, y| x $op y))
            }
        }
        impl $trait<f32> for Wide {
            type Output = Wide;
            fn $method(self, o: f32) -> Wide {
                Wide(self.0.iter().map(|&x| x $op o).collect())
            }
        }
        impl $trait<Wide> for f32 {
            type Output = Wide;
            fn $method(self, o: Wide) -> Wide {
                Wide(o.0.iter().map(|&y| self $op y).collect())
            }
        }
        impl $trait for Wide3 {
            type Output = Wide3;
            fn $method(self, o: Wide3) -> Wide3 {
                Wide3 {
                    x: zip(&self.x, &o.x, |a, b| a $op b),
                    y: zip(&self.y, &o.y, |a, b| a $op b),
                    z: zip(&self.z, &o.z, |a, b| a $op b),
                }
            }
        }
        impl $trait<Vec3> for Wide3 {
            type Output = Wide3;
            fn $method(self, o: Vec3) -> Wide3 {
                Wide3 {
                    x: self.x.iter().map(|&a| a $op o.x).collect(),
                    y: self.y.iter().map(|&a| a $op o.y).collect(),
                    z: self.z.iter().map(|&a| a $op o.z).collect(),
                }
            }
        }
        impl $trait<Wide3> for Vec3 {
            type Output = Wide3;
            fn $method(self, o: Wide3) -> Wide3 {
                Wide3 {
                    x: o.x.iter().map(|&b| self.x $op b).collect(),
                    y: o.y.iter().map(|&b| self.y $op b).collect(),
                    z: o.z.iter().map(|&b| self.z $op b).collect(),
                }
            }
        }
        impl $trait<Wide> for Wide3 {
            type Output = Wide3;
            fn $method(self, o: Wide) -> Wide3 {
                Wide3 {
                    x: zip(&self.x, &o.0, |a, b| a $op b),
                    y: zip(&self.y, &o.0, |a, b| a $op b),
                    z: zip(&self.z, &o.0, |a, b| a $op b),
                }
            }
        }
        impl $trait<Wide3> for Wide {
            type Output = Wide3;
            fn $method(self, o: Wide3) -> Wide3 {
                Wide3 {
                    x: zip(&self.0, &o.x, |a, b| a $op b),
                    y: zip(&self.0, &o.y, |a, b| a $op b),
                    z: zip(&self.0, &o.z, |a, b| a $op b),
                }
            }
        }
        impl $trait<f32> for Wide3 {
            type Output = Wide3;
            fn $method(self, o: f32) -> Wide3 {
                self $op Vec3::splat(o)
            }
        }
        impl $trait<Wide3> for f32 {
            type Output = Wide3;
            fn $method(self, o: Wide3) -> Wide3 {
                Vec3::splat(self) $op o
            }
        }
    };
}

wide_binop!(Add, add, +);
wide_binop!(Sub, sub, -);
wide_binop!(Mul, mul, *);
wide_binop!(Div, div, /);

impl Neg for Wide {
    type Output = Wide;
    fn neg(self) -> Wide {
        self.map(|x| -x)
    }
}

impl Neg for Wide3 {
    type Output = Wide3;
    fn neg(self) -> Wide3 {
        Wide3 {
            x: self.x.iter().map(|&a| -a).collect(),
            y: self.y.iter().map(|&a| -a).collect(),
            z: self.z.iter().map(|&a| -a).collect(),
        }
    }
}

impl BitAnd for WideMask {
    type Output = WideMask;
    fn bitand(self, o: WideMask) -> WideMask {
        WideMask(self.0.iter().zip(&o.0).map(|(&a, &b)| a & b).collect())
    }
}

impl BitOr for WideMask {
    type Output = WideMask;
    fn bitor(self, o: WideMask) -> WideMask {
        WideMask(self.0.iter().zip(&o.0).map(|(&a, &b)| a | b).collect())
    }
}

impl Not for WideMask {
    type Output = WideMask;
    fn not(self) -> WideMask {
        WideMask(self.0.iter().map(|&a| !a).collect())
    }
}

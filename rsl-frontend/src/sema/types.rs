//! RSL types and storage classes, as the semantic pass sees them.
//!
//! A value has a [`Type`] (what it is) and a [`Class`] (how it varies over the shading grid);
//! [`Ty`] pairs the two. Both print in RSL spelling (`varying color`, `uniform float[3]`).
//!
//! Besides the declarable types, [`Type`] has two *untyped* literal shapes, [`Type::Triple`]
//! and [`Type::Tuple16`]: `(a, b, c)` and the 16-float matrix tuple take their type from
//! context (an assignment target, a cast, an argument slot, the other operand). When nothing
//! in the context decides, the checker uses [`Type::untyped_default`].

use std::fmt;

use crate::syntax::ast::{StorageClass, TypeName};

/// The non-array value types of RSL (RSL 2.0 adds `shader`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BaseType {
    Float,
    Color,
    Point,
    Vector,
    Normal,
    Matrix,
    String,
    /// A co-shader or light handle (RSL 2.0); compared with `null`.
    Shader,
}

impl BaseType {
    /// Every base type, in declaration order.
    pub const ALL: [BaseType; 8] = [
        BaseType::Float,
        BaseType::Color,
        BaseType::Point,
        BaseType::Vector,
        BaseType::Normal,
        BaseType::Matrix,
        BaseType::String,
        BaseType::Shader,
    ];

    /// The RSL keyword for this type.
    pub const fn keyword(self) -> &'static str {
        match self {
            BaseType::Float => "float",
            BaseType::Color => "color",
            BaseType::Point => "point",
            BaseType::Vector => "vector",
            BaseType::Normal => "normal",
            BaseType::Matrix => "matrix",
            BaseType::String => "string",
            BaseType::Shader => "shader",
        }
    }

    /// Parses a type keyword (`void` is not a base type).
    pub fn from_keyword(word: &str) -> Option<BaseType> {
        BaseType::ALL.into_iter().find(|b| b.keyword() == word)
    }

    /// The base type named by a parsed type name; `None` for `void`.
    pub const fn from_type_name(name: TypeName) -> Option<BaseType> {
        Some(match name {
            TypeName::Float => BaseType::Float,
            TypeName::Color => BaseType::Color,
            TypeName::Point => BaseType::Point,
            TypeName::Vector => BaseType::Vector,
            TypeName::Normal => BaseType::Normal,
            TypeName::Matrix => BaseType::Matrix,
            TypeName::String => BaseType::String,
            TypeName::Shader => BaseType::Shader,
            TypeName::Void => return None,
        })
    }

    /// point, vector or normal: three floats that differ only in how transforms treat them.
    pub const fn is_point_like(self) -> bool {
        matches!(self, BaseType::Point | BaseType::Vector | BaseType::Normal)
    }

    /// A three-component type: color or point-like.
    pub const fn is_triple(self) -> bool {
        matches!(self, BaseType::Color | BaseType::Point | BaseType::Vector | BaseType::Normal)
    }

    /// Types with arithmetic: float, the triples and matrix.
    pub const fn is_numeric(self) -> bool {
        !matches!(self, BaseType::String | BaseType::Shader)
    }
}

impl fmt::Display for BaseType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.keyword())
    }
}

/// The length of a one-dimensional array type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ArrayLen {
    /// `float a[3]`: a compile-time length.
    Fixed(u32),
    /// `float a[]` as a shader parameter or function formal (or the array a builtin such as
    /// `getlights()` returns): the length is that of the actual value, known at run time.
    Unsized,
    /// `color c[];` as a local without initializer (RSL 2.0): grows and shrinks with
    /// `resize`, `push`, `pop`.
    Resizable,
}

/// The type of an RSL value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    /// Only as a function result.
    Void,
    Base(BaseType),
    /// A one-dimensional array (RSL has no arrays of arrays).
    Array(BaseType, ArrayLen),
    /// An untyped `(a, b, c)`: becomes a color or point-like type from context.
    Triple,
    /// An untyped 16-float tuple: becomes a matrix from context.
    Tuple16,
}

impl Type {
    pub const FLOAT: Type = Type::Base(BaseType::Float);
    pub const COLOR: Type = Type::Base(BaseType::Color);
    pub const POINT: Type = Type::Base(BaseType::Point);
    pub const VECTOR: Type = Type::Base(BaseType::Vector);
    pub const NORMAL: Type = Type::Base(BaseType::Normal);
    pub const MATRIX: Type = Type::Base(BaseType::Matrix);
    pub const STRING: Type = Type::Base(BaseType::String);
    pub const SHADER: Type = Type::Base(BaseType::Shader);
    pub const VOID: Type = Type::Void;

    /// The type a parsed type name denotes (`void` included), without array suffix.
    pub const fn from_type_name(name: TypeName) -> Type {
        match BaseType::from_type_name(name) {
            Some(b) => Type::Base(b),
            None => Type::Void,
        }
    }

    /// The base type of a non-array typed value.
    pub const fn base(self) -> Option<BaseType> {
        match self {
            Type::Base(b) => Some(b),
            _ => None,
        }
    }

    /// The element type of an array.
    pub const fn element(self) -> Option<BaseType> {
        match self {
            Type::Array(b, _) => Some(b),
            _ => None,
        }
    }

    pub const fn is_array(self) -> bool {
        matches!(self, Type::Array(..))
    }

    pub const fn is_void(self) -> bool {
        matches!(self, Type::Void)
    }

    /// `Triple` or `Tuple16`: the type still has to come from context.
    pub const fn is_untyped(self) -> bool {
        matches!(self, Type::Triple | Type::Tuple16)
    }

    pub const fn is_float(self) -> bool {
        matches!(self, Type::Base(BaseType::Float))
    }

    pub const fn is_point_like(self) -> bool {
        match self {
            Type::Base(b) => b.is_point_like(),
            _ => false,
        }
    }

    /// The type an untyped tuple takes when nothing in its context decides: a triple is a
    /// `point` (the oldest reading: RSL before 3.2 had only points), a 16-tuple a `matrix`.
    /// The checker should warn when it relies on this. Typed values are returned unchanged.
    pub const fn untyped_default(self) -> Type {
        match self {
            Type::Triple => Type::POINT,
            Type::Tuple16 => Type::MATRIX,
            other => other,
        }
    }
}

impl From<BaseType> for Type {
    fn from(b: BaseType) -> Type {
        Type::Base(b)
    }
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Type::Void => f.write_str("void"),
            Type::Base(b) => write!(f, "{b}"),
            Type::Array(b, ArrayLen::Fixed(n)) => write!(f, "{b}[{n}]"),
            Type::Array(b, ArrayLen::Unsized | ArrayLen::Resizable) => write!(f, "{b}[]"),
            Type::Triple => f.write_str("untyped triple"),
            Type::Tuple16 => f.write_str("untyped 16-tuple"),
        }
    }
}

/// How a value varies over the shading grid. The order is the order of flow:
/// `Constant < Uniform < Varying`, and a value may flow into a class at least as high.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Class {
    /// One value per shader instance (RSL 2.0 `constant` members) or a literal.
    Constant,
    /// One value per grid (shading batch).
    Uniform,
    /// One value per shading point.
    Varying,
}

impl Class {
    pub const fn keyword(self) -> &'static str {
        match self {
            Class::Constant => "constant",
            Class::Uniform => "uniform",
            Class::Varying => "varying",
        }
    }

    pub const fn from_storage(class: StorageClass) -> Class {
        match class {
            StorageClass::Uniform => Class::Uniform,
            StorageClass::Varying => Class::Varying,
            StorageClass::Constant => Class::Constant,
        }
    }

    /// The class of a value computed from values of both classes: varying if either is.
    pub fn join(self, other: Class) -> Class {
        self.max(other)
    }

    /// The class of a value computed from all of `classes` (`Constant` for none).
    pub fn join_all(classes: impl IntoIterator<Item = Class>) -> Class {
        classes.into_iter().fold(Class::Constant, Class::join)
    }

    /// Whether a value of this class may be stored in (or passed as) `target`:
    /// uniform -> varying is fine, varying -> uniform is not.
    pub fn flows_into(self, target: Class) -> bool {
        self <= target
    }
}

impl fmt::Display for Class {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.keyword())
    }
}

/// A typed value: its type and its class.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Ty {
    pub ty: Type,
    pub class: Class,
}

impl Ty {
    pub const fn new(ty: Type, class: Class) -> Ty {
        Ty { ty, class }
    }

    pub const fn uniform(ty: Type) -> Ty {
        Ty::new(ty, Class::Uniform)
    }

    pub const fn varying(ty: Type) -> Ty {
        Ty::new(ty, Class::Varying)
    }

    pub const fn constant(ty: Type) -> Ty {
        Ty::new(ty, Class::Constant)
    }
}

impl fmt::Display for Ty {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.class, self.ty)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_uses_rsl_spelling() {
        assert_eq!(Ty::varying(Type::COLOR).to_string(), "varying color");
        assert_eq!(
            Ty::uniform(Type::Array(BaseType::Float, ArrayLen::Fixed(3))).to_string(),
            "uniform float[3]"
        );
        assert_eq!(Type::Array(BaseType::Shader, ArrayLen::Resizable).to_string(), "shader[]");
        assert_eq!(Ty::constant(Type::MATRIX).to_string(), "constant matrix");
        assert_eq!(Type::Triple.to_string(), "untyped triple");
    }

    #[test]
    fn class_join_and_flow() {
        assert_eq!(Class::Uniform.join(Class::Varying), Class::Varying);
        assert_eq!(Class::Constant.join(Class::Uniform), Class::Uniform);
        assert_eq!(Class::join_all([Class::Constant, Class::Constant]), Class::Constant);
        assert!(Class::Uniform.flows_into(Class::Varying));
        assert!(Class::Constant.flows_into(Class::Uniform));
        assert!(!Class::Varying.flows_into(Class::Uniform));
    }

    #[test]
    fn keywords_round_trip() {
        for b in BaseType::ALL {
            assert_eq!(BaseType::from_keyword(b.keyword()), Some(b));
        }
        assert_eq!(BaseType::from_keyword("void"), None);
        assert_eq!(Type::from_type_name(TypeName::Void), Type::Void);
        assert_eq!(Type::from_type_name(TypeName::Normal), Type::NORMAL);
    }

    #[test]
    fn untyped_defaults() {
        assert_eq!(Type::Triple.untyped_default(), Type::POINT);
        assert_eq!(Type::Tuple16.untyped_default(), Type::MATRIX);
        assert_eq!(Type::COLOR.untyped_default(), Type::COLOR);
    }
}

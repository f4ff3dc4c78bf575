//! The semantic pass: types, classes and their rules.
//!
//! This part holds the foundations the checker builds on:
//! - [`types`]: [`Type`], [`Class`] and the typed-value pair [`Ty`];
//! - [`conversions`]: implicit conversions with their cost order, and the class-flow rule;
//! - [`operators`]: the result type (or an error) of every operator on every operand type.
//!
//! The builtin functions, the predefined globals and the RSL 2.0 method names live in
//! [`crate::builtins`], which also resolves overloaded calls.
//!
//! On these foundations, [`check`] turns the AST into the [`typed_ast`], with every message
//! it can report worded in [`messages`].

pub mod check;
pub mod conversions;
pub mod messages;
pub mod operators;
pub mod typed_ast;
pub mod types;

pub use conversions::{Conversion, class_flow_error, common_type, conversion_error, convert};
pub use operators::{
    AssignTyping, BinaryTyping, OpError, OpNote, UnaryTyping, assign, binary, result_class, unary,
};
pub use types::{ArrayLen, BaseType, Class, Ty, Type};

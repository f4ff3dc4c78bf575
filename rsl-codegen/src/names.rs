//! Rust names for RSL names: the parameter struct's type name, field names and local
//! variables. RSL identifiers that are Rust keywords are mangled; generated locals all start
//! with `__` or with `v<number>_`, which RSL-derived names are made not to produce.

use proc_macro2::{Ident, Span};

/// Rust keywords (strict and reserved, edition 2024).
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "union", "_",
];

/// Names the generated module itself defines; a shader's type name must avoid them.
const MODULE_ITEMS: &[&str] = &["INFO", "GANG_W", "PARAMS"];

pub(crate) fn ident(s: &str) -> Ident {
    Ident::new(s, Span::call_site())
}

/// `s` with every character that cannot appear in a Rust identifier replaced by `_`, and a
/// leading `_` added when it would start with a digit or be empty.
fn sanitize(s: &str) -> String {
    let mut out: String =
        s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// `name` made a Rust identifier: sanitized, with a trailing `_` when it is a Rust keyword
/// (`match` -> `match_`; `r#` names would read badly in paths users type).
fn unkeyword(name: &str) -> String {
    let s = sanitize(name);
    if KEYWORDS.contains(&s.as_str()) { format!("{s}_") } else { s }
}

/// A field of the parameter struct for the RSL parameter `name`: the name itself, or with a
/// trailing `_` when it is a Rust keyword.
pub(crate) fn field(name: &str) -> Ident {
    ident(&unkeyword(name))
}

/// The module a build or a generated crate names after an RSL shader.
pub(crate) fn module_name(shader: &str) -> String {
    unkeyword(shader)
}

/// The Rust local holding variable number `id` (its RSL name kept for reading).
pub(crate) fn local(id: u32, name: &str) -> Ident {
    ident(&format!("v{id}_{}", sanitize(name)))
}

/// The grid array backing variable number `id` when it lives across a barrier.
pub(crate) fn array(id: u32, name: &str) -> Ident {
    ident(&format!("a{id}_{}", sanitize(name)))
}

/// The parameter struct's name: the shader name in CamelCase (`plastic` -> `Plastic`,
/// `my_wood2` -> `MyWood2`), with a `Shader` suffix when that would be a keyword or a name the
/// module defines.
pub(crate) fn type_name(shader: &str) -> Ident {
    let mut out = String::new();
    let mut upper = true;
    for c in shader.chars() {
        if c.is_ascii_alphanumeric() {
            if upper {
                out.extend(c.to_uppercase());
            } else {
                out.push(c);
            }
            upper = c.is_ascii_digit();
        } else {
            upper = true;
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "Shader");
    }
    if KEYWORDS.contains(&out.as_str()) || MODULE_ITEMS.contains(&out.as_str()) {
        out.push_str("Shader");
    }
    ident(&out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_mangled_only_where_needed() {
        assert_eq!(type_name("plastic").to_string(), "Plastic");
        assert_eq!(type_name("my_wood2").to_string(), "MyWood2");
        assert_eq!(type_name("self").to_string(), "SelfShader");
        assert_eq!(type_name("i_n_f_o").to_string(), "INFOShader");
        assert_eq!(type_name("3d").to_string(), "Shader3D");
        assert_eq!(field("Kd").to_string(), "Kd");
        assert_eq!(field("type").to_string(), "type_");
        assert_eq!(field("self").to_string(), "self_");
        assert_eq!(local(3, "x").to_string(), "v3_x");
        assert_eq!(local(4, "$tmp.1").to_string(), "v4__tmp_1");
    }
}

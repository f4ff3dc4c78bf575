//! Function signatures written in RSL spelling, with a few additions for builtins, and the
//! parser that reads them from the table.
//!
//! The notation (one signature per string):
//! ```text
//! [uniform|varying] RET NAME(PARAM, PARAM, ..., REST)
//! PARAM := [output] [uniform] [resizable] TYPE NAME [ "[]" | "[N]" ]
//! TYPE  := float | color | point | vector | normal | matrix | string | shader
//!        | any        -- any value, arrays included (e.g. the `output` of attribute())
//!        | T          -- a type variable, bound by the first argument that uses it
//! RET   := void | TYPE | TYPE[]
//! REST  := TYPE ...   -- zero or more further arguments of that type (min, concat, printf)
//!        | ...params  -- zero or more "name", value pairs (texture, trace, getlights)
//! ```
//! `uniform` on a parameter means the argument must be uniform (space names, pnoise periods);
//! on the result it fixes the result's class (otherwise the result is varying if an input
//! is). `resizable` marks an array whose length the function changes. Parameters are
//! separated by `,` (`;` is accepted too) and each carries its own type.

use std::fmt;

use crate::sema::types::{ArrayLen, BaseType, Class, Type};

/// A parameter or result type in a signature.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SigType {
    /// A concrete type; array parameters are `Type::Array(_, Unsized)`.
    Type(Type),
    /// Any value of any type, arrays included (not void).
    Any,
    /// The type variable `T`: a base type, the same everywhere in the signature.
    Var,
    /// `T a[]`: an array whose element type is the type variable.
    VarArray,
}

impl SigType {
    pub const fn is_array(self) -> bool {
        matches!(self, SigType::VarArray | SigType::Type(Type::Array(..)))
    }

    fn write_base(self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SigType::Type(Type::Array(b, _)) => write!(f, "{b}"),
            SigType::Type(t) => write!(f, "{t}"),
            SigType::Any => f.write_str("any"),
            SigType::Var | SigType::VarArray => f.write_str("T"),
        }
    }

    fn array_suffix(self) -> String {
        match self {
            SigType::Type(Type::Array(_, ArrayLen::Fixed(n))) => format!("[{n}]"),
            t if t.is_array() => "[]".to_string(),
            _ => String::new(),
        }
    }
}

/// One declared parameter.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SigParam {
    pub name: String,
    pub ty: SigType,
    /// Written by the function: the argument must be a variable (of exactly this type, or
    /// another point-like type for point-like parameters).
    pub output: bool,
    /// The argument must be uniform.
    pub uniform: bool,
    /// An array whose length the function changes: the argument must be resizable.
    pub resizable: bool,
}

/// What may follow the declared parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Rest {
    /// Nothing: the call has exactly the declared arguments.
    None,
    /// `TYPE ...`: zero or more further arguments of one type.
    Repeat(SigType),
    /// `...params`: zero or more `"name", value` pairs.
    Params,
}

/// A function signature.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Signature {
    pub name: String,
    pub ret: SigType,
    /// A fixed class of the result (`uniform float arraylength(...)`); `None` when the
    /// result is varying exactly if an input is.
    pub ret_class: Option<Class>,
    pub params: Vec<SigParam>,
    pub rest: Rest,
}

impl Signature {
    /// The fewest arguments a call can have.
    pub fn min_args(&self) -> usize {
        self.params.len()
    }

    /// The most arguments a call can have, or `None` when the list is open.
    pub fn max_args(&self) -> Option<usize> {
        match self.rest {
            Rest::None => Some(self.params.len()),
            _ => None,
        }
    }

    /// The result type, when it does not depend on the type variable or on the context.
    pub fn concrete_ret(&self) -> Option<Type> {
        match self.ret {
            SigType::Type(t) => Some(t),
            _ => None,
        }
    }

    pub fn has_output(&self) -> bool {
        self.params.iter().any(|p| p.output)
    }

    pub fn uses_type_var(&self) -> bool {
        let var = |t: SigType| matches!(t, SigType::Var | SigType::VarArray);
        var(self.ret)
            || self.params.iter().any(|p| var(p.ty))
            || matches!(self.rest, Rest::Repeat(t) if var(t))
    }
}

impl fmt::Display for SigParam {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.output {
            f.write_str("output ")?;
        }
        if self.uniform {
            f.write_str("uniform ")?;
        }
        if self.resizable {
            f.write_str("resizable ")?;
        }
        self.ty.write_base(f)?;
        write!(f, " {}{}", self.name, self.ty.array_suffix())
    }
}

impl fmt::Display for Signature {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(class) = self.ret_class {
            write!(f, "{class} ")?;
        }
        self.ret.write_base(f)?;
        write!(f, "{} {}(", self.ret.array_suffix(), self.name)?;
        let mut first = true;
        let mut sep = |f: &mut fmt::Formatter<'_>| {
            let s = if first { "" } else { ", " };
            first = false;
            f.write_str(s)
        };
        for p in &self.params {
            sep(f)?;
            write!(f, "{p}")?;
        }
        match self.rest {
            Rest::None => {}
            Rest::Repeat(t) => {
                sep(f)?;
                t.write_base(f)?;
                f.write_str(" ...")?;
            }
            Rest::Params => {
                sep(f)?;
                f.write_str("...params")?;
            }
        }
        f.write_str(")")
    }
}

/// A token of the signature notation.
#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Word(String),
    Number(u32),
    Punct(char),
    Ellipsis,
}

fn tokenize(text: &str) -> Result<Vec<Tok>, String> {
    let mut toks = Vec::new();
    let mut chars = text.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
        } else if c.is_ascii_alphabetic() || c == '_' {
            let mut end = i;
            while let Some(&(j, d)) = chars.peek() {
                if d.is_ascii_alphanumeric() || d == '_' {
                    end = j + d.len_utf8();
                    chars.next();
                } else {
                    break;
                }
            }
            toks.push(Tok::Word(text[i..end].to_string()));
        } else if c.is_ascii_digit() {
            let mut end = i;
            while let Some(&(j, d)) = chars.peek() {
                if d.is_ascii_digit() {
                    end = j + 1;
                    chars.next();
                } else {
                    break;
                }
            }
            let n = text[i..end]
                .parse::<u32>()
                .map_err(|e| format!("bad array length {:?}: {e}", &text[i..end]))?;
            toks.push(Tok::Number(n));
        } else if text[i..].starts_with("...") {
            for _ in 0..3 {
                chars.next();
            }
            toks.push(Tok::Ellipsis);
        } else if "()[],;".contains(c) {
            chars.next();
            toks.push(Tok::Punct(c));
        } else {
            return Err(format!("unexpected character {c:?} at byte {i}"));
        }
    }
    Ok(toks)
}

struct Parser {
    toks: Vec<Tok>,
    pos: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }

    fn next(&mut self) -> Option<Tok> {
        let t = self.toks.get(self.pos).cloned();
        self.pos += 1;
        t
    }

    fn eat_word(&mut self, w: &str) -> bool {
        if matches!(self.peek(), Some(Tok::Word(x)) if x == w) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn eat_punct(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Punct(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expect_punct(&mut self, c: char) -> Result<(), String> {
        if self.eat_punct(c) {
            Ok(())
        } else {
            Err(format!("expected '{c}', found {:?}", self.peek()))
        }
    }

    fn word(&mut self, what: &str) -> Result<String, String> {
        match self.next() {
            Some(Tok::Word(w)) => Ok(w),
            other => Err(format!("expected {what}, found {other:?}")),
        }
    }

    /// `float`, `any`, `T`, ... (no array suffix).
    fn type_word(&mut self) -> Result<SigType, String> {
        let w = self.word("a type")?;
        match w.as_str() {
            "any" => Ok(SigType::Any),
            "T" => Ok(SigType::Var),
            "void" => Ok(SigType::Type(Type::Void)),
            _ => BaseType::from_keyword(&w)
                .map(|b| SigType::Type(Type::Base(b)))
                .ok_or_else(|| format!("unknown type {w:?}")),
        }
    }

    /// An optional `[]` or `[N]` after a name or result type.
    fn array_suffix(&mut self, ty: SigType) -> Result<SigType, String> {
        if !self.eat_punct('[') {
            return Ok(ty);
        }
        let len = match self.peek() {
            Some(Tok::Number(n)) => {
                let n = *n;
                self.pos += 1;
                if n == 0 {
                    return Err("array length 0".to_string());
                }
                ArrayLen::Fixed(n)
            }
            _ => ArrayLen::Unsized,
        };
        self.expect_punct(']')?;
        match (ty, len) {
            (SigType::Type(Type::Base(b)), len) => Ok(SigType::Type(Type::Array(b, len))),
            (SigType::Var, ArrayLen::Unsized) => Ok(SigType::VarArray),
            (t, _) => Err(format!("{t:?} cannot be an array here")),
        }
    }
}

/// Parses one signature of the notation described in the module documentation.
pub fn parse_signature(text: &str) -> Result<Signature, String> {
    let mut p = Parser { toks: tokenize(text)?, pos: 0 };
    let ret_class = if p.eat_word("uniform") {
        Some(Class::Uniform)
    } else if p.eat_word("varying") {
        Some(Class::Varying)
    } else {
        None
    };
    let ret = p.type_word()?;
    let ret = p.array_suffix(ret)?;
    if ret_class.is_some() && ret == SigType::Type(Type::Void) {
        return Err("a void result has no class".to_string());
    }
    let name = p.word("the function name")?;
    p.expect_punct('(')?;
    let mut params = Vec::new();
    let mut rest = Rest::None;
    if !p.eat_punct(')') {
        loop {
            if rest != Rest::None {
                return Err("nothing may follow a '...' list".to_string());
            }
            if p.peek() == Some(&Tok::Ellipsis) {
                p.pos += 1;
                let w = p.word("`params` after '...'")?;
                if w != "params" {
                    return Err(format!("expected '...params', found '...{w}'"));
                }
                rest = Rest::Params;
            } else {
                let output = p.eat_word("output");
                let uniform = p.eat_word("uniform");
                let resizable = p.eat_word("resizable");
                let ty = p.type_word()?;
                if ty == SigType::Type(Type::Void) {
                    return Err("a parameter cannot be void".to_string());
                }
                if p.peek() == Some(&Tok::Ellipsis) {
                    p.pos += 1;
                    if output || uniform || resizable {
                        return Err("a '...' list takes no qualifiers".to_string());
                    }
                    rest = Rest::Repeat(ty);
                } else {
                    let pname = p.word("a parameter name")?;
                    let ty = p.array_suffix(ty)?;
                    if resizable && !ty.is_array() {
                        return Err(format!("'resizable' parameter {pname} is not an array"));
                    }
                    params.push(SigParam { name: pname, ty, output, uniform, resizable });
                }
            }
            if p.eat_punct(')') {
                break;
            }
            if !(p.eat_punct(',') || p.eat_punct(';')) {
                return Err(format!("expected ',' or ')', found {:?}", p.peek()));
            }
        }
    }
    if let Some(t) = p.peek() {
        return Err(format!("unexpected {t:?} after the parameter list"));
    }
    Ok(Signature { name, ret, ret_class, params, rest })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_qualifiers_arrays_and_rest() {
        let s =
            parse_signature("float spline(uniform string basis, float value, float k[])").unwrap();
        assert_eq!(s.name, "spline");
        assert_eq!(s.ret, SigType::Type(Type::FLOAT));
        assert_eq!(s.params.len(), 3);
        assert!(s.params[0].uniform && !s.params[0].output);
        assert_eq!(s.params[2].ty, SigType::Type(Type::Array(BaseType::Float, ArrayLen::Unsized)));
        assert_eq!(s.rest, Rest::None);

        let s = parse_signature("string concat(string a; string b; string ...)").unwrap();
        assert_eq!(s.rest, Rest::Repeat(SigType::Type(Type::STRING)));
        assert_eq!((s.min_args(), s.max_args()), (2, None));

        let s = parse_signature("uniform shader[] getlights(...params)").unwrap();
        assert_eq!(s.ret_class, Some(Class::Uniform));
        assert_eq!(s.ret, SigType::Type(Type::Array(BaseType::Shader, ArrayLen::Unsized)));
        assert_eq!(s.rest, Rest::Params);

        let s = parse_signature("T pop(output resizable T a[])").unwrap();
        assert_eq!(s.ret, SigType::Var);
        assert!(s.params[0].output && s.params[0].resizable);
        assert_eq!(s.params[0].ty, SigType::VarArray);
        assert!(s.uses_type_var());
    }

    #[test]
    fn prints_what_it_parses() {
        for text in [
            "float noise(point p, float t)",
            "void fresnel(vector I, vector N, float eta, output float Kr, output float Kt)",
            "uniform float arraylength(T a[])",
            "void printf(uniform string fmt, any ...)",
            "float texture(uniform string name, float s, float t, ...params)",
            "float attribute(uniform string name, output any value)",
            "string shadername()",
            "float f(float a[3])",
        ] {
            let s = parse_signature(text).unwrap();
            assert_eq!(s.to_string(), text);
            assert_eq!(parse_signature(&s.to_string()).unwrap(), s);
        }
    }

    #[test]
    fn rejects_malformed_signatures() {
        for bad in [
            "",
            "float",
            "float f(",
            "float f(float)",
            "float f(wibble x)",
            "float f(void x)",
            "uniform void f()",
            "float f(...params, float x)",
            "float f(float ..., float x)",
            "float f(output float ...)",
            "float f(resizable float x)",
            "float f(float x[0])",
            "float f(any x[])",
            "float f(float x) extra",
            "float f(float x $)",
            "float f(...stuff)",
        ] {
            assert!(parse_signature(bad).is_err(), "accepted {bad:?}");
        }
    }
}

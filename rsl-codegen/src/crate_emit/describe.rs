//! A shader's parameters as text, for the README of an emitted crate (what `rslc info`
//! tells, in the form an RSL writer reads).

use rsl_frontend::ir::{Const, Unit, UnitKind};
use rsl_frontend::sema::types::Class;
use rsl_frontend::syntax::ast::ShaderKind;

/// One parameter of a compiled shader, described.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamDoc {
    pub name: String,
    /// The declaration without the default: `uniform float Kd`, `output varying color c`.
    pub decl: String,
    /// The default as RSL text: `0.5`, `"plastic"`, `(1, 1, 1)`, or the expression.
    pub default: String,
}

/// The role of a unit as RSL names it (`surface`, `light`, ...).
pub(crate) fn kind_name(unit: &Unit) -> &'static str {
    match unit.kind {
        UnitKind::Shader(ShaderKind::Surface) => "surface",
        UnitKind::Shader(ShaderKind::Displacement) => "displacement",
        UnitKind::Shader(ShaderKind::Light) => "light",
        UnitKind::Shader(ShaderKind::Volume) => "volume",
        UnitKind::Shader(ShaderKind::Imager) => "imager",
        UnitKind::Shader(ShaderKind::Transformation) => "transformation",
        UnitKind::Class => "class",
    }
}

fn konst(c: &Const) -> String {
    match c {
        Const::Float(f) => format!("{f}"),
        Const::Triple([a, b, c]) => format!("({a}, {b}, {c})"),
        Const::Matrix(m) => {
            let parts: Vec<String> = m.iter().map(|f| f.to_string()).collect();
            format!("({})", parts.join(", "))
        }
        Const::String(s) => format!("{s:?}"),
        Const::Array(xs) => {
            let parts: Vec<String> = xs.iter().map(konst).collect();
            format!("{{{}}}", parts.join(", "))
        }
        Const::Null => "null".into(),
    }
}

/// Every parameter of `unit`, in declaration order.
pub(crate) fn params(unit: &Unit) -> Vec<ParamDoc> {
    let mut out = Vec::new();
    for p in &unit.params {
        let Some(v) = unit.vars.get(p.var.0 as usize) else { continue };
        let class = if v.class == Class::Varying { "varying" } else { "uniform" };
        let output = if p.output { "output " } else { "" };
        let default = match &p.default {
            Some(c) => {
                let text = konst(c);
                match &p.space {
                    Some(space) => format!("{space:?} {text}"),
                    None => text,
                }
            }
            None => crate::items::computed_text(unit, p.var),
        };
        out.push(ParamDoc {
            name: v.name.clone(),
            decl: format!("{output}{class} {} {}", v.ty, v.name),
            default,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_read_as_rsl() {
        assert_eq!(konst(&Const::Float(0.5)), "0.5");
        assert_eq!(konst(&Const::Triple([1.0, 0.0, 2.5])), "(1, 0, 2.5)");
        assert_eq!(konst(&Const::String("plastic".into())), "\"plastic\"");
        let arr = Const::Array(vec![Const::Float(1.0), Const::Float(2.0)]);
        assert_eq!(konst(&arr), "{1, 2}");
    }
}

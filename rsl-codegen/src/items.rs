//! The items of a shader module: `INFO`, the parameter struct with its `Default` (the RSL
//! defaults), `impl Shader` (parameters by name) and the entry point of the shader's type.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;
use rsl_frontend::ir::{Const, ExprKind, Param, Place, Stmt, Unit, VarId};
use rsl_frontend::sema::types::{ArrayLen, BaseType, Class, Type};
use rsl_frontend::syntax::ast::ShaderKind;

use crate::consts;
use crate::em::{Em, Mode};
use crate::error::{EmitError, Result};
use crate::names;
use crate::run::{uty, zero};
use crate::shape::Shape;
use crate::store::Store;
use crate::unit::UnitCx;

/// How a parameter is held in the struct.
struct PInfo<'a> {
    param: &'a Param,
    name: &'a str,
    field: Ident,
    local: Ident,
    ty: Type,
    varying: bool,
}

fn params(unit: &Unit) -> Result<Vec<PInfo<'_>>> {
    let mut out: Vec<PInfo> = Vec::new();
    for p in &unit.params {
        let v = unit
            .vars
            .get(p.var.0 as usize)
            .ok_or_else(|| EmitError::internal("parameter variable out of range"))?;
        let mut field = names::field(&v.name);
        while out.iter().any(|o| o.field == field) {
            field = names::ident(&format!("{field}_"));
        }
        out.push(PInfo {
            param: p,
            name: &v.name,
            field,
            local: names::local(p.var.0, &v.name),
            ty: v.ty,
            varying: v.class == Class::Varying,
        });
    }
    Ok(out)
}

fn base_of(p: &PInfo, unit: &Unit) -> Result<BaseType> {
    match p.ty {
        Type::Base(b) | Type::Array(b, _) if b != BaseType::Shader => Ok(b),
        _ => Err(EmitError::unsupported(
            format!("parameter `{}` of type {}", p.name, p.ty),
            unit.span,
        )),
    }
}

/// The field's Rust type.
fn field_ty(p: &PInfo, unit: &Unit) -> Result<TokenStream> {
    let b = base_of(p, unit)?;
    let shape = Shape::of_base(b).ok_or_else(|| EmitError::internal("shape"))?;
    let elem = uty(shape);
    Ok(match (p.ty.is_array(), p.varying, shape) {
        (true, false, _) => quote!(::std::vec::Vec<#elem>),
        (true, true, _) => {
            return Err(EmitError::unsupported(
                format!("varying array parameter `{}`", p.name),
                unit.span,
            ));
        }
        (false, true, Shape::F | Shape::T) => quote!(rt::varying::Varying<#elem>),
        (false, true, _) => {
            return Err(EmitError::unsupported(
                format!("varying {} parameter `{}`", b, p.name),
                unit.span,
            ));
        }
        (false, false, _) => elem,
    })
}

fn param_type_tok(b: BaseType) -> TokenStream {
    match b {
        BaseType::Float => quote!(Float),
        BaseType::Color => quote!(Color),
        BaseType::Point => quote!(Point),
        BaseType::Vector => quote!(Vector),
        BaseType::Normal => quote!(Normal),
        BaseType::Matrix => quote!(Matrix),
        BaseType::String => quote!(String),
        BaseType::Shader => quote!(Shader),
    }
}

fn default_info(c: &Const, unit: &Unit) -> Result<TokenStream> {
    let f = consts::f32_lit;
    Ok(match c {
        Const::Float(x) => {
            let x = f(*x);
            quote!(Float(#x))
        }
        Const::Triple(t) => {
            let t = t.map(f);
            quote!(Triple([#(#t),*]))
        }
        Const::Matrix(m) => {
            let m = m.map(f);
            quote!(Matrix([#(#m),*]))
        }
        Const::String(s) => quote!(Str(#s)),
        Const::Null => quote!(Null),
        Const::Array(xs) => {
            let all = |k: fn(&Const) -> bool| xs.iter().all(k);
            if all(|c| matches!(c, Const::Float(_))) {
                let v = xs
                    .iter()
                    .filter_map(|c| if let Const::Float(x) = c { Some(f(*x)) } else { None });
                quote!(FloatArray(&[#(#v),*]))
            } else if all(|c| matches!(c, Const::Triple(_))) {
                let v = xs
                    .iter()
                    .filter_map(|c| if let Const::Triple(t) = c { Some(t.map(f)) } else { None });
                let v = v.map(|t| quote!([#(#t),*]));
                quote!(TripleArray(&[#(#v),*]))
            } else if all(|c| matches!(c, Const::String(_))) {
                let v =
                    xs.iter().filter_map(|c| if let Const::String(s) = c { Some(s) } else { None });
                quote!(StrArray(&[#(#v),*]))
            } else {
                return Err(EmitError::unsupported("this array default", unit.span));
            }
        }
    })
}

/// The text of a computed default: the expression the defaults body assigns to the parameter.
pub(crate) fn computed_text(unit: &Unit, var: VarId) -> String {
    let body = &unit.defaults;
    for s in &body.block.stmts {
        if let Stmt::Assign { place: Place::Var(v), value, .. } = s {
            if *v == var {
                return crate::rsl_text::render(unit, body, *value, 0);
            }
        }
    }
    String::from("(computed)")
}

pub(crate) fn info(unit: &Unit, kind: ShaderKind) -> Result<TokenStream> {
    let name = &unit.name;
    let ty = match kind {
        ShaderKind::Surface => quote!(Surface),
        ShaderKind::Displacement => quote!(Displacement),
        ShaderKind::Light => quote!(Light),
        ShaderKind::Volume => quote!(Volume),
        ShaderKind::Imager => quote!(Imager),
        ShaderKind::Transformation => {
            return Err(EmitError::unsupported("transformation shaders", unit.span));
        }
    };
    let mut ps = Vec::new();
    for p in params(unit)? {
        let b = base_of(&p, unit)?;
        let pname = p.name;
        let pty = param_type_tok(b);
        let class = if p.varying { quote!(Varying) } else { quote!(Uniform) };
        let output = p.param.output;
        let len = match p.ty {
            Type::Array(_, ArrayLen::Fixed(n)) => {
                let n = Literal::usize_unsuffixed(n as usize);
                quote!(Some(#n))
            }
            Type::Array(..) => quote!(Some(0)),
            _ => quote!(None),
        };
        let default = match &p.param.default {
            Some(c) => default_info(c, unit)?,
            None => {
                let text = computed_text(unit, p.param.var);
                quote!(Computed(#text))
            }
        };
        let space = match &p.param.space {
            Some(s) => quote!(Some(#s)),
            None => quote!(None),
        };
        ps.push(quote!(rt::info::ParamInfo {
            name: #pname,
            ty: rt::info::ParamType::#pty,
            class: rt::info::ParamClass::#class,
            output: #output,
            array_len: #len,
            default: rt::info::DefaultValue::#default,
            space: #space,
        }));
    }
    Ok(quote!(
        /// What this shader is and which parameters it takes (like `sloinfo`).
        pub const INFO: rt::info::ShaderInfo = rt::info::ShaderInfo {
            name: #name,
            ty: rt::info::ShaderType::#ty,
            params: &[#(#ps),*],
            methods: &[],
        };
    ))
}

/// The struct, `Default`, `impl Shader`.
pub(crate) fn param_items(unit: &Unit, tname: &Ident) -> Result<TokenStream> {
    let ps = params(unit)?;
    let mut fields = Vec::new();
    for p in &ps {
        let f = &p.field;
        let t = field_ty(p, unit)?;
        let doc = format!(" `{}`{}", p.name, if p.param.output { " (output)" } else { "" });
        fields.push(quote!(#[doc = #doc] pub #f: #t,));
    }
    let default_fn = defaults(unit, &ps)?;
    let sname = &unit.name;
    let mut sets = Vec::new();
    let mut gets = Vec::new();
    for p in &ps {
        let b = base_of(p, unit)?;
        let (f, n) = (&p.field, p.name);
        let fixed = match p.ty {
            Type::Array(_, ArrayLen::Fixed(k)) => {
                let k = Literal::usize_unsuffixed(k as usize);
                quote!(Some(#k))
            }
            _ => quote!(None),
        };
        let (setter, getter, expected) = match (p.ty.is_array(), p.varying, b) {
            (false, false, BaseType::Float) => (
                quote!(set_float(&mut self.#f, value)),
                quote!(rt::value::Value::Float(self.#f)),
                "float",
            ),
            (false, false, BaseType::Matrix) => (
                quote!(set_matrix(&mut self.#f, value)),
                quote!(rt::value::Value::Matrix(self.#f)),
                "matrix",
            ),
            (false, false, BaseType::String) => (
                quote!(set_string(&mut self.#f, value)),
                quote!(rt::value::Value::String(self.#f.clone())),
                "string",
            ),
            (false, false, _) => (
                quote!(set_triple(&mut self.#f, value)),
                quote!(rt::value::Value::Triple(self.#f)),
                "triple",
            ),
            (false, true, BaseType::Float) => (
                quote!(set_varying_float(&mut self.#f, value)),
                quote!(rt::params::varying_float(&self.#f)),
                "varying float",
            ),
            (false, true, _) => (
                quote!(set_varying_triple(&mut self.#f, value)),
                quote!(rt::params::varying_triple(&self.#f)),
                "varying triple",
            ),
            (true, _, BaseType::Float) => (
                quote!(set_float_array(&mut self.#f, value, #fixed)),
                quote!(rt::value::Value::FloatArray(self.#f.clone())),
                "float[]",
            ),
            (true, _, BaseType::Matrix) => (
                quote!(set_matrix_array(&mut self.#f, value, #fixed)),
                quote!(rt::value::Value::MatrixArray(self.#f.clone())),
                "matrix[]",
            ),
            (true, _, BaseType::String) => (
                quote!(set_string_array(&mut self.#f, value, #fixed)),
                quote!(rt::value::Value::StringArray(self.#f.clone())),
                "string[]",
            ),
            (true, _, _) => (
                quote!(set_triple_array(&mut self.#f, value, #fixed)),
                quote!(rt::value::Value::TripleArray(self.#f.clone())),
                "triple[]",
            ),
        };
        sets.push(quote!(#n => if rt::params::#setter { Ok(()) } else { Err(rt::params::wrong_type(#sname, name, #expected, value)) },));
        gets.push(quote!(#n => Some(#getter),));
    }
    Ok(quote!(
        /// The shader's parameters; `Default` holds the RSL defaults.
        #[derive(Clone, Debug, PartialEq)]
        pub struct #tname {
            #(#fields)*
        }

        impl ::std::default::Default for #tname {
            fn default() -> Self {
                #default_fn
            }
        }

        impl rt::shader::Shader for #tname {
            fn info(&self) -> &'static rt::info::ShaderInfo {
                &INFO
            }

            fn set_param(&mut self, name: &str, value: &rt::value::Value) -> ::std::result::Result<(), rt::value::ParamError> {
                match name {
                    #(#sets)*
                    _ => Err(rt::params::unknown(#sname, name)),
                }
            }

            fn get_param(&self, name: &str) -> ::std::option::Option<rt::value::Value> {
                match name {
                    #(#gets)*
                    _ => None,
                }
            }
        }
    ))
}

/// The body of `Default::default()`: constant defaults, then the unit's defaults body (with
/// the parameter's own space conversion left out: a value is kept in its parameter's space).
fn defaults(unit: &Unit, ps: &[PInfo]) -> Result<TokenStream> {
    let mut dunit = unit.clone();
    for v in &mut dunit.vars {
        v.class = Class::Uniform;
    }
    // Strip `point "space" x` when it is the parameter's own space.
    let mut body = dunit.defaults.clone();
    for s in &mut body.block.stmts {
        if let Stmt::Assign { place: Place::Var(v), value, .. } = s {
            let own = ps.iter().find(|p| p.param.var == *v).and_then(|p| p.param.space.clone());
            if let (Some(space), Some(e)) = (own, body.exprs.get(value.0 as usize)) {
                if let ExprKind::InSpace { space: s2, expr } = &e.kind {
                    if *s2 == space {
                        *value = *expr;
                    }
                }
            }
        }
    }
    dunit.defaults = body.clone();
    let mut cx = UnitCx::new(&dunit, ShaderKind::Surface, &unit.name, None);
    for i in 0..cx.vars.len() {
        cx.store[i] = Store::Uniform;
    }
    let mut em = Em::new(&cx, &body, Mode::Uniform);
    for s in &body.block.stmts {
        em.stmt(s)?;
    }
    let stmts = std::mem::take(&mut em.out);
    let mut decls = Vec::new();
    let mut inits = Vec::new();
    for p in ps {
        let b = base_of(p, unit)?;
        let shape = Shape::of_base(b).ok_or_else(|| EmitError::internal("shape"))?;
        let (local, field) = (&p.local, &p.field);
        if p.ty.is_array() {
            let v = match &p.param.default {
                Some(Const::Array(xs)) => {
                    let mut els = Vec::new();
                    for x in xs {
                        els.push(consts::scalar(x, unit.span)?.ts);
                    }
                    quote!(::std::vec![#(#els),*])
                }
                _ => quote!(::std::vec::Vec::new()),
            };
            let t = uty(shape);
            decls.push(quote!(let mut #local: ::std::vec::Vec<#t> = #v;));
            inits.push(quote!(#field: #local,));
            continue;
        }
        let init = match &p.param.default {
            Some(c) => consts::scalar(c, unit.span)?.ts,
            None => zero(shape),
        };
        let t = uty(shape);
        decls.push(quote!(let mut #local: #t = #init;));
        inits.push(if p.varying {
            quote!(#field: rt::varying::Varying::Uniform(#local),)
        } else {
            quote!(#field: #local,)
        });
    }
    // Temporaries of the defaults body.
    let mut temps = Vec::new();
    for (i, v) in dunit.vars.iter().enumerate() {
        if ps.iter().any(|p| p.param.var.0 as usize == i) {
            continue;
        }
        if let Some((shape, len)) = crate::arrays::array_of(v.ty) {
            let local = names::local(i as u32, &v.name);
            let (t, z) = (uty(shape), zero(shape));
            let init = match len {
                ArrayLen::Fixed(n) => {
                    let n = Literal::usize_unsuffixed(n as usize);
                    quote!(::std::vec![#z; #n])
                }
                _ => quote!(::std::vec::Vec::new()),
            };
            temps.push(quote!(let mut #local: ::std::vec::Vec<#t> = #init;));
            continue;
        }
        if let Some(shape) = Shape::of(v.ty) {
            if shape != Shape::Void {
                let local = names::local(i as u32, &v.name);
                let (t, z) = (uty(shape), zero(shape));
                temps.push(quote!(let mut #local: #t = #z;));
            }
        }
    }
    let _ = temps.len();
    let uses_temps = !stmts.is_empty();
    let temps = if uses_temps { temps } else { Vec::new() };
    Ok(quote!(
        let ctx = &rt::context::ShadeCtx::standalone();
        let __seed = 0u32;
        #(#decls)*
        #(#temps)*
        #(#stmts)*
        Self { #(#inits)* }
    ))
}

/// The entry point of the shader's type.
pub(crate) fn entry(
    cx: &UnitCx,
    tname: &Ident,
    body_ts: TokenStream,
    gang_form: Option<TokenStream>,
) -> Result<TokenStream> {
    // After the body: the results that hold NaN or an infinity warn (rt::results).
    let site = cx.site_lit(cx.unit.span);
    let check = |globals: &[&str]| quote!(rt::results::check(ctx, #site, g, &[#(#globals),*]););
    let (tr, method, ret, tail) = match cx.kind {
        ShaderKind::Surface => {
            (quote!(SurfaceShader), quote!(surface), quote!(), check(&["Ci", "Oi"]))
        }
        ShaderKind::Displacement => {
            (quote!(DisplacementShader), quote!(displacement), quote!(), check(&["P", "N"]))
        }
        ShaderKind::Volume => {
            (quote!(VolumeShader), quote!(volume), quote!(), check(&["Ci", "Oi"]))
        }
        ShaderKind::Imager => {
            (quote!(ImagerShader), quote!(imager), quote!(), check(&["Ci", "Oi", "alpha"]))
        }
        ShaderKind::Light => {
            let ambient = !has_light_statement(cx.unit);
            let tail = if ambient {
                quote!(let _ = __lit; rt::light::Emission::Ambient)
            } else {
                quote!(rt::light::Emission::Lit(__lit))
            };
            (quote!(LightShader), quote!(light), quote!(-> rt::light::Emission), tail)
        }
        ShaderKind::Transformation => {
            return Err(EmitError::unsupported("transformation shaders", cx.unit.span));
        }
    };
    let path =
        if cx.kind == ShaderKind::Light { quote!(rt::light::#tr) } else { quote!(rt::shader::#tr) };
    let with_params = if cx.kind == ShaderKind::Light {
        let fields = match crate::grid_reads::optional_fields_read(&body_ts) {
            Some(f) => quote!(::std::option::Option::Some(&[#(#f),*])),
            None => quote!(::std::option::Option::None),
        };
        quote!(
            fn grid_fields(&self) -> ::std::option::Option<&'static [&'static str]> {
                #fields
            }

            fn with_params(
                &self,
                overrides: &[(::std::string::String, rt::value::Value)],
            ) -> ::std::boxed::Box<dyn rt::light::LightShader> {
                // A value that does not fit its parameter is left out (the light keeps its own).
                let mut s = self.clone();
                for (name, value) in overrides {
                    let _ = rt::shader::Shader::set_param(&mut s, name, value);
                }
                ::std::boxed::Box::new(s)
            }

            #gang_form
        )
    } else {
        quote!()
    };
    Ok(quote!(
        impl #path for #tname {
            fn #method(&self, g: &mut rt::grid::Grid, ctx: &mut rt::context::ShadeCtx) #ret {
                #body_ts
                #tail
            }
            #with_params
        }
    ))
}

pub(crate) fn has_light_statement(unit: &Unit) -> bool {
    fn block(b: &rsl_frontend::ir::Block) -> bool {
        b.stmts.iter().any(|s| match s {
            Stmt::Illuminate { .. } | Stmt::Solar { .. } => true,
            s => crate::uses::stmt_blocks(s).into_iter().any(block),
        })
    }
    unit.main.as_ref().is_some_and(|b| block(&b.block))
}

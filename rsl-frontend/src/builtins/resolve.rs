//! Overload resolution: given the candidates of a name, the argument types and optionally the
//! type the context expects, pick the candidate a call means.
//!
//! Works for builtins and for user functions alike: anything with a [`Signature`] is a
//! [`Candidate`].
//!
//! The ranking:
//! 1. A candidate is viable when every argument converts to its parameter (output arguments
//!    only to the same type or, for point-like parameters, another point-like type).
//! 2. Each viable candidate's conversions, sorted worst first, are compared lexicographically
//!    in the cost order of [`Conversion`]: all-exact beats anything with a conversion, a
//!    point-like conversion beats a promotion, and so on.
//! 3. Among equally good candidates, the one whose result converts best to the expected type
//!    wins (`color c = noise(P)` picks the color noise).
//! 4. If candidates remain that have the same shape (they differ only in their result type or
//!    in which point-like type a parameter has), the first one in table order is taken and
//!    the match is marked [`Match::by_default`]: with no expected type, the checker should
//!    warn (`noise(P)` alone picks the float noise). Otherwise the call is ambiguous.
//!
//! Classes are not part of the ranking: the checker checks `uniform` parameters on the chosen
//! candidate ([`ArgMatch::uniform`]).

use crate::sema::conversions::{Conversion, conversion_error, convert};
use crate::sema::types::{ArrayLen, BaseType, Type};

use super::signature::{Rest, SigParam, SigType, Signature};

/// Anything with a signature that calls can resolve to.
pub trait Candidate {
    fn signature(&self) -> &Signature;
}

impl Candidate for Signature {
    fn signature(&self) -> &Signature {
        self
    }
}

/// What an argument matched in the chosen signature.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArgRole {
    /// The declared parameter with this index.
    Param(usize),
    /// One of the `TYPE ...` arguments.
    Repeat,
    /// The name of a `...params` pair.
    ParamName,
    /// The value of a `...params` pair.
    ParamValue,
}

/// How one argument of a call is passed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArgMatch {
    pub role: ArgRole,
    /// The type the argument is converted to: its own type for `any` slots and `...params`
    /// values, which may still be an untyped tuple (see [`Type::untyped_default`]).
    pub target: Type,
    pub conversion: Conversion,
    /// The argument is written: it must be a variable.
    pub output: bool,
    /// The argument must be uniform.
    pub uniform: bool,
    /// The argument must be a resizable array.
    pub resizable: bool,
}

/// A candidate the arguments fit, with how they fit.
#[derive(Debug)]
pub struct Match<'a, C> {
    pub candidate: &'a C,
    /// One entry per argument of the call.
    pub args: Vec<ArgMatch>,
    /// The result type, with the type variable bound (`pop(float a[])` gives float).
    pub result: Type,
    /// The choice among equally good candidates fell to table order. With no expected type
    /// this is the "ambiguous by return type, picked float" case the checker warns about.
    pub by_default: bool,
}

impl<'a, C> Clone for Match<'a, C> {
    fn clone(&self) -> Self {
        Match {
            candidate: self.candidate,
            args: self.args.clone(),
            result: self.result,
            by_default: self.by_default,
        }
    }
}

/// A candidate the arguments do not fit, and why.
#[derive(Debug)]
pub struct Rejection<'a, C> {
    pub candidate: &'a C,
    pub reason: String,
}

/// The outcome of resolving a call.
#[derive(Debug)]
pub enum Resolution<'a, C> {
    Found(Match<'a, C>),
    /// No candidate fits (the list is empty for an unknown name).
    NoMatch(Vec<Rejection<'a, C>>),
    /// Several candidates fit equally well; the checker lists them.
    Ambiguous(Vec<Match<'a, C>>),
}

impl<'a, C> Resolution<'a, C> {
    pub fn found(&self) -> Option<&Match<'a, C>> {
        match self {
            Resolution::Found(m) => Some(m),
            _ => None,
        }
    }
}

/// Resolves a call with arguments of types `args` among `candidates` (in table order).
pub fn resolve<'a, C: Candidate>(
    candidates: &[&'a C],
    args: &[Type],
    expected: Option<Type>,
) -> Resolution<'a, C> {
    let mut viable = Vec::new();
    let mut rejected = Vec::new();
    for &c in candidates {
        match match_candidate(c, args, expected) {
            Ok(m) => viable.push(m),
            Err(reason) => rejected.push(Rejection { candidate: c, reason }),
        }
    }
    if viable.is_empty() {
        return Resolution::NoMatch(rejected);
    }

    let best = min_by_key_all(viable, |m| cost(m));
    if best.len() == 1 {
        return Resolution::Found(best.into_iter().next().expect("one element"));
    }

    let best = match expected {
        Some(want) => min_by_key_all(best, |m| result_rank(m.result, want)),
        None => best,
    };
    if best.len() == 1 {
        return Resolution::Found(best.into_iter().next().expect("one element"));
    }

    let first = best[0].candidate.signature();
    if best.iter().all(|m| same_shape(first, m.candidate.signature())) {
        let mut m = best.into_iter().next().expect("non-empty");
        m.by_default = true;
        Resolution::Found(m)
    } else {
        Resolution::Ambiguous(best)
    }
}

/// The conversions of a match, worst first: smaller is better.
fn cost<C>(m: &Match<'_, C>) -> Vec<Conversion> {
    let mut v: Vec<Conversion> = m.args.iter().map(|a| a.conversion).collect();
    v.sort_unstable_by(|a, b| b.cmp(a));
    v
}

/// How well a result fits the expected type: a conversion's cost, or worst when none.
fn result_rank(result: Type, want: Type) -> u8 {
    match convert(result, want) {
        Some(c) => c as u8,
        None => u8::MAX,
    }
}

/// Keeps every element with the smallest key, in their original order.
fn min_by_key_all<T, K: Ord>(items: Vec<T>, key: impl Fn(&T) -> K) -> Vec<T> {
    let keys: Vec<K> = items.iter().map(&key).collect();
    let Some(min) = keys.iter().min() else {
        return items;
    };
    let keep: Vec<bool> = keys.iter().map(|k| k == min).collect();
    items.into_iter().zip(keep).filter_map(|(item, k)| k.then_some(item)).collect()
}

/// Two signatures that differ at most in their result type and in which point-like type
/// their parameters have.
fn same_shape(a: &Signature, b: &Signature) -> bool {
    fn same_type(x: SigType, y: SigType) -> bool {
        let point_like = |t: SigType| match t {
            SigType::Type(Type::Base(b)) => b.is_point_like(),
            _ => false,
        };
        x == y || (point_like(x) && point_like(y))
    }
    a.params.len() == b.params.len()
        && a.params
            .iter()
            .zip(&b.params)
            .all(|(p, q)| p.output == q.output && same_type(p.ty, q.ty))
        && match (a.rest, b.rest) {
            (Rest::Repeat(x), Rest::Repeat(y)) => same_type(x, y),
            (x, y) => x == y,
        }
}

/// Checks one candidate against the argument types.
pub fn match_candidate<'a, C: Candidate>(
    candidate: &'a C,
    args: &[Type],
    expected: Option<Type>,
) -> Result<Match<'a, C>, String> {
    let sig = candidate.signature();
    let n = sig.params.len();
    let plural = |k: usize| if k == 1 { "" } else { "s" };
    match sig.rest {
        Rest::None if args.len() != n => {
            return Err(format!("expects {n} argument{}, got {}", plural(n), args.len()));
        }
        _ if args.len() < n => {
            return Err(format!("expects at least {n} argument{}, got {}", plural(n), args.len()));
        }
        Rest::Params if (args.len() - n) % 2 != 0 => {
            return Err(format!(
                "the optional arguments after argument {n} must be \"name\", value pairs"
            ));
        }
        _ => {}
    }

    let mut binding: Option<BaseType> = None;
    let mut out = Vec::with_capacity(args.len());
    for (i, (&arg, param)) in args.iter().zip(&sig.params).enumerate() {
        let (target, conversion) = match_param(param, arg, &mut binding)
            .map_err(|e| format!("argument {}: {e}", i + 1))?;
        out.push(ArgMatch {
            role: ArgRole::Param(i),
            target,
            conversion,
            output: param.output,
            uniform: param.uniform,
            resizable: param.resizable,
        });
    }
    for (k, &arg) in args.iter().enumerate().skip(n) {
        let at = |e: String| format!("argument {}: {e}", k + 1);
        let plain = |role, target, conversion, uniform| ArgMatch {
            role,
            target,
            conversion,
            output: false,
            uniform,
            resizable: false,
        };
        match sig.rest {
            Rest::None => return Err(at("too many arguments".to_string())),
            Rest::Repeat(ty) => {
                let (target, conversion) = match_type(ty, arg, false, &mut binding).map_err(at)?;
                out.push(plain(ArgRole::Repeat, target, conversion, false));
            }
            Rest::Params if (k - n) % 2 == 0 => {
                if arg != Type::STRING {
                    return Err(at(format!("a parameter name must be a string, not {arg}")));
                }
                out.push(plain(ArgRole::ParamName, arg, Conversion::Exact, true));
            }
            Rest::Params => {
                if arg.is_void() {
                    return Err(at("a void function call has no value".to_string()));
                }
                out.push(plain(ArgRole::ParamValue, arg, Conversion::Exact, false));
            }
        }
    }

    let result = match sig.ret {
        SigType::Type(t) => t,
        SigType::Var => Type::Base(binding.unwrap_or(BaseType::Float)),
        SigType::VarArray => Type::Array(binding.unwrap_or(BaseType::Float), ArrayLen::Unsized),
        // Only entries with an unknown signature (renderer-specific, rejected by name).
        SigType::Any => expected.unwrap_or(Type::FLOAT),
    };
    Ok(Match { candidate, args: out, result, by_default: false })
}

fn match_param(
    param: &SigParam,
    arg: Type,
    binding: &mut Option<BaseType>,
) -> Result<(Type, Conversion), String> {
    if param.resizable {
        if let Type::Array(_, ArrayLen::Fixed(_)) = arg {
            return Err(format!(
                "{arg} has a fixed length; {} needs a resizable array (declared without a length)",
                param.name
            ));
        }
    }
    match_type(param.ty, arg, param.output, binding)
}

fn match_type(
    ty: SigType,
    arg: Type,
    output: bool,
    binding: &mut Option<BaseType>,
) -> Result<(Type, Conversion), String> {
    if arg.is_void() {
        return Err("a void function call has no value".to_string());
    }
    match ty {
        SigType::Any => Ok((arg, Conversion::Exact)),
        SigType::Type(want) => convert_to(arg, want, output),
        SigType::Var => match *binding {
            Some(b) => convert_to(arg, Type::Base(b), output),
            None => match arg {
                Type::Base(b) => {
                    *binding = Some(b);
                    Ok((arg, Conversion::Exact))
                }
                Type::Triple if !output => {
                    *binding = Some(BaseType::Point);
                    Ok((Type::POINT, Conversion::Tuple))
                }
                _ => Err(format!("expected a single value, got {arg}")),
            },
        },
        SigType::VarArray => match arg {
            Type::Array(b, _) => match *binding {
                Some(bound) if bound != b => {
                    Err(format!("expected an array of {bound}, got {arg}"))
                }
                _ => {
                    *binding = Some(b);
                    Ok((arg, Conversion::Exact))
                }
            },
            _ => Err(format!("expected an array, got {arg}")),
        },
    }
}

fn convert_to(arg: Type, want: Type, output: bool) -> Result<(Type, Conversion), String> {
    match convert(arg, want) {
        Some(c @ (Conversion::Exact | Conversion::PointLike)) => Ok((want, c)),
        Some(_) if output => {
            Err(format!("an output argument must be a {want} variable, not {arg}"))
        }
        Some(c) => Ok((want, c)),
        None => Err(conversion_error(arg, want)),
    }
}

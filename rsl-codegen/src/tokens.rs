//! Questions asked of generated token streams.

use proc_macro2::{TokenStream, TokenTree};

/// Whether `ts` uses one of the identifiers `names`, at any depth.
pub(crate) fn uses_any(ts: &TokenStream, names: &[&str]) -> bool {
    ts.clone().into_iter().any(|t| match t {
        TokenTree::Ident(id) => names.iter().any(|n| id == *n),
        TokenTree::Group(g) => uses_any(&g.stream(), names),
        _ => false,
    })
}

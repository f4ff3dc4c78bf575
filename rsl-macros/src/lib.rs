//! `include_rsl!`. Not written yet: the build-integration issue fills this crate, as a thin
//! layer over rsl-codegen. It exports no macro until then.

//! The C preprocessor that RSL shaders are written for.

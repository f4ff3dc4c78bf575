//! (filled in by the runtime shadeop work)

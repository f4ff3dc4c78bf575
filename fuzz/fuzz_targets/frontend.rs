//! Any bytes through the preprocessor and the parser: they must answer, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rsl_frontend::driver;
use rsl_frontend::preprocess::{FsLoader, Options};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data).into_owned();
    let _ = driver::parse_text("fuzz.sl", text, &Options::default(), &mut FsLoader);
});

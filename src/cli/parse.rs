//! `rslc parse FILE`: the syntax tree in the stable form of `syntax::dump`.

use std::path::PathBuf;

use rsl::frontend::driver;
use rsl::frontend::preprocess::FsLoader;
use rsl::frontend::syntax;

use super::EXIT_ERRORS;
use super::common::{PreprocessorFlags, print_diagnostics, print_plain_error};

#[derive(clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    pp: PreprocessorFlags,
    /// The shader file.
    #[arg(value_name = "FILE")]
    file: PathBuf,
}

pub(crate) fn run(args: Args) -> u8 {
    let parsed = match driver::parse_file(&args.file, &args.pp.options(), &mut FsLoader) {
        Ok(p) => p,
        Err(e) => {
            print_plain_error(&e.to_string());
            return EXIT_ERRORS;
        }
    };
    print_diagnostics(&parsed.files, &parsed.diags);
    if parsed.has_errors() {
        return EXIT_ERRORS;
    }
    if let Some(unit) = &parsed.unit {
        print!("{}", syntax::dump(unit));
    }
    0
}

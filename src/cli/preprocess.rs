//! `rslc preprocess FILE`: the expanded text with `#line` markers.

use std::path::PathBuf;

use rsl::frontend::diag::Diagnostics;
use rsl::frontend::driver;
use rsl::frontend::preprocess::{self, FsLoader};
use rsl::frontend::source::SourceFiles;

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
    let mut files = SourceFiles::new();
    let main = match driver::load_main(&args.file, &mut FsLoader, &mut files) {
        Ok(id) => id,
        Err(e) => {
            print_plain_error(&e.to_string());
            return EXIT_ERRORS;
        }
    };
    let mut diags = Diagnostics::new();
    let expanded =
        driver::preprocess_loaded(&mut files, main, &args.pp.options(), &mut FsLoader, &mut diags);
    print_diagnostics(&files, &diags);
    if diags.has_errors() {
        return EXIT_ERRORS;
    }
    print!("{}", preprocess::with_line_markers(&expanded, &files));
    0
}

//! `rslc ir FILE`: the checked and lowered IR in its stable text form.

use std::path::PathBuf;

use rsl::frontend::driver;
use rsl::frontend::ir;
use rsl::frontend::preprocess::FsLoader;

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
    let lowered = match driver::lower_file(&args.file, &args.pp.options(), &mut FsLoader) {
        Ok(l) => l,
        Err(e) => {
            print_plain_error(&e.to_string());
            return EXIT_ERRORS;
        }
    };
    print_diagnostics(&lowered.files, &lowered.diags);
    match &lowered.module {
        Some(m) if !lowered.diags.has_errors() => {
            print!("{}", ir::print::print(m));
            0
        }
        _ => EXIT_ERRORS,
    }
}

//! `rslc`: the RSL compiler's command-line tool.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}

//! `mcone`: the motioncone command-line tool (DESIGN §6); the program is
//! the `motioncone-cli` crate's [`motioncone_cli::run`], which the Python
//! package's `mcone` console script runs too.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(motioncone_cli::run(std::env::args_os()))
}

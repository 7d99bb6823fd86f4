//! `mcone`: the motioncone command-line tool (DESIGN §6).
//!
//! Exit codes: 0 success, 1 no plan within budget (planner, later), 2 invalid
//! input with a message on stderr naming the file, the field and the reason.

mod args;
mod check;
mod cone;
mod output;
mod validate;

use clap::Parser;
use std::process::ExitCode;

/// A refusal: printed on stderr, exit code 2.
#[derive(Debug)]
pub struct Invalid(pub String);

impl<E: std::fmt::Display> From<E> for Invalid {
    fn from(e: E) -> Self {
        Self(e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    let result = match &cli.command {
        args::Command::Cone(a) => cone::run(a),
        args::Command::Check(a) => check::run(a),
        args::Command::Validate(a) => validate::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Invalid(msg)) => {
            eprintln!("mcone: {msg}");
            ExitCode::from(2)
        }
    }
}

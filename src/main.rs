//! `mcone`: the motioncone command-line tool (DESIGN §6).
//!
//! Exit codes: 0 success, 1 no plan within budget (or a replay that differs), 2 invalid
//! input with a message on stderr naming the file, the field and the reason
//! (for `lint`: some file refused).

/// `println!` that ends the program quietly when stdout is closed early
/// (`mcone … | head`), as Unix tools do, instead of panicking.
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout(), $($t)*) {
            $crate::output::stdout_failed(&e)
        }
    }};
}

mod args;
mod bench;
mod check;
mod cone;
mod diagnose;
mod lint;
mod output;
mod plan;
mod plot;
mod replay;
mod validate;

use clap::Parser;
use std::process::ExitCode;

/// How a successful run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Exit 0.
    Done,
    /// No plan within the budget: exit 1.
    NotFound,
    /// Input refused, its messages printed already (`mcone lint`, which
    /// goes on past a bad file to the next): exit 2.
    Refused,
}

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
        args::Command::Plan(a) => plan::run(a),
        args::Command::Bench(a) => bench::bench(a),
        args::Command::Lint(a) => lint::run(a),
        args::Command::Plot(c) => plot::run(c),
    };
    match result {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::NotFound) => ExitCode::from(1),
        Ok(Outcome::Refused) => ExitCode::from(2),
        Err(Invalid(msg)) => {
            eprintln!("mcone: {msg}");
            ExitCode::from(2)
        }
    }
}

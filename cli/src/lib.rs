//! `mcone`: the motioncone command-line tool (DESIGN §6), as a library so
//! that two programs run the very same code: the workspace's `mcone` binary
//! and the Python package's `mcone` console script (through the extension,
//! DESIGN §6.9). [`run`] is the whole program; nothing here but its output
//! and its exit code leaves it.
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
mod import;
mod lint;
mod output;
mod plan;
mod plot;
mod replay;
mod validate;

use clap::Parser;

/// How a successful run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Outcome {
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
pub(crate) struct Invalid(pub String);

impl<E: std::fmt::Display> From<E> for Invalid {
    fn from(e: E) -> Self {
        Self(e.to_string())
    }
}

/// Run `mcone` on `args` (the program's name first, as `std::env::args_os`
/// gives them) and return its exit code (0 done, 1 no plan, 2 refused). `--help`, `--version` and a usage
/// error print as clap prints them and return clap's code, so a caller (the
/// Python console script) is never ended from inside.
pub fn run<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match args::Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // Printing fails only when both streams are closed; nothing is left to say then.
            let _ = e.print();
            return u8::try_from(e.exit_code()).unwrap_or(2);
        }
    };
    let result = match &cli.command {
        args::Command::Cone(a) => cone::run(a),
        args::Command::Check(a) => check::run(a),
        args::Command::Validate(a) => validate::run(a),
        args::Command::Plan(a) => plan::run(a),
        args::Command::Bench(a) => bench::bench(a),
        args::Command::Lint(a) => lint::run(a),
        args::Command::Plot(c) => plot::run(c),
        args::Command::Import(a) => import::run(a),
    };
    // A caller that lives on (the Python interpreter) does not flush Rust's
    // stdout for us at its exit.
    if let Err(e) = std::io::Write::flush(&mut std::io::stdout()) {
        output::stdout_failed(&e);
    }
    match result {
        Ok(Outcome::Done) => 0,
        Ok(Outcome::NotFound) => 1,
        Ok(Outcome::Refused) => 2,
        Err(Invalid(msg)) => {
            eprintln!("mcone: {msg}");
            2
        }
    }
}

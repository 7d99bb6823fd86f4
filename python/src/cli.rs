//! `mcone` from the wheel: the command-line tool's own `run`
//! (`motioncone-cli`, the code the workspace's `mcone` binary runs), called
//! by the console script `mcone` (`motioncone/_cli.py`, `[project.scripts]`
//! in pyproject.toml). DESIGN §6.9 says why this and not a bin target.

use pyo3::prelude::*;

/// Run `mcone` with `argv` (the program's name first, as `sys.argv`) and
/// return its exit code. Its output goes to the process's stdout and stderr
/// as the binary's does; the GIL is released meanwhile, so other Python
/// threads run on.
#[pyfunction]
pub fn mcone(py: Python<'_>, argv: Vec<String>) -> u8 {
    py.detach(|| motioncone_cli::run(argv))
}

"""The ``mcone`` console script: the command-line tool of DESIGN §6, run by
the extension from the same Rust code as the ``mcone`` binary, so
``pip install motioncone`` gives the whole tool with no Rust toolchain."""

import signal
import sys

from ._motioncone import mcone


def main() -> None:
    """Run ``mcone`` with this process's arguments and exit with its code."""
    # Ctrl+C ends the tool at once, as it ends the binary: Python's own
    # handler would only set a flag that Rust code in a long plan never reads.
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    sys.exit(mcone(["mcone", *sys.argv[1:]]))


if __name__ == "__main__":
    main()

"""Shared fixtures of the motioncone pytest suite: the repository, its
scenarios, and the `mcone` binary whose numbers the bindings must reproduce.

`mcone` is taken from `$MCONE` if set, else the newest of
`target/release/mcone` and `target/debug/mcone` (CI's `cargo test --workspace`
builds the debug one); failing both, `cargo build --bin mcone` builds it.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "assets" / "scenarios"
SHIPPED = sorted(SCENARIOS.glob("*.toml"))


def _mcone() -> Path:
    if os.environ.get("MCONE"):
        return Path(os.environ["MCONE"])
    built = [ROOT / "target" / p / "mcone" for p in ("release", "debug")]
    built = [b for b in built if b.exists()]
    if not built:
        subprocess.run(["cargo", "build", "--bin", "mcone"], cwd=ROOT, check=True)
        built = [ROOT / "target" / "debug" / "mcone"]
    return max(built, key=lambda b: b.stat().st_mtime)


MCONE = _mcone()


def mcone(*args: str, ok: bool = True) -> subprocess.CompletedProcess:
    """Run `mcone ARGS` in the repository root."""
    out = subprocess.run(
        [str(MCONE), *map(str, args)], cwd=ROOT, capture_output=True, text=True
    )
    if ok:
        assert out.returncode in (0, 1), out.stderr
    return out


def mcone_json(*args: str) -> dict:
    """The JSON document of `mcone ARGS --json`."""
    return json.loads(mcone(*args, "--json").stdout)


@pytest.fixture(params=SHIPPED, ids=[p.stem for p in SHIPPED])
def shipped(request) -> Path:
    """Every scenario in assets/scenarios."""
    return request.param

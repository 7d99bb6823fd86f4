"""The ``mcone`` console script the wheel installs (DESIGN §6.9) is the
command-line tool itself: the same output, refusals and exit codes as the
``mcone`` binary, byte for byte, and it ends quietly when its reader stops."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import MCONE, ROOT, SCENARIOS

# The script pip put beside this interpreter (a venv's bin/).
SCRIPT = Path(sys.executable).with_name("mcone")


def run(program, *args):
    return subprocess.run([str(program), *map(str, args)], cwd=ROOT, capture_output=True, text=True)


@pytest.fixture(scope="module")
def script():
    if not SCRIPT.exists():
        pytest.fail(f"pip installed no mcone console script beside {sys.executable}")
    return SCRIPT


@pytest.mark.parametrize(
    "args",
    [
        ("--version",),
        ("cone", SCENARIOS / "t-shape-regrasp.toml", "--pose=5,-2,10", "--samples", "8", "--json"),
        ("check", SCENARIOS / "rect-validation.toml", "--twist", "10,0,0"),
        ("plan", SCENARIOS / "rect-regrasp.toml", "--seed", "3", "--iterations", "3000", "--json"),
        ("cone", "no-such-file.toml"),
        ("plan", SCENARIOS / "rect-regrasp.toml", "--seed", "-1"),
        ("frobnicate",),
    ],
)
def test_the_script_is_the_binary(script, args):
    a, b = run(script, *args), run(MCONE, *args)
    assert a.returncode == b.returncode, (a.stderr, b.stderr)
    assert a.stderr == b.stderr
    if "plan" in args and "--json" in args:
        # The report records how long the plan took; all else is the same.
        import json

        ja, jb = json.loads(a.stdout), json.loads(b.stdout)
        for k in ("found", "iterations", "path", "pushes", "scenario_sha256"):
            assert ja[k] == jb[k], k
    else:
        assert a.stdout == b.stdout


def test_the_script_needs_nothing_but_its_venv(script, tmp_path):
    # No cargo, no target/, no source tree on PATH or in the working directory.
    scenario = tmp_path / "t.toml"
    shutil.copy(SCENARIOS / "t-shape-regrasp.toml", scenario)
    p = subprocess.run(
        [str(script), "cone", "t.toml"], cwd=tmp_path, capture_output=True, text=True, env={"PATH": "/usr/bin:/bin"}
    )
    assert p.returncode == 0, p.stderr
    assert "holds the object: yes" in p.stdout


def test_a_reader_that_stops_early_ends_the_script_quietly(script):
    p = subprocess.Popen(
        [str(script), "check", SCENARIOS / "rect-validation.toml", "--twists", ROOT / "assets" / "twists.txt"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    p.stdout.readline()
    p.stdout.close()
    assert p.wait(timeout=60) == 0
    assert p.stderr.read() == b""

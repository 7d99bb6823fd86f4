"""The type stubs are the extension: mypy's ``stubtest`` compares every name
and signature in ``motioncone/_motioncone.pyi`` with the compiled module, and
every name the package exports exists. CI needs ``pip install mypy``."""

import subprocess
import sys

import motioncone


def test_stubtest_finds_the_stubs_and_the_extension_alike(tmp_path):
    # Run from elsewhere, so the installed package is the one compared.
    out = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "motioncone._motioncone"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert "No module named mypy" not in out.stderr, "install mypy (pip install mypy) to check the stubs"
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Success: no issues found" in out.stdout


def test_every_exported_name_exists():
    for name in motioncone.__all__:
        assert hasattr(motioncone, name), name
    # read_plan is in the stubs, so it is in the package too.
    assert motioncone.read_plan is motioncone._motioncone.read_plan

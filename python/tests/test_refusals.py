"""The table of refused inputs (``tests/fixtures/refusals.toml``) through
Python: each file case raises ``ValueError`` from ``Scenario.load`` and
``Scenario.from_toml`` with the table's message, and each call with the
table's ``python_says``, word for word. ``mcone`` and the viewer read the
same table (``tests/refusals.rs``, ``viewer/tests/refusals.rs``)."""

import tomllib

import pytest

import motioncone
from conftest import ROOT, SCENARIOS

RECT = SCENARIOS / "rect-validation.toml"
CASES = tomllib.loads((ROOT / "tests" / "fixtures" / "refusals.toml").read_text())["case"]


def _bytes(case):
    """The bytes of a file case, or None when there is no file."""
    if case["input"] == "missing":
        return None
    if case["input"] == "bytes":
        return bytes.fromhex(case["bytes"])
    base = RECT.read_text()
    assert case["from"] in base, case["from"]
    return base.replace(case["from"], case["to"], 1).encode()


@pytest.mark.parametrize("case", [c for c in CASES if "input" in c], ids=lambda c: c["what"])
def test_a_refused_file_raises_the_tables_message(case, tmp_path):
    path = tmp_path / "refused.toml"
    data = _bytes(case)
    if data is not None:
        path.write_bytes(data)
    want = case["message"].replace("{file}", str(path))
    with pytest.raises(ValueError) as e:
        motioncone.Scenario.load(path)
    assert str(e.value) == want
    if data is not None and case["input"] == "edit":
        with pytest.raises(ValueError) as e:
            motioncone.Scenario.from_toml(data.decode(), str(path))
        assert str(e.value) == want


@pytest.mark.parametrize("case", [c for c in CASES if "python" in c], ids=lambda c: c["what"])
def test_a_refused_call_raises_the_tables_message(case):
    sc = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError) as e:
        eval(case["python"], {"sc": sc})  # the table's own trusted expressions
    assert str(e.value) == case["python_says"]


def test_the_table_covers_files_and_calls():
    assert sum("input" in c for c in CASES) >= 9
    assert sum("python" in c for c in CASES) >= 9

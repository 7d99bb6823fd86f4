"""Plans from Python as ``mcone plan`` makes and reads them: ``load_plan``,
``trajectory`` and ``Plan.replay`` refuse, in ``mcone plan --replay``'s
words, a document that is not a plan, a plan whose path no longer follows
from its twists or pushes from its path, and one whose scenario does not
hash as recorded (the core's one check, DESIGN §6.6)."""

import json

import pytest

import motioncone
from conftest import SCENARIOS, mcone

T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"


@pytest.fixture(scope="module")
def planned() -> dict:
    """The report of ``mcone plan t-shape-regrasp.toml --json``."""
    out = mcone("plan", T_SHAPE, "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def refusals(doc: dict, tmp_path) -> str:
    """What ``mcone plan --replay`` says of ``doc`` saved, asserting that
    ``load_plan`` says the same and that ``trajectory`` and ``Plan.replay``
    refuse the dict in the same words (named ``plan``)."""
    saved = tmp_path / "plan.json"
    saved.write_text(json.dumps(doc))
    cli = mcone("plan", "--replay", saved, ok=False)
    assert cli.returncode == 2 and cli.stdout == "", cli.stdout
    said = cli.stderr.strip().removeprefix("mcone: ")
    with pytest.raises(ValueError) as e:
        motioncone.load_plan(saved)
    assert str(e.value) == said
    as_dict = said.replace(f"{saved}: ", "plan: ", 1)
    for call in (motioncone.trajectory, lambda d: motioncone.Plan(d).replay(), motioncone.plan_scenario):
        with pytest.raises(ValueError) as e:
            call(doc)
        assert str(e.value) == as_dict
    return said


def test_a_cone_document_is_not_a_plan(tmp_path):
    cone = json.loads(mcone("cone", T_SHAPE, "--json").stdout)
    said = refusals(cone, tmp_path)
    assert said.endswith(
        ": missing field `scenario_sha256`: not a plan report (is this the output of `mcone plan --json`?)"
    )


def test_a_path_pose_shifted_by_3_mm_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    k = len(doc["path"]) - 1
    doc["path"][k]["pose"][1] += 3.0
    said = refusals(doc, tmp_path)
    assert f": path[{k}].pose: " in said and f"does not follow from path[{k - 1}] by its twist" in said
    assert "(0 mm and 0 deg away" not in said and "3 mm and 0 deg away; the report was edited)" in said


def test_a_push_that_no_longer_follows_from_the_path_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    doc["pushes"][0]["twists"][0][2] += 1.0
    said = refusals(doc, tmp_path)
    assert ": pushes[0].twists[0]: " in said and "but the path's push 1 has" in said


def test_a_scenario_that_does_not_hash_as_recorded_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    doc["scenario_file"]["grasp"]["friction"] = 0.9
    said = refusals(doc, tmp_path)
    assert ": scenario_sha256: does not match the recorded scenario_file (the report was edited): " in said
    assert f"it records {planned['scenario_sha256']}, the scenario_file hashes to " in said


def test_an_untouched_plan_loads_and_replays(planned, tmp_path):
    saved = tmp_path / "plan.json"
    saved.write_text(json.dumps(planned))
    plan = motioncone.load_plan(saved)
    assert plan == planned
    r = plan.replay()
    assert r["identical"] is True and r["why"] is None
    assert r["scenario_sha256_on_disk"] == planned["scenario_sha256"]

"""``Cone.cut``: the cone cut by one ω as closed polylines (DESIGN §3.9),
NumPy (n, 2) arrays in mm/s, checked against the exact stick test and
polyhedral membership, and the matplotlib block of python/README.md run as
it stands."""

from pathlib import Path

import numpy as np
import pytest

import motioncone
from conftest import SCENARIOS

T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"
README = Path(__file__).resolve().parents[1] / "README.md"


def area(loops):
    """Signed shoelace area of closed loops (holes count against)."""
    total = 0.0
    for l in loops:
        x, z = l[:, 0], l[:, 1]
        total += 0.5 * float(np.sum(x * np.roll(z, -1) - np.roll(x, -1) * z))
    return total


def inside(loops, p):
    """Crossing parity of point p over all loops."""
    n = 0
    for l in loops:
        a, b = l, np.roll(l, -1, axis=0)
        cross = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            x = a[:, 0] + (p[1] - a[:, 1]) / (b[:, 1] - a[:, 1]) * (b[:, 0] - a[:, 0])
        n += int(np.sum(cross & (x > p[0])))
    return n % 2 == 1


def test_a_cut_is_closed_loops_that_hold_what_sticks():
    sc = motioncone.Scenario.load(T_SHAPE)
    rng = np.random.default_rng(3)
    for name in sc.pushers:
        cone = sc.cone(name)
        for omega in (0.0, 30.0):
            loops = cone.cut(omega=omega)
            assert loops, f"{name} at ω {omega}"
            for l in loops:
                assert l.ndim == 2 and l.shape[1] == 2 and l.shape[0] >= 3
                assert l.dtype == np.float64
                assert np.all(np.hypot(l[:, 0], l[:, 1]) <= 25.0 + 1e-9)
            assert area(loops) > 0.0
            # Random points of the disc: inside the loops iff they stick,
            # but for points right at the boundary.
            pts = rng.uniform(-25, 25, size=(400, 2))
            pts = pts[np.hypot(pts[:, 0], pts[:, 1]) < 25]
            twists = np.column_stack([pts, np.full(len(pts), omega)])
            sticks = cone.sticks(twists)
            near = np.array([min(np.min(np.hypot(*(l - p).T)) for l in loops) for p in pts]) < 0.2
            ours = np.array([inside(loops, p) for p in pts])
            assert np.all((ours == sticks) | near), name


def test_the_polyhedral_cut_is_the_cone_s_polygon_and_bad_kinds_are_refused():
    cone = motioncone.Scenario.load(T_SHAPE).cone("right")
    poly = cone.cut(kind="polyhedral")
    assert poly and all(l.shape[1] == 2 for l in poly)
    pts = np.array([[-20.0, 0.0], [15.0, 15.0], [0.0, -20.0]])
    got = [inside(poly, p) for p in pts]
    want = list(cone.contains(np.column_stack([pts, np.zeros(3)])))
    assert got == want
    assert cone.cut(kind="gravity_free")
    with pytest.raises(ValueError, match='kind: "flat" is not a cut'):
        cone.cut(kind="flat")
    with pytest.raises(ValueError, match="radius: "):
        cone.cut(radius=0.0)


def test_at_omega_zero_a_cut_s_area_is_its_share_of_directions():
    # At ω = 0 each cut is sectors from the apex, so its share of the disc
    # is the share of directions of the (Vx, Vz) plane that stick.
    sc = motioncone.Scenario.load(T_SHAPE)
    angles = np.linspace(0, 2 * np.pi, 3600, endpoint=False)
    dirs = np.column_stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)])
    for name in sc.pushers:
        cone = sc.cone(name)
        share = area(cone.cut(radius=10.0)) / (np.pi * 100.0)
        counted = float(np.mean(cone.sticks(dirs)))
        assert abs(share - counted) < 2e-3, (name, share, counted)


def test_the_readme_s_matplotlib_block_runs(tmp_path, monkeypatch):
    text = README.read_text()
    start = text.index("**Cone cuts as curves.**")
    block = text[text.index("```python\n", start) + len("```python\n") :]
    block = block[: block.index("```")]
    root = Path(__file__).resolve().parents[2]
    monkeypatch.chdir(root)
    code = block.replace('"cone-cut.png"', repr(str(tmp_path / "cone-cut.png")))
    exec(compile(code, str(README), "exec"), {})
    png = tmp_path / "cone-cut.png"
    assert png.exists() and png.stat().st_size > 10_000


def test_pusher_color_is_the_viewer_s_by_name_and_never_purple():
    # The core's palette (core/src/palette.rs): left, right and bottom keep
    # Okabe and Ito's orange, blue and bluish green.
    assert motioncone.pusher_color("left") == (0.9, 0.62, 0.0)
    assert motioncone.pusher_color("right") == (0.0, 0.45, 0.7)
    assert motioncone.pusher_color("bottom") == (0.0, 0.62, 0.45)
    # By name alone: the editor's "pusher 4" is top's slot, a hashed name
    # is stable, and every colour is in [0, 1] and not purple (blue and red
    # both above green by a margin).
    assert motioncone.pusher_color("pusher 4") == motioncone.pusher_color("top")
    assert motioncone.pusher_color("front") == motioncone.pusher_color("front")
    for name in ["left", "top", "web", "end", "front", "a pusher", ""]:
        r, g, b = motioncone.pusher_color(name)
        assert all(0.0 <= c <= 1.0 for c in (r, g, b)), name
        assert not (r > g + 0.2 and b > g + 0.2), name

"""Any simple outline in the MuJoCo scene (`motioncone/mujoco/outline.py`).

The decomposition is checked on its own: every piece convex, made of the
outline's own vertices, inside the outline, no two overlapping, their areas
summing to the outline's; either orientation, collinear vertices and
self-intersections. Then the scene: one geom per piece on one body whose
mass, COM and inertia are the ones given. Last, two chamfered parts of our
own (`tests/data/`), a non-convex T and a convex octagon with a pusher on a
slanted face, are planned by `mcone plan` and their plans replayed within
the task's tolerance, as the shipped plans are (`test_mujoco.py`).
"""

import json
import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from conftest import mcone_json

mj = pytest.importorskip("motioncone.mujoco", exc_type=ImportError)
from motioncone.mujoco import outline, scene  # noqa: E402

DATA = Path(__file__).resolve().parent / "data"

T = [(-15, -25), (15, -25), (15, 5), (35, 5), (35, 25), (-35, 25), (-35, 5), (-15, 5)]
T_CHAMFERED = [
    (-15, -25), (13, -25), (15, -23), (15, 0), (20, 5), (35, 5),
    (35, 25), (-35, 25), (-35, 5), (-15, 5),
]  # fmt: skip
L_CHAMFERED = [(0, 0), (60, 0), (60, 15), (20, 15), (15, 20), (15, 50), (0, 50)]
OCTAGON = [(-36, -19), (30, -19), (40, -9), (40, 15), (36, 19), (-36, 19), (-40, 15), (-40, -15)]
# A comb: many reflex vertices, slanted teeth.
COMB = [(0, 0), (50, 0), (50, 10)] + [
    p for k in range(5) for p in ((50 - 10 * k - 2, 30), (50 - 10 * k - 5, 12), (50 - 10 * k - 8, 30))
] + [(0, 10)]
STAR = [
    ((30 + 15 * (k % 2)) * math.cos(math.pi * k / 12), (30 + 15 * (k % 2)) * math.sin(math.pi * k / 12))
    for k in range(24)
]
OUTLINES = {
    "T": T,
    "T-chamfered": T_CHAMFERED,
    "L-chamfered": L_CHAMFERED,
    "octagon": OCTAGON,
    "comb": COMB,
    "star": STAR,
}


def area(poly) -> float:
    n = len(poly)
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n))


def turn(a, b, c) -> float:
    """`(b − a) × (c − b)`: positive at a left turn."""
    return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])


def clip(subject, window):
    """Sutherland–Hodgman: `subject` (any simple polygon) cut to the convex,
    counter-clockwise `window`. Its area is that of the intersection (the
    zero-width bridges it may leave have none)."""
    out = list(subject)
    for i in range(len(window)):
        a, b = window[i], window[(i + 1) % len(window)]
        side = lambda p: (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])  # noqa: E731
        src, out = out, []
        for j in range(len(src)):
            p, q = src[j - 1], src[j]
            sp, sq = side(p), side(q)
            if sq >= 0:
                if sp < 0:
                    t = sp / (sp - sq)
                    out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
                out.append(q)
            elif sp >= 0:
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        if not out:
            return []
    return out


def assert_partition(poly, pieces):
    """`pieces` are convex, counter-clockwise, inside `poly`, pairwise
    disjoint (but for their boundaries) and cover it; made of `poly`'s own
    vertices but where an axis-aligned outline is cut into rectangles."""
    whole = abs(area(poly))
    tol = 1e-9 * whole
    ccw = poly if area(poly) > 0 else poly[::-1]
    vertices = set(poly)
    for piece in pieces:
        assert len(piece) >= 3
        assert set(piece) <= vertices or outline.is_rectilinear(poly), piece
        assert area(piece) > tol, piece
        for k in range(len(piece)):
            a, b, c = piece[k - 1], piece[k], piece[(k + 1) % len(piece)]
            assert turn(a, b, c) >= -tol, piece
        # Inside: the outline cut to the piece is the whole piece.
        assert area(clip(ccw, piece)) == pytest.approx(area(piece), abs=tol)
    for i, p in enumerate(pieces):
        for q in pieces[i + 1 :]:
            overlap = clip(p, q)
            assert (area(overlap) if len(overlap) >= 3 else 0.0) == pytest.approx(0.0, abs=tol), (p, q)
    assert sum(area(p) for p in pieces) == pytest.approx(whole, rel=1e-12)


@pytest.mark.parametrize("name", OUTLINES)
@pytest.mark.parametrize("orientation", ["ccw", "cw"])
def test_pieces_are_convex_and_cover_the_outline(name, orientation):
    poly = OUTLINES[name] if orientation == "ccw" else OUTLINES[name][::-1]
    pieces = outline.convex_pieces(poly)
    assert_partition(poly, pieces)
    ring = outline.simple_outline(poly)
    n_reflex = sum(turn(ring[k - 1], b, ring[(k + 1) % len(ring)]) < 0 for k, b in enumerate(ring))
    # Hertel–Mehlhorn's bound: at most 2r + 1 pieces for r reflex vertices.
    assert len(pieces) <= 2 * n_reflex + 1, (len(pieces), n_reflex)


@pytest.mark.parametrize("seed", range(25))
def test_random_star_shaped_outlines_are_cut_into_a_partition(seed):
    # Star-shaped about the origin (angles sorted, radii random) is simple;
    # every third vertex gets a collinear one after it, and odd seeds run
    # clockwise.
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 40))
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    radii = rng.uniform(10, 50, n)
    poly = [(float(r * math.cos(a)), float(r * math.sin(a))) for a, r in zip(angles, radii)]
    with_straight = []
    for k, p in enumerate(poly):
        with_straight.append(p)
        if k % 3 == 0:
            q = poly[(k + 1) % n]
            with_straight.append(((p[0] + q[0]) / 2, (p[1] + q[1]) / 2))
    if seed % 2:
        with_straight.reverse()
    pieces = outline.convex_pieces(with_straight)
    assert_partition(poly if seed % 2 == 0 else poly[::-1], pieces)


def test_a_convex_outline_is_one_piece_and_a_rectilinear_one_its_rectangles():
    assert outline.convex_pieces(OCTAGON) == [OCTAGON]
    # The T as the scene has always cut it: three vertical strips, boxes of
    # no rotation.
    rects = sorted(outline.rectangle(p) for p in outline.convex_pieces(T))
    assert rects == [
        ((-25.0, 15.0), (10.0, 10.0), 0.0),
        ((0.0, 0.0), (15.0, 25.0), 0.0),
        ((25.0, 15.0), (10.0, 10.0), 0.0),
    ]


@pytest.mark.parametrize("angle", [0.0, 0.3, 1.0, 2.0, -2.5])
def test_a_rectangle_at_any_angle_is_a_box(angle):
    c, s = math.cos(angle), math.sin(angle)
    rect = [(5 + c * x - s * z, 1 + s * x + c * z) for x, z in [(-3, -1), (3, -1), (3, 1), (-3, 1)]]
    (centre, half, turn_) = outline.rectangle(rect)
    assert centre == pytest.approx((5, 1))
    # The box's own x axis is the side nearest the plane's x axis.
    assert abs(turn_) <= math.pi / 4 + 1e-12
    long_side_first = abs(math.remainder(angle, math.pi)) <= math.pi / 4
    assert half == pytest.approx((3, 1) if long_side_first else (1, 3))
    assert math.remainder(turn_ - angle, math.pi / 2) == pytest.approx(0, abs=1e-12)
    assert outline.rectangle([(0, 0), (4, 0), (4, 2), (1, 2)]) is None
    assert outline.rectangle(OCTAGON) is None


def test_collinear_vertices_change_nothing():
    # Every edge of the chamfered T split at a third and two thirds, as CAD
    # exports write faces.
    split = []
    for k, a in enumerate(T_CHAMFERED):
        b = T_CHAMFERED[(k + 1) % len(T_CHAMFERED)]
        split += [a, ((2 * a[0] + b[0]) / 3, (2 * a[1] + b[1]) / 3), ((a[0] + 2 * b[0]) / 3, (a[1] + 2 * b[1]) / 3)]
    assert outline.simple_outline(split) == outline.simple_outline(T_CHAMFERED)
    assert outline.convex_pieces(split) == outline.convex_pieces(T_CHAMFERED)
    # A repeated vertex too.
    assert outline.simple_outline(T_CHAMFERED + [T_CHAMFERED[-1]]) == outline.simple_outline(T_CHAMFERED)


@pytest.mark.parametrize(
    "poly, why",
    [
        ([(0, 0), (10, 10), (10, 0), (0, 10)], "edges 0 and 2 cross or touch"),
        # Two corners at one point: the outline pinches there.
        ([(0, 0), (20, 0), (20, 20), (10, 10), (10, 20), (0, 20), (10, 10)], "cross or touch"),
        # Folding back along itself.
        ([(0, 0), (10, 0), (5, 0), (5, 5)], "cross or touch"),
        ([(0, 0), (10, 0), (20, 0)], "no area"),
        ([(0, 0), (10, 0)], "at least 3"),
        ([(0, 0), (10, 0), (float("nan"), 5)], "not a finite number"),
    ],
)
def test_an_outline_that_is_not_simple_is_refused(poly, why):
    with pytest.raises(ValueError, match=f"^object.polygon: .*{why}"):
        outline.convex_pieces(poly)


def test_the_scene_has_one_geom_per_piece_and_the_given_inertia():
    import mujoco

    poly = [(x * 1e-3, z * 1e-3) for x, z in T_CHAMFERED]
    pieces = outline.convex_pieces(poly)
    xml = scene.mjcf(poly, (0.001, 0.005), 0.062, 3.1e-5, (0.0, -9.81), 0.5, 0.0012, [], scene.Settings())
    m = mujoco.MjModel.from_xml_string(xml)
    body = m.body("object")
    assert body.mass[0] == pytest.approx(0.062)
    assert np.allclose(body.ipos, [0.001, 0.005, 0.0])
    assert np.allclose(body.inertia, [3.1e-5] * 3)
    geoms = [m.geom(i) for i in range(m.ngeom) if m.geom(i).name.startswith("outline")]
    assert len(geoms) == len(pieces) > 1
    kinds = sorted(int(g.type[0]) for g in geoms)
    box, mesh = int(mujoco.mjtGeom.mjGEOM_BOX), int(mujoco.mjtGeom.mjGEOM_MESH)
    expected = sorted(box if outline.rectangle(p) else mesh for p in pieces)
    assert kinds == expected and mesh in kinds
    # Each mesh is its piece's prism, ±HALF_THICKNESS about the plane
    # (MuJoCo keeps a mesh in its own principal frame: back to the body's).
    for g, piece in zip(geoms, pieces):
        if int(g.type[0]) != mesh:
            continue
        start, count = m.mesh_vertadr[g.dataid[0]], m.mesh_vertnum[g.dataid[0]]
        body_v = []
        for v in m.mesh_vert[start : start + count]:
            out = np.zeros(3)
            mujoco.mju_rotVecQuat(out, v.astype(float), g.quat)
            body_v.append(out + g.pos)
        want = np.array([(x, z, s * scene.HALF_THICKNESS) for x, z in piece for s in (-1, 1)])
        gap = np.linalg.norm(np.array(body_v)[:, None, :] - want[None, :, :], axis=2)
        # Every vertex of the mesh is one of the prism's and back (float32).
        assert len(body_v) == len(want)
        assert gap.min(axis=0).max() < 1e-7 and gap.min(axis=1).max() < 1e-7
    with pytest.raises(ValueError, match="^scenario_file: object.polygon: edges 0 and 2 cross"):
        scene.mjcf([(0, 0), (0.01, 0.01), (0.01, 0), (0, 0.01)], (0, 0), 0.1, 1e-5, (0, -9.81), 0.5, 0.001, [], scene.Settings())


@lru_cache(maxsize=None)
def planned(stem: str) -> str:
    """`mcone plan`'s seed-0 plan of `tests/data/STEM.toml` (60 s clock, so
    a loaded machine cannot cut the search short), as JSON text."""
    return json.dumps(mcone_json("plan", DATA / f"{stem}.toml", "--budget-ms", "60000"))


@pytest.mark.parametrize("stem", ["t-shape-chamfered", "prism-chamfered"])
def test_a_chamfered_part_is_planned_and_replays_within_tolerance(stem, tmp_path):
    doc = json.loads(planned(stem))
    assert doc["found"], f"{stem}: no plan at seed 0"
    # Through the file, as `python -m motioncone.mujoco PLAN.json` reads it.
    path = tmp_path / "plan.json"
    path.write_text(planned(stem))
    r = mj.replay(path)
    assert r.within_tolerance, (r.final, r.goal, r.tolerance)
    assert r.grasp_kept
    assert [s.pusher for s in r.slip] == [p["pusher"] for p in doc["pushes"]]
    assert all(s.slip_mm < 0.25 and s.separation_mm < 0.25 for s in r.slip), r.slip
    h = r.history
    err = np.abs(h["simulated"] - h["planned"])
    assert err[:, :2].max() < 1.0 and err[:, 2].max() < 2.0, err.max(axis=0)

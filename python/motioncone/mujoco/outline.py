"""An object's outline as convex pieces, the shapes MuJoCo collides: the
scene (``scene.py``) gives the object one geom per piece, all on one body
whose mass, COM and inertia are the scenario's (the pieces carry none).

MuJoCo's collision shapes are convex (a mesh geom is its convex hull), so a
non-convex outline must be cut. :func:`convex_pieces` keeps the cuts that
have always served: a convex outline is one piece, an axis-aligned
rectilinear one (T, U, Z) the rectangles of :func:`rectilinear_boxes`; any
other simple outline (a chamfer, a slanted face) is ear-clipped into
triangles and the triangles merged across every diagonal whose removal
leaves a convex piece (Hertel and Mehlhorn, 1983: at most four times the
fewest convex pieces). Written here rather than taken from a package: it is
a few hundred lines, the outlines of a scene have tens of vertices, and
the ``[mujoco]`` extra then needs nothing but MuJoCo (shapely's
constrained triangulation would bring GEOS for this one call, and
``mapbox_earcut`` gives only the triangles, not the merge).

The input is what the core has already checked at load (DESIGN §5.1:
counter-clockwise, no self-intersection, collinear runs allowed); the
functions here still accept either orientation, drop collinear and repeated
vertices, and refuse a self-intersecting outline, so that they are safe on
their own.
"""

from __future__ import annotations

import math
from typing import Dict, List, Optional, Sequence, Tuple

Point = Tuple[float, float]
#: An axis-aligned rectangle ``(x0, x1, z0, z1)``.
Rect = Tuple[float, float, float, float]

#: Relative tolerance (of the outline's bounding-box diagonal) below which a
#: vertex counts as on the line of its neighbours, or two as the same point.
#: A nanometre on a 1 m part: nothing a contact could feel, and far above
#: rounding noise.
REL_TOL = 1e-9


def _cross(o: Point, a: Point, b: Point) -> float:
    """``(a − o) × (b − o)``: positive when ``o → a → b`` turns left."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def signed_area(poly: Sequence[Point]) -> float:
    """Shoelace area: positive for a counter-clockwise outline."""
    n = len(poly)
    return 0.5 * sum(
        poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n)
    )


def tolerance(poly: Sequence[Point]) -> float:
    """The distance below which two points of ``poly`` count as one (see
    :data:`REL_TOL`)."""
    xs = [p[0] for p in poly]
    zs = [p[1] for p in poly]
    return REL_TOL * math.hypot(max(xs) - min(xs), max(zs) - min(zs))


def _off_line(a: Point, b: Point, c: Point) -> float:
    """Distance of ``b`` from the line through ``a`` and ``c``."""
    length = math.hypot(c[0] - a[0], c[1] - a[1])
    if length == 0.0:
        return math.hypot(b[0] - a[0], b[1] - a[1])
    return abs(_cross(a, b, c)) / length


def _between(a: Point, b: Point, c: Point) -> bool:
    """``b`` lies between ``a`` and ``c`` along their line (not a fold-back)."""
    return (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) >= 0.0


def _segments_meet(p: Point, q: Point, r: Point, s: Point, tol: float) -> bool:
    """Segments ``pq`` and ``rs`` cross or touch (within ``tol``)."""
    if (
        max(p[0], q[0]) + tol < min(r[0], s[0])
        or max(r[0], s[0]) + tol < min(p[0], q[0])
        or max(p[1], q[1]) + tol < min(r[1], s[1])
        or max(r[1], s[1]) + tol < min(p[1], q[1])
    ):
        return False

    def side(o: Point, a: Point, b: Point) -> int:
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        c = _cross(a, b, o) / length if length else 0.0
        return 0 if abs(c) <= tol else (1 if c > 0 else -1)

    d1, d2 = side(r, p, q), side(s, p, q)
    d3, d4 = side(p, r, s), side(q, r, s)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True

    def on(o: Point, a: Point, b: Point) -> bool:
        return (
            min(a[0], b[0]) - tol <= o[0] <= max(a[0], b[0]) + tol
            and min(a[1], b[1]) - tol <= o[1] <= max(a[1], b[1]) + tol
        )

    return (
        (d1 == 0 and on(r, p, q))
        or (d2 == 0 and on(s, p, q))
        or (d3 == 0 and on(p, r, s))
        or (d4 == 0 and on(q, r, s))
    )


def first_self_intersection(poly: Sequence[Point]) -> Optional[Tuple[int, int]]:
    """The first pair of edges ``(i, j)`` (edge ``i`` from vertex ``i`` to
    ``i + 1``) that cross or touch other than at a shared vertex, or None.
    A sweep over the edges sorted by their lowest ``x``: an edge is tested
    only against those whose ``x`` span overlaps it, so a part's outline
    costs far less than all pairs."""
    n = len(poly)
    tol = tolerance(poly)
    edges = sorted(
        range(n), key=lambda i: min(poly[i][0], poly[(i + 1) % n][0])
    )
    for a, i in enumerate(edges):
        p, q = poly[i], poly[(i + 1) % n]
        right = max(p[0], q[0]) + tol
        for b in range(a + 1, n):
            j = edges[b]
            r, s = poly[j], poly[(j + 1) % n]
            if min(r[0], s[0]) > right:
                break
            lo, hi = min(i, j), max(i, j)
            if hi - lo == 1 or (lo == 0 and hi == n - 1):
                # Neighbours share a vertex; they meet elsewhere only when
                # one folds back along the other.
                shared = poly[hi] if hi - lo == 1 else poly[0]
                p_far = poly[lo] if hi - lo == 1 else poly[n - 1]
                s_far = poly[(hi + 1) % n] if hi - lo == 1 else poly[1]
                if _off_line(p_far, shared, s_far) <= tol and not _between(p_far, shared, s_far):
                    return (lo, hi)
                continue
            if _segments_meet(p, q, r, s, tol):
                return (lo, hi)
    return None


def simple_outline(poly: Sequence[Point], name: str = "object.polygon") -> List[Point]:
    """``poly`` counter-clockwise, without repeated vertices or vertices on
    the line between their neighbours. ``ValueError`` (naming ``name``) for
    fewer than three corners, a non-finite coordinate, no area or a
    self-intersection."""
    pts = [(float(x), float(z)) for x, z in poly]
    if len(pts) < 3:
        raise ValueError(f"{name}: {len(pts)} vertices; an outline needs at least 3")
    if not all(math.isfinite(c) for p in pts for c in p):
        raise ValueError(f"{name}: a vertex is not a finite number")
    tol = tolerance(pts)
    if tol == 0.0:
        raise ValueError(f"{name}: every vertex is the same point")
    # Self-intersections are looked for before any vertex is dropped, so a
    # fold-back (which looks collinear) is refused, not merged away.
    ring = [p for i, p in enumerate(pts) if math.dist(p, pts[i - 1]) > tol]
    far = max(ring, key=lambda p: math.dist(p, ring[0]))
    if all(_off_line(ring[0], p, far) <= tol for p in ring):
        raise ValueError(f"{name}: the outline has no area (its vertices are on one line)")
    if len(ring) >= 3:
        hit = first_self_intersection(ring)
        if hit is not None:
            raise ValueError(
                f"{name}: edges {hit[0]} and {hit[1]} cross or touch; "
                "the MuJoCo scene needs a simple outline"
            )
    # Drop straight vertices, a pass at a time (dropping one can leave its
    # predecessor straight between its new neighbours) until none is left.
    while len(ring) >= 3:
        kept: List[Point] = []
        for i, b in enumerate(ring):
            a = kept[-1] if kept else ring[i - 1]
            if _off_line(a, b, ring[(i + 1) % len(ring)]) > tol:
                kept.append(b)
        if len(kept) == len(ring):
            break
        ring = kept
    if len(ring) < 3 or abs(signed_area(ring)) <= tol * tol:
        raise ValueError(f"{name}: the outline has no area")
    if signed_area(ring) < 0:
        ring.reverse()
    return ring


def is_convex(poly: Sequence[Point], tol: float = 0.0) -> bool:
    """True when no turn of the counter-clockwise ``poly`` is a right one by
    more than ``tol`` (a distance off the line of the neighbours)."""
    n = len(poly)
    for i in range(n):
        a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
        if _cross(a, b, c) < 0 and _off_line(a, b, c) > tol:
            return False
    return True


def is_rectilinear(poly: Sequence[Point]) -> bool:
    """True when every edge is horizontal or vertical."""
    n = len(poly)
    return all(
        poly[i][0] == poly[(i + 1) % n][0] or poly[i][1] == poly[(i + 1) % n][1]
        for i in range(n)
    )


def rectilinear_boxes(poly: Sequence[Point]) -> List[Rect]:
    """An axis-aligned rectilinear polygon as rectangles ``(x0, x1, z0, z1)``
    covering it without overlap: cut into vertical strips at every vertex
    ``x``, each strip into the ``z`` intervals inside the outline (between
    the horizontal edges that span it, paired in order), and strips whose
    intervals are alike merged."""
    xs = sorted({p[0] for p in poly})
    n = len(poly)
    edges = [(poly[i], poly[(i + 1) % n]) for i in range(n)]
    strips: List[Tuple[float, float, tuple]] = []
    for x0, x1 in zip(xs, xs[1:]):
        mid = 0.5 * (x0 + x1)
        zs = sorted(
            a[1]
            for a, b in edges
            if a[1] == b[1] and min(a[0], b[0]) < mid < max(a[0], b[0])
        )
        intervals = tuple(zip(zs[0::2], zs[1::2]))
        if strips and strips[-1][2] == intervals and strips[-1][1] == x0:
            strips[-1] = (strips[-1][0], x1, intervals)
        else:
            strips.append((x0, x1, intervals))
    return [(x0, x1, z0, z1) for x0, x1, iv in strips for z0, z1 in iv]


def ear_triangles(poly: Sequence[Point], name: str = "object.polygon") -> List[Tuple[int, int, int]]:
    """Triangles (counter-clockwise vertex indices) covering the simple,
    counter-clockwise ``poly`` without overlap, by ear clipping: a convex
    vertex whose triangle with its neighbours holds no other remaining
    vertex (on its boundary included) is cut off, until three are left.
    Only a reflex (or straight) vertex can lie in an ear, so only those
    are tested; cutting an ear never makes a neighbour reflex. A vertex
    left on the line of its neighbours by earlier cuts is dropped without a
    triangle (it would have none of area). The ring is a linked list, so a
    cut costs the reflex vertices only: O(n·r)."""
    n = len(poly)
    tol = tolerance(poly)
    prev = [(k - 1) % n for k in range(n)]
    nxt = [(k + 1) % n for k in range(n)]

    def reflex(k: int) -> bool:
        return _cross(poly[prev[k]], poly[k], poly[nxt[k]]) <= 0

    reflexes = {k for k in range(n) if reflex(k)}
    tris: List[Tuple[int, int, int]] = []

    def is_ear(ia: int, ib: int, ic: int) -> bool:
        a, b, c = poly[ia], poly[ib], poly[ic]
        lo_x, hi_x = min(a[0], b[0], c[0]), max(a[0], b[0], c[0])
        lo_z, hi_z = min(a[1], b[1], c[1]), max(a[1], b[1], c[1])
        for k in reflexes:
            p = poly[k]
            if k in (ia, ib, ic) or not (lo_x <= p[0] <= hi_x and lo_z <= p[1] <= hi_z):
                continue
            # On the boundary counts: a vertex on the cut would touch it.
            if _cross(a, b, p) >= 0 and _cross(b, c, p) >= 0 and _cross(c, a, p) >= 0:
                return False
        return True

    def unlink(k: int) -> int:
        a, c = prev[k], nxt[k]
        nxt[a], prev[c] = c, a
        reflexes.discard(k)
        for v in (a, c):
            if reflex(v):
                reflexes.add(v)
            else:
                reflexes.discard(v)
        return a

    remaining, k, stalled = n, 0, 0
    while remaining > 3:
        ia, ic = prev[k], nxt[k]
        a, b, c = poly[ia], poly[k], poly[ic]
        if _off_line(a, b, c) <= tol:
            if _between(a, b, c):
                k, remaining, stalled = unlink(k), remaining - 1, 0
                continue
        elif _cross(a, b, c) > 0 and is_ear(ia, k, ic):
            tris.append((ia, k, ic))
            k, remaining, stalled = unlink(k), remaining - 1, 0
            continue
        k = nxt[k]
        stalled += 1
        if stalled > remaining:
            # Only a ring that is not simple has no ear (two-ears theorem).
            raise ValueError(f"{name}: no ear to clip; the outline is not simple")
    ia, ic = prev[k], nxt[k]
    if _off_line(poly[ia], poly[k], poly[ic]) > tol:
        tris.append((ia, k, ic))
    return tris


def hertel_mehlhorn(poly: Sequence[Point], tris: Sequence[Tuple[int, int, int]]) -> List[List[int]]:
    """Convex pieces (counter-clockwise vertex indices) from a triangulation
    of ``poly``: two pieces sharing a diagonal are merged whenever their
    union is convex, until no diagonal can go."""
    tol = tolerance(poly)
    pieces: Dict[int, List[int]] = {p: list(t) for p, t in enumerate(tris)}
    # Directed edge -> the piece it bounds (counter-clockwise).
    owner: Dict[Tuple[int, int], int] = {}
    for p, t in pieces.items():
        for k in range(len(t)):
            owner[(t[k], t[(k + 1) % len(t)])] = p
    merged = True
    while merged:
        merged = False
        for (u, v), pa in list(owner.items()):
            pb = owner.get((v, u))
            if owner.get((u, v)) != pa or pb is None or pb == pa:
                continue
            a, b = pieces[pa], pieces[pb]
            # a = [v, …, u] and b = [u, …, v]; their union runs v … u … (v).
            ka, kb = a.index(v), b.index(u)
            a_rot, b_rot = a[ka:] + a[:ka], b[kb:] + b[:kb]
            if a_rot[-1] != u or b_rot[-1] != v:
                continue
            union = a_rot + b_rot[1:-1]
            if not is_convex([poly[k] for k in union], tol):
                continue
            for k in range(len(b)):
                owner.pop((b[k], b[(k + 1) % len(b)]), None)
            owner.pop((u, v), None)
            del pieces[pb]
            pieces[pa] = union
            for k in range(len(union)):
                owner[(union[k], union[(k + 1) % len(union)])] = pa
            merged = True
    return list(pieces.values())


def convex_pieces(poly: Sequence[Point], name: str = "object.polygon") -> List[List[Point]]:
    """Convex, counter-clockwise pieces that cover the simple outline
    ``poly`` (either orientation) without overlap: the outline itself when
    convex, the rectangles of :func:`rectilinear_boxes` when every edge is
    axis-aligned, else ear-clipped triangles merged by
    :func:`hertel_mehlhorn`. ``ValueError`` naming ``name`` for an outline
    that is not simple."""
    ring = simple_outline(poly, name)
    if is_convex(ring, tolerance(ring)):
        return [ring]
    if is_rectilinear(ring):
        return [
            [(x0, z0), (x1, z0), (x1, z1), (x0, z1)] for x0, x1, z0, z1 in rectilinear_boxes(ring)
        ]
    tol = tolerance(ring)
    pieces = []
    for piece in hertel_mehlhorn(ring, ear_triangles(ring, name)):
        # A corner of a neighbour can sit straight on a piece's side; without
        # it a rectangle is four corners again, and so a box.
        pts = [ring[k] for k in piece]
        pieces.append(
            [b for j, b in enumerate(pts) if _off_line(pts[j - 1], b, pts[(j + 1) % len(pts)]) > tol]
        )
    return pieces


def rectangle(piece: Sequence[Point]) -> Optional[Tuple[Point, Point, float]]:
    """A piece that is a rectangle as ``(centre, half sizes, angle)``, the
    angle (rad) of its first edge from the ``x`` axis; None otherwise. A
    rectangle becomes a box geom, whose contact MuJoCo computes exactly."""
    tol = tolerance(piece)
    if len(piece) != 4:
        return None
    for k in range(4):
        a, b, c = piece[k - 1], piece[k], piece[(k + 1) % 4]
        ux, uz = a[0] - b[0], a[1] - b[1]
        vx, vz = c[0] - b[0], c[1] - b[1]
        # |u·v| / |v| is how far a's foot on bc's line is from b.
        if abs(ux * vx + uz * vz) > tol * math.hypot(vx, vz):
            return None
    # Start at the side nearest the x axis, so an axis-aligned piece is a
    # box of no rotation.
    k = min(
        range(4),
        key=lambda j: abs(math.atan2(piece[(j + 1) % 4][1] - piece[j][1], piece[(j + 1) % 4][0] - piece[j][0])),
    )
    (ax, az), (bx, bz), (cx, cz) = piece[k], piece[(k + 1) % 4], piece[(k + 2) % 4]
    centre = ((ax + cx) / 2, (az + cz) / 2)
    half = (math.hypot(bx - ax, bz - az) / 2, math.hypot(cx - bx, cz - bz) / 2)
    return centre, half, math.atan2(bz - az, bx - ax)

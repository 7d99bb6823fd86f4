"""The MuJoCo scene of a plan: the object, the gripper's two fingers and the
pushers as MJCF, built from the scenario a plan records (DESIGN §5, §6.6).

Frames. MuJoCo's world ``x`` is the grasp plane's ``x``, its ``y`` the
plane's ``z`` (up in the initial grasp, DESIGN §2) and its ``z`` the
fingers' squeeze direction, so a rotation about ``+z`` is the plane's
counter-clockwise θ. The object's body frame is its outline's frame.

What stands for what:

- the **object** moves only in the grasp plane (slide ``x``, slide ``y``,
  hinge ``z``) with the file's mass, the core's COM and ``m L²`` about it
  (``L`` the core's radius of gyration); its outline
  is a union of boxes (an axis-aligned rectilinear outline cut into
  rectangles, a convex one as a single prism) that only the pushers touch,
  and the fingers press on one face box over its bounding box (whether the
  patch is still on the outline is the core's test, asked during a replay);
- the **gripper** is a body on three planar joints driven kinematically
  (its pose and velocity are set, and its inertia is large enough that no
  contact force moves it within a step); each **finger** is a sphere on a
  slide joint along the squeeze axis pressed by a constant force equal to
  the grip, touching the object at one point, the patch centre: ``condim 4``
  with an elliptic cone and friction ``(μ, μ, c·r·μ)``, the last the
  torsional coefficient in metres, so one finger resists a twist about its
  centre up to ``c·r·μ·N`` as the limit surface says (DESIGN §3.1);
- a **line pusher** is two point contacts at its ends (small spheres, the
  object's friction coefficient with it), a point pusher one; each pusher is
  a mocap body, parked out of reach until its push starts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Sequence, Tuple

Point = Tuple[float, float]

#: Half the object's thickness along the squeeze axis (m). The scenario does
#: not give one and nothing in the planar model depends on it.
HALF_THICKNESS = 0.010
#: Finger sphere radius (m); only the contact point's position matters.
FINGER_RADIUS = 0.008
#: Radius of a pusher's contact spheres (m).
PUSHER_RADIUS = 0.002
#: Where an idle pusher waits (m along the squeeze axis, far from anything).
PARKED_Z = 1.0


@dataclass
class Settings:
    """Solver and contact settings of the simulation (none of them is the model's)."""

    #: Time step (s).
    dt: float = 1e-4
    #: Ratio of frictional to normal constraint impedance: high, so friction
    #: that should hold does not creep.
    impratio: float = 1e5
    #: Pusher contacts: stiff (time constant s, damping ratio) and hard.
    pusher_solref: Tuple[float, float] = (0.0005, 1.0)
    pusher_solimp: Tuple[float, float, float] = (0.9, 0.95, 0.001)
    #: Finger contacts: a slightly softer normal, so a sliding finger keeps
    #: its contact.
    finger_solref: Tuple[float, float] = (0.002, 1.0)
    finger_solimp: Tuple[float, float, float] = (0.95, 0.99, 0.001)


def rectilinear_boxes(poly: Sequence[Point]) -> List[Tuple[float, float, float, float]]:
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


def is_rectilinear(poly: Sequence[Point]) -> bool:
    """True when every edge is horizontal or vertical."""
    n = len(poly)
    return all(
        poly[i][0] == poly[(i + 1) % n][0] or poly[i][1] == poly[(i + 1) % n][1]
        for i in range(n)
    )


def is_convex(poly: Sequence[Point]) -> bool:
    """True when every turn of the (counter-clockwise) outline is a left one."""
    n = len(poly)
    for i in range(n):
        (ax, az), (bx, bz), (cx, cz) = poly[i], poly[(i + 1) % n], poly[(i + 2) % n]
        if (bx - ax) * (cz - bz) - (bz - az) * (cx - bx) < 0:
            return False
    return True


def _v(*xs: float) -> str:
    return " ".join(f"{x:.9g}" for x in xs)


@dataclass
class PusherSpec:
    """One pusher as the scene needs it: contact points on the object (m,
    object coordinates), the normal into the object, its friction."""

    name: str
    points: List[Point]
    normal: Point
    friction: float


def mjcf(
    polygon_m: Sequence[Point],
    com_m: Point,
    mass_kg: float,
    inertia: float,
    gravity: Point,
    finger_friction: float,
    torsion_m: float,
    pushers: Sequence[PusherSpec],
    settings: Settings,
) -> str:
    """The scene as MJCF text (SI units). ``inertia`` is the object's moment
    of inertia about its COM (kg·m²), ``gravity`` the in-plane acceleration
    (m/s², world axes = object axes at the start)."""
    if is_rectilinear(polygon_m):
        parts = [
            f'<geom name="outline{i}" type="box" pos="{_v((x0 + x1) / 2, (z0 + z1) / 2, 0)}" '
            f'size="{_v((x1 - x0) / 2, (z1 - z0) / 2, HALF_THICKNESS)}" class="outline"/>'
            for i, (x0, x1, z0, z1) in enumerate(rectilinear_boxes(polygon_m))
        ]
        assets = ""
    elif is_convex(polygon_m):
        verts = [(x, z, s * HALF_THICKNESS) for x, z in polygon_m for s in (-1, 1)]
        assets = f'<mesh name="outline" vertex="{_v(*[c for v in verts for c in v])}"/>'
        parts = ['<geom name="outline0" type="mesh" mesh="outline" class="outline"/>']
    else:
        raise ValueError(
            "scenario_file: object.polygon: the MuJoCo scene takes a convex outline "
            "or an axis-aligned rectilinear one (a union of rectangles); this one is neither"
        )
    xs = [p[0] for p in polygon_m]
    zs = [p[1] for p in polygon_m]
    pad = 0.02
    face = (
        f'<geom name="face" type="box" pos="{_v((min(xs) + max(xs)) / 2, (min(zs) + max(zs)) / 2, 0)}" '
        f'size="{_v((max(xs) - min(xs)) / 2 + pad, (max(zs) - min(zs)) / 2 + pad, HALF_THICKNESS)}" '
        f'class="face"/>'
    )
    finger_z = HALF_THICKNESS + FINGER_RADIUS
    pusher_bodies = []
    pairs = []
    n_outline = len(parts)
    for k, p in enumerate(pushers):
        geoms = []
        for j, (px, pz) in enumerate(p.points):
            # Outside the object, touching its face at the contact point.
            cx = px - PUSHER_RADIUS * p.normal[0]
            cz = pz - PUSHER_RADIUS * p.normal[1]
            geoms.append(
                f'<geom name="pusher{k}_{j}" type="sphere" size="{PUSHER_RADIUS}" '
                f'pos="{_v(cx, cz, 0)}" class="pusher"/>'
            )
            for i in range(n_outline):
                pairs.append(
                    f'<pair geom1="pusher{k}_{j}" geom2="outline{i}" condim="3" '
                    f'friction="{_v(p.friction, p.friction, 0, 0, 0)}" '
                    f'solref="{_v(*settings.pusher_solref)}" solimp="{_v(*settings.pusher_solimp)}"/>'
                )
        pusher_bodies.append(
            f'<body name="pusher{k}" mocap="true" pos="0 0 {PARKED_Z}">{"".join(geoms)}</body>'
        )
    for side in ("pos", "neg"):
        pairs.append(
            f'<pair geom1="finger_{side}" geom2="face" condim="4" '
            f'friction="{_v(finger_friction, finger_friction, torsion_m, 0, 0)}" '
            f'solref="{_v(*settings.finger_solref)}" solimp="{_v(*settings.finger_solimp)}"/>'
        )
    return f"""<mujoco model="motioncone replay">
  <compiler angle="radian"/>
  <option timestep="{settings.dt}" gravity="{_v(gravity[0], gravity[1], 0)}"
          cone="elliptic" impratio="{settings.impratio}" solver="Newton"
          iterations="100" tolerance="1e-12" integrator="implicitfast"/>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="outline"><geom rgba="0.8 0.6 0.3 1"/></default>
    <default class="face"><geom rgba="0.8 0.6 0.3 0.2" group="3"/></default>
    <default class="pusher"><geom rgba="0.3 0.3 0.3 1"/></default>
  </default>
  <asset>{assets}</asset>
  <worldbody>
    <body name="object">
      <joint name="obj_x" type="slide" axis="1 0 0"/>
      <joint name="obj_z" type="slide" axis="0 1 0"/>
      <joint name="obj_th" type="hinge" axis="0 0 1"/>
      <inertial pos="{_v(com_m[0], com_m[1], 0)}" mass="{mass_kg}"
                diaginertia="{_v(inertia, inertia, inertia)}"/>
      {"".join(parts)}
      {face}
    </body>
    <body name="gripper">
      <joint name="grip_x" type="slide" axis="1 0 0" armature="1e6"/>
      <joint name="grip_z" type="slide" axis="0 1 0" armature="1e6"/>
      <joint name="grip_th" type="hinge" axis="0 0 1" armature="1e4"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="finger_pos" pos="0 0 {finger_z}">
        <joint name="finger_pos" type="slide" axis="0 0 1" damping="20"/>
        <geom name="finger_pos" type="sphere" size="{FINGER_RADIUS}" mass="0.02" rgba="0.2 0.4 0.8 0.6"/>
      </body>
      <body name="finger_neg" pos="0 0 {-finger_z}">
        <joint name="finger_neg" type="slide" axis="0 0 1" damping="20"/>
        <geom name="finger_neg" type="sphere" size="{FINGER_RADIUS}" mass="0.02" rgba="0.2 0.4 0.8 0.6"/>
      </body>
    </body>
    {"".join(pusher_bodies)}
  </worldbody>
  <contact>
    {"".join(pairs)}
  </contact>
</mujoco>
"""

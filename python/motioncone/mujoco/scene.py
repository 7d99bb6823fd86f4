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
  is a union of convex prisms of the same body (``outline.py``: a convex
  outline one prism, an axis-aligned rectilinear one cut into rectangles,
  any other simple outline ear-clipped and merged into convex pieces; boxes
  where a piece is a rectangle, convex meshes elsewhere) that only the
  pushers touch, and the fingers press on one face box over its bounding
  box (whether the patch is still on the outline is the core's test, asked
  during a replay);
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

from dataclasses import dataclass
from typing import List, Sequence, Tuple

from . import outline as _outline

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


def _v(*xs: float) -> str:
    return " ".join(f"{x:.9g}" for x in xs)


def outline_geoms(polygon_m: Sequence[Point]) -> Tuple[List[str], str]:
    """The object's outline as MJCF: its geoms (``outline0`` …, one per
    convex piece of :func:`outline.convex_pieces`, each extruded to
    ``±HALF_THICKNESS``) and the mesh assets they use. A rectangular piece
    is a box, whose contacts MuJoCo computes in closed form; any other
    piece a convex mesh (its prism's twelve or so vertices, of which MuJoCo
    takes the hull). The geoms carry no mass: the object body's inertial is
    the scenario's."""
    geoms: List[str] = []
    meshes: List[str] = []
    for i, piece in enumerate(_outline.convex_pieces(polygon_m, "scenario_file: object.polygon")):
        rect = _outline.rectangle(piece)
        if rect is not None:
            (cx, cz), (hx, hz), angle = rect
            geoms.append(
                f'<geom name="outline{i}" type="box" pos="{_v(cx, cz, 0)}" '
                f'axisangle="0 0 1 {angle:.12g}" size="{_v(hx, hz, HALF_THICKNESS)}" class="outline"/>'
            )
        else:
            verts = [c for x, z in piece for s in (-1, 1) for c in (x, z, s * HALF_THICKNESS)]
            meshes.append(f'<mesh name="outline{i}" vertex="{_v(*verts)}"/>')
            geoms.append(f'<geom name="outline{i}" type="mesh" mesh="outline{i}" class="outline"/>')
    return geoms, "".join(meshes)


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
    parts, assets = outline_geoms(polygon_m)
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

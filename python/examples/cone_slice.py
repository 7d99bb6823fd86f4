"""The ω = 0 slice of every pusher's exact motion cone, and the verdicts of
the exact stick test (DESIGN §3.4) for a grid of twists, drawn with
matplotlib and saved to a PNG. matplotlib is not a dependency of the
package: install it beside the wheel (`pip install matplotlib`).

    python python/examples/cone_slice.py [OUT.png] [--scenario FILE] [--grip N]

The slice is the set of pure slides (ω = 0, in mm/s along the object's x and
z axes, relative to the fingers) that a pusher can cause without slipping.
Only a twist's direction matters, so each slice is a wedge (or a union of
wedges) from the origin. `Cone.cut` gives its boundary as closed polylines,
each vertex on it to 0.01° of direction (DESIGN §3.9), the curves the
viewer's slice and `mcone plot cone` draw; the dark outlines are where the
paper's polyhedral cone crosses the same plane. Each pusher has the colour
it has in the viewer (`motioncone.pusher_color`).
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import PathPatch  # noqa: E402
from matplotlib.path import Path  # noqa: E402
import numpy as np  # noqa: E402

import motioncone  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def compound(loops):
    """One matplotlib path of closed loops: outer boundaries counter-clockwise,
    holes clockwise (as `Cone.cut` gives them), so the default nonzero fill
    leaves the holes empty."""
    verts, codes = [], []
    for loop in loops:
        verts.extend(loop.tolist() + [loop[0].tolist()])
        codes.extend([Path.MOVETO] + [Path.LINETO] * (len(loop) - 1) + [Path.CLOSEPOLY])
    return Path(verts, codes)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", default="cone_slice.png", help="PNG to write")
    ap.add_argument(
        "--scenario",
        default=str(ROOT / "assets" / "scenarios" / "rect-validation.toml"),
        help="scenario file (TOML, DESIGN §5)",
    )
    ap.add_argument("--grip", type=float, default=None, help="grip per finger, N")
    a = ap.parse_args()

    sc = motioncone.Scenario.load(a.scenario)
    grip = sc.grip if a.grip is None else a.grip
    speed = 10.0  # mm/s: the half-width of the probe grid
    reach = 2.0 * speed  # the wedges run past the plot's edges

    # The grid of probe twists.
    g = np.linspace(-speed, speed, 17)
    vx, vz = np.meshgrid(g, g)
    grid = np.column_stack([vx.ravel(), vz.ravel(), np.zeros(vx.size)])
    grid = grid[np.hypot(grid[:, 0], grid[:, 1]) > 1e-9]

    fig, ax = plt.subplots(figsize=(7.5, 7.0), dpi=120)
    stuck_by = np.full(len(grid), -1)
    for i, name in enumerate(sc.pushers):
        colour = motioncone.pusher_color(name)
        cone = sc.cone(name, grip=grip)
        exact = cone.cut(omega=0.0, radius=reach)
        if exact:
            ax.add_patch(PathPatch(compound(exact), facecolor=colour, alpha=0.3, lw=0,
                                   label=f"{name}: exact cone (sticks)"))
        dark = tuple(0.5 * c for c in colour)
        for loop in cone.cut(omega=0.0, radius=reach, kind="polyhedral"):
            ax.plot(*np.vstack([loop, loop[:1]]).T, color=dark, lw=1.2)
        hits = cone.sticks(grid)
        stuck_by[hits & (stuck_by == -1)] = i
        stuck_by[hits & (stuck_by >= 0) & (stuck_by != i)] = len(sc.pushers)
        ax.scatter(grid[stuck_by == i, 0], grid[stuck_by == i, 1], s=22, color=colour,
                   edgecolor="black", linewidth=0.4, zorder=3, label=f"probe sticks on {name}")
    several = stuck_by == len(sc.pushers)
    if several.any():
        ax.scatter(grid[several, 0], grid[several, 1], s=26, marker="D", color="gold",
                   edgecolor="black", zorder=3, label="probe sticks on several")
    none = stuck_by == -1
    ax.scatter(grid[none, 0], grid[none, 1], s=14, marker="x", color="0.55", zorder=2,
               label="probe slips on every pusher")
    ax.plot([], [], color="0.3", lw=1.2, label="polyhedral cone (paper), dark outline")

    ax.set_aspect("equal")
    lim = 1.08 * speed
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.axhline(0, color="0.8", lw=0.6, zorder=0)
    ax.axvline(0, color="0.8", lw=0.6, zorder=0)
    ax.set_xlabel("$v_x$ [mm/s]  (object's slide along x, relative to the fingers)")
    ax.set_ylabel("$v_z$ [mm/s]")
    ax.set_title(
        f"{sc.object}: motion cones at ω = 0 deg/s\n"
        "pose X {:g} mm, Z {:g} mm, θ {:g}°; ".format(*sc.start)
        + f"grip {grip:g} N per finger "
        f"(holds above {sc.min_grip():.2f} N)",
        fontsize=10,
    )
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(a.out, bbox_inches="tight")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()

"""The ω = 0 slice of every pusher's exact motion cone, and the verdicts of
the exact stick test (DESIGN §3.4) for a grid of twists, drawn with
matplotlib and saved to a PNG. matplotlib is not a dependency of the
package: install it beside the wheel (`pip install matplotlib`).

    python python/examples/cone_slice.py [OUT.png] [--scenario FILE] [--grip N]

The slice is the set of pure slides (ω = 0, in mm/s along the object's x and
z axes, relative to the fingers) that a pusher can cause without slipping.
Only a twist's direction matters, so each slice is a wedge (or a union of
wedges) from the origin, found by testing 3600 directions. The dashed lines
are where the paper's polyhedral cone crosses the same plane.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import motioncone  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
# No purple: in every motioncone picture purple means a push with more than
# one outcome (the viewer's "ambiguous" layer), never a pusher.
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:olive", "tab:brown"]


def runs(mask: np.ndarray):
    """(start, end) index pairs of the runs of True in a cyclic mask."""
    n = len(mask)
    if mask.all():
        yield 0, n
        return
    shift = int(np.argmin(mask))  # start the scan on a False
    rolled = np.roll(mask, -shift)
    edges = np.flatnonzero(np.diff(np.r_[0, rolled.astype(int), 0]))
    for a, b in zip(edges[::2], edges[1::2]):
        yield a + shift, b + shift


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

    # 3600 directions of pure slides, and the grid of probe twists.
    phi = np.linspace(0.0, 2 * np.pi, 3600, endpoint=False)
    ring = np.column_stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)]) * speed
    g = np.linspace(-speed, speed, 17)
    vx, vz = np.meshgrid(g, g)
    grid = np.column_stack([vx.ravel(), vz.ravel(), np.zeros(vx.size)])
    grid = grid[np.hypot(grid[:, 0], grid[:, 1]) > 1e-9]

    fig, ax = plt.subplots(figsize=(7.5, 7.0), dpi=120)
    stuck_by = np.full(len(grid), -1)
    for i, name in enumerate(sc.pushers):
        colour = COLOURS[i % len(COLOURS)]
        cone = sc.cone(name, grip=grip)
        exact = cone.sticks(ring)
        first = True
        for s, e in runs(exact):
            idx = np.arange(s, e) % len(phi)
            ang = phi[idx]
            xs = np.r_[0.0, reach * np.cos(ang), 0.0]
            zs = np.r_[0.0, reach * np.sin(ang), 0.0]
            ax.fill(xs, zs, color=colour, alpha=0.22, lw=0,
                    label=f"{name}: exact cone (sticks)" if first else None)
            first = False
        poly = cone.contains(ring)
        for s, e in runs(poly):
            for k in (s % len(phi), (e - 1) % len(phi)):
                ax.plot([0, 2 * ring[k, 0]], [0, 2 * ring[k, 1]], "--", color=colour, lw=1.2)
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
    ax.plot([], [], "--", color="0.3", lw=1.2, label="polyhedral cone (paper) edges")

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

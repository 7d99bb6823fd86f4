"""How the grip decides which pushes stick: sweep the grip force on the
T-shape and plot, for each pusher, the share of pushes that stick, nominally
and robustly (for every friction, grip and mass in a ±10 % box), saved to a
PNG. Written as notebook cells (``# %%``): run it whole, or cell by cell in
an editor that knows them. Needs the examples extra:
``pip install './python[examples]'``.

    python python/examples/grip_sweep.py [OUT.png] [--scenario FILE] [--box F]

"Pushes" are 2000 directions spread evenly over the sphere of twists,
``(vx, vz, ω·L)`` with ``L`` the object's radius of gyration (the twist
view's scaling), so a share is the part of twist space where a push sticks.
Below the least grip that holds the object nothing sticks. Exits 1 if a
robust share is ever above its nominal one (the box contains the nominal
parameters, so it cannot be).
"""

# %% Imports and the scenario
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import motioncone  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("out", nargs="?", default="grip_sweep.png", help="PNG to write")
ap.add_argument(
    "--scenario",
    default=str(ROOT / "assets" / "scenarios" / "t-shape-regrasp.toml"),
    help="scenario file (TOML, DESIGN §5)",
)
ap.add_argument("--box", type=float, default=0.1, help="relative half-width of every parameter (0.1: ±10 %%)")
a = ap.parse_args()
sc = motioncone.Scenario.load(a.scenario)
box = {"friction": a.box, "grip": a.box, "mass": a.box}

# %% 2000 push directions, evenly over the sphere (a Fibonacci lattice)
n = 2000
k = np.arange(n) + 0.5
z = 1 - 2 * k / n
r = np.sqrt(1 - z * z)
phi = np.pi * (3 - np.sqrt(5)) * k
unit = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
# (vx mm/s, vz mm/s, ω·L mm/s) -> (vx, vz, ω deg/s)
twists = unit * np.array([1.0, 1.0, np.degrees(1.0) / sc.characteristic_length])

# %% The sweep: from just above the least grip that holds to 4x the file's
need = sc.min_grip()
grips = np.geomspace(need * 1.01, 4 * sc.grip, 24)
nominal = {p: [] for p in sc.pushers}
robust = {p: [] for p in sc.pushers}
for g in grips:
    for p in sc.pushers:
        nominal[p].append(100 * sc.sticks(p, twists, grip=g).mean())
        robust[p].append(100 * sc.sticks(p, twists, grip=g, uncertainty=box).mean())

# %% The figure
fig, ax = plt.subplots(figsize=(7.5, 4.8), dpi=120)
for i, p in enumerate(sc.pushers):
    colour = f"C{i}"
    ax.plot(grips, nominal[p], color=colour, lw=2, label=f"{p}: sticks")
    ax.plot(grips, robust[p], color=colour, lw=1.5, ls="--", label=f"{p}: sticks over ±{100 * a.box:g} %")
ax.axvline(need, color="0.4", lw=1, ls=":")
ax.text(need, ax.get_ylim()[1], " holds from here", va="top", fontsize=8, color="0.3")
ax.axvline(sc.grip, color="0.2", lw=1)
ax.text(sc.grip, ax.get_ylim()[1] * 0.9, " the file's grip", va="top", fontsize=8, color="0.2")
ax.set_xscale("log")
ax.set_xlabel("grip force per finger [N]")
ax.set_ylabel("share of push directions that stick [%]")
ax.set_title(f"{sc.object}: which pushes stick, by grip")
ax.legend(fontsize=8, loc="best")
ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(a.out)
print(f"wrote {a.out}: {len(grips)} grips from {grips[0]:.3g} to {grips[-1]:.3g} N, {n} pushes each")

# %% The check: a robust push sticks nominally too
worse = [(p, g) for p in sc.pushers for g, nom, rob in zip(grips, nominal[p], robust[p]) if rob > nom]
if worse:
    print(f"a robust share above its nominal one: {worse[:3]}", file=sys.stderr)
    sys.exit(1)

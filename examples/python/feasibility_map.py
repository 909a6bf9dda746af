"""Where the platform may stand, from `Scene.evaluate` over grids of configurations on the
Rescue scene: (left) platform positions in a vertical plane through the start, the rest of
the configuration as at the start: valid, touching an obstacle, or outside the bounds; (right)
the platform's tilt (phi, theta) at the start: the cost where statically feasible. Statics do
not change with position (Eq. 3-7 hold in the platform's frame), obstacles and bounds do.

    python examples/python/feasibility_map.py --resolution 200 --out feasibility.png
"""

import argparse
import sys
import time

import numpy as np

import flycrane


def grid(scene, q0, a, b, xs, ys):
    """Configurations q0 with coordinates a, b set over xs x ys, and their evaluation."""
    X, Y = np.meshgrid(xs, ys)
    Q = np.tile(q0, (X.size, 1))
    Q[:, a], Q[:, b] = X.ravel(), Y.ravel()
    started = time.perf_counter()
    r = scene.evaluate(Q)
    took = time.perf_counter() - started
    print(f"{X.size} configurations ({scene.state_names[a]}, {scene.state_names[b]}) in "
          f"{took:.3f} s ({X.size / took:,.0f} per second): {r['valid'].mean():.1%} valid, "
          f"{r['collides'].mean():.1%} touching, "
          f"{(~np.isfinite(r['cost'])).mean():.1%} statically infeasible")
    return {k: v.reshape(X.shape) if v.ndim == 1 else v for k, v in r.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="rescue", help="a built-in scene or a scene file")
    ap.add_argument("--resolution", type=int, default=200, help="grid points per side")
    ap.add_argument("--out", default="feasibility_map.png")
    args = ap.parse_args()

    scene = (flycrane.Scene.builtin(args.scene) if args.scene in flycrane.Scene.builtins()
             else flycrane.Scene.from_file(args.scene))
    q0, n = scene.start, args.resolution
    xs, zs = np.linspace(q0[0] - 6, q0[0] + 6, n), np.linspace(0, 9, n)
    place = grid(scene, q0, 0, 2, xs, zs)
    tilt = np.linspace(-45, 45, n)
    angle = grid(scene, q0, 3, 4, tilt, tilt)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.colors import ListedColormap, LogNorm
        from matplotlib.patches import Patch
    except ImportError:
        print("figure skipped: matplotlib is not installed (pip install matplotlib)")
        return 0
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6), constrained_layout=True)
    # 0 valid, 1 touching, 2 outside the bounds (feasible, touching nothing, not valid).
    what = np.where(place["valid"], 0, np.where(place["collides"], 1, 2))
    colours = ["#4c9f70", "#555555", "#d9d9d9"]
    left.imshow(what, origin="lower", extent=(xs[0], xs[-1], zs[0], zs[-1]),
                cmap=ListedColormap(colours), vmin=0, vmax=2, aspect="auto")
    left.plot(q0[0], q0[2], "o", color="red")
    left.legend(handles=[Patch(color=c, label=l) for c, l in
                         zip(colours, ["valid", "touches an obstacle", "outside the bounds"])]
                + [left.lines[0]], labels=["valid", "touches an obstacle", "outside the bounds",
                                           "start"], loc="upper right", fontsize=8)
    left.set(title=f"{scene.name}: platform positions at y = {q0[1]:g} m",
             xlabel="x (m)", ylabel="z (m)")
    cost = np.ma.masked_invalid(angle["cost"])
    image = right.imshow(cost, origin="lower", extent=(tilt[0], tilt[-1], tilt[0], tilt[-1]),
                         cmap="viridis", norm=LogNorm())
    right.set_facecolor("#d9d9d9")
    right.plot(q0[3], q0[4], "o", color="red")
    right.set(title="tilt at the start: cost where statically feasible (grey: not)",
              xlabel="phi, tilt azimuth (deg)", ylabel="theta, tilt (deg)")
    fig.colorbar(image, ax=right, label=f"cost ({scene.check()['cost']}), log scale")
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

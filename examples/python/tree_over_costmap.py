"""A cost map drawn with numpy, planned on with RRT and T-RRT: each one's tree and path over
the map (the paper's teaching picture, Fig. 2), from `plan().trees()` and `waypoints`.

    python examples/python/tree_over_costmap.py --out trees.png
"""

import argparse
import sys

import numpy as np

import flycrane


def landscape():
    """Two hills between the start and the goal, and a wall with a gap."""
    xs, ys = np.linspace(0, 10, 201), np.linspace(0, 6, 121)
    X, Y = np.meshgrid(xs, ys)
    Z = 1 + 8 * np.exp(-((X - 4) ** 2 + (Y - 2) ** 2) / 1.5) \
        + 6 * np.exp(-((X - 6.5) ** 2 + (Y - 4.2) ** 2) / 1.0)
    wall = [[(7.8, 0.0), (8.2, 0.0), (8.2, 3.5), (7.8, 3.5)]]
    return Z, (0, 10, 0, 6), wall


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--expansions", type=int, default=4000)
    ap.add_argument("--out", default="tree_over_costmap.png")
    args = ap.parse_args()

    Z, extent, wall = landscape()
    scene = flycrane.Scene.costmap(Z, extent, start=(0.7, 3.0), goal=(9.3, 1.0), polygons=wall)
    plans = {name: flycrane.plan(scene, planner=name, seed=args.seed,
                                 max_expansions=args.expansions, bidirectional=False)
             for name in ("rrt", "trrt")}
    for name, p in plans.items():
        m = p.metrics
        print(f"{name:>5}: solved {p.solved}, {m['nodes']} nodes, "
              f"max cost {m['max_cost']:.2f}, mechanical work {m['mechanical_work']:.2f}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection
    except ImportError:
        print("figure skipped: matplotlib is not installed (pip install matplotlib)")
        return 0
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), constrained_layout=True)
    for ax, (name, p) in zip(axes, plans.items()):
        image = ax.imshow(Z, origin="lower", extent=extent, cmap="viridis")
        for tree in p.trees():
            s, parent = tree["states"], tree["parents"]
            edges = np.stack([s[parent[1:]], s[1:]], axis=1)
            ax.add_collection(LineCollection(edges, colors="white", linewidths=0.4, alpha=0.6))
        for poly in wall:
            ax.fill(*zip(*poly), color="0.2")
        w = p.waypoints
        ax.plot(w[:, 0], w[:, 1], color="red", linewidth=2, label="path")
        ax.plot(*scene.start, "o", color="white", mec="black", label="start")
        ax.plot(*scene.goal, "*", color="white", mec="black", ms=12, label="goal")
        ax.set(title=f"{name.upper()}: {p.metrics['nodes']} nodes, "
                     f"max cost {p.metrics['max_cost']:.1f}", xlabel="x", ylabel="y")
        ax.legend(loc="upper left", fontsize=8)
    fig.colorbar(image, ax=axes, label="cost")
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

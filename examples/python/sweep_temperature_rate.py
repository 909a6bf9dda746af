"""A sweep of T-RRT's temperature rate T_rate on the Slot scene: runs per value into a
table (pandas where installed) and a figure of success, time and mechanical work.

    python examples/python/sweep_temperature_rate.py --runs 10 --out sweep.png
"""

import argparse
import statistics
import sys
from pathlib import Path

import flycrane

ROOT = Path(__file__).resolve().parents[2]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(ROOT / "scenes" / "slot.toml"))
    ap.add_argument("--values", default="0.1,0.3,1,3", help="T_rate values, comma-separated")
    ap.add_argument("--runs", type=int, default=10, help="runs (seeds 1..runs) per value")
    ap.add_argument("--max-time", type=float, default=10.0, help="seconds per run")
    ap.add_argument("--out", default="sweep_temperature_rate.png", help="the figure")
    args = ap.parse_args()

    scene = flycrane.Scene.from_file(args.scene)
    values = [float(v) for v in args.values.split(",")]
    rows = []
    for v in values:
        runs = flycrane.bench(scene, planners="trrt", runs=args.runs, max_time=args.max_time,
                              temperature_rate=v)
        solved = [r for r in runs if r["solved"]]
        rows.append({
            "T_rate": v,
            "solved": f"{len(solved)}/{len(runs)}",
            "median_time_s": statistics.median(r["time_s"] for r in runs),
            "mean_MW": statistics.fmean(r["mechanical_work"] for r in solved) if solved else None,
        })

    try:
        import pandas
        print(pandas.DataFrame(rows).to_string(index=False))
    except ImportError:
        print("T_rate  solved  median t (s)  mean MW")
        for r in rows:
            mw = "—" if r["mean_MW"] is None else f"{r['mean_MW']:.3e}"
            print(f"{r['T_rate']:>6}  {r['solved']:>6}  {r['median_time_s']:>12.3f}  {mw}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("figure skipped: matplotlib is not installed (pip install matplotlib)")
        return 0
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    left.plot(values, [r["median_time_s"] for r in rows], "o-")
    left.axhline(args.max_time, color="0.6", linestyle="--", linewidth=1)
    left.annotate("time limit", (values[-1], args.max_time), textcoords="offset points",
                  xytext=(0, -12), ha="right", fontsize=8, color="0.4")
    left.set(ylabel="median planning time (s)", ylim=(0, args.max_time * 1.1),
             title=f"T-RRT on {scene.name}, {args.runs} runs per value")
    solved = [r for r in rows if r["mean_MW"] is not None]
    right.plot([r["T_rate"] for r in solved], [r["mean_MW"] for r in solved], "o-", color="C1")
    for r in solved:
        right.annotate(f"{r['solved']} solved", (r["T_rate"], r["mean_MW"]),
                       textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
    # A value no run solved has no mean: a cross on the axis says so instead of a gap.
    at_axis = matplotlib.transforms.blended_transform_factory(right.transData, right.transAxes)
    for r in rows:
        if r["mean_MW"] is None:
            right.plot(r["T_rate"], 0.02, "x", color="C3", transform=at_axis, clip_on=False)
            right.annotate(f"{r['solved']} solved", (r["T_rate"], 0.02), xycoords=at_axis,
                           textcoords="offset points", xytext=(0, 7), ha="center",
                           fontsize=8, color="C3")
    mws = [r["mean_MW"] for r in solved]
    # A log axis only where the means span more than a decade; else plain, in 1e8s.
    wide = len(mws) > 1 and max(mws) > 10 * min(mws)
    right.set(yscale="log" if wide else "linear", ylabel="mean mechanical work MW (solved runs)")
    right.margins(y=0.2)
    if not wide:
        right.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_xticks(values, [f"{v:g}" for v in values])
        ax.minorticks_off()
        ax.set_xlim(values[0] / 1.5, values[-1] * 1.5)
        ax.set_xlabel("T_rate (temperature rate)")
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""ompl/results.csv -> the markdown table of ompl/RESULTS.md (run by ompl/run.sh)."""
import argparse
import csv
import math

from runs import fmt, med  # the suite's table's helpers (ompl/runs.py)

ORDER = ["flycrane-trrt", "flycrane-rrt", "ompl-trrt", "ompl-bitrrt", "ompl-rrt", "ompl-rrtconnect", "ompl-biest",
         "ompl-stride", "ompl-kpiece1", "ompl-bkpiece1"]


def fmt_t(s):
    if math.isnan(s):
        return "—"
    return f"{s * 1000:.1f} ms" if s < 1 else f"{s:.2f} s"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--ompl-version", default="unknown")
    ap.add_argument("--limits", default="")
    ap.add_argument("--elapsed", type=int, default=0)
    ap.add_argument("--elapsed-note", default="")
    ap.add_argument("--machine", default="")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    print("# flycrane against OMPL: results\n")
    print(f"Made by `ompl/run.sh` (OMPL {a.ompl_version}, Debian `libompl-dev`); time limits {a.limits}; "
          f"{a.elapsed // 60} min {a.elapsed % 60} s of wall time{a.elapsed_note}; {a.machine}. "
          "All paths unsmoothed; MW, avgC and maxC recomputed for every planner by flycrane's "
          "`path_metrics` at the scene's edge resolution. Times are the wall time of the planning call "
          "only (OMPL: `solve()`; ours: `stats.time_s`); medians over solved runs, except `max t`, "
          "which counts an unsolved run at its limit. N: tree vertices (both trees for the "
          "bidirectional planners). The raw runs are in `ompl/results.csv`.\n")
    for scene in scenes:
        print(f"## {scene}\n")
        print("| planner | solved | median t | max t | median N | median MW | median avgC | median maxC |")
        print("|---|---|---|---|---|---|---|---|")
        planners = sorted({r["planner"] for r in rows if r["scene"] == scene},
                          key=lambda p: ORDER.index(p) if p in ORDER else len(ORDER))
        for p in planners:
            runs = [r for r in rows if r["scene"] == scene and r["planner"] == p]
            ok = [r for r in runs if r["solved"] == "1"]
            times_all = [float(r["time_s"]) for r in runs if r["time_s"] != "nan"]
            col = lambda k: [float(r[k]) for r in ok]
            print(f"| {p} | {len(ok)}/{len(runs)} | {fmt_t(med(col('time_s')))} | "
                  f"{fmt_t(max(times_all) if times_all else math.nan)} | {fmt(med(col('nodes')), 4)} | "
                  f"{fmt(med(col('mechanical_work')))} | {fmt(med(col('avg_cost')))} | "
                  f"{fmt(med(col('max_cost')))} |")
        print()


if __name__ == "__main__":
    main()

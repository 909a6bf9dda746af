#!/usr/bin/env python3
"""The Python half of ompl/run.sh and ompl/run_suite.sh (stdlib only).

  runs.py header results|suite
      the CSV header of run.sh's results.csv or run_suite.sh's results_suite.csv
  runs.py problems SUITE_DIR [--per-family N] [--families a,b]
      one tab-separated line per problem of the suite: family, size, index, seed, file (as
      the manifest gives it), file (absolute), kind ("flycrane" or "costmap"), in the manifest's order
  runs.py ours JSON PLANNER SEED [--format results|suite]
      the CSV line of one run of ours from its path JSON (`flycrane plan --out`): results
      (run.sh's twelve columns, the path as written: run.sh plans with --smooth none) or suite
      (run_suite.sh's: the unsmoothed MW of the first and final paths, and after the run's
      smoothing)
  runs.py hand-suite DIR
      a suite.json in DIR over copies of the repository's scenes (suite.json's format,
      crates/flycrane-core/src/suite/manifest.rs), for trying run_suite.sh before `flycrane suite` exists
  runs.py table CSV [--suite DIR] [--limit S] [--skipped TEXT] [--ompl-version V]
                    [--ompl2-version V]
                    [--elapsed S] [--elapsed-note TEXT] [--machine TEXT]
      results_suite.csv -> the markdown of ompl/RESULTS_suite.md
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import sys
import tomllib

RESULTS_HEADER = ("planner,scene,seed,solved,time_s,nodes,waypoints,mechanical_work,avg_cost,max_cost,"
                  "integral_cost,length")
# The suite's columns: the problem, then the harness's line with --first, then the smoothed
# MW of ours (`none`, nan, nan for OMPL's planners, which are scored as planned).
SUITE_HEADER = ("family,size,index,file," + RESULTS_HEADER +
                ",first_time_s,first_mechanical_work,smoothing,smoothed_mechanical_work,"
                "smoothed_first_mechanical_work")


def num(v):
    return "nan" if v is None else f"{v:.6g}"


# --- problems ---------------------------------------------------------------------------

def scene_kind(path):
    try:
        with open(path, "rb") as f:
            return tomllib.load(f).get("kind", "flycrane")
    except (OSError, tomllib.TOMLDecodeError):
        return "flycrane"  # the harness says what is wrong with it


def problems(a):
    folder = os.path.abspath(a.suite)
    with open(os.path.join(folder, "suite.json")) as f:
        manifest = json.load(f)
    if manifest.get("version") != 1:
        sys.exit(f"runs.py: {folder}/suite.json: manifest version {manifest.get('version')}; this reads 1")
    wanted = set(a.families.split(",")) if a.families else None
    taken = {}
    for p in manifest["problems"]:
        family = p["family"]
        if wanted is not None and family not in wanted:
            continue
        taken[family] = taken.get(family, 0) + 1
        if a.per_family and taken[family] > a.per_family:
            continue
        path = os.path.normpath(os.path.join(folder, p["file"]))
        print("\t".join([family, f"{p['size']:g}", str(p["index"]), str(p["seed"]), p["file"], path,
                         scene_kind(path)]))


# --- ours -------------------------------------------------------------------------------

def ours(a):
    label = f"flycrane-{a.planner}"
    try:
        with open(a.json) as f:
            r = json.load(f)
    except (OSError, ValueError):
        if a.format == "results":
            print(f"{label},?,{a.seed},0,nan,0,0,nan,nan,nan,nan,nan")
        else:
            print(f"{label},?,{a.seed},0,nan,0,0,nan,nan,nan,nan,nan,nan,nan,?,nan,nan")
        return
    s = r["stats"]
    solved = bool(r["solved"])
    if a.format == "results":
        print(",".join([label, r["scene"], str(a.seed), str(int(solved)), f"{s['time_s']:.6f}",
                        str(s["nodes"]), str(s["raw_waypoints"] if solved else 0), num(s["mechanical_work"]),
                        num(s["avg_cost"]), num(s["max_cost"]), num(s["integral_cost"]), num(s["length"])]))
        return
    first = r.get("first_solution") if solved else None
    # avgC, maxC, IC and length: the JSON has them for the smoothed path only; not kept.
    print(",".join([label, r["scene"], str(a.seed), str(int(solved)), f"{s['time_s']:.6f}", str(s["nodes"]),
                    str(s["raw_waypoints"] if solved else 0),
                    num(s["raw_mechanical_work"] if solved else None), "nan", "nan", "nan", "nan",
                    f"{first['time_s']:.6f}" if first else "nan", num(first["mechanical_work"] if first else None),
                    s["smoothing"], num(s["mechanical_work"] if solved else None),
                    num(first.get("smoothed_mechanical_work") if first else None)]))


# --- a suite by hand --------------------------------------------------------------------

HAND = [  # family, size, the scene, relative to the repository
    ("open", 0.0, "scenes/open.toml"),
    ("open_generic", 0.0, "ompl/open_generic.toml"),
    ("open_generic", 0.0, "tests/fixtures/open_generic_downhill.toml"),
    ("slot", 0.5, "scenes/slot.toml"),
    ("plate", 0.5, "scenes/puzzle.toml"),
    ("rubble", 0.5, "scenes/rescue.toml"),
    ("costmap", 0.5, "scenes/ridges.toml"),
]


def hand_suite(a):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = os.path.abspath(a.dir)
    entries, count = [], {}
    for family, size, scene in HAND:
        index = count.get(family, 0)
        count[family] = index + 1
        src = os.path.join(root, scene)
        rel = f"{family}/{family}-{index:03}.toml"
        os.makedirs(os.path.join(out, family), exist_ok=True)
        text = open(src).read()
        # Mesh files are relative to the scene file: point them at the repository's.
        here = os.path.dirname(src)
        text = re.sub(r'^(\s*file\s*=\s*)"([^"]+)"',
                      lambda m: f'{m.group(1)}"{os.path.normpath(os.path.join(here, m.group(2)))}"',
                      text, flags=re.M)
        with open(os.path.join(out, rel), "w") as f:
            f.write(f"# A copy of {scene} (ompl/runs.py hand-suite)\n" + text)
        entries.append({"family": family, "size": size, "index": index, "seed": 0, "file": rel})
    with open(os.path.join(out, "suite.json"), "w") as f:
        json.dump({"version": 1, "seed": 0, "problems": entries}, f, indent=2)
        f.write("\n")
    print(f"wrote {out}/suite.json: {len(entries)} problems")


# --- the table --------------------------------------------------------------------------

# Our planner each one is measured against: the same algorithm, or our T-RRT for OMPL's
# planners that stop at their first path and have no counterpart run.
COUNTERPART = {"trrt": "trrt", "bitrrt": "trrt", "rrt": "rrt", "rrtconnect": "rrt", "rrtstar": "rrtstar",
               "trrtstar": "trrtstar", "atrrt": "atrrt"}
# OMPL's planners that look at validity only and stop at their first path (the harness's
# feasibility planners): the "First paths" table puts them beside ours.
FEASIBILITY = ["rrt", "rrtconnect", "biest", "stride", "kpiece1", "bkpiece1"]
ORDER = (["flycrane-trrt", "flycrane-rrt", "flycrane-atrrt", "flycrane-trrtstar", "flycrane-rrtstar"] +
         [f"{v}-{p}" for v in ("ompl", "ompl2") for p in ["trrt", "bitrrt"] + FEASIBILITY + ["rrtstar"]] +
         ["ompl2-trrtstar", "ompl2-atrrt"])


def fnum(row, key):
    v = row.get(key, "nan")
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def med(values):
    return statistics.median(values) if values else math.nan


def fmt(v, digits=3):
    if math.isnan(v):
        return "—"
    if math.isinf(v):
        return "∞"
    return f"{v:.{digits}g}"


def fmt_t(s, limit):
    if math.isnan(s):
        return "—"
    if math.isinf(s):
        return f"> {limit:g} s" if limit else "∞"
    return f"{s * 1000:.1f} ms" if s < 1 else f"{s:.2f} s"


def first_paths(runs):
    """How many of the runs solved, and the median time to their first path over all of them,
    an unsolved run counting as never (inf); nan where a solved run's first time is unknown."""
    first_t = [fnum(r, "first_time_s") if r["solved"] == "1" else math.inf for r in runs]
    solved = sum(r["solved"] == "1" for r in runs)
    return solved, (math.nan if any(math.isnan(t) for t in first_t) else med(first_t))


def first_paths_table(rows, families, planners, limit):
    """Per family (rows) and planner (columns): solved/runs and the median time to the first
    path; the shortest median of a family in bold."""
    print("## First paths: OMPL's feasibility planners beside ours\n")
    print("Per family: solved/runs, and the median time to the first path over all the runs (an unsolved run "
          "counting as never, so `>` the limit where half the runs or more found none); the shortest in bold. "
          "Ours are T-RRT (it stops at its first path, like OMPL's) and the anytime planners, whose first path "
          "comes before they go on improving it. OMPL's feasibility planners look at validity only; their "
          "paths' work is in the family tables below.\n")
    print("| family | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for family in families + (["all"] if len(families) > 1 else []):
        cells = {}
        for p in planners:
            runs = [r for r in rows if r["planner"] == p and (family == "all" or r["family"] == family)]
            if runs:
                cells[p] = (*first_paths(runs), len(runs))
        finite = [t for _, t, _ in cells.values() if math.isfinite(t)]
        best = min(finite) if finite else None
        out = []
        for p in planners:
            if p not in cells:
                out.append("")
                continue
            solved, t, n = cells[p]
            text = fmt_t(t, limit)
            out.append(f"{solved}/{n}, " + (f"**{text}**" if t == best else text))
        print(f"| {family} | " + " | ".join(out) + " |")
    print()


def reference_of(planner, present):
    if planner.startswith("flycrane-"):
        return None
    algorithm = planner.split("-", 1)[1]
    ours = f"flycrane-{COUNTERPART.get(algorithm, 'trrt')}"
    return ours if ours in present else ("flycrane-trrt" if "flycrane-trrt" in present else None)


def ratio(mine, theirs, key_mine, key_theirs):
    """Median over the (problem, seed) pairs of MW(mine) / MW(theirs); a side without a path
    counts as infinite MW (pairs where neither has one are left out). Also: how many pairs,
    and in how many `mine` is strictly lower."""
    by = {(r["file"], r["seed"]): r for r in theirs}
    values, lower = [], 0
    for r in mine:
        t = by.get((r["file"], r["seed"]))
        if t is None:
            continue
        a = fnum(r, key_mine) if r["solved"] == "1" else math.inf
        b = fnum(t, key_theirs) if t["solved"] == "1" else math.inf
        if math.isnan(a) or math.isnan(b) or (math.isinf(a) and math.isinf(b)):
            continue
        values.append(1.0 if a == b else (0.0 if math.isinf(b) else math.inf if b == 0 else a / b))
        lower += a < b
    return med(values), len(values), lower


def table(a):
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    if a.families:
        keep = set(a.families.split(","))
        rows = [r for r in rows if r["family"] in keep]
    families = list(dict.fromkeys(r["family"] for r in rows))
    present = set(r["planner"] for r in rows)
    planners = sorted(present, key=lambda p: ORDER.index(p) if p in ORDER else len(ORDER))
    print("# flycrane against OMPL on a problem suite: results\n")
    seeds = sorted(set(r["seed"] for r in rows), key=int)
    suite = ""
    if a.suite:
        with open(os.path.join(a.suite, "suite.json")) as f:
            suite = f" (suite seed {json.load(f)['seed']})"
    planning = sum(t for t in (fnum(r, "time_s") for r in rows) if math.isfinite(t))
    versions = f"{a.ompl_version} (Debian `libompl-dev`; `ompl-`)"
    if any(p.startswith("ompl2-") for p in present):
        versions += f", {a.ompl2_version} (the PyPI wheel's `libompl.so`, `ompl/get_ompl2.sh`; `ompl2-`)"
    last = f"; {a.elapsed // 60} min {a.elapsed % 60} s of wall time{a.elapsed_note}" if a.elapsed else ""
    n = len(set(r["file"] for r in rows))
    print(f"Made by `ompl/run_suite.sh`: {n} FlyCrane problem{'s' * (n != 1)} in "
          f"{len(families)} famil{'ies' if len(families) != 1 else 'y'}{suite}, "
          f"seed{'s' * (len(seeds) > 1)} {', '.join(seeds)}, "
          f"{a.limit:g} s per run; {len(rows)} runs, {planning / 60:.1f} min of planning time{last}; {a.machine}. "
          f"OMPL: {versions}. The raw runs are in `{a.csv_name}`.\n")
    print("Every path is scored by flycrane's `path_metrics` at the scene's edge resolution (OMPL's through the "
          "bridge). Columns:\n")
    print("- solved: runs with a path at the end of the run (OMPL's verdict for OMPL's planners).")
    print("- t first: median time to the first path over all the runs, an unsolved run counting as never "
          "(so `>` the limit where half the runs or more found none); `—` where the planner does not report "
          "its first path (OMPL 2.0.1's AT-RRT).")
    print("- MW first, MW final: median and mean mechanical work of the first and final paths as planned, "
          "unsmoothed, over the solved runs. For the planners that stop at their first path, first = final.")
    print("- First paths: the feasibility planners (OMPL's RRT, RRTConnect, BiEST, STRIDE, KPIECE1, BKPIECE1: "
          "validity only, they stop at their first path) beside all of ours, solved and t first only.")
    print("- smoothed: ours only, after the default smoothing (`--smooth auto`: by length after T-RRT, by cost "
          "after the anytime planners), as `flycrane bench` reports them; OMPL's paths are scored as planned "
          "(no `simplifySolution`).")
    print("- × ours: per problem and seed, this planner's final MW over that of our planner of the same "
          "algorithm (`vs`) in the same time limit, both unsmoothed; median over the pairs, a run without a "
          "path counting as infinite MW (pairs where neither found one are left out); `lower` counts the pairs "
          "where this planner's MW is strictly below ours. `× ours smoothed`: the same against our planner's "
          "default output (smoothed). Where ours found a path of no work at all (MW 0: all downhill), any "
          "other path's ratio is ∞.")
    print("- ∞ as an MW: a path OMPL accepted that is invalid at our edge resolution (OMPL's motion check is "
          "coarser); the harness names its first invalid configuration on stderr (`OUT/harness.log`).\n")
    if a.skipped:
        print(f"Not run: {a.skipped} (the harness is FlyCrane-only).\n")
    # The whole in one matrix: per family and planner, the median final MW as planned over the
    # solved runs, and how many runs solved.
    print("## Summary: median final MW as planned (solved/runs)\n")
    print("| family | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for family in families + (["all"] if len(families) > 1 else []):
        cells = []
        for p in planners:
            runs = [r for r in rows if r["planner"] == p and (family == "all" or r["family"] == family)]
            mw = [fnum(r, "mechanical_work") for r in runs if r["solved"] == "1"]
            cells.append(f"{fmt(med(mw), 2)} ({len(mw)}/{len(runs)})" if runs else "")
        print(f"| {family} | " + " | ".join(cells) + " |")
    print()
    feasibility = [p for p in planners if p.split("-", 1)[1] in FEASIBILITY and not p.startswith("flycrane-")]
    if feasibility:
        first_paths_table(rows, families, [p for p in planners if p.startswith("flycrane-")] + feasibility, a.limit)
    groups = [(f, [r for r in rows if r["family"] == f]) for f in families]
    if len(families) > 1:
        groups.append(("all families", rows))
    for family, fam_rows in groups:
        problems = len(set(r["file"] for r in fam_rows))
        seeds = len(set(r["seed"] for r in fam_rows))
        print(f"## {family} ({problems} problem{'s' if problems != 1 else ''}, {seeds} seed{'s' if seeds != 1 else ''})\n")
        print("| planner | solved | t first | MW first, median | MW final, median | MW final, mean | "
              "smoothed final, median | smoothed final, mean | vs | × ours | lower | × ours smoothed |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for p in planners:
            runs = [r for r in fam_rows if r["planner"] == p]
            if not runs:
                continue
            ok = [r for r in runs if r["solved"] == "1"]
            _, t_first = first_paths(runs)
            col = lambda k: [v for v in (fnum(r, k) for r in ok) if not math.isnan(v)]
            mean = lambda v: sum(v) / len(v) if v else math.nan
            final = col("mechanical_work")
            smoothed = col("smoothed_mechanical_work")
            ref = reference_of(p, present)
            if ref:
                theirs = [r for r in fam_rows if r["planner"] == ref]
                m, n, lower = ratio(runs, theirs, "mechanical_work", "mechanical_work")
                ms, _, _ = ratio(runs, theirs, "mechanical_work", "smoothed_mechanical_work")
                vs, rx, lw, rs = ref.removeprefix("flycrane-"), fmt(m), f"{lower}/{n}", fmt(ms)
            else:
                vs = rx = lw = rs = "—"
            print(f"| {p} | {len(ok)}/{len(runs)} | {fmt_t(t_first, a.limit)} | {fmt(med(col('first_mechanical_work')))} | "
                  f"{fmt(med(final))} | {fmt(mean(final))} | {fmt(med(smoothed))} | {fmt(mean(smoothed))} | "
                  f"{vs} | {rx} | {lw} | {rs} |")
        print()
    unsolved = {}
    for r in rows:
        unsolved.setdefault((r["family"], r["file"]), []).append(r["solved"] == "1")
    never = [k for k, v in unsolved.items() if not any(v)]
    if never:
        print("Problems no planner solved: " + ", ".join(f"`{os.path.basename(f)}` ({fam})" for fam, f in never) + ".\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("header")
    p.add_argument("format", choices=["results", "suite"])
    p = sub.add_parser("problems")
    p.add_argument("suite")
    p.add_argument("--per-family", type=int, default=0)
    p.add_argument("--families", default="")
    p = sub.add_parser("ours")
    p.add_argument("json")
    p.add_argument("planner")
    p.add_argument("seed")
    p.add_argument("--format", choices=["results", "suite"], default="results")
    p = sub.add_parser("hand-suite")
    p.add_argument("dir")
    p = sub.add_parser("table")
    p.add_argument("csv")
    p.add_argument("--csv-name", default="ompl/results_suite.csv")
    p.add_argument("--families", default="")
    p.add_argument("--limit", type=float, default=0.0)
    p.add_argument("--suite", default="")
    p.add_argument("--skipped", default="")
    p.add_argument("--ompl-version", default="unknown")
    p.add_argument("--ompl2-version", default="unknown")
    p.add_argument("--elapsed", type=int, default=0)
    p.add_argument("--elapsed-note", default="")
    p.add_argument("--machine", default="")
    a = ap.parse_args()
    header = lambda a: print(RESULTS_HEADER if a.format == "results" else SUITE_HEADER)
    {"header": header, "problems": problems, "ours": ours, "hand-suite": hand_suite, "table": table}[a.command](a)


if __name__ == "__main__":
    main()

"""The Python API (docs/python.md): errors, shapes and dtypes, the same answers as the CLI,
Ctrl-C, threads. The CLI is the debug build `cargo test` made (FLYCRANE_BIN overrides)."""

import json
import math
import os
import signal
import sys
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import flycrane

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("FLYCRANE_BIN", str(ROOT / "target" / "debug" / "flycrane"))
SLOT = ROOT / "scenes" / "slot.toml"


def cli(*args, check=True):
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"flycrane {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
    return r


@pytest.fixture(scope="module")
def rescue():
    return flycrane.Scene.builtin("rescue")


# --- loading and errors -------------------------------------------------------------------


def test_a_bad_scene_raises_scene_error_with_its_place(tmp_path):
    text = SLOT.read_text().replace("cable_length = ", "cable_length = -", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(flycrane.SceneError) as e:
        flycrane.Scene.from_file(bad)
    cli_message = cli("check", bad, check=False).stderr
    assert str(e.value) in cli_message
    assert e.value.file == str(bad)
    assert e.value.key is not None and "cable_length" in e.value.key
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "cable_length = -" in l)
    assert e.value.line == line and e.value.column >= 1
    assert isinstance(e.value, ValueError)


def test_scene_errors_from_text_missing_files_and_names(tmp_path):
    with pytest.raises(flycrane.SceneError) as e:
        flycrane.Scene.from_toml("name = [")
    assert e.value.file == "<string>" and e.value.line == 1
    with pytest.raises(flycrane.SceneError, match="cannot read"):
        flycrane.Scene.from_file(tmp_path / "absent.toml")
    with pytest.raises(flycrane.SceneError, match="rescue"):
        flycrane.Scene.builtin("rescu")
    assert "rescue" in flycrane.Scene.builtins()


def test_from_toml_reads_files_relative_to_base_dir():
    text = (ROOT / "scenes" / "puzzle.toml").read_text()
    with pytest.raises(flycrane.SceneError, match="puzzle_piece.obj"):
        flycrane.Scene.from_toml(text, base_dir="/nonexistent")
    scene = flycrane.Scene.from_toml(text, base_dir=ROOT / "scenes")
    assert scene.kind == "flycrane"


def test_unknown_names_suggest_the_nearest(rescue):
    with pytest.raises(ValueError, match="did you mean `temperature_rate`"):
        flycrane.plan(rescue, temprature_rate=0.5)
    with pytest.raises(ValueError, match="did you mean `trrt`"):
        flycrane.plan(rescue, planner="trtt")
    with pytest.raises(ValueError, match="goal_bias"):
        flycrane.plan(rescue, goal_bias=2.0)
    with pytest.raises(ValueError, match="smoothing"):
        flycrane.plan(rescue, smooth="lenght")
    # The start is the scene's, not a near miss of `step`.
    with pytest.raises(ValueError, match="the start is the scene's") as e:
        flycrane.plan(rescue, start=[0.0] * 9)
    assert "did you mean" not in str(e.value)
    with pytest.raises(ValueError, match="did you mean `temperature_rate`"):
        flycrane.plan(rescue, temperature=0.5)
    # Labels in any case name planners, as in the viewer.
    p = flycrane.plan(rescue, planner="AT-RRT", max_expansions=300)
    assert json.loads(p.to_json())["planner"].startswith("atrrt")


def test_bad_states_name_the_argument(rescue):
    with pytest.raises(ValueError, match=r"\(M, 9\)"):
        rescue.evaluate(np.zeros((3, 8)))
    with pytest.raises(ValueError, match="row 1"):
        rescue.evaluate(np.array([rescue.start, [math.nan] * 9]))
    with pytest.raises(ValueError, match="q: expected 9"):
        rescue.inspect([1, 2, 3])


def test_costmap_arguments_are_checked():
    g = np.ones((4, 5))
    with pytest.raises(flycrane.SceneError) as e:
        flycrane.Scene.costmap(g, (0, 1, 0, 1), (0.1, 0.1), (2, 0.5))
    assert e.value.key == "goal" and e.value.file == "<numpy>"
    g[1, 2] = math.inf
    with pytest.raises(flycrane.SceneError, match="row 1, column 2"):
        flycrane.Scene.costmap(g, (0, 1, 0, 1), (0.1, 0.1), (0.9, 0.9))


# --- shapes, dtypes, check ----------------------------------------------------------------


def test_check_matches_the_cli(rescue):
    c = rescue.check()
    assert c["valid"] and c["start"]["valid"] and c["goal"]["valid"]
    out = cli("check").stdout
    for f in c["start"]["factors"] + c["goal"]["factors"]:
        assert f in out
    m = c["start"]["tightest_cable"]
    assert m["margin"] == pytest.approx(m["value"] - m["limit"])
    assert c["start"]["tightest_robot"]["limit_key"] == "max_thrust"


def test_evaluate_shapes_dtypes_and_inspect_values(rescue):
    rng = np.random.default_rng(7)
    q = np.tile(rescue.start, (200, 1))
    q[:, :3] += rng.normal(0, 0.5, (200, 3))
    q[:, 3:6] += rng.normal(0, 8, (200, 3))
    q[:, 6:] += rng.normal(0, 10, (200, 3))
    r = rescue.evaluate(q)
    assert r["valid"].dtype == np.bool_ and r["valid"].shape == (200,)
    assert r["collides"].dtype == np.bool_
    assert r["cost"].dtype == np.float64 and r["cost"].shape == (200,)
    assert r["tensions"].shape == (200, 6) and r["thrusts"].shape == (200, 3)
    assert 0 < r["valid"].sum() < 200, "the sample should hold valid and invalid states"
    for k in range(0, 200, 7):
        i = rescue.inspect(q[k])
        assert bool(r["valid"][k]) == i["valid"]
        assert bool(r["collides"][k]) == (not i["collision_free"])
        assert (math.isnan(r["cost"][k]) and i["cost"] is None) or r["cost"][k] == i["cost"]
        if i["tensions"] is not None:
            assert list(r["tensions"][k]) == i["tensions"]
            assert list(r["thrusts"][k]) == i["thrust_highest"]
    # Not C-contiguous, and integers: converted.
    np.testing.assert_array_equal(rescue.evaluate(np.asfortranarray(q))["cost"], r["cost"])
    assert rescue.evaluate([[0, -5, 1, 0, 0, 0, 55, 55, 55]])["valid"][0]


def test_inspect_equals_the_cli(rescue):
    q = "0.2,-4.5,1.3,3,-2,10,50,60,55"
    mine = rescue.inspect([float(x) for x in q.split(",")])
    theirs = json.loads(cli("inspect", "--config", q).stdout)
    assert mine == theirs


# --- the same answers as the CLI ----------------------------------------------------------


@pytest.mark.parametrize("planner", ["trrt", "atrrt"])
def test_plan_returns_the_cli_waypoints_bit_for_bit(tmp_path, planner):
    out = tmp_path / "p.json"
    cli("plan", "--planner", planner, "--seed", 3, "--max-expansions", 20000, "--out", out)
    theirs = json.loads(out.read_text())
    scene = flycrane.Scene.builtin("rescue")
    p = flycrane.plan(scene, planner=planner, seed=3, max_expansions=20000)
    mine = json.loads(p.to_json())
    assert p.solved == theirs["solved"]
    w = theirs["waypoints"]
    expected = np.array([x["position"] + x["tilt_torsion_deg"] + x["alpha_deg"] for x in w])
    assert p.waypoints.shape == expected.shape
    assert p.waypoints.tobytes() == expected.tobytes()
    timing = {"time_s", "smoothing_time_s"}
    strip = lambda d: {k: v for k, v in d.items() if k not in timing}
    assert strip(mine["stats"]) == strip(theirs["stats"])
    assert mine["waypoints"] == theirs["waypoints"]
    assert mine["parameters"] == theirs["parameters"]
    assert p.metrics["mechanical_work"] == theirs["stats"]["mechanical_work"]
    assert [r[1:] for r in p.progress.tolist()] == [
        [i["expansions"], i["nodes"], i["cost"]] for i in theirs["progress"]
    ]
    p.save(tmp_path / "again.json")
    assert json.loads((tmp_path / "again.json").read_text())["waypoints"] == theirs["waypoints"]


def test_trees_are_states_and_parents(rescue):
    p = flycrane.plan(rescue, seed=2, max_expansions=4000)
    trees = p.trees()
    assert len(trees) == 2  # a start tree and a goal tree
    nodes = 0
    for t in trees:
        n = t["states"].shape[0]
        nodes += n
        assert t["states"].shape == (n, 9) and t["parents"].dtype == np.int64
        assert t["parents"][0] == -1 and (t["parents"][1:] >= 0).all()
        assert (t["parents"][1:] < np.arange(1, n)).all()
        assert t["costs"].shape == (n,)
    assert nodes == p.metrics["nodes"]
    assert np.allclose(trees[0]["states"][0], rescue.start)
    assert p.raw_waypoints.shape[0] >= p.waypoints.shape[0]


def test_a_cost_map_from_numpy_plans_and_evaluates():
    xs, ys = np.linspace(0, 10, 41), np.linspace(0, 5, 21)
    X, Y = np.meshgrid(xs, ys)
    Z = 1 + 5 * np.exp(-((X - 5) ** 2 + (Y - 2.5) ** 2) / 2)
    m = flycrane.Scene.costmap(Z, (0, 10, 0, 5), (0.5, 2.5), (9.5, 2.5), discs=[(5, 4.5, 0.4)])
    assert m.kind == "costmap" and m.state_names == ["x", "y"]
    r = m.evaluate(np.c_[X.ravel(), Y.ravel()])
    assert np.allclose(r["cost"][r["valid"]], Z.ravel()[r["valid"]])
    assert r["collides"].sum() > 0 and set(r) == {"valid", "cost", "collides"}
    p = flycrane.plan(m, seed=1, max_expansions=5000)
    assert p.solved and p.waypoints.shape[1] == 2
    assert all(t["states"].shape[1] == 2 for t in p.trees())
    # Every waypoint is valid, and its cost is the path JSON's.
    e = m.evaluate(p.waypoints)
    assert e["valid"].all()
    assert e["cost"].tolist() == [w["cost"] for w in json.loads(p.to_json())["waypoints"]]


# --- bench ----------------------------------------------------------------------------------


def test_bench_rows_have_the_columns_of_runs_csv(tmp_path):
    runs = flycrane.bench(SLOT, planners=["rrt", "trrt"], runs=2, max_expansions=2000, out=tmp_path / "b")
    assert len(runs) == 4
    header = (tmp_path / "b" / "runs.csv").read_text().splitlines()[0].split(",")
    assert list(runs[0]) == header
    assert {r["planner"] for r in runs} == {"rrt", "trrt"}
    assert all(isinstance(r["solved"], bool) and isinstance(r["nodes"], int) for r in runs)
    cli_dir = tmp_path / "c"
    cli("bench", SLOT, "--planners", "rrt,trrt", "--runs", 2, "--max-expansions", 2000, "--out", cli_dir, "--quiet")
    theirs = (cli_dir / "runs.csv").read_text().splitlines()
    col = {name: k for k, name in enumerate(header)}
    assert len(theirs) == 5
    for mine, line in zip(runs, theirs[1:]):
        cells = line.split(",")
        assert mine["seed"] == int(cells[col["seed"]]) and mine["planner"] == cells[col["planner"]]
        assert mine["nodes"] == int(cells[col["nodes"]])
        mw = cells[col["mechanical_work"]]
        assert (mw == "" and math.isnan(mine["mechanical_work"])) or mine["mechanical_work"] == float(mw)
    assert "| " in runs.table
    pandas = pytest.importorskip("pandas")
    df = runs.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == header and len(df) == 4


# --- Ctrl-C and threads -------------------------------------------------------------------


def interrupt_after(seconds):
    # A shell without job control starts background jobs with SIGINT ignored, and Python
    # then installs no handler for it: put Python's own back, as in a terminal.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    main = threading.main_thread().ident
    timer = threading.Timer(seconds, lambda: signal.pthread_kill(main, signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_plan(rescue):
    interrupt_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        flycrane.plan(rescue, planner="atrrt", max_time=60)
    # Far sooner than the 60 s limit (docs/performance.md has the latency itself).
    assert time.monotonic() - started < 10


def test_ctrl_c_stops_a_bench_and_keeps_the_finished_runs(tmp_path):
    out = tmp_path / "b"
    interrupt_after(1.0)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        flycrane.bench(SLOT, planners=["rrt", "atrrt"], runs=4, max_time=3, out=out, threads=2)
    assert time.monotonic() - started < 2.5, "the runs in flight stop at once"
    kept = (out / "runs.csv").read_text().splitlines()[1:]
    assert all(",rrt," in line for line in kept), "only finished runs are kept"
    # The same call with resume=True finishes what is missing.
    runs = flycrane.bench(SLOT, planners=["rrt", "atrrt"], runs=4, max_time=3, out=out, resume=True)
    assert len(runs) == 8


def test_plans_from_several_threads_agree_with_one(rescue):
    one = [flycrane.plan(rescue, seed=s, max_expansions=2000).waypoints for s in range(1, 5)]
    results = [None] * 4

    def work(k):
        results[k] = flycrane.plan(rescue, seed=k + 1, max_expansions=2000).waypoints

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(one, results):
        assert a.tobytes() == b.tobytes()


# --- type stubs -----------------------------------------------------------------------------


def test_the_stubs_match_the_module_and_catch_a_wrong_call(tmp_path):
    pytest.importorskip("mypy")
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "flycrane._flycrane"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    wrong = tmp_path / "wrong.py"
    wrong.write_text("import flycrane\n"
                     "s = flycrane.Scene.builtin('rescue')\n"
                     "p = flycrane.plan(s, seed='one')\n"
                     "s.evaluatee([])\n")
    r = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", str(wrong)],
                       capture_output=True, text=True, cwd=tmp_path)
    assert 'Argument "seed" to "plan" has incompatible type "str"' in r.stdout, r.stdout
    assert '"Scene" has no attribute "evaluatee"' in r.stdout, r.stdout


def test_threads_race_seeds_and_the_winner_repeats_alone(rescue):
    raced = json.loads(flycrane.plan(rescue, seed=3, threads=2, max_expansions=100000).to_json())
    race = raced["race"]
    assert race["threads"] == 2 and race["winner"] in (0, 1)
    alone = json.loads(
        flycrane.plan(rescue, seed=race["winner_seed"], max_expansions=100000).to_json()
    )
    assert "race" not in alone
    assert alone["waypoints"] == raced["waypoints"]
    with pytest.raises(ValueError, match="threads"):
        flycrane.plan(rescue, threads=0)


def test_a_parameter_the_planner_does_not_read_warns(rescue):
    with pytest.warns(UserWarning, match="temperature_rate: rrt does not read it"):
        flycrane.plan(rescue, planner="rrt", temperature_rate=0.5, max_expansions=200)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        flycrane.plan(rescue, planner="trrt", temperature_rate=0.5, max_expansions=200)

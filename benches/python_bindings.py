"""The Python package's figures (docs/performance.md §Python), against the Rust benchmarks
and the CLI on the same machine. Run with a release wheel installed and a release CLI:

    maturin build --release -o dist && pip install dist/flycrane-*.whl
    cargo build --release
    python benches/python_bindings.py [--seeds 10] [--cli target/release/flycrane]

- evaluate: the 10,000 configurations of benches/model.rs (`evaluate/10k_configurations`),
  repeated to 1,000,000, on one thread (RAYON_NUM_THREADS=1, in a child process) and on all;
- plan: T-RRT on Puzzle, each seed through `flycrane.plan` and through the CLI, planning time
  as each reports it (the path JSON's `stats.time_s`);
- import: `import flycrane` in a fresh interpreter;
- Ctrl-C: from SIGINT to KeyboardInterrupt, in a long `plan` and a long `bench`;
- the wheel's size, where `--wheel` names it.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PRIMES = [2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0]
SPAN = [1.0, 1.0, 1.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0]


def sample(centre, n):
    """benches/model.rs's `sample`, bit for bit."""
    k = np.arange(n, dtype=np.float64)[:, None]
    x = k * np.sqrt(np.array(PRIMES))[None, :]
    return np.asarray(centre)[None, :] + (x - np.floor(x) - 0.5) * np.array(SPAN)[None, :]


def evaluate_rate(repeat=5):
    """Configurations per second of Scene.evaluate on 1,000,000 rows (best of `repeat`)."""
    import flycrane

    scene = flycrane.Scene.from_file(ROOT / "scenes" / "rescue.toml")
    rows = np.tile(sample(scene.start, 10_000), (100, 1))
    best = min(timed(lambda: scene.evaluate(rows)) for _ in range(repeat))
    return len(rows) / best


def timed(f):
    started = time.perf_counter()
    f()
    return time.perf_counter() - started


def child(flag):
    env = dict(os.environ, RAYON_NUM_THREADS="1") if flag == "one" else dict(os.environ)
    out = subprocess.run([sys.executable, __file__, "--child", flag], env=env, check=True,
                         capture_output=True, text=True).stdout
    return float(out.strip().splitlines()[-1])


def plan_times(seeds, cli):
    import flycrane

    scene_file = ROOT / "scenes" / "puzzle.toml"
    scene = flycrane.Scene.from_file(scene_file)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, seeds + 1):
            p = flycrane.plan(scene, planner="trrt", seed=seed)
            out = Path(tmp) / f"{seed}.json"
            subprocess.run([cli, "plan", scene_file, "--seed", str(seed), "--quiet", "--out",
                            out], capture_output=True)
            theirs = json.loads(out.read_text())
            same = json.loads(p.to_json())["waypoints"] == theirs["waypoints"]
            rows.append((seed, p.metrics["time_s"], theirs["stats"]["time_s"], same))
    return rows


def interrupt_latency(call, after=1.0):
    """Seconds from a SIGINT sent `after` seconds into `call()` to its KeyboardInterrupt."""
    import signal
    import threading

    sent = []

    def fire():
        sent.append(time.perf_counter())
        signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)

    threading.Timer(after, fire).start()
    try:
        call()
    except KeyboardInterrupt:
        return time.perf_counter() - sent[0]
    raise AssertionError("the call ended before the signal")


def import_time(repeat=10):
    code = "import time; t = time.perf_counter(); import flycrane; print(time.perf_counter() - t)"
    times = [float(subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                                  text=True).stdout) for _ in range(repeat)]
    return statistics.median(times), min(times)


def main():
    ap = argparse.ArgumentParser(description="the Python package's figures")
    ap.add_argument("--child", choices=["one", "all"])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "flycrane"))
    ap.add_argument("--wheel")
    args = ap.parse_args()
    if args.child:
        print(evaluate_rate())
        return
    print(f"machine: {os.cpu_count()} logical cores; Python {sys.version.split()[0]}")
    one, every = child("one"), child("all")
    print(f"evaluate, 1,000,000 Rescue configurations: {one:,.0f}/s on one thread, "
          f"{every:,.0f}/s on all ({every / one:.2f}x)")
    median, best = import_time()
    print(f"import flycrane: median {median * 1000:.1f} ms, best {best * 1000:.1f} ms")
    if args.wheel:
        print(f"wheel {Path(args.wheel).name}: {Path(args.wheel).stat().st_size / 1e6:.2f} MB")
    import flycrane

    scene = flycrane.Scene.builtin("rescue")
    latencies = [interrupt_latency(lambda: flycrane.plan(scene, planner="atrrt", max_time=60))
                 for _ in range(5)]
    print(f"Ctrl-C in plan(): KeyboardInterrupt after {max(latencies) * 1000:.0f} ms at most "
          f"(5 tries, median {statistics.median(latencies) * 1000:.0f} ms)")
    with tempfile.TemporaryDirectory() as tmp:
        latency = interrupt_latency(lambda: flycrane.bench(
            scene, planners=["atrrt"], runs=4, max_time=60, out=Path(tmp) / "b"))
    print(f"Ctrl-C in bench(): KeyboardInterrupt after {latency * 1000:.0f} ms")
    rows = plan_times(args.seeds, args.cli)
    print("seed  plan() t (s)  CLI t (s)  ratio  same waypoints")
    for seed, mine, theirs, same in rows:
        print(f"{seed:>4}  {mine:>12.3f}  {theirs:>9.3f}  {mine / theirs:>5.3f}  {same}")
    total_mine, total_cli = sum(r[1] for r in rows), sum(r[2] for r in rows)
    print(f"total {total_mine:.3f} s against {total_cli:.3f} s: {total_mine / total_cli:.3f}; "
          f"median ratio {statistics.median(r[1] / r[2] for r in rows):.3f}")


if __name__ == "__main__":
    main()

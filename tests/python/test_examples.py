"""The examples in examples/python run as a user runs them (small sizes), make their figure,
and say so clearly where matplotlib is absent."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "python"
SMALL = {
    "sweep_temperature_rate.py": ["--values", "0.3,1", "--runs", "2", "--max-time", "3"],
    "tree_over_costmap.py": ["--expansions", "2000"],
    "feasibility_map.py": ["--resolution", "60"],
}


def run(name, out, *extra_env):
    env = dict(__import__("os").environ)
    for key, value in extra_env:
        env[key] = value
    return subprocess.run([sys.executable, str(EXAMPLES / name), *SMALL[name], "--out", str(out)],
                          capture_output=True, text=True, env=env, timeout=300)


@pytest.mark.parametrize("name", sorted(SMALL))
def test_each_example_makes_its_figure(tmp_path, name):
    pytest.importorskip("matplotlib")
    out = tmp_path / "figure.png"
    r = run(name, out)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"wrote {out}" in r.stdout


def test_without_matplotlib_an_example_says_why_it_draws_nothing(tmp_path):
    blocker = tmp_path / "block"
    blocker.mkdir()
    (blocker / "matplotlib.py").write_text("raise ImportError('blocked for the test')\n")
    out = tmp_path / "figure.png"
    r = run("feasibility_map.py", out, ("PYTHONPATH", str(blocker)))
    assert r.returncode == 0, r.stderr
    assert "matplotlib is not installed" in r.stdout
    assert "configurations" in r.stdout and not out.exists()

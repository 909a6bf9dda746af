"""What the flight tests share: the flycrane binary, `flycrane fly` run on a scene and path
into a folder, and its CSVs and floats read back as the tests compare them."""

import csv
import json
import os
import struct
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("FLYCRANE_BIN", str(ROOT / "target" / "debug" / "flycrane"))


def fly(out, scene, path, *extra):
    """`flycrane fly SCENE PATH --out OUT EXTRA...`, which must succeed: its result and
    uploads.json."""
    r = subprocess.run([CLI, "fly", str(scene), str(path), "--out", str(out), *extra],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r, json.loads((out / "uploads.json").read_text())


def csv_rows(path):
    """A CSV of numbers: its header and its rows as floats."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [[float(c) for c in r] for r in reader]


def f32(v):
    """`v` rounded to a 32-bit float, as the Crazyflie stores it."""
    return struct.unpack("<f", struct.pack("<f", v))[0]

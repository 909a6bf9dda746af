"""`flycrane fly`'s uploads as cflib packs them (issue 42): every piece of every
robotK_uploadJ.csv goes through cflib's own `Poly4D.pack()` (or `CompressedStart` and
`CompressedSegment`) in a `TrajectoryMemory`, as cflib writes it to a Crazyflie; the bytes fit
the memory, are the size uploads.json says, and unpacked they are our CSV's numbers (to f32,
or to the integer), whose pieces follow robotK.csv within the tolerance.

The CLI is the debug build `cargo test` made (FLYCRANE_BIN overrides). Where cflib is not
installed the tests skip, naming it, except with FLYCRANE_REQUIRE_CFLIB=1 (CI), where they
fail."""

import math
import os
import struct
import subprocess

import pytest

try:
    from cflib.crazyflie.mem import (
        CompressedSegment,
        CompressedStart,
        MemoryElement,
        Poly4D,
        TrajectoryMemory,
    )
except ImportError as e:  # pragma: no cover - which branch depends on the machine
    if os.environ.get("FLYCRANE_REQUIRE_CFLIB") == "1":
        raise
    pytest.skip(f"cflib is not installed ({e}): pip install cflib", allow_module_level=True)

import fly_files
from fly_files import CLI, ROOT, csv_rows, f32
# Puzzle's unsmoothed RRT path, seed 2: a 97 s flight, more than 31 pieces a robot.
SCENE = ROOT / "scenes" / "puzzle.toml"
PATH = ROOT / "tests" / "fixtures" / "puzzle_rrt_2_unsmoothed.json"
TOLERANCE = 0.005


class Captured:
    """cflib's memory handler, replaced: what `TrajectoryMemory.write_data` would send."""

    def __init__(self):
        self.writes = []

    def write(self, mem, addr, data, flush_queue=False):
        self.writes.append((addr, bytes(data)))
        return True


def memory_bytes(trajectory, size):
    """The bytes cflib writes for `trajectory` into a trajectory memory of `size` bytes."""
    handler = Captured()
    mem = TrajectoryMemory(id=1, type=MemoryElement.TYPE_TRAJ, size=size, mem_handler=handler)
    mem.trajectory = trajectory
    written = mem.write_data(lambda *_: None)
    assert len(handler.writes) == 1 and handler.writes[0][0] == 0
    data = handler.writes[0][1]
    assert written == len(data)
    return data


rows = csv_rows


def fly(out, *extra):
    return fly_files.fly(out, SCENE, PATH, *extra)


def horner(coefficients, tau):
    return sum(c * tau**k for k, c in enumerate(coefficients))


def track(out, k):
    """robotK.csv: (t, x, y, z) rows."""
    _, samples = rows(out / f"robot{k}.csv")
    return [(s[0], s[1:4]) for s in samples]


def worst_error(pieces, samples):
    """How far `pieces` ([(duration, position(tau))]) played from 0 stray from `samples`."""
    starts, t = [], 0.0
    for d, _ in pieces:
        starts.append(t)
        t += d
    worst, j = 0.0, 0
    for t, at in samples:
        while j + 1 < len(pieces) and t > starts[j + 1]:
            j += 1
        p = pieces[j][1](t - starts[j])
        worst = max(worst, math.dist(p, at))
    return worst, t


@pytest.mark.parametrize("memory", [4096, 1500])
def test_every_poly4d_piece_packs_with_cflib_into_the_memory(tmp_path, memory):
    r, report = fly(tmp_path, "--memory-bytes", str(memory))
    capacity = memory // 132
    assert report["format"] == "poly4d" and report["memory_bytes"] == memory
    assert report["capacity_pieces"] == capacity
    uploads = report["uploads"]
    assert len(uploads) >= 2, "the long RRT flight needs more than one upload"
    assert "uploads each" in r.stderr and "warning:" in r.stderr
    assert f"at most {capacity} pieces each" in r.stdout
    for k in (1, 2, 3):
        header, whole = rows(tmp_path / f"robot{k}_poly.csv")
        assert header[0] == "Duration" and len(header) == 33
        flown, concatenated = [], []
        for j, upload in enumerate(uploads, start=1):
            entry = upload["robots"][k - 1]
            assert entry["file"] == f"robot{k}_upload{j}.csv"
            header, pieces = rows(tmp_path / entry["file"])
            assert header[0] == "Duration" and len(pieces) == entry["pieces"] <= capacity
            trajectory = [
                Poly4D(p[0], *(Poly4D.Poly(p[1 + 8 * a:9 + 8 * a]) for a in range(4)))
                for p in pieces
            ]
            data = memory_bytes(trajectory, memory)
            assert len(data) == 132 * len(pieces) == entry["bytes"] <= memory
            for n, p in enumerate(pieces):
                packed = struct.unpack_from("<33f", data, 132 * n)
                # cflib's order: x, y, z, yaw (eight each, lowest power first), then the duration.
                ours = [f32(v) for v in p[1:] + p[:1]]
                assert list(packed) == ours, f"robot {k} upload {j} piece {n + 1}"
                coefficients = [packed[8 * a:8 * a + 8] for a in range(3)]
                flown.append((packed[32], lambda tau, c=coefficients: [horner(a, tau) for a in c]))
            concatenated += pieces
        # The uploads, one after the other, are robotK_poly.csv, and flown in f32 numbers they
        # follow robotK.csv within the tolerance to its end.
        assert concatenated == whole
        worst, end = worst_error(flown, track(tmp_path, k))
        assert worst <= TOLERANCE + 1e-5, f"robot {k}: {worst} m off"
        assert abs(sum(d for d, _ in flown) - end) < 1e-4
    # Each upload starts where the one before ended: the hand-over state, written.
    for before, after in zip(uploads, uploads[1:]):
        assert before["t"][1] == after["t"][0]
        assert before["ends_at_rest"] is False and after["starts_at_rest"] is False
        for a, b in zip(before["robots"], after["robots"]):
            assert a["end"] == b["start"]
            assert math.hypot(*b["start"]["velocity"]) > 0
    assert uploads[0]["starts_at_rest"] and uploads[-1]["ends_at_rest"]


def cflib_metres(q, scale=1000):
    """The value to hand cflib for the integer `q` (mm, ms; tenths of a degree with `scale`
    10) it should store: it truncates (`int(v * 1000)`), and q / 1000 * 1000 falls just below
    q for some q (1001, 1003, …)."""
    return 0.0 if q == 0 else (q + math.copysign(0.5, q)) / scale


def bezier(points, u):
    n = len(points) - 1
    return sum(math.comb(n, i) * u**i * (1 - u) ** (n - i) * p for i, p in enumerate(points))


def yaw_track(out, k):
    """robotK.csv: (t, yaw in degrees) rows."""
    _, samples = rows(out / f"robot{k}.csv")
    return [(s[0], [s[10]]) for s in samples]


@pytest.mark.parametrize("yaw", ["fixed", "fixed:-33.3", "along"])
def test_the_compressed_upload_packs_with_cflib_into_the_memory(tmp_path, yaw):
    r, report = fly(tmp_path, "--upload-format", "compressed", "--yaw", yaw)
    curve = yaw == "along"
    piece = 59 if curve else 45
    assert report["format"] == "compressed" and report["capacity_pieces"] == (4096 - 8) // piece
    assert report["yaw_stored"] == ("curve" if curve else "constant")
    uploads = report["uploads"]
    assert len(uploads) == 1, f"{(4096 - 8) // piece} compressed pieces hold the flight"
    assert "warning:" not in r.stderr
    for k in (1, 2, 3):
        entry = uploads[0]["robots"][k - 1]
        header, segments = rows(tmp_path / entry["file"])
        assert header[0] == "duration_ms" and len(header) == 33 and header[25] == "yaw0_decideg"
        segments = [[int(v) for v in s] for s in segments]
        # x, y, z in mm and the yaw in tenths of a degree: cflib takes metres and radians and
        # truncates.
        start = [segments[0][1 + 8 * a] for a in range(4)]
        if not curve:
            assert all(s[25:33] == [start[3]] * 8 for s in segments), "a constant yaw"
        trajectory = [CompressedStart(*(cflib_metres(q) for q in start[:3]),
                                      math.radians(cflib_metres(start[3], 10)))]
        for s in segments:
            axes = [s[1 + 8 * a:9 + 8 * a] for a in range(4)]
            yaw_points = [math.radians(cflib_metres(q, 10)) for q in axes[3][1:]] if curve else []
            trajectory.append(CompressedSegment(
                cflib_metres(s[0]), *([cflib_metres(q) for q in axis[1:]] for axis in axes[:3]),
                yaw_points))
        data = memory_bytes(trajectory, 4096)
        assert len(data) == 8 + piece * len(segments) == entry["bytes"] <= 4096
        assert list(struct.unpack_from("<hhhh", data, 0)) == start
        flown, turned, previous = [], [], start
        for n, s in enumerate(segments):
            axes = [s[1 + 8 * a:9 + 8 * a] for a in range(4)]
            stored = axes if curve else axes[:3]
            types, ms, *points = struct.unpack_from(f"<BH{7 * len(stored)}h", data, 8 + piece * n)
            # x, y and z full 7th-degree Bézier curves (11); yaw too (11) or constant (00).
            assert types == (0b11111111 if curve else 0b00111111) and ms == s[0]
            assert points == [q for axis in stored for q in axis[1:]]
            assert [axis[0] for axis in axes] == previous, "point 0 is the last one's 7"
            previous = [axis[7] for axis in axes]
            curves = [[q / 1000 for q in axis] for axis in axes[:3]]
            d = ms / 1000
            flown.append((d, lambda tau, c=curves, d=d: [bezier(a, tau / d) for a in c]))
            degrees = [q / 10 for q in axes[3]]
            turned.append((d, lambda tau, c=degrees, d=d: [bezier(c, tau / d)]))
        worst, end = worst_error(flown, track(tmp_path, k))
        assert worst <= TOLERANCE, f"robot {k}: {worst} m off"
        assert abs(sum(d for d, _ in flown) - end) <= 0.0005
        worst_yaw, _ = worst_error(turned, yaw_track(tmp_path, k))
        assert worst_yaw <= 1.0 + 1e-6, f"robot {k}: yaw {worst_yaw}° off"


def test_a_memory_too_small_for_one_piece_exits_2_naming_it(tmp_path):
    r = subprocess.run([CLI, "fly", str(SCENE), str(PATH), "--memory-bytes", "131"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2
    assert "--memory-bytes" in r.stderr and "131 bytes" in r.stderr and "132" in r.stderr

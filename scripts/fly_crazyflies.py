#!/usr/bin/env python3
"""Fly `flycrane fly --out DIR`'s trajectories on three Crazyflies with cflib (docs/usage.md
§fly). UNTESTED ON HARDWARE: it is tested against cflib's own classes with the radio link
replaced at the transport (tests/python/test_fly_crazyflies.py), never on robots.

    python3 scripts/fly_crazyflies.py URI1 URI2 URI3 DIR [--dry-run]

URI K flies robot K (robotK_upload*.csv). For each robot: it opens the link, finds the
trajectory memory, writes the upload's pieces there with cflib's `TrajectoryMemory` (the
`Poly4D` or compressed pieces, as uploads.json says) and defines the trajectory with the
high-level commander. Then all three take off vertically to their trajectory's first point
(from where each stands, below it), go there exactly, and start their trajectories back to
back (one `start_trajectory` each, within milliseconds); at the end they land on the floor.

A flight split into several uploads flies them one after the other: each upload must fit in
half of the trajectory memory (`fly --memory-bytes`), the next one is written into the other
half before the hand-over and started at it, and the half just flown takes the one after.
Ctrl-C (or any error after take-off) lands the robots. Exit 0 after the landing, 2 on bad
input (arguments, files), 1 when a link or an upload fails.
"""

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

ROBOTS = 3
# How fast the take-off and landing climb and descend, m/s, and their shortest duration, s.
CLIMB_SPEED = 0.3
SHORTEST_MOVE = 2.0
# How long the robots take to go from the take-off's end to the trajectory's first point, s.
GO_TO_START = 2.0
# How long they hover before the start and after each command, s.
SETTLE = 1.0
# How late a hand-over may start before the script warns, s.
LATE = 0.05


class BadInput(Exception):
    """A bad argument or file: exit 2."""


class FlightFailed(Exception):
    """A link, memory or upload that fails: exit 1."""


def cflib_metres(q, scale=1000):
    """The float to hand cflib for the integer `q` (mm, ms or tenths of a degree) it should
    store: cflib truncates (`int(v * 1000)`), and q / 1000 * 1000 falls just below q for
    some q."""
    return 0.0 if q == 0 else (q + math.copysign(0.5, q)) / scale


def read_rows(path):
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            return header, [[float(c) for c in r] for r in reader if r]
    except (OSError, StopIteration, ValueError) as e:
        raise BadInput(f"{path}: cannot read its pieces ({e})") from e


class Upload:
    """One robot's upload: its pieces, as cflib's trajectory elements, and where it starts."""

    def __init__(self, path, fmt, entry, yaw_curve=True):
        self.path = path
        header, rows = read_rows(path)
        if not rows:
            raise BadInput(f"{path}: no pieces")
        if len(rows) != entry["pieces"]:
            raise BadInput(f"{path}: {len(rows)} pieces where uploads.json says {entry['pieces']}")
        self.pieces = len(rows)
        self.bytes = entry["bytes"]
        if fmt == "poly4d":
            if header[0] != "Duration" or len(header) != 33:
                raise BadInput(f"{path}: not a uav_trajectories CSV (Duration, then 32 coefficients)")
            self.rows = rows
            self.duration = sum(r[0] for r in rows)
            first = rows[0]
            self.start = [first[1], first[9], first[17]]
            self.yaw = first[25]
            last = rows[-1]
            self.end = [sum(c * last[0] ** k for k, c in enumerate(last[1 + 8 * a:9 + 8 * a])) for a in range(3)]
        elif fmt == "compressed":
            if header[0] != "duration_ms" or len(header) != 33:
                raise BadInput(f"{path}: not a compressed upload CSV (duration_ms, then 32 control points)")
            self.rows = [[int(v) for v in r] for r in rows]
            self.duration = sum(r[0] for r in self.rows) / 1000
            first = self.rows[0]
            self.start = [first[1 + 8 * a] / 1000 for a in range(3)]
            self.yaw = math.radians(first[25] / 10)
            self.end = [self.rows[-1][8 + 8 * a] / 1000 for a in range(3)]
        else:
            raise BadInput(f"uploads.json: unknown format {fmt!r} (poly4d or compressed)")
        self.format = fmt
        self.yaw_curve = yaw_curve

    def trajectory(self, mem_module):
        """The pieces as cflib's trajectory elements (from `cflib.crazyflie.mem`)."""
        if self.format == "poly4d":
            return [
                mem_module.Poly4D(r[0], *(mem_module.Poly4D.Poly(r[1 + 8 * a:9 + 8 * a]) for a in range(4)))
                for r in self.rows
            ]
        first = self.rows[0]
        yaw = cflib_metres(first[25], 10)
        out = [mem_module.CompressedStart(*(cflib_metres(first[1 + 8 * a]) for a in range(3)), math.radians(yaw))]
        for r in self.rows:
            axes = [r[1 + 8 * a:9 + 8 * a] for a in range(4)]
            # The yaw's tenths of a degree as radians; none where it is constant (the start's).
            turns = [math.radians(cflib_metres(q, 10)) for q in axes[3][1:]] if self.yaw_curve else []
            out.append(mem_module.CompressedSegment(
                cflib_metres(r[0]), *([cflib_metres(q) for q in axis[1:]] for axis in axes[:3]), turns))
        return out


class Flight:
    """`fly --out DIR`'s uploads: for each upload its time and each robot's pieces."""

    def __init__(self, folder):
        folder = Path(folder)
        report = folder / "uploads.json"
        try:
            data = json.loads(report.read_text())
        except (OSError, ValueError) as e:
            raise BadInput(f"{report}: cannot read it ({e}); give the folder `flycrane fly --out` wrote") from e
        self.format = data.get("format")
        self.memory_bytes = data.get("memory_bytes")
        self.frame = data.get("frame", "")
        uploads = data.get("uploads") or []
        if not uploads:
            raise BadInput(f"{report}: no uploads")
        self.times = []
        self.uploads = []
        for u in uploads:
            robots = u.get("robots") or []
            if len(robots) != ROBOTS:
                raise BadInput(f"{report}: upload {u.get('upload')} has {len(robots)} robots, not {ROBOTS}")
            self.times.append(tuple(u["t"]))
            curve = data.get("yaw_stored", "curve") == "curve"
            self.uploads.append([Upload(folder / r["file"], self.format, r, curve) for r in robots])

    def duration(self):
        return self.times[-1][1] - self.times[0][0]


def trajectory_memory(cf, uri, mem_module):
    mems = cf.mem.get_mems(mem_module.MemoryElement.TYPE_TRAJ)
    if not mems:
        raise FlightFailed(f"{uri}: no trajectory memory (a firmware without the high-level commander?)")
    return mems[0]


class Robot:
    """One Crazyflie: its link, trajectory memory and high-level commander."""

    def __init__(self, number, uri, scf, mem_module):
        self.number = number
        self.uri = uri
        self.scf = scf
        self.cf = scf.cf
        self.mem = trajectory_memory(self.cf, uri, mem_module)
        self.hl = self.cf.high_level_commander
        self.mem_module = mem_module

    def upload(self, upload, slot, half):
        """Write `upload` into memory slot `slot` (0 or 1: the halves) and define trajectory
        `slot + 1` on it."""
        offset = slot * half
        self.mem.trajectory = upload.trajectory(self.mem_module)
        if not self.mem.write_data_sync(start_addr=offset):
            raise FlightFailed(f"{self.uri}: writing {upload.path.name} to the trajectory memory failed")
        kind = (self.hl.TRAJECTORY_TYPE_POLY4D if upload.format == "poly4d"
                else self.hl.TRAJECTORY_TYPE_POLY4D_COMPRESSED)
        self.hl.define_trajectory(slot + 1, offset, upload.pieces, type=kind)


class Clock:
    """The time the flight is timed by (the tests give their own)."""

    now = staticmethod(time.monotonic)
    sleep = staticmethod(time.sleep)


def plan(flight, sizes):
    """Checks that the uploads fit `sizes` (each robot's trajectory memory, bytes): one upload
    in the whole memory, several in half each. Returns the half's size."""
    several = len(flight.uploads) > 1
    for k, size in enumerate(sizes):
        room = size // 2 if several else size
        for j, robots in enumerate(flight.uploads, start=1):
            need = robots[k].bytes
            if need > room:
                how = (f"half its {size}-byte trajectory memory (the flight has {len(flight.uploads)} "
                       f"uploads; run fly with --memory-bytes {size // 2})") if several else \
                    f"its {size}-byte trajectory memory (run fly with --memory-bytes {size})"
                raise BadInput(f"robot {k + 1}: upload {j} takes {need} bytes, more than {how}")
    return min(sizes) // 2 if several else 0


def fly(robots, flight, clock, say, floor=0.0):
    """Uploads, takes off, flies every upload in turn and lands the robots."""
    half = plan(flight, [r.mem.size for r in robots])
    first = flight.uploads[0]
    for r in robots:
        r.upload(first[r.number - 1], 0, half)
        if len(flight.uploads) > 1:
            r.upload(flight.uploads[1][r.number - 1], 1, half)
    n = len(flight.uploads)
    say(f"uploaded {min(2, n)} of {n} upload(s) to each robot")
    flying = False
    try:
        rise = max(first[k].start[2] - floor for k in range(ROBOTS))
        takeoff = max(SHORTEST_MOVE, rise / CLIMB_SPEED)
        for r in robots:
            u = first[r.number - 1]
            r.hl.takeoff(u.start[2], takeoff, yaw=u.yaw)
        flying = True
        say(f"taking off ({takeoff:.1f} s)")
        clock.sleep(takeoff + SETTLE)
        for r in robots:
            u = first[r.number - 1]
            r.hl.go_to(*u.start, u.yaw, GO_TO_START)
        clock.sleep(GO_TO_START + SETTLE)
        start = clock.now()
        for j, (t, uploads) in enumerate(zip(flight.times, flight.uploads)):
            slot = j % 2
            if j > 0:
                due = start + (t[0] - flight.times[0][0])
                late = clock.now() - due
                if late > LATE:
                    # The robots reached the end of the last upload moving, and stopped there.
                    say(f"warning: upload {j + 1} starts {late:.3f} s late (writing it took longer "
                        f"than upload {j} flew): the robots stopped at the hand-over")
                clock.sleep(max(0.0, due - clock.now()))
            for r in robots:
                r.hl.start_trajectory(slot + 1)
            say(f"upload {j + 1}: started at {t[0]:.3f} s of the flight")
            if j > 0 and j + 1 < len(flight.uploads):
                # The half upload j - 1 flew from is free: it takes upload j + 1.
                for r in robots:
                    r.upload(flight.uploads[j + 1][r.number - 1], (j + 1) % 2, half)
        clock.sleep(max(0.0, start + flight.duration() - clock.now()) + SETTLE)
    finally:
        if flying:
            last = flight.uploads[-1]
            height = max(u.end[2] for u in last) - floor
            land = max(SHORTEST_MOVE, height / CLIMB_SPEED)
            for r in robots:
                # Keeping the yaw it has (cflib's default would turn it to 0 on the way down).
                r.hl.land(floor, land, yaw=None)
            say(f"landing ({land:.1f} s)")
            clock.sleep(land + SETTLE)
            for r in robots:
                r.hl.stop()


def describe(flight, uris):
    lines = [f"{len(flight.uploads)} upload(s) in the {flight.format} format, a flight of {flight.duration():.3f} s",
             f"frame: {flight.frame}"]
    for k, uri in enumerate(uris):
        pieces = "+".join(str(u[k].pieces) for u in flight.uploads)
        u = flight.uploads[0][k]
        lines.append(f"robot {k + 1} on {uri}: {pieces} pieces; starts at "
                     f"({u.start[0]:.3f}, {u.start[1]:.3f}, {u.start[2]:.3f}) m, yaw {math.degrees(u.yaw):.1f}°")
    return "\n".join(lines)


def main(argv=None, clock=Clock()):
    parser = argparse.ArgumentParser(
        description="Fly flycrane fly --out DIR on three Crazyflies with cflib (untested on hardware).")
    parser.add_argument("uris", nargs=ROBOTS, metavar="URI", help="robot 1's, 2's and 3's radio URI")
    parser.add_argument("folder", metavar="DIR", help="the folder flycrane fly --out wrote")
    parser.add_argument("--dry-run", action="store_true",
                        help="read and check the files, pack every piece with cflib, connect to nothing")
    parser.add_argument("--floor", type=float, default=0.0, metavar="Z",
                        help="the floor's height in the files' frame, where the robots land (m, default 0)")
    args = parser.parse_args(argv)
    try:
        try:
            from cflib.crazyflie import mem as mem_module
        except ImportError as e:
            raise BadInput(f"cflib is not installed ({e}): pip install cflib") from e
        flight = Flight(args.folder)
        print(describe(flight, args.uris))
        if args.dry_run:
            for j, uploads in enumerate(flight.uploads, start=1):
                for k, u in enumerate(uploads):
                    data = b"".join(e.pack() for e in u.trajectory(mem_module))
                    if len(data) != u.bytes:
                        raise BadInput(f"{u.path}: cflib packs {len(data)} bytes, uploads.json says {u.bytes}")
            print("dry run: every piece packs with cflib; nothing sent")
            return 0
        import cflib.crtp
        from cflib.crazyflie import Crazyflie
        from cflib.crazyflie.syncCrazyflie import SyncCrazyflie
        cflib.crtp.init_drivers()
        links = []
        try:
            for uri in args.uris:
                scf = SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None))
                try:
                    scf.open_link()
                except Exception as e:
                    raise FlightFailed(f"{uri}: cannot connect ({e})") from e
                links.append(scf)
            robots = [Robot(k + 1, uri, scf, mem_module) for k, (uri, scf) in enumerate(zip(args.uris, links))]
            fly(robots, flight, clock, print, floor=args.floor)
        finally:
            for scf in links:
                scf.close_link()
        print("landed")
        return 0
    except BadInput as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the robots were told to land", file=sys.stderr)
        return 130
    except FlightFailed as e:
        print(f"error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

"""scripts/fly_crazyflies.py against cflib's real classes, with no radio (issue 42): the link is
replaced at the transport by a CRTP driver of our own (registered first in `cflib.crtp.CLASSES`,
as cflib's drivers are), which answers as a Crazyflie's firmware does for the connection (the
protocol version, empty log and parameter TOCs, one trajectory memory), keeps what cflib's
`Memory` and `TrajectoryMemory` write into that memory, and records the high-level commander's
packets. Everything above the transport is cflib's own: `Crazyflie`, `SyncCrazyflie`, `Memory`,
`TrajectoryMemory`, `Poly4D`, `HighLevelCommander`.

The test flies `flycrane fly --frame ... --yaw along --takeoff-height ...` output and checks
that the bytes in each fake robot's trajectory memory are our CSV's numbers (as 32-bit floats),
that the trajectories are defined on them, and that the three start commands are sent back to
back (at one time of the flight's clock), between take-off and landing. The script is untested
on hardware. Where cflib is not installed the tests skip, naming it, except with
FLYCRANE_REQUIRE_CFLIB=1 (CI), where they fail."""

import importlib.util
import os
import queue
import struct
import sys
import threading

import pytest

try:
    import cflib.crtp
    from cflib.crtp.crtpdriver import CRTPDriver
    from cflib.crtp.crtpstack import CRTPPacket, CRTPPort
    from cflib.crtp.exceptions import WrongUriType
except ImportError as e:  # pragma: no cover - which branch depends on the machine
    if os.environ.get("FLYCRANE_REQUIRE_CFLIB") == "1":
        raise
    pytest.skip(f"cflib is not installed ({e}): pip install cflib", allow_module_level=True)

import fly_files
from fly_files import CLI, ROOT, csv_rows, f32
SCRIPT = ROOT / "scripts" / "fly_crazyflies.py"
# Open has room to land; Rescue's longer flight needs several small uploads.
OPEN = (ROOT / "scenes" / "open.toml", ROOT / "tests" / "fixtures" / "paths" / "open_trrt_1.json")
RESCUE = (ROOT / "scenes" / "rescue.toml", ROOT / "tests" / "fixtures" / "paths" / "rescue_trrt_1.json")
URIS = [f"radio://0/80/2M/E7E7E7E70{k}" for k in (1, 2, 3)]
TRAJECTORY_MEMORY = 4096
PROTOCOL = 10
TYPE_TRAJ = 0x12

# The high-level commander's commands (the firmware's crtp_commander_high_level.c numbers).
DEFINE_TRAJECTORY, TAKEOFF_2, LAND_2, STOP, GO_TO_2, START_TRAJECTORY_2 = 6, 7, 8, 3, 12, 13


class FakeClock:
    """The flight's clock: sleeping moves it on at once."""

    def __init__(self):
        self.t = 0.0

    def now(self):
        return self.t

    def sleep(self, s):
        self.t += max(0.0, s)


CLOCK = FakeClock()


class Firmware:
    """What one Crazyflie answers over CRTP, as far as the script's connection and flight need."""

    def __init__(self, uri):
        self.uri = uri
        self.memory = bytearray(TRAJECTORY_MEMORY)
        self.written = []  # (address, length)
        self.commands = []  # (flight clock, high-level commander data)
        self.replies = queue.Queue()

    def reply(self, port, channel, data):
        pk = CRTPPacket()
        pk.set_header(port, channel)
        pk.data = bytes(data)
        self.replies.put(pk)

    def receive(self, pk):
        port, ch, data = pk.port, pk.channel, bytes(pk.data)
        if port == CRTPPort.LINKCTRL and ch == 1:  # the source: who is there
            self.reply(port, ch, b"Bitcraze Crazyflie" + bytes(10))
        elif port == CRTPPort.LINKCTRL and ch == 0:  # echo
            self.reply(port, ch, data)
        elif port == CRTPPort.PLATFORM and ch == 1 and data[:1] == b"\x00":
            self.reply(port, ch, bytes([0, PROTOCOL]))
        elif port == CRTPPort.LOGGING and ch == 1 and data[:1] == b"\x05":  # reset logging
            self.reply(port, ch, bytes([5, 0, 0]))
        elif port in (CRTPPort.LOGGING, CRTPPort.PARAM) and ch == 0 and data[:1] == b"\x03":
            self.reply(port, ch, bytes([3]) + struct.pack("<HI", 0, 0x5EED))  # an empty TOC
        elif port == CRTPPort.MEM and ch == 0 and data[:1] == b"\x01":  # how many memories
            self.reply(port, ch, bytes([1, 1]))
        elif port == CRTPPort.MEM and ch == 0 and data[:1] == b"\x02":  # memory 0's details
            self.reply(port, ch, bytes([2, 0, TYPE_TRAJ]) + struct.pack("<I", TRAJECTORY_MEMORY) + bytes(8))
        elif port == CRTPPort.MEM and ch == 2:  # a write
            mem_id, addr = struct.unpack_from("<BI", data)
            chunk = data[5:]
            assert mem_id == 0 and addr + len(chunk) <= TRAJECTORY_MEMORY, (addr, len(chunk))
            self.memory[addr:addr + len(chunk)] = chunk
            self.written.append((addr, len(chunk)))
            self.reply(port, ch, struct.pack("<BIB", mem_id, addr, 0))
        elif port == CRTPPort.SETPOINT_HL:
            self.commands.append((CLOCK.now(), data))


FIRMWARES = {}


class FakeDriver(CRTPDriver):
    """A CRTP link driver whose other end is a `Firmware`, for every radio URI."""

    def __init__(self):
        super().__init__()
        self.needs_resending = False
        self.firmware = None
        self.lock = threading.Lock()

    def connect(self, uri, radio_link_statistics_callback, link_error_callback):
        if not uri.startswith("radio://"):
            raise WrongUriType("not a radio URI")
        self.firmware = FIRMWARES.setdefault(uri, Firmware(uri))

    def send_packet(self, pk):
        with self.lock:
            self.firmware.receive(pk)

    def receive_packet(self, wait=0):
        try:
            return self.firmware.replies.get(timeout=max(wait, 0.001)) if wait != 0 else \
                self.firmware.replies.get_nowait()
        except queue.Empty:
            return None

    def get_status(self):
        return "fake"

    def get_name(self):
        return "fake"

    def scan_interface(self, address=None):
        return []

    def close(self):
        pass


@pytest.fixture
def script(monkeypatch):
    """The script as a module, cflib's drivers list starting with the fake one."""
    FIRMWARES.clear()
    CLOCK.t = 0.0
    monkeypatch.setattr(cflib.crtp, "CLASSES", [FakeDriver])
    spec = importlib.util.spec_from_file_location("fly_crazyflies", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def fly(out, *extra, on=OPEN):
    return fly_files.fly(out, on[0], on[1], *extra)


def rows(path):
    return csv_rows(path)[1]


def commands(firmware, code):
    return [(t, d) for t, d in firmware.commands if d[0] == code]


def test_the_script_uploads_our_pieces_and_starts_the_three_at_once(tmp_path, script):
    _, report = fly(tmp_path, "--frame", "1,2,0,90", "--yaw", "along", "--takeoff-height", "0.6")
    assert len(report["uploads"]) == 1
    assert script.main([*URIS, str(tmp_path)], clock=CLOCK) == 0
    assert sorted(FIRMWARES) == URIS
    starts = []
    for k, uri in enumerate(URIS, start=1):
        fw = FIRMWARES[uri]
        pieces = rows(tmp_path / f"robot{k}_upload1.csv")
        # The memory holds our pieces, packed as cflib's Poly4D (x, y, z, yaw, duration).
        assert fw.written and fw.written[0][0] == 0
        assert sum(n for _, n in fw.written) == 132 * len(pieces)
        for n, p in enumerate(pieces):
            packed = struct.unpack_from("<33f", fw.memory, 132 * n)
            assert list(packed) == [f32(v) for v in p[1:] + p[:1]], f"robot {k} piece {n + 1}"
        # Yaw along the motion: the pieces' yaw is not all 0.
        assert any(abs(c) > 1e-3 for p in pieces for c in p[25:33])
        # The trajectory is defined on them: id 1, in memory, Poly4D, offset 0, every piece.
        [(_, define)] = commands(fw, DEFINE_TRAJECTORY)
        assert struct.unpack("<BBBBIB", define) == (DEFINE_TRAJECTORY, 1, 1, 0, 0, len(pieces))
        # Take-off to the trajectory's first point, with its yaw; then the start; then landing.
        [(t_up, takeoff)] = commands(fw, TAKEOFF_2)
        _, _, height, yaw, _, _ = struct.unpack("<BBff?f", takeoff)
        assert abs(height - pieces[0][17]) < 1e-6 and abs(yaw - pieces[0][25]) < 1e-6
        [(t_go, go_to)] = commands(fw, GO_TO_2)
        assert struct.unpack("<BBBBfffff", go_to)[4:7] == tuple(f32(pieces[0][c]) for c in (1, 9, 17))
        [(t_start, start)] = commands(fw, START_TRAJECTORY_2)
        assert struct.unpack("<BBBBBBf", start) == (START_TRAJECTORY_2, 0, 0, 0, 0, 1, 1.0)
        [(t_land, land)] = commands(fw, LAND_2)
        # Down to the floor, keeping the yaw it has.
        assert struct.unpack("<BBff?f", land)[2:5] == (0.0, 0.0, True)
        assert commands(fw, STOP) and t_up < t_go < t_start < t_land
        # The landing waits for the whole flight.
        assert t_land - t_start >= sum(p[0] for p in pieces)
        starts.append(t_start)
    # All three started at one time.
    assert max(starts) - min(starts) == 0.0


def test_a_flight_of_several_uploads_flies_them_from_the_two_halves(tmp_path, script):
    _, report = fly(tmp_path, "--memory-bytes", "396", on=RESCUE)
    uploads = report["uploads"]
    assert len(uploads) >= 3, "the test needs three uploads or more"
    assert script.main([*URIS, str(tmp_path)], clock=CLOCK) == 0
    half = TRAJECTORY_MEMORY // 2
    for k, uri in enumerate(URIS, start=1):
        fw = FIRMWARES[uri]
        defines = [struct.unpack("<BBBBIB", d) for _, d in commands(fw, DEFINE_TRAJECTORY)]
        assert [(d[1], d[4]) for d in defines] == [(j % 2 + 1, j % 2 * half) for j in range(len(uploads))]
        starts = commands(fw, START_TRAJECTORY_2)
        assert [struct.unpack("<BBBBBBf", s)[5] for _, s in starts] == [j % 2 + 1 for j in range(len(uploads))]
        # Each upload started at its time of the flight after the first.
        t0 = starts[0][0]
        for (t, _), u in zip(starts, uploads):
            assert abs((t - t0) - (u["t"][0] - uploads[0]["t"][0])) < 1e-9
        # The last upload is in its half of the memory as our CSV says.
        j = len(uploads) - 1
        pieces = rows(tmp_path / f"robot{k}_upload{j + 1}.csv")
        for n, p in enumerate(pieces):
            packed = struct.unpack_from("<33f", fw.memory, (j % 2) * half + 132 * n)
            assert list(packed) == [f32(v) for v in p[1:] + p[:1]]


def test_bad_input_exits_2_naming_it(tmp_path, script, capsys, monkeypatch):
    assert script.main([*URIS, str(tmp_path)], clock=CLOCK) == 2
    assert "uploads.json" in capsys.readouterr().err
    fly(tmp_path, "--memory-bytes", "660", on=RESCUE)
    # Robots of 1000 bytes: uploads of 660 do not fit twice.
    monkeypatch.setattr(sys.modules[__name__], "TRAJECTORY_MEMORY", 1000)
    assert script.main([*URIS, str(tmp_path)], clock=CLOCK) == 2
    err = capsys.readouterr().err
    assert "--memory-bytes 500" in err and "660 bytes" in err, err
    assert not any(fw.commands for fw in FIRMWARES.values()), "nothing flown"
    with pytest.raises(SystemExit) as e:
        script.main(URIS[:2] + [str(tmp_path)], clock=CLOCK)
    assert e.value.code == 2


def test_a_dry_run_packs_every_piece_and_sends_nothing(tmp_path, script, capsys):
    fly(tmp_path, "--upload-format", "compressed", "--yaw", "fixed:30")
    assert script.main([*URIS, str(tmp_path), "--dry-run"], clock=CLOCK) == 0
    out = capsys.readouterr().out
    assert "dry run" in out and "yaw 30.0°" in out
    assert not FIRMWARES


def test_a_compressed_upload_lands_in_memory_as_our_integers(tmp_path, script):
    _, report = fly(tmp_path, "--upload-format", "compressed", "--yaw", "fixed:-45", "--takeoff-height", "0.6")
    assert script.main([*URIS, str(tmp_path)], clock=CLOCK) == 0
    for k, uri in enumerate(URIS, start=1):
        fw = FIRMWARES[uri]
        segments = [[int(v) for v in r] for r in rows(tmp_path / f"robot{k}_upload1.csv")]
        entry = report["uploads"][0]["robots"][k - 1]
        assert sum(n for _, n in fw.written) == entry["bytes"] == 8 + 45 * len(segments)
        start = [segments[0][1 + 8 * a] for a in range(3)] + [segments[0][25]]
        assert list(struct.unpack_from("<hhhh", fw.memory, 0)) == start
        assert start[3] == -450
        for n, s in enumerate(segments):
            types, ms, *points = struct.unpack_from("<BH21h", fw.memory, 8 + 45 * n)
            axes = [s[1 + 8 * a:9 + 8 * a] for a in range(3)]
            assert (types, ms, points) == (0b00111111, s[0], [q for a in axes for q in a[1:]])
        [(_, define)] = commands(fw, DEFINE_TRAJECTORY)
        assert struct.unpack("<BBBBIB", define) == (DEFINE_TRAJECTORY, 1, 1, 1, 0, len(segments))
        [(_, takeoff)] = commands(fw, TAKEOFF_2)
        assert abs(struct.unpack("<BBff?f", takeoff)[3] + 0.25 * 3.141592653589793) < 1e-3

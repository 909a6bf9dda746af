#!/usr/bin/env python3
"""Headless-browser driver for the flycrane web build (wasm32 + WebGL2 or WebGPU).

Serves a static dist folder (index.html, flycrane.js, flycrane_bg.wasm) on
127.0.0.1, starts chromedriver, drives Debian's headless Chromium (WebGL2 on
SwiftShader; with --webgpu, WebGPU on SwiftShader too) through the W3C WebDriver
HTTP protocol with the standard library only, and writes OUTDIR/result.json,
OUTDIR/screenshot.png and the page's downloads in OUTDIR/downloads/.

    python3 tests/web/drive.py --dist DIR --out OUTDIR \
        [--query '?scene=ridges&planner=trrt&seed=3'] \
        [--mode interactive|determinism|slice|downloads] [--webgpu] [--timeout S]
        [--verbose]

The harness does not judge the page: it records what the page published in
#flycrane-status, #flycrane-widgets and window.flycraneErrors, and a Rust test
checks result.json.  Exit status: 0 when the script ran to the end (whatever
the page did), 1 when the harness itself failed (missing chromedriver/chromium,
page never published a status, hard timeout).  See tests/web/README.md.
"""
import argparse, base64, functools, http.server, json, os, shutil, signal
import socket, subprocess, sys, tempfile, threading, time, urllib.error, urllib.request

CHROME_ARGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu-sandbox", "--disable-dev-shm-usage",
    "--disable-background-networking", "--disable-component-update", "--no-first-run",
    "--disable-sync", "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist", "--window-size=1280,800",
] + os.environ.get("FLYCRANE_CHROME_ARGS", "").split()
# WebGPU on SwiftShader: Chromium 156 gives an adapter with --enable-unsafe-webgpu, but
# presents a WebGPU canvas only where its compositor runs on (SwiftShader's) Vulkan too;
# without the last two the device is lost at the first frame ("Could not find
# SharedImageBackingFactory ... WebgpuSwapChainTexture" in Chromium's log).
WEBGPU_ARGS = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader"]
READ_JS = """const g = id => { const e = document.getElementById(id); return e ? e.textContent : null; };
return [g('flycrane-status'), g('flycrane-widgets')];"""
WEBGL_JS = """const gl = document.createElement('canvas').getContext('webgl2');
if (!gl) return {webgl2: false};
const e = gl.getExtension('WEBGL_debug_renderer_info');
return {webgl2: true, version: gl.getParameter(gl.VERSION),
        renderer: gl.getParameter(e ? e.UNMASKED_RENDERER_WEBGL : gl.RENDERER),
        inner: [innerWidth, innerHeight], dpr: devicePixelRatio};"""


class HarnessError(Exception):
    """The harness (not the page) failed: exit 1."""


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def serve(dist, verbose):
    """Serve `dist` from a daemon thread; returns (server, base_url)."""
    class Handler(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                          ".wasm": "application/wasm", ".js": "text/javascript"}

        def do_GET(self):
            # no favicon in dist: answer 204 so the console log has no spurious 404
            if self.path == "/favicon.ico" and not os.path.exists(os.path.join(dist, "favicon.ico")):
                self.send_response(204)
                self.end_headers()
                return
            super().do_GET()

        def end_headers(self):
            self.send_header("Cache-Control", "no-store")
            super().end_headers()

        def log_message(self, *a):
            if verbose:
                super().log_message(*a)

    class Server(http.server.ThreadingHTTPServer):
        daemon_threads = True

        def handle_error(self, request, client_address):
            if verbose:
                super().handle_error(request, client_address)

    srv = Server(("127.0.0.1", 0), functools.partial(Handler, directory=dist))
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv, "http://127.0.0.1:%d/" % srv.server_address[1]


class WebDriver:
    """Minimal W3C WebDriver client (urllib + json)."""

    def __init__(self, base):
        self.base, self.sid = base, None

    def call(self, method, path, body=None, timeout=30):
        data = None if body is None else json.dumps(body).encode()
        url = self.base + (path if self.sid is None else path.replace("{s}", self.sid))
        req = urllib.request.Request(url, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read() or b"{}").get("value")
        except urllib.error.HTTPError as e:
            try:
                v = json.loads(e.read()).get("value", {})
            except ValueError:
                v = {}
            raise HarnessError("%s %s: HTTP %d %s: %s" % (method, path, e.code, v.get("error"),
                                                          str(v.get("message", ""))[:300]))

    def js(self, script, *args):
        return self.call("POST", "/session/{s}/execute/sync", {"script": script, "args": list(args)})

    def pointer(self, steps):
        self.call("POST", "/session/{s}/actions", {"actions": [{
            "type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"},
            "actions": steps}]})
        self.call("DELETE", "/session/{s}/actions")


def descendants(pid):
    """Pids of all descendants of `pid` (read from /proc)."""
    kids = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open("/proc/%s/stat" % d) as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
                kids.setdefault(ppid, []).append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    out, todo = [], [pid]
    while todo:
        for k in kids.get(todo.pop(), []):
            out.append(k)
            todo.append(k)
    return out


class Harness:
    def __init__(self, args):
        self.a, self.t0 = args, time.monotonic()
        self.downloads = os.path.abspath(os.path.join(args.out, "downloads"))
        self.statuses, self.widgets = [], []
        self.result = {"mode": args.mode, "harness_ok": False, "harness_error": None}

    def now(self):
        return round(time.monotonic() - self.t0, 3)

    # ---- setup -----------------------------------------------------------
    def start(self, tmp):
        chromedriver = shutil.which("chromedriver")
        if not chromedriver:
            raise HarnessError("chromedriver not found: apt-get install -y chromium-driver")
        chromium = shutil.which("chromium") or shutil.which("chromium-browser")
        if not chromium:
            raise HarnessError("chromium not found: apt-get install -y chromium")
        self.srv, base = serve(os.path.abspath(self.a.dist), self.a.verbose)
        self.result["url"] = base + "index.html" + self.a.query
        port = free_port()
        self.cd_log = os.path.join(tmp, "chromedriver.log")
        self.cd = subprocess.Popen(
            [chromedriver, "--port=%d" % port, "--log-path=" + self.cd_log]
            + (["--verbose"] if self.a.verbose else []),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        self.wd = WebDriver("http://127.0.0.1:%d" % port)
        for _ in range(100):
            try:
                if self.wd.call("GET", "/status", timeout=2).get("ready"):
                    break
            except (OSError, HarnessError):
                pass
            if self.cd.poll() is not None:
                raise HarnessError("chromedriver exited with %s" % self.cd.returncode)
            time.sleep(0.1)
        else:
            raise HarnessError("chromedriver did not become ready")
        caps = {"browserName": "chrome", "pageLoadStrategy": "normal",
                "goog:loggingPrefs": {"browser": "ALL"},
                "goog:chromeOptions": {"binary": chromium, "args": CHROME_ARGS + [
                    "--user-data-dir=" + os.path.join(tmp, "profile")]
                    + (WEBGPU_ARGS if self.a.webgpu else []),
                    "prefs": {"download.default_directory": self.downloads,
                              "download.prompt_for_download": False}}}
        v = self.wd.call("POST", "/session", {"capabilities": {"alwaysMatch": caps}}, timeout=60)
        self.wd.sid = v["sessionId"]
        self.result["browser"] = {"version": v["capabilities"].get("browserVersion"),
                                  "chromedriver": v["capabilities"].get("chrome", {})
                                  .get("chromedriverVersion", "").split(" ")[0]}
        self.wd.call("POST", "/session/{s}/timeouts",
                     {"pageLoad": int(self.a.timeout * 1000), "script": 10000})

    def stop(self):
        wd, cd = getattr(self, "wd", None), getattr(self, "cd", None)
        if wd and wd.sid:
            try:
                wd.call("DELETE", "/session/{s}", timeout=10)
            except (OSError, HarnessError):
                pass
        if cd:
            pids = descendants(cd.pid)
            for sig in (signal.SIGTERM, signal.SIGKILL):
                for p in [cd.pid] + pids:
                    try:
                        os.kill(p, sig)
                    except OSError:
                        pass
                try:
                    os.killpg(cd.pid, sig)
                except OSError:
                    pass
                try:
                    cd.wait(timeout=3)
                except subprocess.TimeoutExpired:
                    pass
        if getattr(self, "srv", None):
            self.srv.shutdown()
            self.srv.server_close()

    # ---- page access -----------------------------------------------------
    def read(self, phase=None):
        """Read status and widgets; record the status (with `phase`) when valid."""
        raw_s, raw_w = self.wd.js(READ_JS)
        status = None
        try:
            status = json.loads(raw_s) if raw_s else None
        except ValueError:
            pass
        try:
            self.widgets = json.loads(raw_w) if raw_w else self.widgets
        except ValueError:
            pass
        if isinstance(status, dict):
            self.statuses.append({"t": self.now(), "phase": phase, "status": status})
            return status
        return None

    def sample(self, phase, seconds, until=None):
        """Poll every 100 ms for `seconds` (or until `until(status)`); return samples."""
        out, end = [], min(time.monotonic() + seconds, self.deadline)
        while time.monotonic() < end:
            s = self.read(phase)
            if s is not None:
                out.append({"t": self.now(), "status": s})
                if until and until(s):
                    break
            time.sleep(0.1)
        return out

    def find(self, name, wait=15.0, role=None):
        """Widget whose label is, starts with or contains `name` (case-insensitive), of
        AccessKit role `role` where given (a slider's name is also a label of its own),
        waiting up to `wait` s for it to appear (a slow page shows a click's effect frames
        later)."""
        n = name.lower()
        deadline = time.monotonic() + wait
        while True:
            for test in (lambda l: l == n, lambda l: l.startswith(n), lambda l: n in l):
                for w in self.widgets:
                    if (isinstance(w, dict) and (role is None or w.get("role") == role)
                            and test(str(w.get("label", "")).strip().lower())):
                        return w
            if time.monotonic() >= deadline:
                break
            time.sleep(0.1)
            self.read()
        print("drive.py: no widget %r; labels seen: %s" % (
            name, [w.get("label") for w in self.widgets if isinstance(w, dict)]), file=sys.stderr)
        self.result.setdefault("missing_widgets", []).append(name)
        return None

    def viewport(self, x, y):
        sx, sy = self.wd.js("return [scrollX, scrollY];")
        return int(round(x - sx)), int(round(y - sy))

    def scroll_into_view(self, name, w):
        """Wheels the panel under the widget until it is inside the window (the side panel
        scrolls); the widget as it then is."""
        for _ in range(10):
            x, y, ww, h = w["rect"]
            height = self.wd.js("return innerHeight;")
            if 0 <= y and y + h <= height:
                return w
            # egui scrolls what is under the pointer: it must have moved there first.
            self.wd.pointer([{"type": "pointerMove", "duration": 0, "x": int(x + ww / 2),
                              "y": int(height / 2), "origin": "viewport"}])
            self.wd.call("POST", "/session/{s}/actions", {"actions": [{
                "type": "wheel", "id": "wheel", "actions": [{
                    "type": "scroll", "x": int(x + ww / 2), "y": int(height / 2),
                    "deltaX": 0, "deltaY": int(y + h / 2 - height / 2), "origin": "viewport"}]}]})
            self.wd.call("DELETE", "/session/{s}/actions")
            time.sleep(1.0)
            self.read()
            w = self.find(name) or w
        return w

    def click(self, name):
        w = self.find(name)
        if not w:
            return False
        w = self.scroll_into_view(name, w)
        x, y, ww, h = w["rect"]
        cx, cy = self.viewport(x + ww / 2, y + h / 2)
        self.wd.pointer([{"type": "pointerMove", "duration": 0, "x": cx, "y": cy, "origin": "viewport"},
                         {"type": "pointerDown", "button": 0}, {"type": "pause", "duration": 50},
                         {"type": "pointerUp", "button": 0}])
        self.result["clicked"][name] = w["rect"]
        return True

    def drag_slider(self, name, fraction=0.3):
        w = self.find(name, role="Slider")
        if not w:
            return False
        x, y, ww, h = w["rect"]
        lo, hi, v = w.get("min"), w.get("max"), w.get("value")
        f = 0.1   # handle position along the rail, from value/min/max when known
        if all(isinstance(q, (int, float)) for q in (lo, hi, v)) and hi > lo:
            f = min(max((v - lo) / (hi - lo), 0.02), 0.98)
        x0 = x + f * ww
        x1 = min(x0 + fraction * ww, x + ww - 2)
        (sx, sy), (ex, _) = self.viewport(x0, y + h / 2), self.viewport(x1, y + h / 2)
        self.wd.pointer([{"type": "pointerMove", "duration": 0, "x": sx, "y": sy, "origin": "viewport"},
                         {"type": "pointerDown", "button": 0}, {"type": "pause", "duration": 50},
                         {"type": "pointerMove", "duration": 300, "x": ex, "y": sy, "origin": "viewport"},
                         {"type": "pause", "duration": 50}, {"type": "pointerUp", "button": 0}])
        self.result["clicked"][name] = w["rect"]
        self.result["drag"] = {"from": [sx, sy], "to": [ex, sy]}
        return True

    # ---- modes -----------------------------------------------------------
    def load(self):
        self.deadline = time.monotonic() + self.a.timeout
        nav = time.monotonic()
        self.wd.call("POST", "/session/{s}/url", {"url": self.result["url"]},
                     timeout=self.a.timeout + 10)
        self.result["harness_load_s"] = round(time.monotonic() - nav, 3)
        first = self.sample("load", self.a.timeout, until=lambda s: (s.get("frame") or 0) >= 1)
        if not first or (first[-1]["status"].get("frame") or 0) < 1:
            raise HarnessError("page never published a status with frame >= 1 in %ss" % self.a.timeout)
        st = first[-1]["status"]
        self.result["load_to_first_frame_ms"] = st.get("first_frame_ms")
        self.result["harness_first_frame_s"] = round(time.monotonic() - nav, 3)
        try:
            self.result["webgl2"] = self.wd.js(WEBGL_JS)
        except HarnessError as e:
            self.result["webgl2"] = {"error": str(e)}

    def determinism(self):
        done = lambda s: bool(s.get("runs")) and all(
            r.get("finished") is not None for r in s["runs"])
        got = self.sample("wait_finished", self.a.timeout, until=done)
        final = got[-1]["status"] if got else self.statuses[-1]["status"]
        self.result["all_finished"] = done(final)
        self.result["final"] = final
        if self.a.idle > 0:
            idle = self.sample("idle", self.a.idle)
            if len(idle) >= 2 and idle[-1]["t"] > idle[0]["t"]:
                frames = idle[-1]["status"].get("frame", 0) - idle[0]["status"].get("frame", 0)
                self.result["fps_idle"] = frames / (idle[-1]["t"] - idle[0]["t"])

    def interactive(self):
        ph, r = self.result["phases"], self.result
        nodes = lambda s: ((s.get("runs") or [{}])[0].get("nodes") or 0)
        hist = []

        frames = []

        def grows(s):
            # One count a frame: a slow page rewrites its status about once a second.
            if not frames or s.get("frame") != frames[-1]:
                frames.append(s.get("frame"))
                hist.append(nodes(s))
            return len(hist) >= 3 and 1 < hist[-3] < hist[-2] < hist[-1]
        self.sample("wait_grow", self.a.timeout, until=grows)
        r["grew"] = len(hist) >= 3 and 1 < hist[-3] < hist[-2] < hist[-1]
        pick = lambda xs: [{"t": x["t"], "nodes": nodes(x["status"]), "frame": x["status"].get("frame"),
                            "expansions": (x["status"].get("runs") or [{}])[0].get("expansions")}
                           for x in xs]
        ph["grow"] = pick(self.sample("grow", 2.0))
        running = lambda s: bool((s.get("runs") or [{}])[0].get("running"))
        ph["before_step"] = self.read("before_step")
        r["step_clicked"] = self.click("Step")
        # A slow page (a software rasteriser) shows a click's effect frames later: wait for it.
        self.sample("wait_paused", 15.0, until=lambda s: not running(s))
        ph["after_step"] = self.read("after_step")
        ph["paused"] = pick(self.sample("paused", 1.0))
        r["run_clicked"] = self.click("Run")
        self.sample("wait_running", 15.0, until=running)
        run = self.sample("run", 3.0)
        ph["run"] = pick(run)
        if len(run) >= 2 and run[-1]["t"] > run[0]["t"]:
            f0, f1 = run[0]["status"].get("frame") or 0, run[-1]["status"].get("frame") or 0
            r["fps_while_planning"] = round((f1 - f0) / (run[-1]["t"] - run[0]["t"]), 2)
            fps = [x["status"].get("fps") for x in run if isinstance(x["status"].get("fps"), (int, float))]
            r["page_fps_mean"] = round(sum(fps) / len(fps), 2) if fps else None
        before = self.read("slider_before")
        ph["slider_before"] = before and before.get("parameters")
        r["slider_dragged"] = self.drag_slider("T_rate")
        rate = lambda s: (s.get("parameters") or {}).get("temperature_rate")
        was = rate(before or {})
        self.sample("wait_slider", 15.0, until=lambda s: rate(s) != was)
        after = self.read("slider_after")
        ph["slider_after"] = after and after.get("parameters")
        if self.a.open_scene:
            self.open_scene(self.a.open_scene)
        r["final"] = self.statuses[-1]["status"] if self.statuses else None

    def slice(self):
        """Opens the FlyCrane side panel's "Cost slice" section and waits for the slice's
        read-out ("N × N cells, …% feasible, … ms"), computed on the page between frames."""
        r = self.result
        r["slice_clicked"] = self.click("Cost slice")
        started = time.monotonic()
        cells = lambda: next((w.get("label") for w in self.widgets if isinstance(w, dict)
                              and "cells," in str(w.get("label", ""))), None)
        self.sample("wait_slice", self.a.timeout, until=lambda s: cells() is not None)
        r["slice_label"] = cells()
        r["slice_wait_s"] = round(time.monotonic() - started, 2)
        r["final"] = self.statuses[-1]["status"] if self.statuses else None

    def download(self, button, pattern):
        """Clicks `button` and waits for a finished download whose name matches `pattern`
        (a regular expression) in the browser's download folder: its name and bytes."""
        import re
        listed = lambda: set(os.listdir(self.downloads)) if os.path.isdir(self.downloads) else set()
        before = listed()
        clicked = self.click(button)
        found, end = None, time.monotonic() + self.a.timeout
        while clicked and found is None and time.monotonic() < end:
            self.read("wait_" + button)
            found = next((n for n in listed() - before if re.fullmatch(pattern, n)), None)
            time.sleep(0.2)
        size = os.path.getsize(os.path.join(self.downloads, found)) if found else None
        # The panel's note shows from the frame after the click's.
        noted = lambda: any(isinstance(w, dict) and str(w.get("label", "")).startswith(
            "downloaded %s " % found) for w in self.widgets)
        if found:
            self.sample("wait_note", 15.0, until=lambda s: noted())
        return {"clicked": clicked, "file": found, "bytes": size, "noted": noted()}

    def downloads_mode(self):
        """Waits for a path, then takes a screenshot and saves the path with the side
        panel's buttons: the browser's downloads, and the notes the panel shows."""
        r = self.result
        has_path = lambda s: any(x.get("best_cost") is not None for x in s.get("runs") or [])
        self.sample("wait_path", self.a.timeout, until=has_path)
        r["screenshot_download"] = self.download("Screenshot", r"flycrane-\d+\.png")
        r["path_download"] = self.download("save path", r"path\.json")
        r["notes"] = [w.get("label") for w in self.widgets if isinstance(w, dict)
                      and str(w.get("label", "")).startswith("downloaded ")]
        r["final"] = self.statuses[-1]["status"] if self.statuses else None

    def open_scene(self, path):
        """Hands the file at `path` to the page as a user's pick would, then records the
        status once the scene changed or an error shows."""
        with open(path, encoding="utf-8") as f:
            text = f.read()
        name = os.path.basename(path)
        before = self.read() or {}
        self.wd.js("import('./flycrane.js').then(m => m.open_scene(arguments[0], arguments[1]));",
                   name, text)
        changed = lambda s: s.get("error") != before.get("error") or s.get("source") != before.get("source")
        got = self.sample("opened", 15.0, until=changed)
        self.result["opened"] = {"file": name, "status": got[-1]["status"] if got else None}

    def console(self):
        for path in ("/session/{s}/se/log", "/session/{s}/log"):
            try:
                self.result["console"] = self.wd.call("POST", path, {"type": "browser"})
                self.result["console_endpoint"] = path.replace("{s}", "ID")
                return
            except HarnessError as e:
                self.result.setdefault("console_endpoint_errors", []).append(str(e))
        self.result["console"], self.result["console_endpoint"] = None, None

    def run(self):
        self.result.update(phases={}, clicked={})
        self.load()
        getattr(self, {"downloads": "downloads_mode"}.get(self.a.mode, self.a.mode))()
        try:
            self.result["errors"] = self.wd.js("return window.flycraneErrors || null;")
        except HarnessError as e:
            self.result["errors"] = ["<harness could not read window.flycraneErrors: %s>" % e]
        self.console()
        png = base64.b64decode(self.wd.call("GET", "/session/{s}/screenshot"))
        with open(os.path.join(self.a.out, "screenshot.png"), "wb") as f:
            f.write(png)
        self.result["screenshot_bytes"] = len(png)
        self.result["harness_ok"] = True


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dist", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--query", default=None)
    p.add_argument("--mode", choices=("interactive", "determinism", "slice", "downloads"),
                   default="interactive")
    p.add_argument("--webgpu", action="store_true",
                   help="give the browser WebGPU (SwiftShader's, --enable-unsafe-webgpu)")
    p.add_argument("--timeout", type=float, default=None,
                   help="seconds for loading and for each wait (default 60; determinism 120)")
    p.add_argument("--verbose", action="store_true")
    p.add_argument("--open-scene", default=None,
                   help="interactive mode: at the end, hand this scene file to the page")
    p.add_argument("--idle", type=float, default=0.0,
                   help="determinism mode: then sample the page this long, for its frame rate")
    a = p.parse_args()
    if a.query is None:
        a.query = "?scene=ridges&planner=trrt&seed=3"
    if a.query and not a.query.startswith("?"):
        a.query = "?" + a.query
    if a.timeout is None:
        a.timeout = 120.0 if a.mode == "determinism" else 60.0
    if not os.path.isfile(os.path.join(a.dist, "index.html")):
        print("drive.py: %s has no index.html" % a.dist, file=sys.stderr)
        return 1
    os.makedirs(a.out, exist_ok=True)

    def watchdog(signum, _):
        raise HarnessError("hard timeout (%ds) reached" % hard if signum == signal.SIGALRM
                           else "killed by signal %d" % signum)
    hard = int(a.timeout * 3 + 60)   # load + wait + fixed-length phases, with margin
    signal.signal(signal.SIGALRM, watchdog)
    signal.signal(signal.SIGTERM, watchdog)
    signal.alarm(hard)
    h, tmp, rc = Harness(a), tempfile.mkdtemp(prefix="flycrane-web-"), 0
    try:
        h.start(tmp)
        h.run()
    except (HarnessError, OSError, KeyError, TypeError, ValueError) as e:
        h.result["harness_error"] = "%s: %s" % (type(e).__name__, e)
        print("drive.py: harness failed: %s" % h.result["harness_error"], file=sys.stderr)
        log = getattr(h, "cd_log", None)
        if log and os.path.exists(log):
            with open(log, errors="replace") as f:
                print("--- chromedriver log tail ---\n" + "".join(f.readlines()[-15:]), file=sys.stderr)
        rc = 1
    finally:
        signal.alarm(0)
        h.stop()
        h.result.update(wall_s=h.now(), statuses=h.statuses, widgets=h.widgets)
        with open(os.path.join(a.out, "result.json"), "w") as f:
            json.dump(h.result, f, indent=1)
        shutil.rmtree(tmp, ignore_errors=True)
    return rc


if __name__ == "__main__":
    sys.exit(main())

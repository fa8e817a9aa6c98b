#!/usr/bin/python3
"""gaitforge-view in a real browser: Debian's headless chromium (SwiftShader WebGL) opens the page
against a live gaitforge-server with one robot and against a monitor log, and the test checks
both the screenshot (the field is drawn; the robot's pixels are where the page says the robot
is) and the state the page reports (window.gaitforgeState); and against a trial run by
gaitforge-trial (its monitor log, its trace with ZMP and CoP columns added here, its fitness):
the overlays are drawn where the page says and aligned with the replay on gt_time_s.

chromium is driven over its DevTools pipe (--remote-debugging-pipe: JSON messages ending in a
NUL byte on file descriptors 3 and 4), so the screenshot and the state are taken from the same
page load, and every wait is for a condition, not a fixed time. Exits 77 (a ctest skip) only
when chromium is not installed.

usage: browser_test.py VIEW_PROGRAM SERVER_PROGRAM TRIAL_PROGRAM LOG_FILE GAIT_FILE
"""
import base64
import csv
import fcntl
import io
import json
import math
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

from PIL import Image

SKIP = 77
# Generous: a loaded 2-core machine renders the first SwiftShader frame in seconds.
WAIT_S = 90.0
WINDOW = (800, 600)
BEAM = (-5.0, 2.0)  # where the live robot is placed, metres


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


def start_listening(command, pattern):
    """Starts a program that prints `listening key=port ...` and returns it with the ports."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = process.stdout.readline()
    check(line.startswith(pattern), f"{command[0]} printed {line!r}, not '{pattern}...'")
    ports = dict(word.split("=") for word in line.split()[1:])
    return process, {key: int(value) for key, value in ports.items()}


class Robot:
    """One NAO on the agent port, beamed to BEAM, answering every percept until closed."""

    def __init__(self, port):
        self.socket = socket.create_connection(("127.0.0.1", port), timeout=WAIT_S)
        self.send("(scene rsg/agent/nao/nao.rsg)")
        self.percepts = 0
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def send(self, text):
        data = text.encode()
        self.socket.sendall(struct.pack(">I", len(data)) + data)

    def receive(self):
        header = self.socket.recv(4, socket.MSG_WAITALL)
        if len(header) < 4:
            return False
        length = struct.unpack(">I", header)[0]
        return len(self.socket.recv(length, socket.MSG_WAITALL)) == length

    def run(self):
        try:
            while self.receive():
                self.percepts += 1
                if self.percepts == 1:
                    self.send("(init (unum 7)(teamname Reds))")
                elif self.percepts == 2:
                    self.send(f"(beam {BEAM[0]} {BEAM[1]} 0)")
        except OSError:
            pass

    def close(self):
        self.socket.close()


class Chromium:
    """A headless chromium driven over its DevTools pipe."""

    def __init__(self, program):
        self.profile = tempfile.mkdtemp(prefix="gaitforge-chromium-")
        to_browser_read, self.to_browser = os.pipe()
        self.from_browser, from_browser_write = os.pipe()

        def as_devtools_pipe():  # above 4 first, so that neither end overwrites the other
            read_end = fcntl.fcntl(to_browser_read, fcntl.F_DUPFD, 10)
            write_end = fcntl.fcntl(from_browser_write, fcntl.F_DUPFD, 10)
            os.dup2(read_end, 3)
            os.dup2(write_end, 4)

        self.process = subprocess.Popen(
            [program, "--headless", "--no-sandbox", "--remote-debugging-pipe", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--no-first-run", "--disable-extensions", "--mute-audio",
             f"--user-data-dir={self.profile}", f"--window-size={WINDOW[0]},{WINDOW[1]}", "about:blank"],
            pass_fds=(3, 4), preexec_fn=as_devtools_pipe,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_read)
        os.close(from_browser_write)
        self.pending = b""
        self.next_id = 0

    def call(self, method, params=None, session=None):
        """The result of one command, or raises Failure with chromium's error."""
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self.pending:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise Failure(f"chromium went away during {method}")
                self.pending += chunk
            raw, self.pending = self.pending.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise Failure(f"{method}: {reply['error']}")
                return reply["result"]

    def open(self, url):
        target = self.call("Target.createTarget", {"url": url})["targetId"]
        return Page(self, self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"])

    def close(self):
        try:
            self.call("Browser.close")
            self.process.wait(timeout=20)
        except (Failure, OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)
        shutil.rmtree(self.profile, ignore_errors=True)


class Page:
    def __init__(self, browser, session):
        self.browser = browser
        self.session = session

    def evaluate(self, expression):
        result = self.browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                                   self.session)
        if "exceptionDetails" in result:
            return None  # e.g. before the page's script ran
        return result["result"].get("value")

    def state(self):
        text = self.evaluate("JSON.stringify(window.gaitforgeState || null)")
        return json.loads(text) if text else None

    def wait_for(self, what, accept):
        """The page's state once `accept` holds for it (and two more frames were drawn)."""
        deadline = time.monotonic() + WAIT_S
        state = None
        while time.monotonic() < deadline:
            state = self.state()
            if state and accept(state):
                drawn = state["rendered"]
                while time.monotonic() < deadline:
                    state = self.state()
                    if state["rendered"] >= drawn + 2 and accept(state):
                        return state
                    time.sleep(0.05)
            time.sleep(0.1)
        raise Failure(f"the page did not show {what} within {WAIT_S:.0f} s; its state: {state}")

    def screenshot(self):
        data = self.browser.call("Page.captureScreenshot", {"format": "png"}, self.session)["data"]
        return Image.open(io.BytesIO(base64.b64decode(data))).convert("RGB")


def shown(page, element_id):
    return page.evaluate(f"getComputedStyle(document.getElementById('{element_id}')).display !== 'none'")


def is_turf(pixel):
    r, g, b = pixel
    return g > r + 40 and g > b + 25


def is_left_team(pixel):  # the torso's colour, lit
    r, g, b = pixel
    return b > r + 60 and b > g + 30


def check_field(image):
    pixels = list(image.getdata())
    turf = sum(1 for p in pixels if is_turf(p)) / len(pixels)
    check(turf > 0.25, f"the field is not drawn: {turf:.0%} of the screenshot is turf green")
    return turf


def check_robot_at(image, screen, radius_px, min_pixels, near_px, max_off_px=None):
    """Team-coloured pixels (torso and number) around the robot's reported screen position: at
    least min_pixels, one within near_px of it, centred on it within max_off_px if given, and none
    in the same window beside it. Returns their count and the distance that was checked."""
    check(screen is not None, "the page reports no screen position for the robot")
    sx, sy = screen

    def team_pixels(x0, x1):
        return [(x, y)
                for y in range(max(0, sy - radius_px), min(image.height, sy + radius_px + 1))
                for x in range(max(0, x0), min(image.width, x1 + 1))
                if is_left_team(image.getpixel((x, y)))]

    found = team_pixels(sx - radius_px, sx + radius_px)
    check(len(found) >= min_pixels,
          f"{len(found)} team-coloured pixels within {radius_px} px of the robot's position {screen} (want {min_pixels})")
    nearest = min(math.hypot(x - sx, y - sy) for x, y in found)
    check(nearest <= near_px, f"the nearest team-coloured pixel is {nearest:.1f} px from the robot's position {screen}")
    off = nearest
    if max_off_px is not None:
        off = math.hypot(sum(x for x, _ in found) / len(found) - sx, sum(y for _, y in found) / len(found) - sy)
        check(off <= max_off_px, f"the robot's pixels are centred {off:.1f} px from its reported position {screen}")
    away = team_pixels(sx + 2 * radius_px, sx + 4 * radius_px)
    check(len(away) < min_pixels, f"{len(away)} team-coloured pixels beside the robot, where there is none")
    return len(found), off


def live_game(browser, view_program, server_program, out):
    server, ports = start_listening([server_program, "--agent-port", "0", "--server-port", "0", "--quiet"],
                                    "listening agent=")
    robot = viewer = None
    try:
        robot = Robot(ports["agent"])
        viewer, view_ports = start_listening(
            [view_program, "--server", "127.0.0.1", "--server-port", str(ports["monitor"]), "--http-port", "0"],
            "listening http=")
        page = browser.open(f"http://127.0.0.1:{view_ports['http']}/?follow=left+7")

        def beamed(s):
            robots = [r for r in s["robots"] if r["side"] == "left" and r["unum"] == 7]
            return (s["connected"] and s["live"] and robots and
                    math.hypot(robots[0]["position"][0] - BEAM[0], robots[0]["position"][1] - BEAM[1]) < 0.2)

        state = page.wait_for(f"robot left 7 connected live and at {BEAM}", beamed)
        image = page.screenshot()
        after = page.state()
        image.save(os.path.join(out, "browser-live.png"))
        check(state["teamLeft"] == "Reds", f"team {state['teamLeft']!r}, not 'Reds'")
        check(state["follow"] == "left 7", f"following {state['follow']!r}")
        check(state["width"] == image.width and state["height"] == image.height,
              f"page {state['width']}x{state['height']} against a {image.width}x{image.height} screenshot")
        turf = check_field(image)
        # Followed from 2.5 m the torso is tens of pixels wide (an arm may hide its centre; its
        # number floats 0.45 m above, outside the window); it barely moves between the state
        # before and after the screenshot (the robot stands).
        pixels, off = check_robot_at(image, after["robots"][0]["screen"], 40, 150, 15, 10)
        check(shown(page, "banner") is False, "a banner shows over a live game")
        check(shown(page, "player") is False, "the log player's controls show in a live game")

        # The server goes away: the page says so, and shows the game again once it is back.
        robot.close()
        robot = None
        server.terminate()
        server.wait()
        page.wait_for("that the server went away",
                      lambda s: not s["connected"] and "reconnecting" in s["message"])
        check(shown(page, "banner") is True, "no banner once the server is gone")
        check("reconnecting" in page.evaluate("document.getElementById('banner').textContent"),
              "the banner does not say the viewer reconnects")
        print(f"live: {turf:.0%} turf, {pixels} robot pixels {off:.1f} px from its reported position; "
              "server gone shown")
    finally:
        for process in (viewer, server):
            if process and process.poll() is None:
                process.terminate()
                process.wait()
        if robot:
            robot.close()


def log_replay(browser, view_program, log, out):
    viewer, ports = start_listening([view_program, "--log", log, "--http-port", "0"], "listening http=")
    try:
        page = browser.open(f"http://127.0.0.1:{ports['http']}/")
        state = page.wait_for("the log playing", lambda s: s["live"] is False and s["playing"] and s["robots"])
        lines = state["lines"]
        check(lines > 100, f"the log has {lines} lines")
        # The page's own controls: pause, then the seek bar to line 100 (0-based).
        page.evaluate("document.getElementById('play').click()")
        page.wait_for("the replay paused", lambda s: not s["playing"])
        page.evaluate("const seek = document.getElementById('seek'); seek.value = 100;"
                      "seek.dispatchEvent(new Event('change'))")
        state = page.wait_for("line 100", lambda s: s["line"] == 100 and not s["playing"])
        image = page.screenshot()
        image.save(os.path.join(out, "browser-log.png"))
        check(page.state()["line"] == 100, "the replay moved while paused")
        check(page.evaluate("document.getElementById('position').textContent").startswith(f"line 101 / {lines}"),
              "the player does not show line 101")
        turf = check_field(image)
        check(shown(page, "player") is True and shown(page, "banner") is False,
              "the log player's controls are hidden or a banner shows")
        check(len(state["robots"]) == 1 and state["robots"][0]["side"] == "left",
              f"robots {state['robots']}, not the log's one left robot")
        # From the default camera the robot is a few pixels tall, its number just above it.
        pixels, off = check_robot_at(image, state["robots"][0]["screen"], 10, 8, 3)
        check(state["ball"] is not None and state["ball"]["screen"] is not None, "no ball on the page")
        print(f"log: line 100 of {lines}, {turf:.0%} turf, {pixels} robot pixels, the nearest {off:.1f} px from its reported position")
    finally:
        viewer.terminate()
        viewer.wait()


def write_trial(trial_program, gait, out):
    """A 2 s trial of `gait` with its monitor log, trace and fitness; the trace gets a ZMP at the
    CoM's ground point and a CoP under the foot that carries more weight (test data, unless the
    agent writes them already)."""
    with open(gait) as f:
        text = f.read()
    family = re.search(r'^family = "(.*)"', text, re.M)
    if family:
        text = text.replace(family.group(0),
                            f'family = "{os.path.join(os.path.dirname(os.path.abspath(gait)), family.group(1))}"')
    text = re.sub(r"^length_s = .*$", "length_s = 2.0", text, flags=re.M)
    params = os.path.join(out, "params.toml")
    with open(params, "w") as f:
        f.write(text)
    files = {name: os.path.join(out, name) for name in ("trial.monitor.log", "trace.csv", "fitness.toml")}
    run = subprocess.run([trial_program, "--params", params, "--fitness-out", files["fitness.toml"],
                          "--trace-out", files["trace.csv"], "--monitor-log", files["trial.monitor.log"],
                          "--timeout", str(WAIT_S)], capture_output=True, text=True, timeout=2 * WAIT_S)
    check(run.returncode == 0, f"gaitforge-trial failed: {run.stderr[-500:]}")
    with open(files["trace.csv"]) as f:
        rows = list(csv.DictReader(f))
    if "zmp_x_m" not in rows[0]:
        for row in rows:
            known = row["com_x_m"] != ""
            left = known and float(row["lfoot_z_m"]) <= float(row["rfoot_z_m"])
            row["zmp_x_m"], row["zmp_y_m"] = (row["com_x_m"], row["com_y_m"]) if known else ("", "")
            row["cop_x_m"], row["cop_y_m"] = ((row["lfoot_x_m"], row["lfoot_y_m"]) if left else
                                              (row["rfoot_x_m"], row["rfoot_y_m"])) if known else ("", "")
        with open(files["trace.csv"], "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            writer.writeheader()
            writer.writerows(rows)
    return files


def is_colour(pixel, colour):
    return all(abs(a - b) < 40 for a, b in zip(pixel, colour))


def colour_near(image, screen, colour, radius_px):
    check(screen is not None, "an overlay marker has no screen position")
    sx, sy = screen
    return sum(1 for y in range(sy - radius_px, sy + radius_px + 1) for x in range(sx - radius_px, sx + radius_px + 1)
               if 0 <= x < image.width and 0 <= y < image.height and is_colour(image.getpixel((x, y)), colour))


def trial_replay(browser, view_program, trial_program, gait, out):
    files = write_trial(trial_program, gait, out)
    viewer, ports = start_listening([view_program, "--log", files["trial.monitor.log"], "--trace", files["trace.csv"],
                                     "--fitness", files["fitness.toml"], "--http-port", "0"], "listening http=")
    try:
        page = browser.open(f"http://127.0.0.1:{ports['http']}/?follow=left+1")
        # The 2 s replay may have ended (the robot gone) before the page is up: only the overlay here.
        state = page.wait_for("the trial's overlay", lambda s: s["overlay"] is not None and s["lines"] > 0)
        check(state["overlay"]["zmp"] and state["overlay"]["cop"], f"no ZMP or CoP in the overlay: {state['overlay']}")
        with open(files["fitness.toml"]) as f:
            fitness = float(re.search(r"^fitness = (\S+)", f.read(), re.M).group(1))
        check(abs(state["fitness"]["fitness"] - fitness) < 1e-4, f"the page shows fitness {state['fitness']}, the file {fitness}")
        check("d_ball_m" in page.evaluate("document.getElementById('fitness').textContent"), "no fitness terms shown")
        # Pause in the gait, a second after the ramp, where the robot has made steps.
        if state["playing"]:
            page.evaluate("document.getElementById('play').click()")
            page.wait_for("the replay paused", lambda s: not s["playing"])
        lines = state["lines"]
        target = lines - 6
        page.evaluate(f"const seek = document.getElementById('seek'); seek.value = {target};"
                      "seek.dispatchEvent(new Event('change'))")
        state = page.wait_for(f"line {target} with the robot",
                              lambda s: s["line"] == target and s["robots"] and s["overlay"]["index"] >= 0)
        image = page.screenshot()
        image.save(os.path.join(out, "browser-trial.png"))
        o = state["overlay"]
        # Aligned on gt_time_s: the trace row shown is the last at or before the scene's time.
        check(o["time"] <= state["time"] + 1e-6 and state["time"] - o["time"] < 0.05,
              f"trace row at {o['time']} s drawn with the scene at {state['time']} s")
        check(o["footprintsShown"] >= 2, f"{o['footprintsShown']} foot placements drawn after {o['time']} s of trial")
        # The CoP marker is drawn last, on top; the ZMP beside it may be partly under it.
        cop = colour_near(image, o["copScreen"], (0, 229, 255), 2)
        zmp = colour_near(image, o["zmpScreen"], (255, 0, 255), 10)
        check(cop >= 9, f"{cop} CoP-coloured pixels at the CoP's reported position {o['copScreen']}")
        check(zmp >= 5, f"{zmp} ZMP-coloured pixels near the ZMP's reported position {o['zmpScreen']}")
        check_field(image)
        print(f"trial: line {target} of {lines} at {state['time']} s shows trace row {o['index'] + 1} "
              f"({o['time']} s), {o['footprintsShown']} foot placements, CoP {cop} and ZMP {zmp} pixels")
    finally:
        viewer.terminate()
        viewer.wait()


def main():
    if len(sys.argv) != 6:
        print(__doc__, file=sys.stderr)
        return 2
    view_program, server_program, trial_program, log, gait = sys.argv[1:]
    chromium = shutil.which("chromium")
    if not chromium:
        print("chromium is not installed (tools/install-deps.sh installs it): skipped")
        return SKIP
    out = tempfile.mkdtemp(prefix="gaitforge-browser-test-")
    browser = Chromium(chromium)
    try:
        started = time.monotonic()
        live_game(browser, view_program, server_program, out)
        log_replay(browser, view_program, log, out)
        trial_replay(browser, view_program, trial_program, gait, out)
        print(f"passed in {time.monotonic() - started:.1f} s")
        shutil.rmtree(out)
        return 0
    except Failure as failure:
        print(f"FAILED: {failure} (screenshots in {out})", file=sys.stderr)
        return 1
    finally:
        browser.close()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""gaitforge-view's cost, the viewer process alone, in one run: a 22-robot game on our server
(11 gaitforge-agents per team walking a gait, robot types as the hetero limits allow, PlayOn) recorded with --monitor-log-every-frame,
then replayed at speed 1 (a scene every 0.04 s: 25 frames/s) to one headless chromium tab.
Prints the viewer's CPU per monitor frame and as a share of one core, the bytes per second it
sends the tab, and its resident memory (now and peak).

usage: tools/bench-viewer.py [--bin build/bin] [--record-s 30] [--measure-s 20]
(run it niced on a shared machine: nice -n 19 /usr/bin/python3 tools/bench-viewer.py)
"""
import argparse
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

GAIT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs", "gaits", "walk-2h-best.toml")
TICKS_PER_S = os.sysconf("SC_CLK_TCK")


def listening(process, what):
    line = process.stdout.readline()
    if not line.startswith("listening "):
        sys.exit(f"{what} printed {line!r}")
    return {k: int(v) for k, v in (word.split("=") for word in line.split()[1:])}


def cpu_s(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS_PER_S  # utime + stime


def memory_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        text = f.read()
    return tuple(int(re.search(rf"^{key}:\s+(\d+) kB", text, re.M).group(1)) for key in ("VmRSS", "VmHWM"))


def trainer(port, command):
    """One trainer command on the monitor port, as a tool would send it."""
    with socket.create_connection(("127.0.0.1", port)) as s:
        data = command.encode()
        s.sendall(struct.pack(">I", len(data)) + data)
        time.sleep(0.2)


def robot_type(unum):
    """Seven of type 0 (the gait's), one of each other type: within the hetero limits."""
    return max(0, unum - 7)


def record(bin_dir, log, record_s):
    # Real time, as a game is watched.
    server = subprocess.Popen([f"{bin_dir}/gaitforge-server", "--agent-port", "0", "--server-port", "0", "--quiet",
                               "--monitor-log", log, "--monitor-log-every-frame"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    ports = listening(server, "gaitforge-server")
    agents = []
    for team in ("Blue", "Red"):
        for unum in range(1, 12):
            # Own half, in the team's frame: four rows from the centre line back.
            x = -1.5 - 3.0 * ((unum - 1) % 4)
            y = -7.5 + 5.0 * ((unum - 1) // 4) + (1.0 if team == "Red" else 0.0)
            agents.append(subprocess.Popen(
                [f"{bin_dir}/gaitforge-agent", "--port", str(ports["agent"]), "--team", team, "--unum", str(unum),
                 "--type", str(robot_type(unum)), "--beam", str(x), str(y), "0", "--gait", GAIT],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            # Every new body appears at the same spawn pose until its agent's init and beam move
            # it; robots built together there overlap, and the exact solver's contact problem
            # grows so large that one step takes minutes. Team scripts start agents apart too.
            time.sleep(0.5)
    time.sleep(1)  # the last agent beamed, BeforeKickOff
    trainer(ports["monitor"], "(playMode PlayOn)")
    time.sleep(record_s)
    for process in agents + [server]:
        process.send_signal(signal.SIGTERM)
    for process in agents + [server]:
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", default="build/bin")
    parser.add_argument("--record-s", type=float, default=30.0, help="seconds of game after the kick-off")
    parser.add_argument("--measure-s", type=float, default=20.0, help="of the replay, after the tab opened")
    parser.add_argument("--tab-wait-s", type=float, default=5.0, help="for chromium to open the page")
    args = parser.parse_args()
    chromium = shutil.which("chromium")
    if not chromium:
        sys.exit("chromium is not installed (tools/install-deps.sh)")
    work = tempfile.mkdtemp(prefix="gaitforge-bench-viewer-")
    log = os.path.join(work, "game.monitor.log")
    started = time.monotonic()
    record(args.bin, log, args.record_s)
    print(f"recorded {args.record_s:g} s after the kick-off in {time.monotonic() - started:.0f} s")
    with open(log) as f:
        lines = sum(1 for _ in f)
    with open(log) as f:
        robots = len(set(re.findall(r"matNum(\d+) mat(Left|Right)", f.read())))
    if lines * 0.04 < args.tab_wait_s + args.measure_s + 2:
        print(f"warning: {lines} lines replay in {lines * 0.04:.0f} s, shorter than the wait and the window "
              "(this machine simulated the game slower than real time): record longer")
    print(f"log: {lines} lines ({os.path.getsize(log) / 1e6:.1f} MB), {robots} robots")

    viewer = subprocess.Popen([f"{args.bin}/gaitforge-view", "--log", log, "--http-port", "0"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    port = listening(viewer, "gaitforge-view")["http"]
    replay_started = time.monotonic()
    started_cpu = cpu_s(viewer.pid)
    started_rss = memory_kib(viewer.pid)[0]
    profile = os.path.join(work, "chromium")
    tab = subprocess.Popen([chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                            "--no-first-run", f"--user-data-dir={profile}", "--window-size=800,600",
                            f"http://127.0.0.1:{port}/"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(args.tab_wait_s)  # the tab is up and reading
    cpu0, wall0 = cpu_s(viewer.pid), time.monotonic()
    time.sleep(args.measure_s)
    cpu1, wall1 = cpu_s(viewer.pid), time.monotonic()
    rss, peak = memory_kib(viewer.pid)
    tab.terminate()
    tab.wait()
    viewer.send_signal(signal.SIGTERM)
    replay_s = time.monotonic() - replay_started
    _, errors = viewer.communicate(timeout=20)
    stats = dict(re.findall(r"(\w+)=(\d+)", re.search(r"stats: (.*)", errors).group(1)))
    stats = {k: int(v) for k, v in stats.items()}
    shutil.rmtree(work, ignore_errors=True)

    wall = wall1 - wall0
    frames_total = stats["published"]
    rate = frames_total / replay_s  # the replay's scenes per second, 25 if it keeps up
    frames = rate * wall
    cpu = cpu1 - cpu0
    print(f"replay: {frames_total} scenes published, {stats['sent_messages']} messages "
          f"({stats['sent_bytes'] / 1e6:.1f} MB) sent to {stats['tabs_opened']} tab(s), {stats['skipped_messages']} skipped")
    print(f"window: {wall:.1f} s at {rate:.1f} frames/s = {frames:.0f} frames; viewer CPU {cpu:.2f} s")
    print(f"  CPU per monitor frame: {cpu / frames * 1e3:.3f} ms")
    print(f"  share of one core:     {100 * cpu / wall:.2f} %  (target <= 5 %)")
    per_message = stats["sent_bytes"] / max(1, stats["sent_messages"])
    print(f"  bytes to the tab:      {per_message * rate / 1e3:.0f} kB/s ({per_message / 1e3:.1f} kB a message)")
    print(f"  memory: RSS {started_rss / 1024:.1f} MiB after loading the log, {rss / 1024:.1f} MiB with the tab, "
          f"peak {peak / 1024:.1f} MiB")
    print(f"  startup (checking and indexing the log): {started_cpu:.2f} s CPU")


if __name__ == "__main__":
    main()

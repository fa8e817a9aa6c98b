#!/usr/bin/python3
"""The player behaviour (gaitforge-agent --behaviour player) measured through a trainer client
(gaitforge-watch on the server's monitor port: ground truth out, trainer commands in).

  reach: time from the robot's placement (after PlayOn) until its torso centre is within 0.5 m (horizontally) of the
         ball centre, from each of the STARTS below (3-6 m from the ball in various directions,
         one 5 m away facing away from it); a fresh server per start. Prints each start's time
         and the median and worst; --json writes them.
  game:  11 agents of one team (started 0.5 s apart, beamed to a formation before kick-off),
         kick-off by the trainer, then --game-s seconds of real time; prints for every player
         the longest time it lay on the ground (torso up axis > 60 deg from vertical or its
         centre below 0.2 m, as the fitness's fall) and how often it fell; --json also lists each
         spell on the ground (game time it began, its length).

Our server by default; --server-command runs another one (e.g. a real rcssserver3d), started by
the harness for each run, as tools/bench-carry-over.py does: {agent_port} and {monitor_port} in it
become free ports (from --port-range when given; without placeholders 3100 and 3200), and the
harness waits until the agent port accepts. The trainer's move is checked in the monitor stream
and sent again (up to 3 times) when the robot is not where it was sent.

  /usr/bin/python3 tools/player_harness.py reach --port-range 39200 39299 \
      --server-command "rcssserver3d-sync --agent-port {agent_port} --server-port {monitor_port}"

  /usr/bin/python3 tools/player_harness.py reach [--bin build/bin] [--seed 1] [--json out.json]
  /usr/bin/python3 tools/player_harness.py game [--bin build/bin] [--seed 1] [--game-s 120] [--json out.json]
"""
import argparse
import contextlib
import importlib.util
import json
import math
import os
import queue
import shlex
import signal
import statistics
import subprocess
import sys
import threading
import time

TOOLS = os.path.dirname(os.path.abspath(__file__))
REACH_M = 0.5
# A trainer move counts as carried out when the torso is this close to where it was sent.
MOVED_WITHIN_M = 0.2
MOVE_TRIES = 3
# How long a trainer command may take to show, in frames and in wall time: a sync-mode server runs
# 25 frames in about 30 ms, less than a loaded machine may take to carry a command to it.
MOVE_WAIT_FRAMES = 25
MOVE_WAIT_S = 2.0
BALL = (0.0, 0.0)
# (distance m, direction of the robot from the ball deg, robot's heading relative to facing the ball deg)
STARTS = [  # the first is the target start
    (5.0, 180.0, 180.0),  # 5 m away, facing away from the ball
    (3.0, 180.0, 0.0),
    (4.0, 90.0, 0.0),
    (6.0, -90.0, 0.0),
    (3.5, 45.0, 90.0),
    (4.5, -135.0, -90.0),
    (5.5, 0.0, 45.0),
    (3.0, 135.0, -135.0),
    (4.0, -45.0, 150.0),
    (6.0, 160.0, -60.0),
]


class Watch:
    """gaitforge-watch on the monitor port: frames as dicts on a queue, trainer commands out."""

    def __init__(self, bin_dir, port):
        self.process = subprocess.Popen([os.path.join(bin_dir, "gaitforge-watch"), "--port", str(port)],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
        self.frames = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.process.stdout:
            self.frames.put(json.loads(line))
        self.frames.put(None)

    def send(self, command):
        self.process.stdin.write(command + "\n")
        self.process.stdin.flush()

    def next(self, timeout_s=30.0):
        frame = self.frames.get(timeout=timeout_s)
        if frame is None:
            raise RuntimeError("the monitor connection ended")
        return frame

    def stop(self):
        self.process.kill()
        self.process.wait()


def carry_over():
    """tools/bench-carry-over.py as a module: how it picks ports for, starts and waits for another server."""
    spec = importlib.util.spec_from_file_location("bench_carry_over", os.path.join(TOOLS, "bench-carry-over.py"))
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, TOOLS)
    spec.loader.exec_module(module)
    return module


def start_server(args, sync):
    if args.server_command:
        other = carry_over()
        argv, agent_port, monitor_port = other.server_argv(args.server_command, args.port_range)
        server = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        why = other.wait_until_accepting(server, agent_port, args.server_start_s)
        if why is not None:
            stop(server)
            raise RuntimeError(why)
        return server, agent_port, monitor_port
    command = [os.path.join(args.bin, "gaitforge-server"), "--agent-port", "0", "--server-port", "0", "--seed", str(args.seed)]
    if sync:
        command.append("--sync")
    server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, start_new_session=True)
    line = server.stdout.readline()
    if not line.startswith("listening "):
        sys.exit(f"gaitforge-server printed {line!r}")
    ports = {k: int(v) for k, v in (word.split("=") for word in line.split()[1:])}
    return server, ports["agent"], ports["monitor"]


def stop(process):
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def start_agent(args, port, unum, beam, sync, log):
    command = [os.path.join(args.bin, "gaitforge-agent"), "--behaviour", "player", "--port", str(port), "--unum", str(unum),
               "--type", str(robot_type(unum)), "--beam", *(f"{v:g}" for v in beam)]
    if args.player:
        command += ["--player", args.player]
    if args.gait:
        command += ["--gait", args.gait]
    if args.verbose_agents:
        command.append("-v")
    if sync:
        command.append("--sync")
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=log, start_new_session=True)


def robot_type(unum):
    """Seven of type 0 (the gaits'), one of each other type: what the hetero limits allow 11 players."""
    return max(0, unum - 7)


def own_robot(frame, unum):
    for robot in frame["robots"]:
        if robot["side"] == "left" and robot["unum"] == unum:
            return robot
    return None


def wait_frames(watch, count, timeout_s=60.0):
    frame = None
    for _ in range(count):
        frame = watch.next(timeout_s)
    return frame


def reach_one(args, start, log):
    distance, direction_deg, facing_deg = start
    x = BALL[0] + distance * math.cos(math.radians(direction_deg))
    y = BALL[1] + distance * math.sin(math.radians(direction_deg))
    heading_deg = direction_deg + 180.0 + facing_deg  # 0: facing the ball
    server, agent_port, monitor_port = start_server(args, sync=not args.server_command)
    watch = agent = None
    try:
        watch = Watch(args.bin, monitor_port)
        agent = start_agent(args, agent_port, 1, (-3.0, 0.0, 0.0), not args.server_command, log)
        deadline = time.monotonic() + 60
        while own_robot(watch.next(), 1) is None:
            if time.monotonic() > deadline or agent.poll() is not None:
                raise RuntimeError(f"the robot never showed in the monitor stream (agent exit {agent.poll()}; see --agent-log)")
        wait_frames(watch, 25)  # beamed and standing
        # Play on first: before kick-off the referee (ours and rcssserver3d's alike) moves a player
        # out of the opponents' half and holds the ball at the centre, so a start at x > 0 would
        # not be the one listed. The clock starts when the monitor shows the robot at its start.
        moves = 0
        placed = None
        while placed is None:
            if moves == MOVE_TRIES:
                where = f"the torso at ({robot['torso'][0]:.2f}, {robot['torso'][1]:.2f})" if robot else "the robot not in the frame"
                where += f", the ball at {frame['ball'][:2]}" if "ball" in frame else ", no ball"
                where += f", play mode {frame['pm']}"
                raise RuntimeError(f"the trainer's move to ({x:.2f}, {y:.2f}) was not carried out in {moves} tries ({where})")
            watch.send("(playMode PlayOn)")  # again: rcssserver3d was seen to ignore one now and then
            # The trainer's rotation 0 faces +y (the body's forward axis); ours 0 faces +x.
            watch.send(f"(agent (team Left) (unum 1) (move {x:.4f} {y:.4f} 0.4 {heading_deg - 90.0:.4f}))")
            watch.send(f"(ball (pos {BALL[0]} {BALL[1]} 0.042) (vel 0 0 0))")
            moves += 1
            sent_at, frames_seen = time.monotonic(), 0
            while frames_seen < MOVE_WAIT_FRAMES or time.monotonic() - sent_at < MOVE_WAIT_S:
                frame = watch.next()
                frames_seen += 1
                robot = own_robot(frame, 1)
                if (frame["pm"] == "PlayOn" and robot is not None and "ball" in frame
                        and math.hypot(robot["torso"][0] - x, robot["torso"][1] - y) <= MOVED_WITHIN_M
                        and math.hypot(frame["ball"][0] - BALL[0], frame["ball"][1] - BALL[1]) <= MOVED_WITHIN_M):
                    placed = frame
                    break
        start_t, start_xy, reached_t = placed["t"], (x, y), None
        fell = False
        closest_m = math.inf
        veer_m = 0.0
        result = {"start": start, "moves_sent": moves}
        while True:
            frame = watch.next()
            robot = own_robot(frame, 1)
            if frame["pm"] != "PlayOn" or robot is None or "ball" not in frame:
                continue
            torso, ball = robot["torso"], frame["ball"]
            elapsed = frame["t"] - start_t
            gap = math.hypot(torso[0] - ball[0], torso[1] - ball[1])
            if reached_t is None:
                fell = fell or robot["fallen"]
                closest_m = min(closest_m, gap)
                veer_m = max(veer_m, off_line_m(start_xy, ball, torso))
                if gap <= REACH_M:
                    reached_t = frame["t"]
                    result.update(time_s=round(elapsed, 3), fell=fell, veer_m=round(veer_m, 3))
                    if args.hold_s <= 0:
                        return result
                    result.update(fell_after=False, farthest_after_m=round(gap, 3))
                elif elapsed >= args.timeout_s:
                    return {**result, "time_s": None, "fell": fell, "closest_m": round(closest_m, 3), "veer_m": round(veer_m, 3)}
            else:  # reached: does it stop there and stay up?
                result["fell_after"] = result["fell_after"] or robot["fallen"]
                result["farthest_after_m"] = round(max(result["farthest_after_m"], gap), 3)
                if frame["t"] - reached_t >= args.hold_s:
                    return result
    finally:
        for process in (agent, server):
            if process is not None:
                stop(process)
        if watch is not None:
            watch.stop()


def off_line_m(start_xy, ball_xy, point_xy):
    """How far `point_xy` is from the straight line from `start_xy` to the ball: the walk's veer."""
    dx, dy = ball_xy[0] - start_xy[0], ball_xy[1] - start_xy[1]
    length = math.hypot(dx, dy)
    if length == 0.0:
        return 0.0
    return abs(dx * (point_xy[1] - start_xy[1]) - dy * (point_xy[0] - start_xy[0])) / length


def reach_with_retries(args, start, log):
    """One run from `start`, run again on a fresh server when it gives no figures."""
    for run in range(1, args.retries + 2):
        try:
            result = reach_one(args, start, log)
            result["runs"] = run
            return result
        except (RuntimeError, queue.Empty) as e:  # e.g. a real server that sends no percept or frame
            print(f"start {start}: run {run} gave no figures: {e}", flush=True)
    sys.exit(f"start {start}: no figures in {args.retries + 1} runs")


def reached_and_held(result):
    """Reached the ball and, when watched after that (--hold-s), stopped within REACH_M and stayed up."""
    return (result["time_s"] is not None and not result.get("fell_after", False)
            and result.get("farthest_after_m", 0.0) <= REACH_M)


def reach(args):
    results = []
    starts = [tuple(float(v) for v in text.split(",")) for text in args.start] if args.start else STARTS
    with open(args.agent_log, "w") as log:
        for start in starts:
            for tried in range(1, args.attempts + 1):
                result = reach_with_retries(args, start, log)
                result["attempts"] = tried
                if reached_and_held(result):
                    break
                print(f"start {start}: attempt {tried} of {args.attempts} did not reach the ball and stay up", flush=True)
            results.append(result)
            shown = f"{result['time_s']:.2f} s" if result["time_s"] is not None else f"not within {args.timeout_s:g} s (closest {result['closest_m']} m)"
            if "fell_after" in result:
                shown += (f"; then {'fell' if result['fell_after'] else 'stayed up'}, at most {result['farthest_after_m']} m "
                          f"from the ball over {args.hold_s:g} s")
            print(f"start {start[0]:.1f} m at {start[1]:+.0f} deg, facing {start[2]:+.0f} deg off the ball: {shown}"
                  f"{', fell' if result['fell'] else ''}; off the straight line at most {result['veer_m']} m", flush=True)
    times = [r["time_s"] if r["time_s"] is not None else math.inf for r in results]
    summary = {"median_s": statistics.median(times), "worst_s": max(times), "starts": results,
               "server": args.server_command or "gaitforge-server", "seed": args.seed}
    print(f"median {summary['median_s']:.2f} s, worst {summary['worst_s']:.2f} s over {len(times)} starts")
    return summary


def formation(unum):
    """Own half, facing the opponent goal (+x): a goalie and 10 field players."""
    spots = [(-14.0, 0.0), (-10.0, -5.0), (-10.0, 0.0), (-10.0, 5.0), (-7.0, -7.0), (-7.0, -2.5), (-7.0, 2.5),
             (-7.0, 7.0), (-3.0, -4.0), (-3.0, 0.0), (-3.0, 4.0)]
    x, y = spots[unum - 1]
    return (x, y, 0.0)


def game(args):
    server, agent_port, monitor_port = start_server(args, sync=False)
    agents = []
    watch = None
    try:
        with contextlib.ExitStack() as logs:
            watch = Watch(args.bin, monitor_port)
            frames = []
            shared_log = None if "{unum}" in args.agent_log else logs.enter_context(open(args.agent_log, "w"))
            for unum in range(1, 12):  # 0.5 s apart: robots spawned in one cycle overlap (docs/RESULTS.md)
                log = shared_log or logs.enter_context(open(args.agent_log.replace("{unum}", str(unum)), "w"))
                agents.append(start_agent(args, agent_port, unum, formation(unum), False, log))
                end = time.monotonic() + 0.5
                while time.monotonic() < end:
                    try:
                        frames.append(watch.next(1.0))
                    except queue.Empty:
                        pass
            deadline = time.monotonic() + 60
            while True:
                frame = watch.next()
                if len(frame["robots"]) == 11:
                    break
                if time.monotonic() > deadline:
                    raise RuntimeError(f"only {len(frame['robots'])} of 11 robots came up in 60 s")
            wait_frames(watch, 50)  # beamed, standing
            watch.send("(kickOff Left)")
            on_ground_since = {}
            longest = {u: 0.0 for u in range(1, 12)}
            falls = {u: 0 for u in range(1, 12)}
            spells = {u: [] for u in range(1, 12)}  # [game time it went down, s on the ground]
            modes = set()
            start_wall = time.monotonic()
            start_t = None
            while time.monotonic() - start_wall < args.game_s:
                frame = watch.next()
                modes.add(frame["pm"])
                t = frame["t"]
                if start_t is None:
                    start_t = t
                for robot in frame["robots"]:
                    unum = robot["unum"]
                    if robot["fallen"]:
                        if unum not in on_ground_since:
                            on_ground_since[unum] = t
                            falls[unum] += 1
                            spells[unum].append([round(t, 2), 0.0])
                        longest[unum] = max(longest[unum], t - on_ground_since[unum])
                        spells[unum][-1][1] = round(t - on_ground_since[unum], 2)
                    else:
                        on_ground_since.pop(unum, None)
            game_s = t - start_t
        players = [{"unum": u, "type": robot_type(u), "falls": falls[u], "longest_on_ground_s": round(longest[u], 2),
                    "on_ground": spells[u]} for u in range(1, 12)]
        for p in players:
            print(f"player {p['unum']:2d} (type {p['type']}): {p['falls']} falls, longest on the ground {p['longest_on_ground_s']:.2f} s")
        worst = max(p["longest_on_ground_s"] for p in players)
        print(f"{game_s:.1f} s of game time in {args.game_s:g} s of real time; longest on the ground {worst:.2f} s; "
              f"play modes seen: {', '.join(sorted(modes))}")
        return {"game_time_s": round(game_s, 2), "real_time_s": args.game_s, "longest_on_ground_s": worst, "players": players,
                "play_modes": sorted(modes), "server": args.server_command or "gaitforge-server", "seed": args.seed}
    finally:
        for process in agents + [server]:
            stop(process)
        if watch is not None:
            watch.stop()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("what", choices=["reach", "game"])
    parser.add_argument("--bin", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin"))
    parser.add_argument("--player", help="player file (default: the agent's configs/player/default.toml)")
    parser.add_argument("--gait", help="the players' walk instead of the player file's (the agent's --gait)")
    parser.add_argument("--seed", type=int, default=1, help="our server's seed (vision noise, beam noise)")
    parser.add_argument("--timeout-s", type=float, default=60.0, help="reach: give up on a start after this much game time")
    parser.add_argument("--start", action="append", metavar="D,DIR,FACING",
                        help="reach: this start instead of the listed ones (repeatable): distance m, direction of the "
                             "robot from the ball deg, heading off facing the ball deg")
    parser.add_argument("--retries", type=int, default=0,
                        help="reach: run a start again on a fresh server this often when a run gives no figures")
    parser.add_argument("--attempts", type=int, default=1,
                        help="reach: run a start up to this often until a run reaches the ball (and stays up, with "
                             "--hold-s); the last run's figures count. For a check of the capability, not for figures")
    parser.add_argument("--hold-s", type=float, default=0.0,
                        help="reach: after reaching the ball, watch this much game time more (does it stop and stay up?)")
    parser.add_argument("--require", action="store_true", help="reach: exit 1 unless every start reached the ball (and, with --hold-s, stayed up within 0.5 m of it)")
    parser.add_argument("--game-s", type=float, default=120.0, help="game: seconds of real time after kick-off")
    parser.add_argument("--server-command",
                        help="start this server instead of ours; {agent_port} and {monitor_port} become free ports (else 3100, 3200)")
    parser.add_argument("--port-range", type=int, nargs=2, metavar=("LOW", "HIGH"),
                        help="take {agent_port}/{monitor_port} from these ports (default: any free port)")
    parser.add_argument("--server-start-s", type=float, default=20.0,
                        help="seconds --server-command's agent port may take to accept")
    parser.add_argument("--agent-log", default=os.devnull,
                        help="the agents' stderr goes here (game: {unum} in it gives each agent its own file)")
    parser.add_argument("--verbose-agents", action="store_true", help="the agents log their state changes (-v)")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()
    summary = reach(args) if args.what == "reach" else game(args)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(summary, f, indent=1)
    if args.require and args.what == "reach":
        if math.isinf(summary["worst_s"]):
            sys.exit("not every start reached the ball")
        if not all(reached_and_held(r) for r in summary["starts"]):
            sys.exit(f"not every start stopped within {REACH_M} m of the ball and stayed up for --hold-s")


if __name__ == "__main__":
    main()

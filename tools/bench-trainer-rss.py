#!/usr/bin/env python3
"""Resident memory of gaitforge-server over a long sync-mode run with a trainer client that sends
commands every cycle and never reads (as other teams' optimisation agents do), against the same
run without it. Prints VmRSS samples, growth and the ratio of the two, in one run.

    tools/bench-trainer-rss.py [--bin build/bin] [--cycles 50000]
"""
import argparse
import os
import socket
import struct
import subprocess
import sys
import time


def frame(payload: str) -> bytes:
    data = payload.encode()
    return struct.pack(">I", len(data)) + data


def receive_frame(sock: socket.socket) -> bytes:
    def exact(n: int) -> bytes:
        out = b""
        while len(out) < n:
            chunk = sock.recv(n - len(out))
            if not chunk:
                raise ConnectionError("the server closed the agent connection")
            out += chunk
        return out

    (length,) = struct.unpack(">I", exact(4))
    return exact(length)


def resident_kib(pid: int, key: str = "VmRSS") -> int:
    with open(f"/proc/{pid}/status") as status:
        for line in status:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    raise RuntimeError(f"no {key} for pid {pid}")


def run(binary: str, cycles: int, with_trainer: bool, samples: int = 10):
    server = subprocess.Popen(
        [binary, "--sync", "--agent-port", "0", "--server-port", "0", "--seed", "1"],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        line = server.stdout.readline()
        fields = dict(item.split("=") for item in line.split()[1:])
        agent = socket.create_connection(("127.0.0.1", int(fields["agent"])))
        agent.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        trainer = None
        if with_trainer:
            trainer = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            trainer.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # never read: fills at once
            trainer.connect(("127.0.0.1", int(fields["monitor"])))
            trainer.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            trainer.sendall(frame("(playMode PlayOn)"))
        agent.sendall(frame("(scene rsg/agent/nao/nao.rsg)"))
        rss = []
        started = time.monotonic()
        for cycle in range(1, cycles + 1):
            receive_frame(agent)
            if trainer is not None:
                # Every cycle a command, and a full frame asked for: the most a trainer can make
                # the server queue for it.
                trainer.sendall(frame(f"(score (left {cycle % 100})(right 0))(reqfullstate)"))
            agent.sendall(frame("(init (unum 1)(teamname Bench))(syn)" if cycle == 1 else "(syn)"))
            if cycle % (cycles // samples) == 0:
                rss.append((cycle, resident_kib(server.pid)))
        elapsed = time.monotonic() - started
        peak = resident_kib(server.pid, "VmHWM")
        alive = server.poll() is None
        agent.close()
        if trainer is not None:
            trainer.close()
        return rss, peak, elapsed, alive
    finally:
        server.terminate()
        server.wait()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", default="build/bin", help="folder with gaitforge-server")
    parser.add_argument("--cycles", type=int, default=50000, help="sync cycles per run (0.02 s each)")
    args = parser.parse_args()
    binary = os.path.join(args.bin, "gaitforge-server")
    results = {}
    for name, with_trainer in (("agent alone", False), ("agent + never-reading trainer", True)):
        rss, peak, elapsed, alive = run(binary, args.cycles, with_trainer)
        results[name] = (rss, peak)
        print(f"{name}: {args.cycles} cycles ({args.cycles * 0.02:.0f} s simulated) in {elapsed:.1f} s, "
              f"server {'running' if alive else 'GONE'}")
        print("  VmRSS KiB at cycle: " + ", ".join(f"{c}: {kib}" for c, kib in rss))
        first, last = rss[0][1], rss[-1][1]
        print(f"  growth from cycle {rss[0][0]} to {rss[-1][0]}: {last - first:+d} KiB; peak (VmHWM) {peak} KiB")
    alone, trained = results["agent alone"], results["agent + never-reading trainer"]
    print(f"ratio with trainer / alone: final VmRSS {trained[0][-1][1] / alone[0][-1][1]:.2f}, "
          f"peak {trained[1] / alone[1]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

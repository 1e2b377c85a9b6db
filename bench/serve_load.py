"""Load benchmark of `arflow serve` (docs/serving.md): N clients on loopback, each sending one binary
actor frame every 1/30 s and waiting for its reaction, for N = 1, 2, 4, ... The table gives each N's
round trip p50 / p99 / max and the frames that went out late; the answer is the largest N whose p99
stays under 33 ms (one frame at 30 fps). Then a soak: that many clients (at least 1) send --soak-frames frames
each as fast as their replies come back, and the server's RSS is read after 10 % and 100 % of them.

  python3 bench/serve_load.py --binary build/arflow --model RUN --actors DIR/synth_test.h5 --label small

The clients run in this process (Python asyncio, Debian's python3-websockets) on the same machine
as the server, so on a 2-core machine they take CPU the server would otherwise have.
"""
import argparse
import asyncio
import json
import os
import re
import subprocess
import sys
import time

import h5py
import numpy as np
import websockets

FPS = 30.0
BUDGET_MS = 1000.0 / FPS


def start_server(binary, model, threads, max_sessions):
    args = [binary] + (["--threads", str(threads)] if threads else []) + [
        "serve", "--model", model, "--port", "0", "--max-sessions", str(max_sessions)]
    process = subprocess.Popen(args, stderr=subprocess.PIPE, text=True)
    lines = []
    while True:
        line = process.stderr.readline()
        if not line:
            sys.exit("arflow serve ended: " + "".join(lines))
        lines.append(line)
        found = re.search(r"on http://127\.0\.0\.1:(\d+)/", line)
        if found:
            return process, int(found.group(1)), line.strip()


def rss_mib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


async def client(url, actor, frames, paced, rtts, late, progress=None, hold=None):
    """Sends `frames` frames of `actor` (looping), paced at 30 fps or as fast as replies come; with
    `hold`, stays connected until it is set."""
    async with websockets.connect(url, max_size=None) as ws:
        start = time.perf_counter()
        for k in range(frames):
            if paced:
                due = start + k / FPS
                wait = due - time.perf_counter()
                if wait > 0:
                    await asyncio.sleep(wait)
                elif wait < -BUDGET_MS / 1000.0:
                    late[0] += 1
            t0 = time.perf_counter()
            await ws.send(actor[k % len(actor)])
            reply = await ws.recv()
            rtts.append((time.perf_counter() - t0) * 1000.0)
            if not isinstance(reply, bytes):
                raise RuntimeError(f"server: {reply}")
            if progress is not None:
                progress[0] += 1
        if hold is not None:
            await hold.wait()


async def level(port, actors, n, seconds, query):
    rtts, late = [], [0]
    frames = int(seconds * FPS)
    await asyncio.gather(*(client(f"ws://127.0.0.1:{port}/stream?seed={k}{query}", actors[k % len(actors)], frames, True,
                                  rtts, late) for k in range(n)))
    return np.array(rtts), late[0], n * frames


async def soak(port, pid, actors, n, frames, query):
    rtts, late, done = [], [0], [0]
    rss = {}
    hold = asyncio.Event()  # the sessions stay open until the last RSS is read

    async def watch():
        marks = [frames // 10, frames]
        while marks:
            if done[0] >= marks[0] * n:
                rss[marks.pop(0)] = rss_mib(pid)
            else:
                await asyncio.sleep(0.02)
        hold.set()
    start = time.perf_counter()
    watcher = asyncio.ensure_future(watch())
    await asyncio.gather(*(client(f"ws://127.0.0.1:{port}/stream?seed={k}{query}", actors[k % len(actors)], frames, False,
                                  rtts, late, done, hold) for k in range(n)))
    await watcher
    return rss, time.perf_counter() - start, np.array(rtts)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--binary", default="build/arflow")
    p.add_argument("--model", required=True, help="run folder to serve")
    p.add_argument("--actors", required=True, help="a ReGenNet-layout .h5 whose actors the clients play")
    p.add_argument("--label", default="", help="the config's name, for the table")
    p.add_argument("--levels", default="1,2,4,6,8,12,16,24,32,48,64", help="client counts to try, in order")
    p.add_argument("--seconds", type=float, default=10, help="seconds each level runs")
    p.add_argument("--soak-frames", type=int, default=10000, help="frames per session in the soak")
    p.add_argument("--query", default="", help="more /stream parameters, e.g. '&guidance=none&beta=0'")
    p.add_argument("--threads", type=int, default=0, help="arflow --threads (0 = LibTorch's default)")
    p.add_argument("--json", default="", help="write the results here too")
    a = p.parse_args()
    with h5py.File(a.actors) as f:
        actors = [np.ascontiguousarray(np.asarray(f[k], dtype="<f4")[:, :, :3]) for k in sorted(f.keys())[:64]]
    actors = [[frame.tobytes() for frame in actor] for actor in actors]
    levels = [int(x) for x in a.levels.split(",")]
    process, port, banner = start_server(a.binary, a.model, a.threads, max(levels))
    print(f"serve load, {a.label or a.model}: {a.seconds:g} s per level, 30 fps per client, binary frames, loopback"
          + (f", /stream?seed=K{a.query}" if a.query else ""))
    print(f"  {banner}")
    print(f"  {'clients':>7} {'frames':>7} {'p50 ms':>8} {'p99 ms':>8} {'max ms':>8} {'late':>6}  p99 < 33 ms")
    results, best = [], 0
    try:
        for n in levels:
            rtts, late, frames = asyncio.run(level(port, actors, n, a.seconds, a.query))
            p50, p99, worst = np.percentile(rtts, 50), np.percentile(rtts, 99), rtts.max()
            ok = p99 < BUDGET_MS
            print(f"  {n:>7} {frames:>7} {p50:>8.2f} {p99:>8.2f} {worst:>8.2f} {late:>6}  {'yes' if ok else 'no'}",
                  flush=True)
            results.append({"clients": n, "frames": frames, "p50_ms": p50, "p99_ms": p99, "max_ms": worst,
                            "late": late})
            if not ok:
                break
            best = n
        print(f"  largest N with p99 < 33 ms: {best}")
        soaked = {}
        if a.soak_frames:
            sessions = max(best, 1)
            rss, seconds, rtts = asyncio.run(soak(port, process.pid, actors, sessions, a.soak_frames, a.query))
            first, last = rss[a.soak_frames // 10], rss[a.soak_frames]
            print(f"  soak: {sessions} sessions x {a.soak_frames} frames, unpaced, in {seconds:.0f} s "
                  f"({sessions * a.soak_frames / seconds:.0f} frames/s, p50 {np.percentile(rtts, 50):.2f} ms): "
                  f"RSS {first:.0f} MiB after {a.soak_frames // 10} frames per session, {last:.0f} MiB after "
                  f"{a.soak_frames} ({last - first:+.0f} MiB)")
            soaked = {"sessions": sessions, "frames_per_session": a.soak_frames, "seconds": seconds,
                      "rss_mib_at_10pct": first, "rss_mib_at_end": last}
    finally:
        process.terminate()
        process.wait(10)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"label": a.label, "model": a.model, "query": a.query, "levels": results, "largest_n": best, "soak": soaked}, f,
                      indent=1)


if __name__ == "__main__":
    main()

"""Hostile-client soak of `arflow serve` (docs/serving.md, "Threat model"): for --seconds, 8 well-behaved
sessions send one binary actor frame every 1/30 s and time each round trip, while another process
runs hostile clients on loopback: random bytes, random UTF-8 requests, oversized frames and bodies,
clients that never read, half-open sockets and reconnect storms. At the end: the well-behaved
sessions' p50 / p99 / max, the server's RSS over time, what the hostile clients did, and whether the
server is still alive. Writes the record as JSON (--out) and prints a markdown table.

  python3 bench/serve_hostile_soak.py --binary build/arflow --model models/synth-small --seconds 600

Every target is 127.0.0.1 (the server this script starts); every loop is bounded by --seconds.
"""
import argparse
import asyncio
import base64
import json
import multiprocessing
import os
import random
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time

import h5py
import numpy as np
import websockets

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_load import rss_mib  # noqa: E402 (the load benchmark's reader of /proc/PID/status)

FPS = 30.0


def start_server(binary, model, log):
    """-> the process and its port; its standard error is read into `log` (a list of lines) from
    then on, so that a server that logs a lot never blocks on a full pipe."""
    process = subprocess.Popen([binary, "--threads", "1", "serve", "--model", model, "--port", "0"],
                               stderr=subprocess.PIPE, text=True)
    while True:
        line = process.stderr.readline()
        if not line:
            sys.exit("arflow serve ended before serving")
        log.append(line)
        found = re.search(r"on http://127\.0\.0\.1:(\d+)/", line)
        if found:
            threading.Thread(target=lambda: log.extend(process.stderr), daemon=True).start()
            return process, int(found.group(1))


async def good_session(url, actor, until, rtts, errors):
    """One session at 30 fps, reconnecting if it is ever closed (that is counted as an error)."""
    while time.perf_counter() < until:
        try:
            async with websockets.connect(url, max_size=None) as ws:
                start, k = time.perf_counter(), 0
                while time.perf_counter() < until:
                    wait = start + k / FPS - time.perf_counter()
                    if wait > 0:
                        await asyncio.sleep(wait)
                    sent = time.perf_counter()
                    await ws.send(actor[k % len(actor)].astype("<f4").tobytes())
                    reply = await ws.recv()
                    rtts.append((time.perf_counter() - sent) * 1000)
                    if len(reply) != 672:
                        errors.append("a reply of " + str(len(reply)) + " bytes")
                    k += 1
        except (OSError, websockets.WebSocketException) as e:
            errors.append(repr(e)[:120])
            await asyncio.sleep(0.1)


# ---------------------------------------------------------------- the hostile clients (their own process)

def random_utf8(rng, n):
    return "".join(chr(rng.choice([rng.randrange(32, 127), rng.randrange(0xA0, 0xD7FF)])) for _ in range(n))


def ws_upgrade(port, path="/stream", rcvbuf=None):
    c = socket.socket()
    if rcvbuf:
        c.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
    c.settimeout(5)
    c.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    c.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n".encode())
    return c


def ws_message(payload, opcode=2):
    mask = os.urandom(4)
    n = len(payload)
    if n < 126:
        head = bytes([0x80 | opcode, 0x80 | n])
    elif n < 65536:
        head = bytes([0x80 | opcode, 0x80 | 126]) + n.to_bytes(2, "big")
    else:
        head = bytes([0x80 | opcode, 0x80 | 127]) + n.to_bytes(8, "big")
    return head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


def attempt(kind, port, rng, held):
    """One hostile act of `kind`; held: sockets kept open (half-open, never-reading)."""
    if kind == "random bytes":
        with socket.create_connection(("127.0.0.1", port), timeout=2) as c:
            c.sendall(os.urandom(rng.randrange(1, 4096)))
    elif kind == "random UTF-8 request":
        path = random_utf8(rng, rng.randrange(1, 200))
        header = random_utf8(rng, rng.randrange(1, 100))
        request = f"GET /{path}?{random_utf8(rng, 20)}={random_utf8(rng, 20)} HTTP/1.1\r\nHost: {header}\r\n" \
                  f"Origin: http://{random_utf8(rng, 10)}\r\n\r\n"
        with socket.create_connection(("127.0.0.1", port), timeout=2) as c:
            c.sendall(request.encode("utf-8", "surrogatepass"))
            c.recv(4096)
    elif kind == "huge frame":
        c = ws_upgrade(port)
        try:
            c.recv(4096)
            c.sendall(ws_message(os.urandom(200_000)))  # over --max-message-bytes: 1009
        finally:
            c.close()
    elif kind == "huge body":
        with socket.create_connection(("127.0.0.1", port), timeout=2) as c:
            c.sendall(b"POST /bvh HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 100000000\r\n\r\nHIERARCHY")
            c.recv(4096)
    elif kind == "never reads":
        c = ws_upgrade(port, rcvbuf=4096)
        frame = ws_message(json.dumps([[0.0, 0.0, 0.0]] * 56).encode(), 1)
        for _ in range(20):
            c.sendall(frame)
        held.append(c)
    elif kind == "half-open":
        c = socket.create_connection(("127.0.0.1", port), timeout=2)
        c.sendall(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n")  # and never the end of the header
        held.append(c)
    elif kind == "reconnect storm":
        for _ in range(5):
            c = ws_upgrade(port)
            c.recv(4096)
            c.sendall(ws_message(np.zeros(168, "<f4").tobytes()))
            c.close()


def hostile(port, until, seed, counts):
    rng = random.Random(seed)
    kinds = ["random bytes", "random UTF-8 request", "huge frame", "huge body", "never reads", "half-open",
             "reconnect storm"]
    held = []
    while time.time() < until:
        kind = rng.choice(kinds)
        try:
            attempt(kind, port, rng, held)
            counts[kind] = counts.get(kind, 0) + 1
        except OSError:
            counts[kind + " (refused or reset)"] = counts.get(kind + " (refused or reset)", 0) + 1
        while len(held) > 40:  # at most 40 held at a time: the rest of the server stays reachable
            held.pop(0).close()
        time.sleep(0.02)  # about 40 attempts a second, beside the 8 sessions on the same 2 cores
    for c in held:
        c.close()


def percentile(values, p):
    return float(np.percentile(np.asarray(values), p)) if values else float("nan")


async def soak(args, port, process):
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([args.binary, "synth", "--out", d, "--train", "1", "--test", "8", "--frames", "150"],
                       check=True, capture_output=True)
        with h5py.File(os.path.join(d, "synth_test.h5")) as f:
            actors = [np.asarray(f[k], dtype=np.float32)[:, :, :3] for k in sorted(f.keys())][:8]
    until = time.perf_counter() + args.seconds
    rtts, errors, rss = [], [], []
    manager = multiprocessing.Manager()
    counts = manager.dict()
    attacker = multiprocessing.Process(target=hostile, args=(port, time.time() + args.seconds, args.seed, counts))
    attacker.start()

    async def watch():
        while time.perf_counter() < until:
            rss.append(rss_mib(process.pid))
            await asyncio.sleep(10)
    url = f"ws://127.0.0.1:{port}/stream"
    await asyncio.gather(watch(), *(good_session(url, a, until, rtts, errors) for a in actors))
    attacker.join()
    return rtts, errors, rss, dict(counts)


def table(record):
    """The record as docs/serving.md's table: the well-behaved sessions, then what the hostile clients did."""
    rss = record["rss_mib"]
    rows = [f"Model `{record['model']}`, {record['date']}, {record['seconds']:.0f} s, one LibTorch thread, the clients "
            "on the same 2 cores (bench/serve_hostile_soak.py; data: docs/data/serve_hostile_soak.json).", "",
            "| well-behaved sessions | frames | p50 ms | p99 ms | max ms | errors | RSS MiB (first, last, max) "
            "| server alive | exit after SIGTERM |",
            "|---|---|---|---|---|---|---|---|---|",
            f"| {record['sessions']} at 30 fps | {record['frames']:,} | {record['p50_ms']} | {record['p99_ms']} | "
            f"{record['max_ms']} | {record['session_errors']} | {rss[0]:.0f}, {rss[-1]:.0f}, {max(rss):.0f} | "
            f"{'yes' if record['server_alive'] else 'NO'} | {record['exit_code_after_sigterm']} |", "",
            "| hostile client | attempts |", "|---|---|"]
    rows += [f"| {kind} | {count:,} |" for kind, count in sorted(record["hostile"].items())]
    return "\n".join(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default="build/arflow", help="the arflow program")
    parser.add_argument("--model", default="models/synth-small", help="the run folder to serve")
    parser.add_argument("--seconds", type=float, default=600, help="how long the soak runs (the record: 600)")
    parser.add_argument("--seed", type=int, default=1, help="the hostile clients' random seed")
    parser.add_argument("--out", help="write the record here as JSON")
    parser.add_argument("--table", metavar="RECORD.json",
                        help="print the markdown table of a committed record (docs/serving.md's) and run nothing")
    args = parser.parse_args()
    if args.table:
        with open(args.table) as f:
            print(table(json.load(f)))
        return 0
    log = []
    process, port = start_server(args.binary, args.model, log)
    rtts, errors, rss, counts = asyncio.run(soak(args, port, process))
    alive = process.poll() is None
    process.terminate()
    process.wait(timeout=30)
    logged = sum("arflow: serve:" in line for line in log)
    record = {
        "date": time.strftime("%Y-%m-%d"), "seconds": args.seconds, "model": args.model, "sessions": 8,
        "frames": len(rtts), "p50_ms": round(percentile(rtts, 50), 2), "p99_ms": round(percentile(rtts, 99), 2),
        "max_ms": round(max(rtts), 1) if rtts else None, "session_errors": len(errors),
        "first_errors": errors[:5], "rss_mib": [round(r, 1) for r in rss], "server_alive": alive,
        "exit_code_after_sigterm": process.returncode, "log_lines": logged, "hostile": counts,
    }
    if args.out:
        with open(args.out, "w") as f:
            json.dump(record, f, indent=1, sort_keys=True)
            f.write("\n")
    print(table(record))
    return 0 if alive and record["p99_ms"] < 1000 / FPS and not errors else 1


if __name__ == "__main__":
    sys.exit(main())

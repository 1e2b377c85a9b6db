"""arflow serve through the real binary, on loopback (docs/serving.md).

Environment: ARFLOW_BINARY (the arflow program), ARFLOW_SOURCE_DIR (for models/synth-small).
Each server is started with --port 0 and read back from its first stderr line.
"""
import asyncio
import base64
import json
import math
import os
import re
import resource
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

import h5py
import numpy as np
import pytest
import websockets

BINARY = os.environ.get("ARFLOW_BINARY", "build/arflow")
SOURCE = os.environ.get("ARFLOW_SOURCE_DIR", ".")
MODEL = os.path.join(SOURCE, "models", "synth-small")
FRAMES = 40


class Server:
    """`arflow serve --model MODEL --port 0 ARGS`, stopped with SIGTERM at the end."""

    def __init__(self, *args, preexec_fn=None):
        self.log = tempfile.TemporaryFile(mode="w+")
        self.process = subprocess.Popen([BINARY, "serve", "--model", MODEL, "--port", "0", *args],
                                        stderr=subprocess.PIPE, text=True, preexec_fn=preexec_fn)
        deadline = time.time() + 60
        self.lines = []
        while time.time() < deadline:
            line = self.process.stderr.readline()
            if not line:
                raise RuntimeError("arflow serve ended: " + "".join(self.lines))
            self.lines.append(line)
            found = re.search(r"on http://127\.0\.0\.1:(\d+)/", line)
            if found:
                self.port = int(found.group(1))
                return
        raise RuntimeError("arflow serve did not start: " + "".join(self.lines))

    def url(self, query=""):
        return f"ws://127.0.0.1:{self.port}/stream" + (f"?{query}" if query else "")

    def http(self, path, data=None):
        """-> (status, body bytes)"""
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{self.port}{path}", data=data, timeout=30) as r:
                return r.status, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.read()

    def health(self):
        status, body = self.http("/health")
        assert status == 200
        return json.loads(body)

    def stop(self):
        """SIGTERM -> (exit code, seconds to exit)"""
        start = time.time()
        self.process.send_signal(signal.SIGTERM)
        code = self.process.wait(timeout=10)
        return code, time.time() - start

    def close(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()


@pytest.fixture(scope="module")
def actors():
    """16 synthetic actors [40,56,3], one per scene of the test split."""
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([BINARY, "synth", "--out", d, "--train", "1", "--test", "16", "--frames", str(FRAMES)],
                       check=True, capture_output=True)
        with h5py.File(os.path.join(d, "synth_test.h5")) as f:
            return [np.asarray(f[k], dtype=np.float32)[:, :, :3] for k in sorted(f.keys())]


@pytest.fixture(scope="module")
def server():
    s = Server()
    yield s
    s.close()


def run(coroutine):
    return asyncio.run(asyncio.wait_for(coroutine, 120))


def lone_stream(actor, *args):
    """`arflow stream` over the actor's frames (jsonl) -> [T,56,3]"""
    text = "".join(json.dumps(f.tolist()) + "\n" for f in actor)
    out = subprocess.run([BINARY, "stream", "--model", MODEL, *args], input=text, capture_output=True, text=True,
                         check=True)
    return np.array([json.loads(line) for line in out.stdout.splitlines()], dtype=np.float32)


async def session(url, actor, binary=False):
    """One session: each frame sent, its reply awaited -> [T,56,3]"""
    out = []
    async with websockets.connect(url, max_size=None) as ws:
        for frame in actor:
            if binary:
                await ws.send(frame.astype("<f4").tobytes())
                out.append(np.frombuffer(await ws.recv(), dtype="<f4").reshape(56, 3))
            else:
                await ws.send(json.dumps(frame.tolist()))
                out.append(np.array(json.loads(await ws.recv()), dtype=np.float32))
    return np.stack(out)


async def closed_with(url, send=None):
    """Connects (sending `send` if given) and waits for the server's close -> (code, reason, messages)"""
    messages = []
    async with websockets.connect(url, max_size=None) as ws:
        if send is not None:
            await ws.send(send)
        try:
            while True:
                messages.append(await ws.recv())
        except websockets.ConnectionClosed as e:
            return e.rcvd.code if e.rcvd else None, e.rcvd.reason if e.rcvd else "", messages


def test_health_page_and_http_errors(server):
    h = server.health()
    assert h["model"] == MODEL and h["step"] > 0 and h["sessions"] == 0
    status, page = server.http("/")
    assert status == 200 and b'id="arflow-data"' in page and b'"live"' in page
    assert server.http("/nope")[0] == 404
    assert server.http("/stream")[0] == 426  # a plain GET where a WebSocket belongs
    assert server.http("/health", data=b"x")[0] == 405


def test_stream_equals_arflow_stream_frame_by_frame(server, actors):
    actor = actors[0]
    expected = lone_stream(actor, "--seed", "7")  # the run's sampling.json: RE-GUID and beta
    text = run(session(server.url("seed=7"), actor))
    np.testing.assert_allclose(text, expected, atol=1e-5)
    binary = run(session(server.url("seed=7"), actor, binary=True))
    np.testing.assert_allclose(binary, expected, atol=1e-5)
    # the query's options are the flags' (unguided, 3 steps, a short context that slides)
    expected = lone_stream(actor, "--guidance", "none", "--beta", "0", "--steps", "3", "--context", "16")
    got = run(session(server.url("guidance=none&beta=0&steps=3&context=16"), actor, binary=True))
    np.testing.assert_allclose(got, expected, atol=1e-5)
    # the folder holds feet (sampling.json: foot_lock true); foot_lock=0 is --foot-lock off
    unlocked = lone_stream(actor, "--seed", "7", "--foot-lock", "off")
    assert np.abs(unlocked - lone_stream(actor, "--seed", "7")).max() > 1e-3
    np.testing.assert_allclose(run(session(server.url("seed=7&foot_lock=0"), actor, binary=True)), unlocked, atol=1e-5)


def test_sixteen_concurrent_sessions_each_equal_their_lone_run(server, actors):
    query = "seed={}&context=16"
    lone = [run(session(server.url(query.format(k)), a, binary=True)) for k, a in enumerate(actors)]
    before = server.health()

    async def together():
        return await asyncio.gather(*(session(server.url(query.format(k)), a, binary=True)
                                      for k, a in enumerate(actors)))
    concurrent = run(together())
    after = server.health()
    for k in range(len(actors)):
        np.testing.assert_allclose(concurrent[k], lone[k], atol=1e-4, err_msg=f"session {k}")
    frames, batches = after["frames"] - before["frames"], after["batches"] - before["batches"]
    assert frames == 16 * FRAMES
    assert batches < frames / 2, f"{frames} frames in {batches} batches: the sessions were not served together"


def test_bad_frames_get_an_error_and_the_session_goes_on(server, actors):
    actor = actors[1]
    expected = lone_stream(actor[:3], "--seed", "3")

    async def go():
        replies = []
        async with websockets.connect(server.url("seed=3")) as ws:
            await ws.send(json.dumps(actor[0].tolist()))
            replies.append(np.array(json.loads(await ws.recv())))
            for bad in ["[1, 2, 3]", "not json", json.dumps([[float("nan")] * 3] * 56).replace("NaN", "1e999"),
                        b"\x00" * 100, np.full(168, np.inf, "<f4").tobytes()]:
                await ws.send(bad)
                reply = json.loads(await ws.recv())
                assert "error" in reply, reply
            await ws.send(actor[1].astype("<f4").tobytes())
            replies.append(np.frombuffer(await ws.recv(), "<f4").reshape(56, 3))
            await ws.send(json.dumps(actor[2].tolist()))
            replies.append(np.array(json.loads(await ws.recv())))
        return np.stack(replies)
    np.testing.assert_allclose(run(go()), expected, atol=1e-5)


def test_bad_options_close_with_their_reason(server):
    for query, words in [("steps=0", "steps"), ("guidance=traditional", "guidance"), ("beta=2", "beta"),
                         ("smoothing=1", "smoothing"), ("foot_lock=yes", "foot_lock"), ("wobble=1", "wobble"), ("context=-1", "context"), ("steps=5&steps=6", "twice")]:
        code, reason, messages = run(closed_with(server.url(query)))
        assert code == 1008, query
        assert words in reason, (query, reason)
        assert words in json.loads(messages[0])["error"]
    assert server.health()["sessions"] == 0


def test_an_oversized_message_closes_only_its_session(actors):
    s = Server("--max-message-bytes", "4096")
    try:
        async def go():
            async with websockets.connect(s.url()) as other:
                code, _, _ = await closed_with(s.url(), send="[" + "0," * 5000 + "0]")
                await other.send(actors[0][0].astype("<f4").tobytes())
                return code, len(await other.recv())
        assert run(go()) == (1009, 672)
    finally:
        s.close()


def test_a_client_that_drops_mid_stream_leaves_the_others_served(server, actors):
    expected = lone_stream(actors[2], "--seed", "5")

    async def go():
        dropped = await websockets.connect(server.url())
        for frame in actors[3][:5]:
            await dropped.send(frame.astype("<f4").tobytes())
        dropped.transport.abort()  # gone without a close, replies unread
        return await session(server.url("seed=5"), actors[2])
    np.testing.assert_allclose(run(go()), expected, atol=1e-5)
    deadline = time.time() + 10
    while server.health()["sessions"] and time.time() < deadline:
        time.sleep(0.05)
    assert server.health()["sessions"] == 0


async def closing_one_frees_its_slot(s, a, b):
    """With sessions a and b open at a cap: closing a lets a new session in, which is served."""
    await a.close()
    for _ in range(100):
        if s.health()["sessions"] == 1:
            break
        await asyncio.sleep(0.05)
    c = await websockets.connect(s.url())
    await c.send(np.zeros(168, "<f4").tobytes())
    assert len(await c.recv()) == 672
    await b.close()
    await c.close()


def test_the_session_cap_refuses_the_next_and_frees_on_close():
    s = Server("--max-sessions", "2")
    try:
        async def go():
            a = await websockets.connect(s.url())
            b = await websockets.connect(s.url())
            code, reason, _ = await closed_with(s.url())
            assert (code, "max_sessions" in reason) == (1013, True), reason
            assert s.health()["sessions"] == 2
            await closing_one_frees_its_slot(s, a, b)
        run(go())
    finally:
        s.close()


def test_idle_sessions_are_closed():
    s = Server("--idle-timeout", "1")
    try:
        start = time.time()
        code, _, _ = run(closed_with(s.url()))
        assert time.time() - start < 10
        assert code in (None, 1006, 1001, 1000)  # Beast drops an idle connection
        assert s.health()["sessions"] == 0
    finally:
        s.close()


def test_sigterm_closes_the_sessions_and_exits_0_within_a_second():
    s = Server()
    try:
        async def go():
            ws = await websockets.connect(s.url())
            await ws.send(np.zeros(168, "<f4").tobytes())
            await ws.recv()
            code, seconds = await asyncio.get_running_loop().run_in_executor(None, s.stop)
            try:
                await ws.recv()
            except websockets.ConnectionClosed as e:
                return code, seconds, e.rcvd.code if e.rcvd else None
        code, seconds, close_code = run(go())
        assert code == 0 and seconds < 1.0 and close_code == 1001
    finally:
        s.close()


def test_the_heaviest_session_allowed_still_lets_sigterm_exit_within_a_second():
    # A session asking 1000 Euler steps made each frame a 1000-pass batch, and SIGTERM waited for the
    # batch running (well past the documented second). --max-steps (20) refuses it; the heaviest
    # session allowed streams, and SIGTERM during its frames still exits 0 within a second.
    s = Server()
    try:
        async def go():
            code, reason, _ = await closed_with(s.url("steps=1000&context=1000"))
            assert code == 1008 and "max_steps" in reason, (code, reason)
            ws = await websockets.connect(s.url("steps=20&context=1000"))
            for _ in range(3):
                await ws.send(np.zeros(168, "<f4").tobytes())
                await ws.recv()
            for _ in range(20):  # frames queued, so a batch is running when the signal comes
                await ws.send(np.zeros(168, "<f4").tobytes())
            return await asyncio.get_running_loop().run_in_executor(None, s.stop)
        code, seconds = run(go())
        assert code == 0 and seconds < 1.0, (code, seconds)
    finally:
        s.close()


def test_loopback_is_the_default_and_refusals_are_clear():
    bad = subprocess.run([BINARY, "serve", "--model", MODEL, "--host", "not-an-address", "--port", "0"],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "--host" in bad.stderr
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        busy = subprocess.run([BINARY, "serve", "--model", MODEL, "--port", str(port)], capture_output=True,
                              text=True, timeout=60)
    assert busy.returncode == 2 and "--port" in busy.stderr and str(port) in busy.stderr


def test_bvh_post_returns_the_files_frames(server, actors):
    with tempfile.TemporaryDirectory() as d:
        np.save(os.path.join(d, "actor.npy"), actors[4])
        subprocess.run([BINARY, "export", "--motion", os.path.join(d, "actor.npy"), "--format", "bvh", "--out",
                        os.path.join(d, "actor.bvh")], check=True, capture_output=True)
        with open(os.path.join(d, "actor.bvh"), "rb") as f:
            status, body = server.http("/bvh", data=f.read())
    assert status == 200
    reply = json.loads(body)
    assert reply["frames"] == FRAMES and math.isclose(reply["frame_time"], 1 / 30, rel_tol=1e-6)
    motion = np.array(reply["motion"], dtype=np.float32).reshape(FRAMES, 56, 3)
    # BVH stores Euler angles in degrees: the same rotations, so the same FK; compare the translation row exactly
    np.testing.assert_allclose(motion[:, 55], actors[4][:, 55], atol=1e-4)
    status, body = server.http("/bvh", data=b"HIERARCHY\nnonsense")
    assert status == 400 and "error" in json.loads(body)


def test_a_real_cmu_clip_posted_as_bvh_is_retargeted_and_streams_to_its_end(server):
    with open("/usr/share/assimp/models/BVH/01_03.bvh", "rb") as f:  # Debian's assimp-testmodels
        status, body = server.http("/bvh", data=f.read())
    assert status == 200, body[:300]
    reply = json.loads(body)
    assert reply["frames"] == 1128 and math.isclose(reply["frame_time"], 1 / 30)
    actor = np.array(reply["motion"], dtype=np.float32).reshape(1128, 56, 3)
    before = server.health()
    partner = run(session(server.url("seed=1"), actor, binary=True))
    assert np.isfinite(partner).all()
    distance = np.linalg.norm(actor[:, 55, [0, 2]] - partner[:, 55, [0, 2]], axis=1)
    assert 0.3 < distance.min() and distance.max() < 4.0, (distance.min(), distance.max())
    assert server.health()["frames"] - before["frames"] == 1128


def chromium(url, profile, budget_ms, *what):
    return subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                           "--no-first-run", "--disable-background-networking", "--disable-component-update",
                           "--disable-sync", f"--user-data-dir={profile}", "--window-size=800,600",
                           f"--virtual-time-budget={budget_ms}", *what, url], capture_output=True, text=True,
                          timeout=180)


def test_live_page_in_headless_chromium_shows_both_figures_moving(server):
    if not shutil.which("chromium"):
        pytest.skip("chromium is not installed (scripts/setup-deps.sh installs Debian's chromium)")
    from PIL import Image
    url = f"http://127.0.0.1:{server.port}/#actor=1&play=1"
    with tempfile.TemporaryDirectory() as d:
        # Chromium's virtual time runs ahead of the real replies on a loaded machine (a CI build beside
        # it): a second, longer look is allowed, and the screenshot takes the budget that worked.
        for budget_ms in (6000, 30000):
            dom = chromium(url, os.path.join(d, "profile"), budget_ms, "--dump-dom").stdout
            stats = re.search(r'<span id="stats"([^>]*)>', dom)
            assert stats, dom[:600]
            attrs = dict(re.findall(r'data-([a-z0-9-]+)="([^"]*)"', stats.group(1)))
            if int(attrs["received"]) > 10:
                break
        assert int(attrs["sent"]) > 10 and int(attrs["received"]) > 10, attrs
        assert attrs["p50"] and attrs["p99"], f"the latency readout is empty: {attrs}"
        # Moving, not frozen: the mean joint travels at least half a millimetre per frame drawn. A reactor
        # can stand almost still, and a loaded machine draws only the first few replies (CI: 0.014 m in
        # about a dozen), so a fixed total is no test of the page.
        assert float(attrs["actor-travel"]) > 0.0005 * int(attrs["sent"]), attrs
        assert float(attrs["reactor-travel"]) > 0.0005 * int(attrs["received"]), attrs
        png = os.path.join(d, "live.png")
        chromium(url, os.path.join(d, "profile"), budget_ms, f"--screenshot={png}")
        rgb = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    blue = ((b > r + 60) & (b > g + 40)).sum()  # tests/io's is_blue and is_green
    green = ((g > r + 50) & (g > b + 30)).sum()
    assert blue > 1500, f"the actor is not on screen ({blue} blue pixels)"
    assert green > 1500, f"the reactor is not on screen ({green} green pixels)"


# ---------------------------------------------------------------- a hostile world (docs/serving.md, "Threat model")

def raw(port, request, timeout=10):
    """`request` bytes on a plain socket -> everything the server sends back until it closes."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as c:
        c.sendall(request)
        c.shutdown(socket.SHUT_WR)
        reply = b""
        while chunk := c.recv(65536):
            reply += chunk
        return reply


def status_of(reply):
    """An HTTP reply's status code and its JSON body (which must be valid UTF-8 JSON)."""
    head, _, body = reply.partition(b"\r\n\r\n")
    return int(head.split(b" ")[1]), json.loads(body.decode("utf-8"))


def get(port, path="/health", **headers):
    headers.setdefault("Host", f"127.0.0.1:{port}")
    lines = "".join(f"{k}: {v}\r\n" for k, v in headers.items())
    return raw(port, f"GET {path} HTTP/1.1\r\n{lines}Connection: close\r\n\r\n".encode("latin-1"))


def test_invalid_utf8_anywhere_is_answered_and_never_ends_the_server(server):
    # One byte ended the server: nlohmann's dump threw on invalid UTF-8 and nothing caught it.
    port = server.port
    host = f"Host: 127.0.0.1:{port}\r\n".encode()
    code, body = status_of(raw(port, b"GET /\xff HTTP/1.1\r\n" + host + b"\r\n"))
    assert code == 404 and "no such page" in body["error"]
    code, body = status_of(raw(port, b"GET /\xc3\x28?\xff=\xfe HTTP/1.1\r\n" + host + b"\r\n"))
    assert code == 404
    code, body = status_of(raw(port, b"GET /health HTTP/1.1\r\nHost: \xff\xfe\r\n\r\n"))
    assert code == 403 and "Host" in body["error"]
    status, body = server.http("/bvh", data=b"HIERARCHY\nROOT \xff\xfe\n{\nOFFSET 0 0 0\nCHANNELS 1 \xff\n")
    assert status == 400 and "error" in json.loads(body.decode("utf-8"))
    for query in ["%FF=1", "steps=%FF", "guidance=%C3%28"]:  # the session's options: refused, reason valid UTF-8
        code, reason, messages = run(closed_with(server.url(query)))
        assert code == 1008, query
        json.loads(messages[0])
    assert server.process.poll() is None
    assert server.health()["sessions"] == 0


def test_origin_and_host_are_checked_on_every_request_and_upgrade(server):
    port = server.port
    assert status_of(get(port))[0] == 200
    assert status_of(get(port, Origin=f"http://127.0.0.1:{port}"))[0] == 200  # its own page
    assert status_of(get(port, Host=f"localhost:{port}"))[0] == 200
    code, body = status_of(get(port, Origin="http://evil.example"))
    assert code == 403 and "allow_origins" in body["error"]
    code, body = status_of(get(port, Host=f"evil.example:{port}"))  # DNS rebinding: a page's name, our address
    assert code == 403 and "allow_hosts" in body["error"]
    assert status_of(get(port, "/", Origin="null"))[0] == 403  # a file:// page

    async def upgrade(origin):
        try:
            async with websockets.connect(server.url(), origin=origin) as ws:
                await ws.send(np.zeros(168, "<f4").tobytes())
                return len(await ws.recv())
        except websockets.InvalidStatusCode as e:
            return e.status_code
    assert run(upgrade(f"http://127.0.0.1:{port}")) == 672
    assert run(upgrade("http://evil.example")) == 403
    s = Server("--allow-origin", "http://evil.example", "--allow-host", "evil.example")
    try:
        assert status_of(get(s.port, Origin="http://evil.example", Host=f"evil.example:{s.port}"))[0] == 200
        assert status_of(get(s.port, Origin="http://other.example"))[0] == 403
    finally:
        s.close()


def test_a_sessions_steps_and_memory_are_capped():
    # small: a default session's caches are 2 x 5 steps x 4 layers x 2 x 61 tokens x 192 floats = 3.6 MiB
    s = Server("--max-steps", "8", "--session-memory-mb", "8", "--memory-mb", "8")
    try:
        async def go():
            code, reason, _ = await closed_with(s.url("steps=9"))
            assert code == 1008 and "max_steps" in reason, reason
            code, reason, _ = await closed_with(s.url("context=1000"))  # 61 MiB of caches
            assert code == 1008 and "session_memory" in reason, reason
            a = await websockets.connect(s.url())
            b = await websockets.connect(s.url("steps=5"))
            code, reason, _ = await closed_with(s.url())  # 3 x 3.6 MiB > 8
            assert code == 1013 and "(memory)" in reason, reason
            await closing_one_frees_its_slot(s, a, b)
        run(go())
    finally:
        s.close()


def test_bvh_bodies_and_frames_are_capped(actors):
    s = Server("--max-bvh-frames", "10", "--max-bvh-bytes", "300000")
    try:
        with tempfile.TemporaryDirectory() as d:
            np.save(os.path.join(d, "actor.npy"), actors[4])
            subprocess.run([BINARY, "export", "--motion", os.path.join(d, "actor.npy"), "--format", "bvh", "--out",
                            os.path.join(d, "actor.bvh")], check=True, capture_output=True)
            with open(os.path.join(d, "actor.bvh"), "rb") as f:
                text = f.read()
        assert len(text) < 300000
        status, body = s.http("/bvh", data=text)  # 40 frames
        assert status == 400 and "10 frames allowed" in json.loads(body)["error"]
        status, body = s.http("/bvh", data=b"0" * 300001)
        assert status == 413
        # the frame count is checked before any value is read: a claim of a billion frames costs nothing
        huge = text.replace(b"Frames: 40", b"Frames: 1000000000")
        assert s.http("/bvh", data=huge)[0] == 400
        code, _ = status_of(raw(s.port, b"POST /health HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 100000\r\n\r\n"))
        assert code == 413  # only /bvh takes a large body
        assert s.health()["sessions"] == 0
    finally:
        s.close()


def ws_connect_raw(port, receive_buffer):
    """A WebSocket handshake by hand on a socket with a small receive buffer -> the socket."""
    c = socket.socket()
    c.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, receive_buffer)
    c.settimeout(30)
    c.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    c.sendall(f"GET /stream HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n".encode())
    head = b""
    while b"\r\n\r\n" not in head:
        head += c.recv(1)
    assert b" 101 " in head, head
    return c


def ws_message(payload, opcode):
    """One masked client frame (RFC 6455 5.2)."""
    mask = os.urandom(4)
    n = len(payload)
    head = bytes([0x80 | opcode]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + n.to_bytes(2, "big"))
    return head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


def test_a_client_that_never_reads_is_closed_after_the_write_timeout(actors):
    # Its window fills, the server's write waits for ever, and the session was never freed.
    s = Server("--write-timeout", "1")
    try:
        c = ws_connect_raw(s.port, 4096)
        c.settimeout(5)
        frame = ws_message(json.dumps(actors[0][0].tolist()).encode(), 1)  # text: 3-4 KB replies
        try:  # 3000 replies are 8-10 MB: more than the kernel's send buffer (4 MB at most) can hold
            for _ in range(3000):
                c.sendall(frame)
        except OSError:
            pass  # the server closed it, or stopped reading, while we sent
        deadline = time.time() + 20
        while s.health()["sessions"] and time.time() < deadline:
            time.sleep(0.1)
        assert s.health()["sessions"] == 0
        c.close()
    finally:
        s.close()


def test_http_connections_are_capped_and_accept_backs_off_without_file_descriptors():
    s = Server("--max-connections", "4")
    try:
        idle = [socket.create_connection(("127.0.0.1", s.port)) for _ in range(4)]
        time.sleep(0.3)
        with socket.create_connection(("127.0.0.1", s.port), timeout=5) as extra:
            assert extra.recv(1) == b""  # closed unread
        for c in idle:
            c.close()
        time.sleep(0.3)
        assert s.health()["sessions"] == 0
    finally:
        s.close()
    # Out of descriptors, accept() fails at once, every time: it was retried at once, a busy loop.
    probe = Server()
    used = len(os.listdir(f"/proc/{probe.process.pid}/fd"))
    probe.close()
    limit = used + 12

    def few_files():
        resource.setrlimit(resource.RLIMIT_NOFILE, (limit, limit))
    s = Server(preexec_fn=few_files)
    try:
        held = [socket.create_connection(("127.0.0.1", s.port)) for _ in range(40)]
        time.sleep(0.5)

        def cpu_seconds():
            with open(f"/proc/{s.process.pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
        before = cpu_seconds()
        time.sleep(2)
        spent = cpu_seconds() - before
        assert spent < 0.5, f"{spent:.2f} s of CPU in 2 s idle: accept() spins on EMFILE"
        for c in held:
            c.close()
        deadline = time.time() + 40  # the connections it did accept end at the HTTP timeout at the latest
        while time.time() < deadline:
            try:
                if s.health()["sessions"] == 0:
                    break
            except (OSError, AssertionError):
                time.sleep(0.2)
        assert s.health()["sessions"] == 0
    finally:
        s.close()


def test_sigterm_while_the_model_loads_stops_it_cleanly():
    p = subprocess.Popen([BINARY, "serve", "--model", MODEL, "--port", "0"], stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 60
        while time.time() < deadline:  # SIGTERM caught (SigCgt bit 15), then sent
            with open(f"/proc/{p.pid}/status") as f:
                caught = int(re.search(r"SigCgt:\s*([0-9a-f]+)", f.read()).group(1), 16)
            if caught & (1 << (signal.SIGTERM - 1)):
                break
            time.sleep(0.001)
        p.send_signal(signal.SIGTERM)
        err = p.communicate(timeout=60)[1]
        assert p.returncode == 0, err
        assert "on http://" not in err and "stopped before serving" in err, err
    finally:
        if p.poll() is None:
            p.kill()


def test_the_soak_table_in_docs_is_the_one_its_committed_record_makes():
    table = subprocess.run([sys.executable, os.path.join(SOURCE, "bench", "serve_hostile_soak.py"), "--table",
                            os.path.join(SOURCE, "docs", "data", "serve_hostile_soak.json")],
                           check=True, capture_output=True, text=True).stdout.strip()
    with open(os.path.join(SOURCE, "docs", "serving.md")) as f:
        assert table in f.read(), "docs/serving.md's soak table is not what its record makes: regenerate it"

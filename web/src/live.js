// The live page of `arflow serve` (docs/serving.md): an actor clip is played at data.fps into the
// server's /stream WebSocket, one binary frame (168 float32: 55 axis-angle rotations, then the root
// translation) per tick, and the partner is drawn as its frames come back. The page does SMPL-X
// forward kinematics itself, from the skeleton's rest joints (data.rest).
//
// URL hash parameters (for links and the browser test): #actor=K&play=0|1&guidance=re-guid|none
// window.arflowLive exposes { ready, sent(), received(), latency() }; #stats carries the same
// numbers as data-* attributes, and how far each figure has moved (metres its mean joint has travelled).
import { makeFk } from './fk.js';
import { baseStyle, createScene, escapeHtml, floats, legendHtml } from './scene.js';

const FRAME = 168;         // floats per frame: 56 rows x 3
const MAX_IN_FLIGHT = 8;   // frames sent and not answered before the page waits (the server is behind)

function percentile(values, q) {
  if (!values.length) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.round(q * (sorted.length - 1)))];
}

// The mean over joints of how far each moved between two poses ([J*3] world positions, metres); 0 for the first.
function meanJointStep(before, after) {
  if (!before) return 0;
  let sum = 0;
  for (let j = 0; j < after.length; j += 3) sum += Math.hypot(after[j] - before[j], after[j + 1] - before[j + 1], after[j + 2] - before[j + 2]);
  return sum / (after.length / 3);
}

export function startLive(data) {
  const J = data.parents.length;
  const fk = makeFk(data.rest, data.parents);
  const actors = data.actors.map((a) => ({ name: a.name, frames: a.frames, motion: floats(a.motion) }));
  const hash = new URLSearchParams(location.hash.slice(1));

  document.title = data.title;
  const style = document.createElement('style');
  style.textContent = baseStyle + `
    #bar select { max-width: 240px; }
    #bar label { white-space: nowrap; }
    #stats { font-variant-numeric: tabular-nums; white-space: nowrap; }
    #status { position: absolute; right: 12px; top: 10px; max-width: 45%; background: rgba(255,255,255,.85);
              padding: 6px 10px; border-radius: 4px; }
    #status.error { color: #c00; }
    #drop { position: absolute; inset: 0 0 54px 0; border: 4px dashed #4a7; display: none; pointer-events: none; }
  `;
  document.head.appendChild(style);
  document.body.innerHTML = `
    <div id="view"></div>
    <div id="drop"></div>
    <div id="legend">${legendHtml(data, '· drop a .bvh here to play it')}</div>
    <div id="status"></div>
    <div id="bar">
      <button id="play" title="play / pause (space)">pause</button>
      <label>actor <select id="actor"></select></label>
      <label title="a .bvh with SMPL-X joint names (arflow export writes one)">
        <input id="file" type="file" accept=".bvh" style="width: 96px"></label>
      <label title="push the partner out of the actor's body (RE-GUID, the paper's Alg. 2)">
        <input id="guid" type="checkbox"> RE-GUID</label>
      <span id="stats"></span>
    </div>`;
  const $ = (id) => document.getElementById(id);
  const view = createScene($('view'), data);

  // ---- state ----
  let actorIndex = Math.min(Math.max(0, parseInt(hash.get('actor') || '0', 10) || 0), Math.max(0, actors.length - 1));
  let playing = hash.get('play') !== '0';
  $('guid').checked = hash.has('guidance') ? hash.get('guidance') === 're-guid' : data.live.re_guid;
  // next: the clip's frame to send; answered: the session's replies; sent / received: all sessions'
  let ws = null, next = 0, answered = 0, sent = 0, received = 0, sentAt = [], rtts = [];
  const positions = [new Float32Array(J * 3), new Float32Array(J * 3)];
  // travel: each person's summed frame-to-frame movement of the mean joint (metres), the test's "moving"
  const travel = [0, 0], lastPelvis = [null, null], lastPositions = [null, null];
  let shown = [false, false], framed = 0;  // framed: 0 not yet, 1 on the actor, 2 on both

  function status(text, error = false) {
    $('status').textContent = text;
    $('status').className = error ? 'error' : '';
    $('status').style.display = text ? 'block' : 'none';
  }

  function stats() {
    const p50 = percentile(rtts, 0.5), p99 = percentile(rtts, 0.99);
    const ms = (x) => (Number.isNaN(x) ? '–' : `${x.toFixed(1)} ms`);
    const el = $('stats');
    el.textContent = `${sent} sent · ${received} back · round trip p50 ${ms(p50)} · p99 ${ms(p99)}`;
    Object.assign(el.dataset, {
      sent, received, p50: Number.isNaN(p50) ? '' : p50.toFixed(2), p99: Number.isNaN(p99) ? '' : p99.toFixed(2),
      actorTravel: travel[0].toFixed(3), reactorTravel: travel[1].toFixed(3),
    });
  }

  // Pose person p (0 actor, 1 reactor) from a frame of 168 floats at frame[at..].
  function place(p, frame, at) {
    fk(frame, at, positions[p]);
    const pelvis = [positions[p][0], positions[p][1], positions[p][2]];
    travel[p] += meanJointStep(lastPositions[p], positions[p]);
    lastPositions[p] = Float32Array.from(positions[p]);
    lastPelvis[p] = pelvis;
    view.pose(p, positions[p], 0);
    if (!shown[p]) view.show(p, (shown[p] = true));
    if (framed < 2 && shown[0] && shown[1]) {  // across the line between the two, once both are there
      view.frameCamera(lastPelvis[0], lastPelvis[1]);
      framed = 2;
    } else if (!framed) {  // the actor alone until the first reply
      view.frameCamera(lastPelvis[p], lastPelvis[p]);
      framed = 1;
    }
  }

  function url() {
    const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
    const q = new URLSearchParams({ steps: String(data.live.steps), guidance: $('guid').checked ? 're-guid' : 'none',
      beta: String(data.live.beta) });
    return `${scheme}//${location.host}/stream?${q}`;
  }

  // A new session from the actor's first frame: a clip, a reconnect (the toggle), the next loop.
  function connect() {
    if (ws) {
      ws.onclose = ws.onmessage = null;
      ws.close();
    }
    next = answered = 0;
    sentAt = [];
    view.show(1, (shown[1] = false));
    if (!actors.length) return status('no actor: drop a .bvh on the page');
    const socket = new WebSocket(url());
    socket.binaryType = 'arraybuffer';
    socket.onopen = () => status('');
    socket.onmessage = (e) => {
      const at = sentAt[answered++];  // replies come in the order of the frames
      if (typeof e.data === 'string') return status(`server: ${JSON.parse(e.data).error || e.data}`, true);
      if (at !== undefined) rtts.push(performance.now() - at);
      if (rtts.length > 600) rtts.splice(0, rtts.length - 600);
      ++received;
      place(1, new Float32Array(e.data), 0);
      stats();
      if (next >= actors[actorIndex].frames && answered === next) connect();  // the clip ended: again
    };
    socket.onclose = (e) => {
      if (ws === socket) {
        ws = null;
        status(`the server closed the session (${e.code}${e.reason ? `: ${e.reason}` : ''}); reload to reconnect`,
          true);
      }
    };
    ws = socket;
  }

  // One tick of the clock: the actor's next frame, drawn and sent.
  function tick() {
    if (!playing || !ws || ws.readyState !== WebSocket.OPEN) return;
    const actor = actors[actorIndex];
    if (next >= actor.frames || next - answered >= MAX_IN_FLIGHT) return;
    const frame = actor.motion.subarray(next * FRAME, (next + 1) * FRAME);
    place(0, actor.motion, next * FRAME);
    sentAt[next] = performance.now();
    ws.send(frame.slice());
    ++next;
    ++sent;
    stats();
  }

  function render() {
    view.render();
    $('play').textContent = playing ? 'pause' : 'play';
    requestAnimationFrame(render);
  }

  function chooseActor(k) {
    actorIndex = k;
    $('actor').value = String(k);
    connect();
  }

  function addActor(name, frames, motion) {
    actors.push({ name, frames, motion });
    $('actor').add(new Option(name, String(actors.length - 1)));
    chooseActor(actors.length - 1);
  }

  async function loadBvh(file) {
    status(`reading ${file.name} ...`);
    try {
      const response = await fetch('/bvh', { method: 'POST', body: await file.text() });
      const reply = await response.json();
      if (!response.ok) return status(`${file.name}: ${reply.error}`, true);
      const motion = new Float32Array(reply.frames * FRAME);
      reply.motion.forEach((f, t) => motion.set(f, t * FRAME));
      const rate = 1 / reply.frame_time;
      addActor(file.name, reply.frames, motion);
      status(Math.abs(rate - data.fps) > 0.5 ? `${file.name}: recorded at ${rate.toFixed(1)} fps, played at ${data.fps}` : '');
    } catch (err) {
      status(`${file.name}: ${err}`, true);
    }
  }

  actors.forEach((a, k) => $('actor').add(new Option(a.name, String(k))));
  $('actor').value = String(actorIndex);
  $('actor').onchange = (e) => chooseActor(Number(e.target.value));
  $('guid').onchange = () => chooseActor(actorIndex);
  $('play').onclick = () => { playing = !playing; };
  $('file').onchange = (e) => e.target.files[0] && loadBvh(e.target.files[0]);
  window.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target.tagName !== 'INPUT' && e.target.tagName !== 'SELECT') {
      playing = !playing;
      e.preventDefault();
    }
  });
  window.addEventListener('dragover', (e) => { e.preventDefault(); $('drop').style.display = 'block'; });
  window.addEventListener('dragleave', () => { $('drop').style.display = 'none'; });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    $('drop').style.display = 'none';
    const file = e.dataTransfer.files[0];
    if (file) loadBvh(file);
  });
  window.addEventListener('resize', () => view.resize());

  view.show(0, false);
  view.show(1, false);
  view.resize();
  stats();
  status('');
  connect();
  setInterval(tick, 1000 / data.fps);
  requestAnimationFrame(render);
  window.arflowLive = {
    ready: true,
    sent: () => sent,
    received: () => received,
    latency: () => ({ p50: percentile(rtts, 0.5), p99: percentile(rtts, 0.99) }),
  };
}

// arflow's motion viewer: the page `arflow render --out FILE.html` writes. The C++ side puts the
// motion in <script type="application/json" id="arflow-data"> (see src/io/viewer.cpp for the
// fields) and this bundle after it; the page needs no network.
//
// Frames where the bodies intersect (data.samples[k].penetrating) get red ticks on the scrub bar,
// a red counter and a red frame around the view.
// URL hash parameters (for links and the browser test): #frame=N&sample=K&play=0|1&speed=S
// window.arflowViewer exposes { ready, frame(), frames(), setFrame(n), setSample(k), play(on) }.
import { baseStyle, createScene, escapeHtml, floats, legendHtml } from './scene.js';

export function startViewer(data) {

  const samples = data.samples.map((s) => ({
    name: s.name,
    frames: s.frames,
    persons: [floats(s.actor), floats(s.reactor)],  // [T*55*3] joint positions, metres, y up
    penetrating: s.penetrating || null,              // [T] 0/1, or absent
  }));

  // ---- page ----
  document.title = data.title;
  const style = document.createElement('style');
  style.textContent = baseStyle + `
    #scrub { flex: 1; -webkit-appearance: none; appearance: none; height: 10px; border-radius: 5px;
             background-color: #dfe2e8; }
    #scrub::-webkit-slider-thumb { -webkit-appearance: none; width: 12px; height: 20px; border-radius: 3px; background: #333; }
    #scrub::-moz-range-thumb { width: 12px; height: 20px; border-radius: 3px; background: #333; }
    #counter { min-width: 150px; font-variant-numeric: tabular-nums; }
    #counter.hit { color: #c00; font-weight: 600; }
    #hitframe { position: absolute; inset: 0 0 54px 0; border: 4px solid #e33; box-sizing: border-box;
                pointer-events: none; display: none; }
  `;
  document.head.appendChild(style);
  document.body.innerHTML = `
    <div id="view"></div>
    <div id="hitframe"></div>
    <div id="legend">${legendHtml(data, '<span id="hitnote"></span>')}</div>
    <div id="bar">
      <button id="play" title="play / pause (space)">pause</button>
      <input id="scrub" type="range" min="0" value="0" step="1" title="frame">
      <span id="counter"></span>
      <label>speed <select id="speed">
        <option value="0.25">0.25x</option><option value="0.5">0.5x</option>
        <option value="1" selected>1x</option><option value="2">2x</option></select></label>
      <label id="samplebox">sample <select id="sample"></select></label>
    </div>`;
  const $ = (id) => document.getElementById(id);
  samples.forEach((s, k) => $('sample').add(new Option(s.name, String(k))));
  if (samples.length < 2) $('samplebox').style.display = 'none';

  // ---- scene ----
  const view = createScene($('view'), data);
  const pelvis = (s, p) => [s.persons[p][0], s.persons[p][1], s.persons[p][2]];
  // Frames the first frame of a sample: looking across the line between the two persons.
  const frameCamera = (s) => view.frameCamera(pelvis(s, 0), pelvis(s, 1));

  // ---- state ----
  const hash = new URLSearchParams(location.hash.slice(1));
  let sampleIndex = Math.min(Math.max(0, parseInt(hash.get('sample') || '0', 10) || 0), samples.length - 1);
  let time = 0;  // seconds into the sample
  let playing = hash.get('play') !== '0';
  let speed = Math.min(4, Math.max(0.05, parseFloat(hash.get('speed') || '1') || 1));
  const current = () => samples[sampleIndex];
  const frameOf = () => Math.min(current().frames - 1, Math.max(0, Math.floor(time * data.fps + 1e-6)));
  const timeOf = (n) => Math.min(current().frames - 1, Math.max(0, Math.floor(Number(n) || 0))) / data.fps;

  function markPenetration() {  // red ticks on the scrub bar where the bodies intersect
    const s = current();
    const n = s.frames;
    const stops = [];  // hard stops: transparent up to a tick, red across it, transparent after
    if (s.penetrating) {
      for (let t = 0; t < n; ++t) {
        if (!s.penetrating[t]) continue;
        const a = (100 * t) / n, b = (100 * (t + 1)) / n;
        stops.push(`transparent ${a}%`, `#e33 ${a}%`, `#e33 ${b}%`, `transparent ${b}%`);
      }
    }
    $('scrub').style.backgroundImage = stops.length ? `linear-gradient(to right, transparent 0%, ${stops.join(', ')})` : 'none';
    const count = s.penetrating ? s.penetrating.reduce((a, b) => a + b, 0) : 0;
    $('hitnote').textContent = s.penetrating ? ` · bodies intersect in ${count} of ${n} frames (red)` : '';
  }

  function setSample(k) {
    sampleIndex = Math.min(Math.max(0, k), samples.length - 1);
    $('sample').value = String(sampleIndex);
    $('scrub').max = String(current().frames - 1);
    time = Math.min(time, (current().frames - 1) / data.fps);
    markPenetration();
    draw();
  }

  function draw() {
    const s = current(), t = frameOf();
    s.persons.forEach((positions, p) => view.pose(p, positions, t));
    const hit = !!(s.penetrating && s.penetrating[t]);
    $('hitframe').style.display = hit ? 'block' : 'none';  // a red frame; the bodies keep their colours
    $('scrub').value = String(t);
    $('counter').textContent = `frame ${t + 1} / ${s.frames} · ${(t / data.fps).toFixed(2)} s`;
    $('counter').className = hit ? 'hit' : '';
    $('play').textContent = playing ? 'pause' : 'play';
    view.render();
  }

  function resize() {
    view.resize();
    draw();
  }

  let last = null;
  function tick(now) {
    if (playing && last !== null) {
      time += ((now - last) / 1000) * speed;
      const duration = current().frames / data.fps;
      if (time >= duration) time %= duration;
    }
    last = now;
    draw();
    requestAnimationFrame(tick);
  }

  $('play').onclick = () => { playing = !playing; draw(); };
  $('scrub').oninput = (e) => { playing = false; time = Number(e.target.value) / data.fps; draw(); };
  if (![...$('speed').options].some((o) => Number(o.value) === speed)) $('speed').add(new Option(`${speed}x`, String(speed)));
  $('speed').value = String(speed);
  $('speed').onchange = (e) => { speed = Number(e.target.value); };
  $('sample').onchange = (e) => setSample(Number(e.target.value));
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;  // the control's own keys
    if (e.code === 'Space') { playing = !playing; e.preventDefault(); }
    if (e.code === 'ArrowRight') { playing = false; time = timeOf(frameOf() + 1); }
    if (e.code === 'ArrowLeft') { playing = false; time = timeOf(frameOf() - 1); }
    draw();
  });
  window.addEventListener('resize', resize);

  if (hash.has('frame')) time = Math.max(0, parseInt(hash.get('frame'), 10) || 0) / data.fps;  // clamped by setSample
  frameCamera(current());
  setSample(sampleIndex);
  resize();
  requestAnimationFrame(tick);

  window.arflowViewer = {
    ready: true,
    frame: frameOf,
    frames: () => current().frames,
    setFrame: (n) => { playing = false; time = timeOf(n); draw(); },
    setSample,
    play: (on) => { playing = !!on; draw(); },
  };
}

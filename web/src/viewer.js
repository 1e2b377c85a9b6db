// arflow's motion viewer: the page `arflow render --out FILE.html` writes. The C++ side puts the
// motion in <script type="application/json" id="arflow-data"> (see src/io/viewer.cpp for the
// fields) and this bundle after it; the page needs no network.
//
// Frames where the bodies intersect (data.samples[k].penetrating) get red ticks on the scrub bar,
// a red counter and a red frame around the view.
// URL hash parameters (for links and the browser test): #frame=N&sample=K&play=0|1&speed=S
// window.arflowViewer exposes { ready, frame(), frames(), setFrame(n), setSample(k), play(on) }.
import {
  Color, CylinderGeometry, DirectionalLight, GridHelper, HemisphereLight, InstancedMesh, Matrix4, Mesh,
  MeshLambertMaterial, PerspectiveCamera, PlaneGeometry, Quaternion, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('arflow-data').textContent);

// base64 of little-endian float32 -> Float32Array
function floats(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

const samples = data.samples.map((s) => ({
  name: s.name,
  frames: s.frames,
  persons: [floats(s.actor), floats(s.reactor)],  // [T*55*3] joint positions, metres, y up
  penetrating: s.penetrating || null,              // [T] 0/1, or absent
}));
const J = data.parents.length;
const bones = [];
for (let j = 0; j < J; ++j) if (data.parents[j] >= 0 && data.radii[j] > 0) bones.push(j);

// ---- page ----
document.title = data.title;
const style = document.createElement('style');
style.textContent = `
  html, body { margin: 0; height: 100%; overflow: hidden; font: 13px system-ui, sans-serif; background: #f4f5f7; }
  #view { position: absolute; inset: 0 0 54px 0; }
  #bar { position: absolute; left: 0; right: 0; bottom: 0; height: 54px; display: flex; align-items: center;
         gap: 10px; padding: 0 12px; background: #fff; border-top: 1px solid #ddd; box-sizing: border-box; }
  #bar button { width: 64px; }
  #scrub { flex: 1; -webkit-appearance: none; appearance: none; height: 10px; border-radius: 5px;
           background-color: #dfe2e8; }
  #scrub::-webkit-slider-thumb { -webkit-appearance: none; width: 12px; height: 20px; border-radius: 3px; background: #333; }
  #scrub::-moz-range-thumb { width: 12px; height: 20px; border-radius: 3px; background: #333; }
  #counter { min-width: 150px; font-variant-numeric: tabular-nums; }
  #counter.hit { color: #c00; font-weight: 600; }
  #hitframe { position: absolute; inset: 0 0 54px 0; border: 4px solid #e33; box-sizing: border-box;
              pointer-events: none; display: none; }
  #legend { position: absolute; left: 12px; top: 10px; background: rgba(255,255,255,.85); padding: 6px 10px;
            border-radius: 4px; }
  .sw { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin: 0 4px 0 10px; }
`;
document.head.appendChild(style);
document.body.innerHTML = `
  <div id="view"></div>
  <div id="hitframe"></div>
  <div id="legend"><b>${escapeHtml(data.title)}</b>
    <span class="sw" style="background:${data.colors.actor}"></span>actor
    <span class="sw" style="background:${data.colors.reactor}"></span>reactor
    <span id="hitnote"></span></div>
  <div id="bar">
    <button id="play" title="play / pause (space)">pause</button>
    <input id="scrub" type="range" min="0" value="0" step="1" title="frame">
    <span id="counter"></span>
    <label>speed <select id="speed">
      <option value="0.25">0.25x</option><option value="0.5">0.5x</option>
      <option value="1" selected>1x</option><option value="2">2x</option></select></label>
    <label id="samplebox">sample <select id="sample"></select></label>
  </div>`;
function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}
const $ = (id) => document.getElementById(id);
samples.forEach((s, k) => $('sample').add(new Option(s.name, String(k))));
if (samples.length < 2) $('samplebox').style.display = 'none';

// ---- scene ----
const view = $('view');
const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new Scene();
scene.background = new Color(0xf4f5f7);
scene.add(new HemisphereLight(0xffffff, 0x8a8f99, 2.2));
const sun = new DirectionalLight(0xffffff, 1.6);
sun.position.set(2, 5, 3);
scene.add(sun);
const floor = new Mesh(new PlaneGeometry(40, 40), new MeshLambertMaterial({ color: 0xe2e4e8 }));
floor.rotation.x = -Math.PI / 2;
scene.add(floor);
const grid = new GridHelper(40, 80, 0xb8bcc4, 0xcfd2d8);
grid.position.y = 0.001;
scene.add(grid);

const cylinder = new CylinderGeometry(1, 1, 1, 14, 1, true);
const sphere = new SphereGeometry(1, 14, 10);
const figures = [data.colors.actor, data.colors.reactor].map((color) => {
  const material = new MeshLambertMaterial({ color: new Color(color) });
  const limbs = new InstancedMesh(cylinder, material, bones.length);
  const joints = new InstancedMesh(sphere, material, 2 * bones.length);
  scene.add(limbs, joints);
  return { material, limbs, joints };
});

const camera = new PerspectiveCamera(40, 1, 0.05, 100);
const controls = new OrbitControls(camera, renderer.domElement);

// Frames the first frame of a sample: looking across the line between the two persons.
function frameCamera(s) {
  const pelvis = (p) => new Vector3(s.persons[p][0], s.persons[p][1], s.persons[p][2]);
  const a = pelvis(0), b = pelvis(1);
  const mid = a.clone().add(b).multiplyScalar(0.5);
  const across = b.clone().sub(a).setY(0);
  if (across.lengthSq() < 1e-6) across.set(1, 0, 0);
  const side = new Vector3(-across.z, 0, across.x).normalize();
  const distance = Math.max(3.5, 1.6 * across.length() + 2.5);
  controls.target.set(mid.x, 0.9, mid.z);
  camera.position.copy(controls.target).addScaledVector(side, distance).add(new Vector3(0, 0.8, 0));
  controls.update();
}

const m = new Matrix4(), q = new Quaternion(), up = new Vector3(0, 1, 0);
const pa = new Vector3(), pb = new Vector3(), dir = new Vector3(), scale = new Vector3();
function pose(figure, positions, t) {
  const at = (j, v) => v.fromArray(positions, (t * J + j) * 3);
  bones.forEach((j, i) => {
    const r = data.radii[j];
    at(data.parents[j], pa);
    at(j, pb);
    dir.subVectors(pb, pa);
    const length = dir.length();
    q.setFromUnitVectors(up, length > 1e-9 ? dir.multiplyScalar(1 / length) : up);
    figure.limbs.setMatrixAt(i, m.compose(pa.clone().add(pb).multiplyScalar(0.5), q, scale.set(r, length, r)));
    figure.joints.setMatrixAt(2 * i, m.compose(pa, q, scale.set(r, r, r)));
    figure.joints.setMatrixAt(2 * i + 1, m.compose(pb, q, scale.set(r, r, r)));
  });
  figure.limbs.instanceMatrix.needsUpdate = true;
  figure.joints.instanceMatrix.needsUpdate = true;
}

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
  figures.forEach((f, p) => pose(f, s.persons[p], t));
  const hit = !!(s.penetrating && s.penetrating[t]);
  $('hitframe').style.display = hit ? 'block' : 'none';  // a red frame; the bodies keep their colours
  $('scrub').value = String(t);
  $('counter').textContent = `frame ${t + 1} / ${s.frames} · ${(t / data.fps).toFixed(2)} s`;
  $('counter').className = hit ? 'hit' : '';
  $('play').textContent = playing ? 'pause' : 'play';
  renderer.render(scene, camera);
}

function resize() {
  const w = view.clientWidth || 1, h = view.clientHeight || 1;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = '100%';
  renderer.domElement.style.height = '100%';
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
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
controls.addEventListener('change', () => renderer.render(scene, camera));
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

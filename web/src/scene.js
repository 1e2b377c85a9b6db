// What both pages draw with: the three.js scene, two capsule figures (actor blue, reactor green)
// posed from joint positions, and a camera that looks across the line between the two persons.
import {
  Color, CylinderGeometry, DirectionalLight, GridHelper, HemisphereLight, InstancedMesh, Matrix4, Mesh,
  MeshLambertMaterial, PerspectiveCamera, PlaneGeometry, Quaternion, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// base64 of little-endian float32 -> Float32Array
export function floats(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

// The page's common style: the view above a 54 px bar, a legend at the top left.
export const baseStyle = `
  html, body { margin: 0; height: 100%; overflow: hidden; font: 13px system-ui, sans-serif; background: #f4f5f7; }
  #view { position: absolute; inset: 0 0 54px 0; }
  #bar { position: absolute; left: 0; right: 0; bottom: 0; height: 54px; display: flex; align-items: center;
         gap: 10px; padding: 0 12px; background: #fff; border-top: 1px solid #ddd; box-sizing: border-box; }
  #bar button { width: 64px; }
  #legend { position: absolute; left: 12px; top: 10px; background: rgba(255,255,255,.85); padding: 6px 10px;
            border-radius: 4px; }
  .sw { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin: 0 4px 0 10px; }
`;

export function legendHtml(data, extra = '') {
  return `<b>${escapeHtml(data.title)}</b>
    <span class="sw" style="background:${data.colors.actor}"></span>actor
    <span class="sw" style="background:${data.colors.reactor}"></span>reactor ${extra}`;
}

// The scene in element `view`. data: parents [J], radii [J], colors {actor, reactor}.
// Returns { pose(p, positions, t), frameCamera(a, b), render(), resize() }: positions is
// [T*J*3] joint positions in metres (y up), t the frame; a, b the two pelvis positions [3].
export function createScene(view, data) {
  const J = data.parents.length;
  const bones = [];
  for (let j = 0; j < J; ++j) if (data.parents[j] >= 0 && data.radii[j] > 0) bones.push(j);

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
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);

  function frameCamera(a3, b3) {
    const a = new Vector3(...a3), b = new Vector3(...b3);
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
  function pose(p, positions, t) {
    const figure = figures[p];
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
  const show = (p, on) => { figures[p].limbs.visible = on; figures[p].joints.visible = on; };

  function resize() {
    const w = view.clientWidth || 1, h = view.clientHeight || 1;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }
  return { pose, show, frameCamera, render, resize };
}

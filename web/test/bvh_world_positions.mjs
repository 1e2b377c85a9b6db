// Reads a BVH file with three.js's BVHLoader and plays its animation clip with three's
// AnimationMixer, writing every joint's world position at every frame as JSON:
//   node web/test/bvh_world_positions.mjs FILE.bvh OUT.json
//   OUT.json: { "frames": T, "frame_time": s, "names": [J names], "positions": [T][J][3] }
// An independent reader for arflow's BVH export test (tests/io/test_io.cpp).
import { readFileSync, writeFileSync } from 'node:fs';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const [bvhPath, outPath] = process.argv.slice(2);
if (!bvhPath || !outPath) {
  console.error('usage: node bvh_world_positions.mjs FILE.bvh OUT.json');
  process.exit(2);
}
const text = readFileSync(bvhPath, 'utf8');
const { skeleton, clip } = new BVHLoader().parse(text);
const frameTime = parseFloat(/Frame Time:\s*([0-9.eE+-]+)/.exec(text)[1]);
const frames = parseInt(/Frames:\s*([0-9]+)/.exec(text)[1], 10);
const joints = skeleton.bones.filter((b) => b.name !== 'ENDSITE');
const root = skeleton.bones[0];

const mixer = new AnimationMixer(root);
const action = mixer.clipAction(clip);
action.setLoop(LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

const positions = [];
const p = new Vector3();
for (let t = 0; t < frames; ++t) {
  mixer.setTime(t * frameTime);
  root.updateMatrixWorld(true);
  positions.push(joints.map((b) => b.getWorldPosition(p).toArray()));
}
writeFileSync(outPath, JSON.stringify({ frames, frame_time: frameTime, names: joints.map((b) => b.name), positions }));

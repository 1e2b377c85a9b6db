// SMPL-X forward kinematics for the live page (live.js), from the skeleton's rest joints: the same
// rule as arflow's C++ FK (src/motion/skeleton.cpp), checked against it by
// tests/io/test_io.cpp (Viewer.LivePageForwardKinematicsEqualsOurs, through web/test/live_page_fk.mjs).
import { Quaternion, Vector3 } from 'three';

// Forward kinematics of one frame (168 axis-angle floats at `frame[at..]`) -> out [55*3] positions:
// pelvis = rest pelvis + translation; each joint = parent + parent's world rotation x rest offset.
export function makeFk(rest, parents) {
  const J = parents.length;
  const offsets = [];
  for (let j = 0; j < J; ++j) {
    const p = parents[j];
    offsets.push(p < 0 ? new Vector3(rest[0], rest[1], rest[2])
      : new Vector3(rest[3 * j] - rest[3 * p], rest[3 * j + 1] - rest[3 * p + 1], rest[3 * j + 2] - rest[3 * p + 2]));
  }
  const world = Array.from({ length: J }, () => new Quaternion());
  const local = new Quaternion(), axis = new Vector3(), v = new Vector3();
  return (frame, at, out) => {
    for (let j = 0; j < J; ++j) {
      axis.set(frame[at + 3 * j], frame[at + 3 * j + 1], frame[at + 3 * j + 2]);
      const angle = axis.length();
      if (angle > 1e-12) local.setFromAxisAngle(axis.multiplyScalar(1 / angle), angle);
      else local.identity();
      const p = parents[j];
      if (p < 0) {
        world[j].copy(local);
        v.copy(offsets[j]).add(axis.set(frame[at + 165], frame[at + 166], frame[at + 167]));
      } else {
        world[j].multiplyQuaternions(world[p], local);
        v.copy(offsets[j]).applyQuaternion(world[p]).add(axis.fromArray(out, 3 * p));
      }
      v.toArray(out, 3 * j);
    }
    return out;
  };
}

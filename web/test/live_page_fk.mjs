// Runs the live page's forward kinematics (web/src/fk.js) on the actors of a live page, as the
// page does: the page's JSON data (rest joints, parents, base64 float32 motions) -> every joint's
// position at every frame, as JSON:
//   node web/test/live_page_fk.mjs PAGE.html OUT.json
//   OUT.json: { "actors": [ { "name", "frames", "positions": [T][55][3] } ] }
// An independent check of the page's FK for tests/io/test_io.cpp.
import { readFileSync, writeFileSync } from 'node:fs';
import { makeFk } from '../src/fk.js';

const [pagePath, outPath] = process.argv.slice(2);
if (!pagePath || !outPath) {
  console.error('usage: node live_page_fk.mjs PAGE.html OUT.json');
  process.exit(2);
}
const html = readFileSync(pagePath, 'utf8');
const found = /<script type="application\/json" id="arflow-data">([\s\S]*?)<\/script>/.exec(html);
if (!found) {
  console.error(`${pagePath}: no arflow-data script`);
  process.exit(1);
}
const data = JSON.parse(found[1]);
const J = data.parents.length, FRAME = 168;
const fk = makeFk(data.rest, data.parents);
const actors = data.actors.map((a) => {
  const bytes = Buffer.from(a.motion, 'base64');
  const motion = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
  const positions = [];
  const out = new Array(3 * J);
  for (let t = 0; t < a.frames; ++t) {
    fk(motion, t * FRAME, out);
    positions.push(Array.from({ length: J }, (_, j) => out.slice(3 * j, 3 * j + 3)));
  }
  return { name: a.name, frames: a.frames, positions };
});
writeFileSync(outPath, JSON.stringify({ actors }));

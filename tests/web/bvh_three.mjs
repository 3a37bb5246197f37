// animation.bvh read by three.js's own BVHLoader (three from web/node_modules): the hierarchy with every
// H-Anim joint, the frame count and rate, and a joint's rotation at a frame as the file states it.
//
// node bvh_three.mjs WEB_DIR FILE.bvh TIMELINE.json
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [web, file, timelineFile] = process.argv.slice(2);
const three = resolve(web, 'node_modules/three');
const { BVHLoader } = await import(pathToFileURL(resolve(three, 'examples/jsm/loaders/BVHLoader.js')).href);
const THREE = await import(pathToFileURL(resolve(three, 'build/three.module.js')).href);

let failed = 0;
function check(ok, what, detail = '') {
  if (!ok) ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
}

const text = readFileSync(file, 'utf8');
const timeline = JSON.parse(readFileSync(timelineFile, 'utf8'));
const { skeleton, clip } = new BVHLoader().parse(text);
const joints = skeleton.bones.filter((b) => b.name !== 'ENDSITE');
check(joints.length === 57, 'the 57 joints', `${joints.length}`);
for (const name of ['humanoid_root', 'r_shoulder', 'r_elbow', 'r_wrist', 'l_index3', 'skullbase', 'temporomandibular']) {
  check(joints.some((b) => b.name === name), `joint ${name}`);
}
const frames = Math.round(timeline.duration * timeline.fps);
const times = clip.tracks[0].times;
check(times.length === frames, 'one keyframe per frame', `${times.length} for ${frames}`);
check(Math.abs(clip.duration - (frames - 1) / timeline.fps) < 1e-4, 'the clip lasts the frames', `${clip.duration}`);
// The root carries the body's height in its position channels (its OFFSET is zero, so no importer adds it
// twice): at frame 0 the right shoulder stands where the body has it, in the file's centimetres.
const root = clip.tracks.find((t) => t.name === 'humanoid_root.position');
skeleton.bones[0].position.set(root.values[0], root.values[1], root.values[2]);
skeleton.bones[0].updateMatrixWorld(true);
const shoulder = new THREE.Vector3().setFromMatrixPosition(joints.find((b) => b.name === 'r_shoulder').matrixWorld);
check(shoulder.y > 135 && shoulder.y < 150 && shoulder.x < -10, 'the right shoulder where the body has it',
  `${shoulder.toArray().map((v) => v.toFixed(1))}`);
// The elbow bends during the stroke: its quaternion track differs from identity there.
const stroke = timeline.gestures[0].phases.find((p) => p.type === 'stroke');
const track = clip.tracks.find((t) => t.name === 'r_elbow.quaternion');
const k = Math.round(stroke.start * timeline.fps);
const w = Math.abs(track.values[4 * k + 3]);
check(w < 0.99, 'the right elbow is bent at the stroke', `w = ${w.toFixed(3)}`);
process.exit(failed ? 1 : 0);

// node validate_glb.mjs WEB_DIR FILE.glb: validates a GLB with the Khronos glTF validator (npm
// gltf-validator, from WEB_DIR/node_modules). Passes with 0 errors; prints every issue it reports.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const [web, file] = process.argv.slice(2);
if (!web || !file) {
  console.error('usage: node validate_glb.mjs WEB_DIR FILE.glb');
  process.exit(2);
}
let validator;
try {
  validator = createRequire(resolve(web, 'package.json'))('gltf-validator');
} catch {
  console.error(`gltf-validator is not installed in ${web}/node_modules: run scripts/setup-web.sh`);
  process.exit(1);
}
const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), { maxIssues: 200 });
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
for (const m of messages) console.log(`${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
const info = report.info || {};
console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints; ` +
  `${info.animationCount} animation(s), ${info.skinCount ?? '?'} skin(s), ${info.totalVertexCount} vertices, ${info.maxAttributes} attributes`);
const ok = numErrors === 0 && numWarnings === 0 && info.animationCount === 1;
console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
process.exit(ok ? 0 : 1);

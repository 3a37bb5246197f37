// The viewer in a real browser (headless Debian chromium through playwright-core): `coverbal view` serves a
// render's folder; the page loads without console errors, the avatar is visible, ?t= opens paused at that
// time, the pose at rest and at the stroke differ where the arms are (and not at the legs), play/pause
// and scrubbing move the time, the timeline shows the gesture's stroke.
//
// node viewer_test.mjs --web WEB_DIR --coverbal COVERBAL --outdir OUTDIR [--chromium PATH]
//                      [--screenshots DIR] [--image PATH]    (--image: keep the stroke screenshot there)
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { checker, chromiumArgs, collectErrors, meanDiff, startServer } from './browser.mjs';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const k of ['web', 'coverbal', 'outdir']) {
  if (!args[k]) {
    console.error('usage: node viewer_test.mjs --web WEB_DIR --coverbal COVERBAL --outdir OUTDIR [--chromium PATH] [--screenshots DIR] [--image PATH]');
    process.exit(2);
  }
}
const require = createRequire(resolve(args.web, 'package.json'));
let chromium, PNG;
try {
  ({ chromium } = require('playwright-core'));
  ({ PNG } = require('pngjs'));
} catch {
  console.error(`playwright-core and pngjs are not installed in ${args.web}/node_modules: run scripts/setup-web.sh`);
  process.exit(1);
}
const shots = resolve(args.screenshots ?? join(args.outdir, 'screenshots'));
mkdirSync(shots, { recursive: true });

const { check, exit } = checker();

// `coverbal view OUTDIR --port 0`: the address from its first line.
const startView = () =>
  startServer(args.coverbal, ['view', args.outdir, '--port', '0', '--for', '110'], /http:\/\/127\.0\.0\.1:\d+\//);

const png = (buffer) => PNG.sync.read(buffer);
// Fraction of the box's pixels for which pred(r, g, b) holds.
function fraction(img, box, pred) {
  let hit = 0, n = 0;
  for (let y = Math.max(0, box.y | 0); y < Math.min(img.height, box.y + box.h); ++y) {
    for (let x = Math.max(0, box.x | 0); x < Math.min(img.width, box.x + box.w); ++x) {
      const i = (y * img.width + x) * 4;
      if (pred(img.data[i], img.data[i + 1], img.data[i + 2])) ++hit;
      ++n;
    }
  }
  return n ? hit / n : 0;
}
function meanRgb(img, box) {
  const c = [0, 0, 0];
  let n = 0;
  for (let y = Math.max(0, box.y | 0); y < Math.min(img.height, box.y + box.h); ++y) {
    for (let x = Math.max(0, box.x | 0); x < Math.min(img.width, box.x + box.w); ++x) {
      const i = (y * img.width + x) * 4;
      for (let k = 0; k < 3; ++k) c[k] += img.data[i + k];
      ++n;
    }
  }
  return c.map((v) => v / Math.max(n, 1));
}
const around = (p, r) => ({ x: p.x - r, y: p.y - r, w: 2 * r, h: 2 * r });

const timeline = JSON.parse(readFileSync(join(args.outdir, 'timeline.json'), 'utf8'));
const stroke = timeline.gestures?.[0]?.phases?.find((p) => p.type === 'stroke');
const strokeTime = stroke ? 0.5 * (stroke.start + stroke.end) : timeline.duration / 2;

// Bad input gets a clear error and the documented exit status (1 invalid input, 2 usage).
for (const [argv, code, what] of [
  [['view', join(args.outdir, 'no-such-folder')], 1, 'a missing folder'],
  [['view', join(args.outdir, 'screenshots-none')], 1, 'a folder without index.html'],
  [['view', args.outdir, '--port', '70000'], 2, 'a port out of range'],
]) {
  if (what === 'a folder without index.html') mkdirSync(argv[1], { recursive: true });
  const r = spawnSync(args.coverbal, argv, { encoding: 'utf8', timeout: 10000 });
  check(r.status === code && r.stderr.includes('error'), `view refuses ${what}`, `exit ${r.status}: ${r.stderr.trim()}`);
}

const { child, url } = await startView();
let browser;
try {
  // The server: the page, a byte range of the audio, nothing outside the folder.
  const index = await fetch(url);
  check(index.status === 200 && (index.headers.get('content-type') || '').startsWith('text/html'), 'view serves index.html');
  const range = await fetch(`${url}speech.wav`, { headers: { Range: 'bytes=0-3' } });
  const head = Buffer.from(await range.arrayBuffer()).toString('latin1');
  check(range.status === 206 && head === 'RIFF', 'view answers byte ranges', `${range.status} ${JSON.stringify(head)}`);
  const escape = await fetch(`${url}..%2f..%2f..%2fetc%2fpasswd`);
  check(escape.status === 404, 'view serves nothing outside OUTDIR', `${escape.status}`);

  browser = await chromium.launch({
    executablePath: args.chromium ?? '/usr/bin/chromium',
    headless: true,
    args: chromiumArgs,
  });
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 }, deviceScaleFactor: 1 });
  const errors = collectErrors(page);

  async function open(t) {
    await page.goto(`${url}index.html?t=${t}`);
    await page.waitForFunction(() => window.coverbal && (window.coverbal.ready || window.coverbal.error), null, { timeout: 30000 });
    const error = await page.evaluate(() => window.coverbal.error);
    if (error) throw new Error(`the viewer reported: ${error}`);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const joints = await page.evaluate(() =>
      ({
        ...Object.fromEntries(['r_wrist', 'l_wrist', 'r_knee', 'l_knee', 'vt6'].map((n) => [n, window.coverbal.jointOnPage(n)])),
        cheek: window.coverbal.jointOnPage('skullbase', [0.035, 0.04, 0.085]),
      }));
    const shot = await page.screenshot();
    return { joints, shot, img: png(shot), time: await page.evaluate(() => window.coverbal.time()) };
  }

  const rest = await open(0);
  writeFileSync(join(shots, 'rest.png'), rest.shot);
  const view = await page.evaluate(() => window.coverbal.viewRect());
  const bg = [42, 48, 57]; // the scene's background, 0x2a3039
  const notBackground = (r, g, b) => Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 40;
  const covered = fraction(rest.img, { x: view.x, y: view.y, w: view.width, h: view.height }, notBackground);
  check(covered > 0.04, 'the avatar is visible', `${(100 * covered).toFixed(1)}% of the view is not background`);
  const chest = fraction(rest.img, around(rest.joints.vt6, 6), (r, g, b) => b > r + 15 && b > 90);
  check(chest > 0.8, 'the chest is the grey-blue of the clothes', `${(100 * chest).toFixed(0)}% of its pixels`);
  // The face: lighter than the clothes and warm (skin), so it reads against the body.
  const luminance = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  const cheek = meanRgb(rest.img, around(rest.joints.cheek, 3)), shirt = meanRgb(rest.img, around(rest.joints.vt6, 6));
  check(luminance(cheek) > luminance(shirt) + 10 && cheek[0] > cheek[2] + 25, 'the face is lighter skin',
    `cheek rgb(${cheek.map(Math.round)}), chest rgb(${shirt.map(Math.round)})`);

  const at = await open(strokeTime);
  writeFileSync(join(shots, 'stroke.png'), at.shot);
  if (args.image) copyFileSync(join(shots, 'stroke.png'), resolve(args.image));
  check(Math.abs(at.time - strokeTime) < 1e-6, '?t= opens at that time', `${at.time} for ${strokeTime}`);
  await page.waitForTimeout(300);
  const later = await page.evaluate(() => window.coverbal.time());
  check(later === at.time, '?t= opens paused', `${later}`);

  // The arms moved, the legs did not.
  for (const j of ['r_wrist', 'l_wrist']) {
    const moved = Math.hypot(at.joints[j].x - rest.joints[j].x, at.joints[j].y - rest.joints[j].y);
    check(moved > 40, `${j} moves on the page between rest and stroke`, `${moved.toFixed(0)} px`);
    const d = Math.max(meanDiff(rest.img, at.img, around(at.joints[j], 25)), meanDiff(rest.img, at.img, around(rest.joints[j], 25)));
    check(d > 12, `the picture differs where the ${j[0]} arm is`, `mean difference ${d.toFixed(1)}`);
  }
  for (const j of ['r_knee', 'l_knee']) {
    const d = meanDiff(rest.img, at.img, around(rest.joints[j], 25));
    check(d < 2, `the picture is the same at ${j}`, `mean difference ${d.toFixed(2)}`);
  }
  // The timeline shows the stroke (its orange) and the cursor in it (white).
  const tl = await page.evaluate(() => {
    const r = document.getElementById('timeline').getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  const orange = fraction(at.img, tl, (r, g, b) => r > 200 && g > 110 && g < 150 && b < 90);
  check(orange > 0.002, 'the timeline shows the stroke phase', `${(100 * orange).toFixed(2)}%`);

  // Scrubbing and playing move the time.
  await page.evaluate(() => {
    const s = document.getElementById('scrub');
    s.value = '1';
    s.dispatchEvent(new Event('input'));
  });
  const scrubbed = await page.evaluate(() => window.coverbal.time());
  check(Math.abs(scrubbed - 1) < 0.01, 'the scrub bar sets the time', `${scrubbed}`);
  await page.click('#play');
  await page.waitForTimeout(400);
  await page.click('#play');
  const played = await page.evaluate(() => window.coverbal.time());
  await page.waitForTimeout(200);
  const paused = await page.evaluate(() => window.coverbal.time());
  check(played > scrubbed, 'play advances the time', `${scrubbed} -> ${played}`);
  check(paused === played, 'pause stops it', `${played} -> ${paused}`);

  check(errors.length === 0, 'no console errors', errors.join(' | '));
} catch (e) {
  check(false, 'the browser test ran', e.message);
} finally {
  if (browser) await browser.close();
  child.kill('SIGTERM');
}
exit();

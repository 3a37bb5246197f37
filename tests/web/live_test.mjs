// coverbal serve's page in a real browser (headless Debian chromium through playwright-core): the page
// opens an agent and follows it; a block typed into the page and sent gets its feedback in the page's log;
// the avatar moves (screenshots at rest and during the gesture differ where the arm is); the speech arrives
// as audio; no console errors.
//
// node live_test.mjs --web WEB_DIR --coverbal COVERBAL [--chromium PATH] [--screenshots DIR]
import { createRequire } from 'node:module';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { checker, chromiumArgs, collectErrors, meanDiff, startServer } from './browser.mjs';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
if (!args.web || !args.coverbal) {
  console.error('usage: node live_test.mjs --web WEB_DIR --coverbal COVERBAL [--chromium PATH] [--screenshots DIR]');
  process.exit(2);
}
const require = createRequire(resolve(args.web, 'package.json'));
const { chromium } = require('playwright-core');
const { PNG } = require('pngjs');
const shots = resolve(args.screenshots ?? 'live-screenshots');
mkdirSync(shots, { recursive: true });

const { check, exit } = checker();

const { child: server, url: address } = await startServer(args.coverbal, ['serve', '--port', '0', '--for', '100'],
  /listening on (http:\/\/127\.0\.0\.1:\d+)/);
const url = `${address}/`;

const block = `<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="live1">
  <speech id="s1"><text>Look at this, it is a big gesture <sync id="big"/> that I make.</text></speech>
  <gesture id="g1" lexeme="BEAT" mode="RIGHT_HAND" stroke="s1:big"/>
</bml>`;

let browser;
try {
  const glb = await fetch(`${url}avatar.glb`);
  check(glb.status === 200 && (await glb.arrayBuffer()).byteLength > 10000, 'serve serves the avatar', `${glb.status}`);
  browser = await chromium.launch({ executablePath: args.chromium ?? '/usr/bin/chromium', headless: true, args: chromiumArgs });
  const page = await browser.newPage({ viewport: { width: 1000, height: 800 }, deviceScaleFactor: 1 });
  const errors = collectErrors(page);
  await page.goto(url);
  await page.waitForFunction(() => window.coverbal?.ready && window.coverbal.live?.frames > 10, null, { timeout: 30000 });
  const state = () => page.evaluate(() => ({ ...window.coverbal.live, feedback: window.coverbal.live.feedback.slice() }));
  let s = await state();
  check(s.agent > 0, 'the page opens an agent', `agent ${s.agent}`);
  const f0 = s.frames;
  await page.waitForTimeout(500);
  s = await state();
  check(s.frames - f0 > 15, 'frames arrive from /stream', `${s.frames - f0} in 0.5 s`);
  const view = { x: 0, y: 0, w: 1000, h: 590 };
  const rest = await page.screenshot({ clip: { x: 0, y: 0, width: 1000, height: 590 } });
  writeFileSync(join(shots, 'live-rest.png'), rest);

  await page.fill('#block', block);
  await page.click('#send');
  await page.waitForFunction(() => window.coverbal.live.feedback.some((m) => m.includes('live1:g1:stroke"')), null, { timeout: 20000 });
  await page.waitForTimeout(200); // the picture is kLatency behind the agent
  const stroke = await page.screenshot({ clip: { x: 0, y: 0, width: 1000, height: 590 } });
  writeFileSync(join(shots, 'live-stroke.png'), stroke);
  const diff = meanDiff(PNG.sync.read(rest), PNG.sync.read(stroke), view);
  check(diff > 0.5, 'the avatar moves while it gestures', `mean difference ${diff.toFixed(2)} over the view`);

  await page.waitForFunction(() => window.coverbal.live.feedback.some((m) => m.startsWith('<blockProgress id="live1:end"')), null, { timeout: 30000 });
  s = await state();
  const order = ['live1:start"', 'live1:s1:start', 'live1:g1:stroke"', 'live1:s1:big', 'live1:s1:end', 'live1:end"'];
  const at = order.map((p) => s.feedback.findIndex((m) => m.includes(p)));
  check(at.every((i, k) => i >= 0 && (k === 0 || i > at[k - 1] || order[k] === 'live1:s1:big')), 'the page logs the feedback in order', at.join(','));
  check(!s.feedback.some((m) => m.startsWith('<warningFeedback')), 'no warnings');
  check(s.audioChunks > 0, 'the speech arrives as audio', `${s.audioChunks} chunks`);
  check(errors.length === 0, 'no console errors', errors.slice(0, 3).join(' | '));
} catch (e) {
  check(false, 'the live page runs', e.message);
} finally {
  if (browser) await browser.close();
  server.kill('SIGINT');
}
exit();

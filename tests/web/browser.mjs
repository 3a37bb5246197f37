// What the browser tests share: headless Debian chromium through playwright-core, and comparing screenshots.
import { spawn } from 'node:child_process';
export const chromiumArgs = ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  '--disable-quic', '--autoplay-policy=no-user-gesture-required']; // playwright gives it a fresh profile of its own

// Every console error, page error, failed request and HTTP error of `page`, as they happen.
export function collectErrors(page) {
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  page.on('response', (r) => r.status() >= 400 && errors.push(`HTTP ${r.status()} for ${r.url()}`));
  return errors;
}

// Mean absolute RGB difference of two screenshots (pngjs images) over a box (page pixels), clipped to the image.
export function meanDiff(a, b, box) {
  let sum = 0, n = 0;
  const x0 = Math.max(0, Math.floor(box.x)), y0 = Math.max(0, Math.floor(box.y));
  const x1 = Math.min(a.width, Math.ceil(box.x + box.w)), y1 = Math.min(a.height, Math.ceil(box.y + box.h));
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const i = (y * a.width + x) * 4;
      sum += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
      ++n;
    }
  }
  return n ? sum / n / 3 : 0;
}

// The tally of a test's checks: each printed as it is made ("ok" or "FAIL", what, and a detail).
export function checker() {
  const c = {
    passed: 0,
    failed: 0,
    check(ok, what, detail = '') {
      if (ok) ++c.passed;
      else ++c.failed;
      console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
    },
    // Prints the tally and exits (1 when a check failed).
    exit() {
      console.log(`${c.passed} passed, ${c.failed} failed`);
      process.exit(c.failed ? 1 : 0);
    },
  };
  return c;
}

// Starts a server command (`coverbal view ...`, `coverbal serve ...`) and resolves with the child and the
// first match of `pattern` in its standard output (the address it prints), within 10 s.
export function startServer(binary, argv, pattern) {
  const child = spawn(binary, argv, { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((ok, fail) => {
    let out = '';
    const timer = setTimeout(() => fail(new Error(`coverbal ${argv[0]} printed no address within 10 s`)), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(pattern);
      if (m) {
        clearTimeout(timer);
        ok({ child, url: m[1] ?? m[0] });
      }
    });
    child.on('exit', (code) => fail(new Error(`coverbal ${argv[0]} exited with ${code}`)));
  });
}

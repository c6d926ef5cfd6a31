// The browser replay in headless Chromium (Debian's chromium, driven by
// playwright-core from replay/node_modules):
//   1. the page opens from the file system with no console error, and its
//      controls work (play, a strike's details on click);
//   2. seeked to the first strike's first contact, with the run's camera, its
//      screenshot matches the OSMesa frame of that instant: the red and the
//      blue robot's silhouettes overlap by at least kMinIoU each
//      (intersection over union of the pixels of each robot's colour).
// Usage: node replay_test.mjs --naobox BUILD/naobox --scenario S.yaml --work DIR
// Exit status 0 pass, 1 fail, 77 skipped (no Chromium).
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith('--') ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []));
const modules = resolve(args.modules);
const { chromium } = require(join(modules, 'playwright-core'));
const { PNG } = require(join(modules, 'pngjs'));

// The stated degree of agreement. Measured on the default fight at its
// first contact: red 0.998, blue 0.968 (the frame's hit label covers part of
// blue's head); the 8-pixel shift of a page margin gave 0.705.
const kMinIoU = 0.9;
const kWidth = 640, kHeight = 480, kFps = 50;

function fail(message) {
  console.error(`replay_test: FAIL: ${message}`);
  process.exit(1);
}

const chromiumPath = ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => existsSync(p));
if (!chromiumPath) {
  console.log('replay_test: SKIP: Chromium is not installed (scripts/test installs it: apt-get install chromium)');
  process.exit(77);
}

// The run: frames at 50 fps fall on replay samples (every second one).
const work = resolve(args.work);
mkdirSync(work, { recursive: true });
const out = join(work, 'run');
const run = spawnSync(args.naobox, ['run', args.scenario, '--out', out, '--force', '--quiet', '--no-plots',
                                    '--fps', String(kFps), '--size', `${kWidth}x${kHeight}`, '--camera', 'side'],
                      { encoding: 'utf8' });
if (run.status !== 0) fail(`naobox run exited ${run.status}: ${run.stderr}`);
const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
const strike = report.strikes.find((s) => s.t_contact_s !== null);
if (!strike) fail('the scenario has no strike that made contact');
// The first frame at or after first contact: frame k shows t = k / fps.
const frame = Math.ceil(strike.t_contact_s * kFps - 1e-9);
const framePath = join(out, 'frames', `frame_${String(frame).padStart(6, '0')}.png`);
const page_url = pathToFileURL(join(out, 'replay.html')).href;

const browser = await chromium.launch({
  executablePath: chromiumPath,
  // Root in a container has no sandbox; WebGL runs on SwiftShader (no GPU).
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const problems = [];
async function open(url) {
  const page = await browser.newPage({ viewport: { width: kWidth, height: kHeight }, deviceScaleFactor: 1 });
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.naoboxReplay && window.naoboxReplay.ready, null, { timeout: 30000 });
  return page;
}

try {
  // 1. The page with its controls.
  const ui = await open(page_url);
  await ui.click('text=Play');
  await ui.waitForTimeout(300);
  await ui.click('text=Pause');
  const index = report.strikes.indexOf(strike);
  await ui.click(`.nb-mark[data-strike="${index}"]`);
  const details = await ui.textContent('.nb-details');
  if (!details.includes(strike.result) || !details.includes('impact impulse')) fail(`strike details show '${details}'`);
  const shown = await ui.evaluate(() => document.querySelector('.nb-overlay').textContent);
  const t_shown = Number(/t ([0-9.]+) s/.exec(shown)?.[1]);
  if (Math.abs(t_shown - strike.t_contact_s) > 1e-3) fail(`clicking the strike shows t = ${t_shown}, not ${strike.t_contact_s}`);
  await ui.close();

  // 2. The bare view at the frame's instant.
  const bare = await open(`${page_url}#bare=1`);
  const t = await bare.evaluate((k) => window.naoboxReplay.seek(window.naoboxReplay.times[k]), frame * (100 / kFps));
  if (Math.abs(t - frame / kFps) > 1e-6) fail(`replay sample at ${t} s, frame at ${frame / kFps} s`);
  const shot = PNG.sync.read(await bare.screenshot());
  writeFileSync(join(work, 'replay_screenshot.png'), PNG.sync.write(shot));
  const osmesa = PNG.sync.read(readFileSync(framePath));
  if (shot.width !== osmesa.width || shot.height !== osmesa.height) {
    fail(`screenshot ${shot.width}x${shot.height}, frame ${osmesa.width}x${osmesa.height}`);
  }
  // A robot's pixel: its hue's channel well above the other two (the ring,
  // floor and text are grey or green; lighting scales all channels alike).
  const isRed = (d, i) => d[i] - Math.max(d[i + 1], d[i + 2]) > 30;
  const isBlue = (d, i) => d[i + 2] - Math.max(d[i], d[i + 1]) > 30;
  const result = {};
  for (const [name, test] of [['red', isRed], ['blue', isBlue]]) {
    let both = 0, either = 0, inShot = 0, inFrame = 0;
    for (let i = 0; i < shot.data.length; i += 4) {
      const a = test(shot.data, i), b = test(osmesa.data, i);
      both += a && b;
      either += a || b;
      inShot += a;
      inFrame += b;
    }
    result[name] = { iou: both / Math.max(either, 1), screenshot_px: inShot, frame_px: inFrame };
  }
  console.log(`replay_test: t = ${frame / kFps} s (frame ${frame}): ${JSON.stringify(result)}`);
  for (const [name, r] of Object.entries(result)) {
    if (r.frame_px < 500) fail(`the frame shows too little of ${name} (${r.frame_px} px)`);
    if (r.iou < kMinIoU) fail(`${name}'s silhouettes overlap by ${r.iou.toFixed(3)} < ${kMinIoU} (see ${work})`);
  }
  await bare.close();
  if (problems.length) fail(problems.join('; '));
} finally {
  await browser.close();
}
console.log('replay_test: pass');

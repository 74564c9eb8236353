// The dashboard in a real browser (Debian's Chromium driven by playwright-core) against a real
// gateway, evolution service, simulator and SQLite file, started by scripts/test-web.sh.
//   node web/tests/dashboard.test.mjs --base http://127.0.0.1:PORT [--screenshots DIR]
// Fails on any console error or page error. Exit status 0 when every check passes.
import { chromium } from 'playwright-core';
import { mkdirSync, readFileSync } from 'node:fs';

const args = process.argv.slice(2);
const arg = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const base = arg('--base');
const shots = arg('--screenshots', '');
if (!base) {
  console.error('usage: dashboard.test.mjs --base http://127.0.0.1:PORT [--screenshots DIR]');
  process.exit(2);
}
if (shots) mkdirSync(shots, { recursive: true });

const results = [];
const consoleErrors = [];
let expectBadRequest = false;  // the bad-field check's own 400 is logged by the browser
async function check(name, f) {
  const start = Date.now();
  try {
    await f();
    results.push([name, true]);
    console.log(`ok   ${name} (${Date.now() - start} ms)`);
  } catch (e) {
    results.push([name, false]);
    console.log(`FAIL ${name}: ${e.message}`);
  }
}
function assert(cond, message) {
  if (!cond) throw new Error(message);
}

const browser = await chromium.launch({
  executablePath: process.env.EVOGAIT_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
const page = await context.newPage();
page.on('console', (m) => {
  if (m.type() !== 'error') return;
  if (expectBadRequest && /status of 400/.test(m.text())) return;
  consoleErrors.push(m.text());
});
page.on('pageerror', (e) => consoleErrors.push(String(e)));
page.setDefaultTimeout(30000);

let experimentId = null;
await check('the experiments page loads', async () => {
  await page.goto(`${base}/`);
  await page.waitForSelector('#experiments');
  await page.waitForSelector('#submit-form');
});

await check('a bad field gets the API\'s own error next to it', async () => {
  await page.fill('[name="population_size"]', '0');
  expectBadRequest = true;
  await page.click('#submit-form button[type=submit]');
  const err = page.locator('[data-error-for="population_size"]');
  await err.waitFor();
  await page.waitForFunction(() => document.querySelector('[data-error-for="population_size"]').textContent.length > 0);
  const text = await err.textContent();
  assert(/^population_size: /.test(text), `error text "${text}"`);
  // The same text the API gives for that body.
  const res = await fetch(`${base}/api/v1/experiments`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ name: 'x', algorithm: 'ga', population_size: 0, generations: 3, seed: 1, trial: { duration_s: 3 }, fitness: { preset: 'upright' } }) });
  assert(res.status === 400, `API answered ${res.status}`);
  assert((await res.json()).error === text, 'the shown error is not the API\'s');
  const invalid = await page.locator('[data-field="population_size"].invalid').count();
  assert(invalid === 1, 'the field is not marked invalid');
  expectBadRequest = false;
});

await check('submitting through the form opens the experiment', async () => {
  await page.fill('[name="name"]', 'browser-test');
  await page.fill('[name="population_size"]', '6');
  // Long enough (about 10 s on two cores) for the page, which refreshes every second, to show
  // the run in progress on a fast machine too.
  await page.fill('[name="generations"]', '40');
  await page.fill('[name="trial.duration_s"]', '10');
  await page.click('#submit-form button[type=submit]');
  await page.waitForURL(/#\/experiments\/\d+$/);
  experimentId = Number(/experiments\/(\d+)/.exec(page.url())[1]);
  assert(experimentId > 0, 'no experiment id');
});

await check('the progress bar and the fitness plot update', async () => {
  const bar = page.locator('.kv .progress > div');
  await bar.waitFor();
  const widths = new Set();
  const pathLengths = new Set();
  const deadline = Date.now() + 120000;
  for (;;) {
    widths.add(await bar.evaluate((e) => e.style.width));
    const d = await page.locator('#fitness-plot path[data-series="best"]').getAttribute('d').catch(() => null);
    if (d) pathLengths.add(d.split('L').length);
    const status = await page.locator('.kv .badge').textContent();
    if (status === 'completed' && widths.size >= 3 && pathLengths.size >= 2) break;
    assert(Date.now() < deadline, `after 120 s: widths ${[...widths]}, plot sizes ${[...pathLengths]}, status ${status}`);
    await page.waitForTimeout(300);
  }
  assert([...widths].some((w) => /^100(\.0)?%$/.test(w)), `the bar never reached 100 %: ${[...widths]}`);
  await page.waitForSelector('#scatter circle');
  await page.waitForSelector('#parallel path');
  if (shots) await page.screenshot({ path: `${shots}/experiment.png`, fullPage: true });
});

await check('the CSV downloads with every evaluation', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#csv')]);
  const path = await download.path();
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  assert(lines[0].startsWith('id,experiment_id,generation,individual,frequency_hz'), `header ${lines[0].slice(0, 60)}`);
  assert(lines.length === 1 + 6 * 40, `${lines.length - 1} rows, expected 240`);
});

await check('the best evaluation\'s replay draws the robot and moves', async () => {
  await page.click('#best-link');
  await page.waitForURL(/#\/evaluations\/\d+/);
  await page.waitForSelector('#replay canvas', { timeout: 60000 });
  await page.waitForFunction(() => window.evogaitReplay && window.evogaitReplay.t > 0.3);
  const grab = () => page.evaluate(() => window.evogaitReplay.canvas.toDataURL('image/png'));
  const a = await grab();
  await page.waitForTimeout(700);
  const b = await grab();
  assert(a.length > 5000, 'the canvas is empty');
  assert(a !== b, 'the canvas did not change between two frames');
  // The robot is drawn: pixels of its light grey body in the middle of the view.
  const robotPixels = await page.evaluate(() => {
    const c = window.evogaitReplay.canvas;
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const ctx = g.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 170 && Math.abs(d[i] - d[i + 1]) < 14 && Math.abs(d[i + 1] - d[i + 2]) < 14 && d[i] < 250) n++;
    return n;
  });
  assert(robotPixels > 500, `only ${robotPixels} robot-coloured pixels`);
  await page.waitForSelector('#joint-plot path');
  await page.click('#play');
  await page.fill('#scrub', '500');
  await page.dispatchEvent('#scrub', 'input');
  if (shots) await page.screenshot({ path: `${shots}/evaluation.png`, fullPage: true });
});

await check('the experiments list shows the finished experiment', async () => {
  await page.goto(`${base}/#/`);
  await page.waitForSelector(`#experiments tr[data-id="${experimentId}"] .badge.completed`);
  if (shots) await page.screenshot({ path: `${shots}/experiments.png`, fullPage: true });
});

await check('the workers page lists the live workers', async () => {
  await page.goto(`${base}/#/workers`);
  await page.waitForSelector('#workers tbody tr');
  if (shots) await page.screenshot({ path: `${shots}/workers.png`, fullPage: true });
});

await check('no console errors', async () => {
  assert(consoleErrors.length === 0, consoleErrors.join(' | '));
});

await browser.close();
const failed = results.filter(([, ok]) => !ok).length;
console.log(`${results.length - failed} of ${results.length} browser checks passed`);
process.exit(failed ? 1 : 0);

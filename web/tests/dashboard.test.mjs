// The dashboard in a real browser (Debian's Chromium driven by playwright-core) against a real
// gateway, evolution service, simulator and SQLite file, started by scripts/test-web.sh.
//   node web/tests/dashboard.test.mjs --base http://127.0.0.1:PORT --token T --gateway-pid PID [--screenshots DIR]
// The gateway must require the bearer token T on POST and DELETE; the last check stops it (PID).
// Fails on any console error, page error or dialog. Exit status 0 when every check passes.
import { chromium } from 'playwright-core';
import { mkdirSync, readFileSync } from 'node:fs';

const args = process.argv.slice(2);
const arg = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const base = arg('--base');
const shots = arg('--screenshots', '');
const token = arg('--token', '');
const gatewayPid = Number(arg('--gateway-pid', '0'));
if (!base || !token || !(gatewayPid > 0)) {
  console.error('usage: dashboard.test.mjs --base http://127.0.0.1:PORT --token T --gateway-pid PID [--screenshots DIR]');
  process.exit(2);
}
if (shots) mkdirSync(shots, { recursive: true });

const results = [];
const consoleErrors = [];
const pageErrors = [];
const dialogs = [];
let expectedConsole = null;  // the console errors a check provokes on purpose (the 400 of a bad field, ...)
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
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// The API from this process, with the token.
async function api(method, path, body) {
  const headers = { Authorization: `Bearer ${token}` };
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  const res = await fetch(`${base}/api/v1${path}`, { method, headers, body: body !== undefined ? JSON.stringify(body) : undefined });
  const data = res.status === 204 ? null : await res.json();
  if (!res.ok) throw new Error(`${method} ${path}: ${res.status} ${data && data.error}`);
  return data;
}
// A small experiment: 4 x 2 trials of 1 s unless told otherwise.
const submit = (fields) => api('POST', '/experiments', { algorithm: 'ga', population_size: 4, generations: 2, seed: 1, trial: { duration_s: 1 }, ...fields });

const browser = await chromium.launch({
  executablePath: process.env.EVOGAIT_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
const page = await context.newPage();
page.on('console', (m) => {
  if (m.type() !== 'error') return;
  if (expectedConsole && expectedConsole.test(m.text())) return;
  consoleErrors.push(m.text());
});
page.on('pageerror', (e) => {
  pageErrors.push(String(e));
  consoleErrors.push(String(e));
});
page.on('dialog', (d) => {
  dialogs.push(`${d.type()}: ${d.message()}`);
  d.dismiss().catch(() => {});
});
page.setDefaultTimeout(30000);

let experimentId = null;
await check('the experiments page loads', async () => {
  await page.goto(`${base}/`);
  await page.waitForSelector('#experiments');
  await page.waitForSelector('#submit-form');
});

await check('the form offers the algorithms and fitness presets the gateway declares (GET /schema)', async () => {
  const declared = await api('GET', '/schema');
  const algorithms = await page.$$eval('[name="algorithm"] option', (os) => os.map((o) => o.value));
  const presets = await page.$$eval('[name="fitness.preset"] option', (os) => os.map((o) => o.value));
  const props = declared.schemas.ExperimentConfig.properties;
  assert(JSON.stringify(algorithms) === JSON.stringify(props.algorithm.enum), `the form offers ${algorithms}`);
  assert(JSON.stringify(presets) === JSON.stringify(props.fitness.properties.preset.enum), `the form offers ${presets}`);
  for (const a of ['ga', 'cmaes', 'nsga2', 'random', 'grid']) assert(algorithms.includes(a), `no ${a} in ${algorithms}`);
});

await check('without the right token a submission shows the API\'s 401; with it, it succeeds', async () => {
  const res = await fetch(`${base}/api/v1/experiments`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: '{}' });
  assert(res.status === 401, `the API answered ${res.status} without a token: is the gateway started with one?`);
  const apiError = (await res.json()).error;
  assert(await page.inputValue('#token') === '', 'the token field is not empty in a fresh browser');
  await page.fill('[name="name"]', 'token-test');
  await page.fill('[name="population_size"]', '4');
  await page.fill('[name="generations"]', '2');
  await page.fill('[name="trial.duration_s"]', '1');
  const general = page.locator('#submit-form > p.error');
  const post = () => page.waitForResponse((r) => r.url() === `${base}/api/v1/experiments` && r.request().method() === 'POST');
  const stored = () => page.evaluate(() => localStorage.getItem('evogait.token'));
  expectedConsole = /status of 401/;
  for (const given of ['', `wrong-${token}`]) {
    await page.fill('#token', given);
    await page.press('#token', 'Tab');  // as a user leaves the field
    assert((await stored()) === (given || null), `token "${given}": localStorage holds ${await stored()}`);
    const [r] = await Promise.all([post(), page.click('#submit-form button[type=submit]')]);
    assert(r.status() === 401, `token "${given}": the API answered ${r.status()}`);
    const sent = r.request().headers().authorization;
    assert(given ? sent === `Bearer ${given}` : sent === undefined, `token "${given}": sent Authorization ${sent}`);
    await page.waitForFunction(() => document.querySelector('#submit-form > p.error').textContent.length > 0);
    const text = await general.textContent();
    assert(text === apiError, `token "${given}": shown "${text}", the API says "${apiError}"`);
    assert(await general.isVisible(), `token "${given}": the error is not visible`);
    assert(/\/(#\/)?$/.test(page.url()), `token "${given}": the page went to ${page.url()}`);
  }
  expectedConsole = null;
  const list = await api('GET', '/experiments?limit=50');
  assert(!list.experiments.some((e) => e.name === 'token-test'), 'a refused submission was stored');
  await page.fill('#token', token);
  await page.press('#token', 'Tab');
  assert((await stored()) === token, `localStorage holds ${await stored()}`);
  const [r] = await Promise.all([post(), page.click('#submit-form button[type=submit]')]);
  assert(r.status() === 201, `with the token the API answered ${r.status()}`);
  await page.waitForURL(/#\/experiments\/\d+$/);
  const id = Number(/experiments\/(\d+)/.exec(page.url())[1]);
  assert((await api('GET', `/experiments/${id}`)).name === 'token-test', 'the opened experiment is not the one submitted');
  await page.reload();
  assert(await page.inputValue('#token') === token, 'the token field is empty after a reload');
  await page.goto(`${base}/#/`);
  await page.waitForSelector('#submit-form');
});

await check('a bad field gets the API\'s own error next to it', async () => {
  await page.fill('[name="population_size"]', '0');
  expectedConsole = /status of 400/;
  await page.click('#submit-form button[type=submit]');
  const err = page.locator('[data-error-for="population_size"]');
  await err.waitFor();
  await page.waitForFunction(() => document.querySelector('[data-error-for="population_size"]').textContent.length > 0);
  const text = await err.textContent();
  assert(/^population_size: /.test(text), `error text "${text}"`);
  // The same text the API gives for that body.
  const res = await fetch(`${base}/api/v1/experiments`, { method: 'POST', headers: { 'Content-Type': 'application/json', Authorization: `Bearer ${token}` },
    body: JSON.stringify({ name: 'x', algorithm: 'ga', population_size: 0, generations: 3, seed: 1, trial: { duration_s: 3 }, fitness: { preset: 'upright' } }) });
  assert(res.status === 400, `API answered ${res.status}`);
  assert((await res.json()).error === text, 'the shown error is not the API\'s');
  const invalid = await page.locator('[data-field="population_size"].invalid').count();
  assert(invalid === 1, 'the field is not marked invalid');
  expectedConsole = null;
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
  widths.add(await bar.evaluate((e) => e.style.width));  // the status may have been read after the last width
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

await check('the Cancel and Resume buttons of the list cancel and resume an experiment', async () => {
  // Long enough to be still running when the buttons are clicked; cancelled at the end.
  const { id } = await submit({ name: 'cancel-test', generations: 1000 });
  try {
    await page.goto(`${base}/#/`);
    const row = page.locator(`#experiments tr[data-id="${id}"]`);
    const listStatus = () => page.locator('#experiments + p').textContent();
    await row.locator('.badge.queued, .badge.running').waitFor();
    await row.getByRole('button', { name: 'Cancel' }).click();
    await row.locator('.badge.cancelled').waitFor().catch(async (e) => { throw new Error(`${e.message}; the list says "${await listStatus()}"`); });
    assert(/\/(#\/)?$/.test(page.url()), `the click also opened ${page.url()}`);
    const cancelled = await api('GET', `/experiments/${id}`);
    assert(cancelled.status === 'cancelled', `the API says ${cancelled.status} after Cancel`);
    assert(await row.getByRole('button', { name: 'Cancel' }).count() === 0, 'a cancelled experiment still has a Cancel button');
    await row.getByRole('button', { name: 'Resume' }).click();
    await row.locator('.badge.queued, .badge.running').waitFor().catch(async (e) => { throw new Error(`${e.message}; the list says "${await listStatus()}"`); });
    const resumed = await api('GET', `/experiments/${id}`);
    assert(resumed.status === 'queued' || resumed.status === 'running', `the API says ${resumed.status} after Resume`);
    // And it runs again: evaluations past those done when it was cancelled.
    const doneAtCancel = cancelled.progress.evaluations_done;
    const deadline = Date.now() + 60000;
    for (;;) {
      const e = await api('GET', `/experiments/${id}`);
      if (e.status === 'running' && e.progress.evaluations_done > doneAtCancel) break;
      assert(e.status === 'queued' || e.status === 'running', `the resumed experiment became ${e.status}`);
      assert(Date.now() < deadline, `60 s after Resume: ${e.status}, ${e.progress.evaluations_done} evaluations (${doneAtCancel} at the cancel)`);
      await sleep(300);
    }
  } finally {
    await api('POST', `/experiments/${id}/cancel`).catch(() => {});
  }
});

await check('an NSGA-II experiment\'s page shows its Pareto front', async () => {
  const { id } = await submit({
    name: 'pareto-test', algorithm: 'nsga2', seed: 5,
    nsga2: { objectives: [{ indicator: 'speed_mps', goal: 'max' }, { indicator: 'lateral_deviation_m', goal: 'min' }] },
  });
  await page.goto(`${base}/#/experiments/${id}`);  // open while it runs: the front must follow
  await page.waitForSelector('.kv .badge.completed', { timeout: 120000 });
  const pareto = await api('GET', `/experiments/${id}/pareto`);
  assert(pareto.front && pareto.front.generation === 1, `the API's front is of generation ${pareto.front && pareto.front.generation}, expected 1`);
  const members = pareto.front.members;
  assert(members.length >= 1, 'the API\'s front is empty');
  assert(await page.inputValue('#scatter-x') === 'speed_mps' && await page.inputValue('#scatter-y') === 'lateral_deviation_m', 'the scatter\'s axes are not the objectives');
  const rings = () => page.locator('#scatter g.front circle').count();
  const deadline = Date.now() + 10000;
  while ((await rings()) !== members.length) {
    assert(Date.now() < deadline, `the page shows ${await rings()} front points, the API's last front has ${members.length}`);
    await sleep(200);
  }
  // Each point sits on its member's evaluation in the scatter.
  const misplaced = await page.evaluate((ids) => {
    const rings = [...document.querySelectorAll('#scatter g.front circle')].map((c) => [+c.getAttribute('cx'), +c.getAttribute('cy')]);
    return ids.filter((eid) => {
      const dot = [...document.querySelectorAll('#scatter circle')].find((c) => c.textContent === `evaluation ${eid}`);
      return !dot || !rings.some(([x, y]) => Math.abs(x - +dot.getAttribute('cx')) < 1.5 && Math.abs(y - +dot.getAttribute('cy')) < 1.5);
    });
  }, members.map((m) => m.evaluation_id));
  assert(misplaced.length === 0, `no front point on evaluations ${misplaced.join(', ')}`);
  if (shots) await page.screenshot({ path: `${shots}/pareto.png`, fullPage: true });
});

await check('an experiment named like HTML shows the name as text', async () => {
  const evil = '<img src=x onerror=alert(1)>';
  const requested = [];
  const onRequest = (r) => { if (/\/x$/.test(new URL(r.url()).pathname)) requested.push(r.url()); };
  page.on('request', onRequest);
  try {
    const { id } = await submit({ name: evil });
    assert((await api('GET', `/experiments/${id}`)).name === evil, 'the API did not keep the name as given');
    await page.goto(`${base}/#/`);
    const cell = page.locator(`#experiments tr[data-id="${id}"] td:nth-child(2)`);
    await cell.waitFor();
    assert(await cell.textContent() === evil, `the list shows "${await cell.textContent()}"`);
    assert(await cell.locator('*').count() === 0, 'the list\'s name cell has elements in it');
    assert(await page.locator('img').count() === 0, 'the list has an <img>');
    await page.goto(`${base}/#/experiments/${id}`);
    await page.waitForFunction((t) => document.querySelector('h1').textContent === t, `Experiment ${id}: ${evil}`);
    assert(await page.locator('img').count() === 0, 'the experiment page has an <img>');
    await sleep(1000);  // for an onerror to have fired
    assert(dialogs.length === 0, `dialogs: ${dialogs.join(' | ')}`);
    assert(requested.length === 0, `the page requested ${requested.join(', ')}`);
  } finally {
    page.off('request', onRequest);
  }
});

await check('the gene plot shows the feedback gains for an experiment of the feedback model only', async () => {
  const open = await submit({ name: 'open-loop-genes' });
  const closed = await submit({ name: 'feedback-genes', gait_model: 'cpg-feedback' });
  const axes = async (id) => {
    await page.goto(`${base}/#/experiments/${id}`);
    await page.waitForSelector('.kv .badge.completed', { timeout: 120000 });
    await page.waitForFunction(() => document.querySelectorAll('#parallel text').length > 0, null, { timeout: 10000 });
    return page.evaluate(() => [...document.querySelectorAll('#parallel text')].map((t) => t.textContent));
  };
  const withGains = await axes(closed.id);
  assert(withGains.includes('heading_gain') && withGains.includes('ankle_pitch_gyro_gain'), `the feedback experiment's axes: ${withGains.join(', ')}`);
  assert(withGains.includes('1/rad'), 'the heading gain is not per radian');
  const without = await axes(open.id);
  assert(without.includes('swing_amplitude') && !without.includes('heading_gain'), `the open-loop experiment's axes: ${without.join(', ')}`);
});

await check('no console errors', async () => {
  assert(consoleErrors.length === 0, consoleErrors.join(' | '));
  assert(dialogs.length === 0, `dialogs: ${dialogs.join(' | ')}`);
});

// The last check: it stops the gateway.
await check('with the gateway stopped the page says it cannot reach the API', async () => {
  await page.goto(`${base}/#/`);
  await page.waitForSelector('#experiments tbody tr');
  const banner = page.locator('#api-status');
  assert(await banner.isHidden(), 'the API status line is shown while the API answers');
  const errorsBefore = consoleErrors.length;
  const pageErrorsBefore = pageErrors.length;
  expectedConsole = /ERR_CONNECTION_REFUSED|ERR_EMPTY_RESPONSE|ERR_CONNECTION_RESET/;
  process.kill(gatewayPid, 'SIGTERM');
  const deadline = Date.now() + 20000;
  for (;;) {
    const up = await fetch(`${base}/api/v1/healthz`).then(() => true, () => false);
    if (!up) break;
    assert(Date.now() < deadline, 'the gateway still answers 20 s after SIGTERM');
    await sleep(100);
  }
  await banner.waitFor({ state: 'visible', timeout: 10000 });
  const text = await banner.textContent();
  assert(/cannot reach the API/i.test(text), `the status line says "${text}"`);
  await page.waitForFunction(() => /cannot reach the API/.test(document.querySelector('#experiments + p').textContent), null, { timeout: 5000 });
  // The page still works: another page, its own poll failing the same way.
  await page.goto(`${base}/#/workers`);
  await page.waitForFunction(() => /cannot reach the API/.test(document.querySelector('#workers + p').textContent), null, { timeout: 5000 });
  assert(await banner.isVisible(), 'the status line went away while the API is down');
  await sleep(2500);  // a few more failed polls
  assert(pageErrors.length === pageErrorsBefore, `page errors: ${pageErrors.slice(pageErrorsBefore).join(' | ')}`);
  assert(consoleErrors.length === errorsBefore, `console errors: ${consoleErrors.slice(errorsBefore).join(' | ')}`);
  if (shots) await page.screenshot({ path: `${shots}/api-down.png`, fullPage: true });
});

await browser.close();
const failed = results.filter(([, ok]) => !ok).length;
console.log(`${results.length - failed} of ${results.length} browser checks passed`);
process.exit(failed ? 1 : 0);

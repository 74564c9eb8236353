// The dashboard's speed in headless Chromium (playwright-core), against references measured in
// the same run: how long an experiment page takes to become interactive (its scatter, genes and
// grid drawn) with 100,000 stored evaluations and with 100, and the replay's frame rate against
// the browser's own animation-frame rate on an empty page. Run by scripts/bench.sh --dashboard.
//   node web/bench/dashboard.bench.mjs --base URL --big ID --small ID --evaluation ID
// Prints a Markdown table.
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
const arg = (n) => args[args.indexOf(n) + 1];
const base = arg('--base');
const browser = await chromium.launch({
  executablePath: process.env.EVOGAIT_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await (await browser.newContext({ viewport: { width: 1400, height: 1000 } })).newPage();

async function interactive(id) {
  const times = [];
  for (let k = 0; k < 3; ++k) {
    await page.goto('about:blank');
    const start = Date.now();
    await page.goto(`${base}/#/experiments/${id}`);
    await page.waitForSelector('#scatter circle', { timeout: 120000 });
    await page.waitForSelector('#parallel path', { timeout: 120000 });
    await page.waitForSelector('#evaluations tbody tr', { timeout: 120000 });
    times.push((Date.now() - start) / 1000);
  }
  times.sort((a, b) => a - b);
  return times[1];
}

async function rafRate(seconds) {
  return page.evaluate((s) => new Promise((done) => {
    let n = 0;
    const t0 = performance.now();
    const tick = (now) => {
      ++n;
      if (now - t0 < s * 1000) requestAnimationFrame(tick);
      else done(n / ((now - t0) / 1000));
    };
    requestAnimationFrame(tick);
  }), seconds);
}

const small = await interactive(arg('--small'));
const big = await interactive(arg('--big'));
await page.goto('about:blank');
const emptyFps = await rafRate(3);
await page.goto(`${base}/#/evaluations/${arg('--evaluation')}`);
await page.waitForFunction(() => window.evogaitReplay && window.evogaitReplay.t > 0.2, null, { timeout: 120000 });
const drawn0 = await page.evaluate(() => window.evogaitReplay.drawn);
const t0 = Date.now();
await page.waitForTimeout(3000);
const drawn1 = await page.evaluate(() => window.evogaitReplay.drawn);
const replayFps = (drawn1 - drawn0) / ((Date.now() - t0) / 1000);
await browser.close();

console.log('| measure | value | reference (same run) | ratio |');
console.log('|---|---|---|---|');
console.log(`| experiment page interactive, 100,000 evaluations | ${big.toFixed(2)} s | ${small.toFixed(2)} s with 100 | ${(big / small).toFixed(2)} |`);
console.log(`| 3D replay frame rate | ${replayFps.toFixed(1)} frames/s | ${emptyFps.toFixed(1)} animation frames/s on an empty page | ${(replayFps / emptyFps).toFixed(2)} |`);

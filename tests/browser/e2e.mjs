#!/usr/bin/env node
// End-to-end test of the demo page in headless Chromium (Debian's chromium,
// driven by playwright-core). It builds nothing: run scripts/build-wasm.sh
// first (www/pkg must exist). It serves www/ on a free localhost port itself.
//
//   node tests/browser/e2e.mjs            (npm run test:browser)
//
// Environment: CHROMIUM=/path/to/chromium (default /usr/bin/chromium),
// SCREENSHOT_DIR (default target/browser-test), E2E_VERBOSE=1 to echo the
// page's console, E2E_MIN_RTF (default 0.5) for the real-time-factor floor.
//
// What it checks, from the page and from the simulator state the page
// exports (window.ptsc): the page loads with no console errors; the main loop
// runs and keeps up with real time; pause, step, reset, the option controls
// and a mouse-drag push work; a bad option is shown on the page as an error
// (not thrown into the console); and the behaviors: with a controller, Kick
// and Jump each end balanced and upright (pelvis height, CoM over the support
// polygon, no fall); without one, the buttons say "not available yet" and the
// passive robot falls. Prints one line per check and "N passed, M failed".

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../scripts/serve.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..', '..');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const SHOTS = path.resolve(ROOT, process.env.SCREENSHOT_DIR ?? 'target/browser-test');
const VERBOSE = process.env.E2E_VERBOSE === '1';
const MIN_RTF = Number(process.env.E2E_MIN_RTF ?? 0.5);

let passed = 0;
let failed = 0;
const results = [];

function check(name, ok, detail = '') {
  if (ok) passed++;
  else failed++;
  const line = `${ok ? 'ok  ' : 'FAIL'} - ${name}${detail ? ` (${detail})` : ''}`;
  results.push(line);
  console.log(line);
  return ok;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitFor(page, fn, arg, { timeout = 10000, interval = 100 } = {}) {
  const t0 = Date.now();
  for (;;) {
    const v = await page.evaluate(fn, arg);
    if (v) return v;
    if (Date.now() - t0 > timeout) return v;
    await sleep(interval);
  }
}

async function main() {
  if (!fs.existsSync(path.join(ROOT, 'www', 'pkg', 'ptsc.js'))) {
    console.error('www/pkg/ptsc.js is missing: build the wasm package first (scripts/build-wasm.sh)');
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  if (!fs.existsSync(CHROMIUM)) {
    console.error(`no Chromium at ${CHROMIUM}: apt-get install chromium, or set CHROMIUM`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  fs.mkdirSync(SHOTS, { recursive: true });
  const server = await startServer({ port: 0 });
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'ptsc-e2e-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
    viewport: { width: 1440, height: 900 },
  });
  const consoleErrors = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on('console', (msg) => {
      if (VERBOSE) console.log(`  [console.${msg.type()}] ${msg.text()}`);
      if (msg.type() === 'error') consoleErrors.push(msg.text());
    });
    page.on('pageerror', (err) => consoleErrors.push(`uncaught: ${err.message}`));
    // No network beyond the page's own files.
    const foreign = [];
    await page.route('**/*', (route) => {
      const url = route.request().url();
      if (!url.startsWith(server.url)) {
        foreign.push(url);
        return route.abort();
      }
      return route.continue();
    });

    await page.goto(server.url, { waitUntil: 'load' });
    const booted = await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
    const ready = await page.evaluate(() => !!window.ptsc?.ready);
    if (!check('page loads the wasm module and starts', ready, booted ? '' : 'timed out')) {
      const banner = await page.textContent('#error-banner').catch(() => '');
      console.log(`  page says: ${banner?.trim()}`);
      throw new Error('cannot continue');
    }
    const info = await page.evaluate(() => window.ptsc.info);
    const caps = info.capabilities;
    console.log(`  model ${info.model.name}: ${info.model.geoms.length} geoms, ${info.contactPoints.length} contact points; ` +
      `controller ${caps.controller ? 'yes' : 'no'}, behaviors [${caps.behaviors.join(', ')}]`);

    // The main loop runs and keeps up with real time: simulated over wall time
    // across 3 s, after a 1.5 s warm-up (the solvers are built at the first steps).
    await sleep(1500);
    const sample = () => page.evaluate(() => ({ t: window.ptsc.status().time, wall: performance.now(), frames: window.ptsc.frames, steps: window.ptsc.status().controlSteps }));
    const a = await sample();
    await sleep(3000);
    const b = await sample();
    const rtf = (b.t - a.t) / ((b.wall - a.wall) / 1000);
    const hz = (b.steps - a.steps) / ((b.wall - a.wall) / 1000);
    const fps = (b.frames - a.frames) / ((b.wall - a.wall) / 1000);
    check('the main loop advances simulated time', b.t > 2.0, `t = ${b.t.toFixed(2)} s after ~4.5 s`);
    // A functional floor, not the performance target: it catches a stuck or
    // spiralling loop on a busy 2-core machine. E2E_MIN_RTF=1 asks for real time.
    check(`real-time factor at least ${MIN_RTF} at speed 1`, rtf >= MIN_RTF && fps >= 10, `RTF ${rtf.toFixed(2)}, control ${hz.toFixed(0)} Hz, ${fps.toFixed(0)} fps`);
    const drawn = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const ctx = c.getContext('2d');
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set();
      for (let i = 0; i < d.length; i += 4 * 997) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return colours.size;
    });
    check('the 3D view is drawn', drawn > 20, `${drawn} distinct sampled colours`);
    const plotted = await page.evaluate(() => window.ptsc.app.plots.map((p) => p.count));
    check('the plots receive telemetry', plotted.every((n) => n > 100), `samples ${plotted.join(', ')}`);
    await page.screenshot({ path: path.join(SHOTS, 'demo-start.png') });

    // Pause stops time; Step advances exactly one control period; Resume runs again.
    await page.click('#btn-pause');
    await sleep(300);
    const p0 = await page.evaluate(() => window.ptsc.status().time);
    await sleep(500);
    const p1 = await page.evaluate(() => window.ptsc.status().time);
    check('Pause stops the simulation', p1 === p0, `${p0} → ${p1}`);
    await page.click('#btn-step');
    await sleep(100);
    const p2 = await page.evaluate(() => window.ptsc.status().time);
    check('Step advances one control period', Math.abs(p2 - p1 - info.controlDt) < 1e-9, `Δt = ${(p2 - p1).toFixed(4)} s`);
    await page.click('#btn-pause');

    // Reset brings time back to zero and the robot to its stance.
    await page.click('#btn-reset');
    const r = await page.evaluate(() => window.ptsc.status());
    check('Reset returns to t ≈ 0, upright', r.time < 0.5 && r.pelvisHeight > 0.85 && !r.fell, `t = ${r.time.toFixed(3)}, pelvis ${r.pelvisHeight.toFixed(3)} m`);

    // Options: terrain (rebuilds the terrain drawing), formulation, control rate, arms locked.
    await page.selectOption('#opt-terrain', 'uneven');
    await sleep(200);
    const quads = await page.evaluate(() => ({ n: window.ptsc.app.renderer.terrainQuads.length, kind: window.ptsc.demo.options().terrain }));
    check('terrain choice "uneven" rebuilds the terrain', quads.kind === 'uneven' && quads.n > 50, `${quads.n} terrain quads`);
    await sleep(400);
    await page.screenshot({ path: path.join(SHOTS, 'demo-uneven.png') });
    await page.selectOption('#opt-terrain', 'slippery');
    await sleep(200);
    const slip = await page.evaluate(() => window.ptsc.app.renderer.terrainQuads.filter((q) => q.slippery).length);
    check('terrain choice "slippery" shows the patch', slip > 0, `${slip} slippery quads`);
    await page.selectOption('#opt-terrain', 'flat');
    await page.selectOption('#opt-formulation', 'qp');
    await page.selectOption('#opt-control-hz', '200');
    await page.check('#opt-arms-locked');
    await sleep(300);
    const o = await page.evaluate(() => window.ptsc.demo.options());
    check('option controls reach the simulation', o.formulation === 'qp' && o.controlHz === 200 && o.armsLocked === true, JSON.stringify({ f: o.formulation, hz: o.controlHz, arms: o.armsLocked }));
    const ex = await page.evaluate(() => ({ state: window.ptsc.demo.status().state, text: document.getElementById('ex-text').textContent }));
    check('with the arms locked the explainer says why the pelvis is steered upright', ex.state === 'Balance' && /locked arms/.test(ex.text) && /upright/.test(ex.text), `${ex.state}: ${ex.text.slice(0, 80)}`);
    // Both formulations on the dense solver: the QP's levels are then the dense solver's too.
    await page.check('#opt-dense-qp');
    await sleep(300);
    const dq = await page.evaluate(() => ({ o: window.ptsc.demo.options(), levels: window.ptsc.demo.status().levels }));
    const solvedBy = dq.levels.filter((l) => !l.skipped).map((l) => l.solver);
    check('"QP on it too" solves the QP on the dense solver', dq.o.denseEqualityRows === true && solvedBy.length > 0 && solvedBy.every((x) => x === 'dense'), JSON.stringify({ dense: dq.o.denseEqualityRows, solvedBy }));
    await page.uncheck('#opt-dense-qp');
    await page.selectOption('#opt-formulation', 'conic');
    // The squared conic objective: the option reaches the controller, which keeps solving.
    await page.selectOption('#opt-objective', 'squared');
    await sleep(300);
    const sq = await page.evaluate(() => ({ o: window.ptsc.demo.options(), s: window.ptsc.demo.status() }));
    const sqSolved = sq.s.levels.filter((l) => !l.skipped);
    check('"min ½‖We‖²" switches the conic objective and the controller keeps solving', sq.o.conicObjective === 'squared' && sq.s.message === null && !sq.s.fell && sqSolved.length > 0 && sqSolved.every((l) => l.iterations > 0), JSON.stringify({ objective: sq.o.conicObjective, message: sq.s.message, iterations: sqSolved.map((l) => l.iterations) }));
    await page.selectOption('#opt-objective', 'epigraph');
    await page.selectOption('#opt-control-hz', '200');
    await page.uncheck('#opt-arms-locked');

    // A nonsense value is an error on the page, with the Rust message.
    await page.fill('#opt-mu-slippery', '-3');
    await page.dispatchEvent('#opt-mu-slippery', 'change');
    await sleep(100);
    const banner = await page.evaluate(() => ({ shown: !document.getElementById('error-banner').hidden, text: document.getElementById('error-text').textContent }));
    check('a bad option shows its error on the page', banner.shown && /muSlippery/.test(banner.text), banner.text);
    await page.fill('#opt-mu-slippery', '0.4');
    await page.dispatchEvent('#opt-mu-slippery', 'change');
    await page.click('#error-close');
    const thrown = await page.evaluate(() => {
      try {
        window.ptsc.demo.setOption('controlHz', 333);
        return null;
      } catch (e) {
        return e instanceof Error ? e.message : String(e);
      }
    });
    check('bad options throw JS errors carrying the Rust message', !!thrown && thrown.includes('controlHz'), thrown ?? 'no exception');

    // Drag a body to push it: grab the torso and pull it sideways.
    await page.click('#btn-reset');
    await sleep(200);
    const grab = await page.evaluate(() => {
      const app = window.ptsc.app;
      const k = app.info.model.geoms.findIndex((g) => g.name === 'chest');
      const s = app.renderer.screen[k];
      const rect = app.canvas.getBoundingClientRect();
      return { x: rect.left + s.ax, y: rect.top + s.ay, com0: window.ptsc.status().com };
    });
    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) {
      await page.mouse.move(grab.x + 5 * i, grab.y);
      await sleep(30);
    }
    await sleep(200);
    const during = await page.evaluate(() => ({ drag: !!window.ptsc.app.drag, com: window.ptsc.status().com, force: window.ptsc.app.drag?.force ?? [0, 0, 0] }));
    await page.screenshot({ path: path.join(SHOTS, 'demo-drag-push.png') });
    await page.mouse.up();
    const moved = Math.hypot(during.com[0] - grab.com0[0], during.com[1] - grab.com0[1]);
    check('dragging a body pushes it', during.drag && moved > 0.01,
      `pulled with ${Math.hypot(...during.force).toFixed(0)} N, CoM moved ${(moved * 100).toFixed(1)} cm`);

    // Behaviors.
    for (const name of ['kick', 'jump']) {
      await page.click('#btn-reset');
      await sleep(300);
      if (!caps.behaviors.includes(name)) {
        await page.click(`#btn-${name}`);
        await sleep(100);
        const b = await page.evaluate(() => ({ shown: !document.getElementById('error-banner').hidden, text: document.getElementById('error-text').textContent }));
        check(`${name}: unavailable behavior says so on the page`, b.shown && /not available yet/.test(b.text), b.text);
        await page.click('#error-close');
        continue;
      }
      // Trigger at a fixed simulated time after reset (0.5 s, the native
      // scenarios' warm-up), not after a wall-clock delay: the outcome must not
      // depend on how fast this machine happens to run the page. (The kick is
      // not yet robust to its start time: see issue 5.)
      await page.evaluate(() => {
        const app = window.ptsc.app;
        app.setPaused(true);
        const demo = window.ptsc.demo;
        if (demo.time < 0.5) demo.advance(0.5 - demo.time);
      });
      await page.click(`#btn-${name}`);
      await page.evaluate(() => window.ptsc.app.setPaused(false));
      // Wait for the state machine to leave and come back to Balance, then 2 s more.
      const left = await waitFor(page, () => window.ptsc.status().state.toLowerCase() !== 'balance', null, { timeout: 5000 });
      const back = await waitFor(page, () => {
        const s = window.ptsc.status();
        return s.fell || s.state.toLowerCase() === 'balance';
      }, null, { timeout: 20000 });
      await sleep(2000);
      const s = await page.evaluate(() => window.ptsc.status());
      await page.screenshot({ path: path.join(SHOTS, `demo-${name}.png`) });
      check(`${name}: runs and returns to Balance`, !!left && !!back && !s.fell, `state ${s.state}, fell ${s.fell}`);
      check(`${name}: ends upright and balanced`, s.pelvisHeight > 0.75 && s.comInSupport === true && Math.hypot(...s.comVelocity) < 0.1,
        `pelvis ${s.pelvisHeight.toFixed(3)} m, CoM margin ${(s.supportMargin ?? NaN).toFixed(3)} m, |v_G| ${Math.hypot(...s.comVelocity).toFixed(3)} m/s`);
    }
    if (caps.controller) {
      // Balance: the controller keeps the robot standing, CoM over the support polygon.
      await page.click('#btn-reset');
      await page.click('#btn-balance');
      await sleep(3000);
      const s = await page.evaluate(() => window.ptsc.status());
      check('balance: the controller keeps the robot upright for 3 s', !s.fell && s.pelvisHeight > 0.85 && s.comInSupport === true,
        `t = ${s.time.toFixed(2)} s, pelvis ${s.pelvisHeight.toFixed(3)} m, CoM margin ${(s.supportMargin ?? NaN).toFixed(3)} m`);
      const solves = await page.evaluate(() => window.ptsc.app.solveCount);
      check('balance: solve times are plotted and summarized', solves > 100, `${solves} solves in the HUD ring`);
      const levels = await page.evaluate(() => document.querySelectorAll('#ex-levels tr').length);
      check('the explainer lists the priority levels', levels >= 2, `${levels} levels`);
      await page.screenshot({ path: path.join(SHOTS, 'demo-balance.png') });
    } else {
      // Without a controller the robot is passive: it must fall (the simulator works).
      await page.click('#btn-reset');
      const fell = await waitFor(page, () => window.ptsc.status().fell, null, { timeout: 8000 });
      const s = await page.evaluate(() => window.ptsc.status());
      check('passive robot (no controller yet) falls and the page reports it', !!fell && s.pelvisHeight < 0.6, `pelvis ${s.pelvisHeight.toFixed(3)} m`);
      await sleep(500);
      await page.screenshot({ path: path.join(SHOTS, 'demo-passive-fall.png') });
    }

    check('no requests outside the page’s own files', foreign.length === 0, foreign.slice(0, 3).join(', '));
    check('no console errors', consoleErrors.length === 0, consoleErrors.slice(0, 3).join(' | '));
    await page.screenshot({ path: path.join(SHOTS, 'demo-end.png') });
    console.log(`  screenshots in ${path.relative(ROOT, SHOTS)}/`);
  } catch (e) {
    if (e.message !== 'cannot continue') check('test ran to the end', false, e.stack ?? String(e));
  } finally {
    await context.close().catch(() => {});
    await server.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
  console.log(`browser: ${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  console.log('0 passed, 1 failed');
  process.exit(1);
});

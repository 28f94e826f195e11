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
// passive robot falls. And the defects of issue 20, each by a check named
// "[20.n]": an honest Fig. 7 (robust y range, warm-up marked, solvers named,
// the conic/QP ratio, Compare on one solver), a stopped simulation offering
// Reset, the arms-locked kick and jump, state labels, behaviors queued, the
// fall-safe passive mode, unwrapped angles, controls disabled while loading,
// the wasm served compressed, Patch μ, the HUD's rate, the force plot, the 3D
// legend and the controller's cones, the phone layout with touch (Chromium's
// touch emulation), accessibility. The teaching tools, by checks named
// "[teach n]" after the issue's feature numbers: Inspect this step (levels,
// rows and holds against the dump, cone margins from the dump's rows, the
// level_k.json download), planned beside simulated, live edits (a slider, a
// task moved a level, Restore), the equations with KaTeX, the plot tools
// (previous run, scrubbing with the 3D view following, hover readout, CSV,
// PNG), the ground shadow in flight and the camera presets, lessons, the ?
// overlay and shareable links (good and bad parameters).
// Prints one line per check and "N passed, M failed".

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import http from 'node:http';
import { startServer } from '../../scripts/serve.mjs';
import { pressAtHalfSecond } from './harness.mjs';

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

/** The response headers of a GET with this Accept-Encoding (the body is drained). */
function headersOf(url, acceptEncoding) {
  return new Promise((resolve, reject) => {
    http.get(url, { headers: { 'Accept-Encoding': acceptEncoding } }, (res) => {
      let n = 0;
      res.on('data', (d) => (n += d.length));
      res.on('end', () => resolve({ ...res.headers, received: n }));
    }).on('error', reject);
  });
}

/** WCAG contrast ratio of two CSS rgb() colours. */
function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/[\d.]+/g).slice(0, 3).map(Number).map((v) => {
      const x = v / 255;
      return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [l1, l2] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (l1 + 0.05) / (l2 + 0.05);
}

const boxesOverlap = (a, b) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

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
    // The wasm is held back 1 s the first time, to see the page while it loads.
    let held = false;
    await page.route('**/*', async (route) => {
      const url = route.request().url();
      if (!url.startsWith(server.url)) {
        foreign.push(url);
        return route.abort();
      }
      if (url.endsWith('ptsc_bg.wasm') && !held) {
        held = true;
        await sleep(1000);
      }
      return route.continue();
    });

    await page.goto(server.url, { waitUntil: 'domcontentloaded' });
    const whileLoading = await page.evaluate(() => ({
      ready: !!window.ptsc?.ready,
      enabled: [...document.querySelectorAll('button.behavior, .controls button, .controls select, .controls input[data-option]')].filter((e) => !e.disabled).map((e) => e.id),
    }));
    check('[20.10] the buttons and options are disabled until the module has loaded', !whileLoading.ready && whileLoading.enabled.length === 0,
      whileLoading.ready ? 'loaded before the check' : `enabled: ${whileLoading.enabled.join(', ') || 'none'}`);
    const booted = await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
    const ready = await page.evaluate(() => !!window.ptsc?.ready);
    if (!check('page loads the wasm module and starts', ready, booted ? '' : 'timed out')) {
      const banner = await page.textContent('#error-banner').catch(() => '');
      console.log(`  page says: ${banner?.trim()}`);
      throw new Error('cannot continue');
    }
    const enabledNow = await page.evaluate(() => [...document.querySelectorAll('[data-needs-module]')].every((e) => !e.disabled));
    const wasmEntry = await page.evaluate(() => {
      const e = performance.getEntriesByType('resource').find((r) => r.name.endsWith('ptsc_bg.wasm'));
      return e ? { encoded: e.encodedBodySize, decoded: e.decodedBodySize } : null;
    });
    const br = await headersOf(`${server.url}pkg/ptsc_bg.wasm`, 'br, gzip');
    const gz = await headersOf(`${server.url}pkg/ptsc_bg.wasm`, 'gzip');
    check('[20.10] the controls are enabled once loaded; serve.mjs sends the wasm compressed', enabledNow && !!wasmEntry && wasmEntry.encoded < 0.6 * wasmEntry.decoded &&
      br['content-encoding'] === 'br' && gz['content-encoding'] === 'gzip',
      wasmEntry ? `${(wasmEntry.decoded / 1024).toFixed(0)} KiB as ${(wasmEntry.encoded / 1024).toFixed(0)} KiB; br ${(br.received / 1024).toFixed(0)} KiB, gzip ${(gz.received / 1024).toFixed(0)} KiB` : 'no resource entry');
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

    // Fig. 7, honest: the y range is set by a high percentile of the samples
    // outside warm-up (marked), not by the first solves' spikes; the legend
    // names the solver of each curve and only the curves with data.
    const fig7 = await page.evaluate(() => {
      const p = window.ptsc.app.solvePlot;
      const n = p.count, vals = [];
      let max = 0;
      for (let k = 0; k < n; k++) {
        const i = (p.head - n + k + 8192) % 8192;
        const v = p.y[0][i];
        if (!Number.isFinite(v)) continue;
        max = Math.max(max, v);
        if (!p.inWarmup(p.t[i])) vals.push(v);
      }
      vals.sort((a, b) => a - b);
      return { hi: p.hi, p95: vals[Math.floor(0.95 * (vals.length - 1))], max, warm: p.warmups.map((w) => [w.t0, w.t1]), legend: p.legendNames, note: document.getElementById('solver-note').textContent };
    });
    check('[20.4] Fig. 7: the y axis follows the 95th percentile, warm-up is marked', fig7.warm.length > 0 && fig7.warm[0][0] === 0 && fig7.hi <= 2.5 * fig7.p95,
      `top ${fig7.hi.toFixed(2)} ms, p95 ${fig7.p95?.toFixed(2)} ms, max ${fig7.max.toFixed(2)} ms, warm-up ${JSON.stringify(fig7.warm)}`);
    check('[20.4] Fig. 7: the legend names the solver and shows no QP without QP data; the Solver menu says what each formulation runs on',
      fig7.legend.length === 1 && fig7.legend[0] === 'conic (dense IPM)' && /conic on dense IPM, QP on Clarabel/.test(fig7.note), `legend ${JSON.stringify(fig7.legend)}; note "${fig7.note}"`);
    // Log scale: every solve visible (the top above the largest sample, nothing clipped).
    await page.check('#solve-log');
    await sleep(150);
    const logged = await page.evaluate(() => {
      const p = window.ptsc.app.solvePlot;
      p.dirty = true;
      p.draw(); // the range of the samples there are now
      let max = 0;
      const tStart = Math.max(p.window, p.lastTime()) - p.window;
      for (let k = 0; k < p.count; k++) {
        const i = (p.head - p.count + k + 8192) % 8192;
        if (p.t[i] >= tStart) max = Math.max(max, p.y[0][i] || 0);
      }
      return { log: p.log, hi: p.hi, max, clipped: p.layout.clipped };
    });
    await page.screenshot({ path: path.join(SHOTS, 'demo-fig7-log.png') });
    await page.uncheck('#solve-log');
    check('[20.4] Fig. 7 on a log scale shows every solve, the spikes too', logged.log && logged.hi >= logged.max && logged.clipped === 0, `top ${logged.hi.toFixed(1)} ms ≥ max ${logged.max.toFixed(1)} ms`);
    // Compare: both formulations on the dense solver by default, a running median ratio.
    await page.check('#opt-compare');
    await sleep(1800);
    const cmp = await page.evaluate(() => ({ o: window.ptsc.demo.options(), legend: window.ptsc.app.solvePlot.legendNames, ratio: document.getElementById('solve-ratio'), note: document.getElementById('solver-note').textContent }))
      .then(async (r) => ({ ...r, ratio: await page.evaluate(() => { const e = document.getElementById('solve-ratio'); const r = e.getBoundingClientRect(), f = e.parentElement.getBoundingClientRect(); return { shown: !e.hidden && r.width > 0 && r.right <= f.right + 0.5, text: e.textContent }; }) }));
    await page.screenshot({ path: path.join(SHOTS, 'demo-compare.png') });
    check('[20.4] Compare runs both formulations on the same solver by default and shows "conic/QP = …"',
      cmp.o.compare && cmp.o.denseEqualityRows && cmp.legend.join('|') === 'conic (dense IPM)|QP (dense IPM)' && cmp.ratio.shown && /^conic\/QP = \d+\.\d\d$/.test(cmp.ratio.text),
      `${JSON.stringify(cmp.legend)}, "${cmp.ratio.text}", note "${cmp.note}"`);
    await page.uncheck('#opt-compare');
    await page.uncheck('#opt-dense-qp');

    // The HUD's control rate per simulated second (at 0.25×: still the set rate), µs/step explained.
    await page.selectOption('#opt-speed', '0.25');
    await sleep(2600);
    const hud = await page.evaluate(() => ({ rate: document.getElementById('hud-rate').textContent, set: window.ptsc.status().controlHz, tip: document.getElementById('hud-fps').parentElement.title }));
    await page.selectOption('#opt-speed', '1');
    const hudHz = parseFloat(hud.rate);
    check('[20.8] the HUD counts the control rate per simulated second (0.25×), and explains µs/step', Math.abs(hudHz - hud.set) < 0.05 * hud.set && /µs\/step/.test(hud.tip),
      `"${hud.rate}" at 0.25×; tooltip "${hud.tip.slice(0, 60)}…"`);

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
    const cones = await page.evaluate(() => ({ mu: window.ptsc.app.renderer.coneMu, sides: window.ptsc.app.renderer.coneSides, muCtrl: window.ptsc.demo.options().muController, n: window.ptsc.info.limits.pyramidSides }));
    await page.screenshot({ path: path.join(SHOTS, 'demo-qp-pyramids.png') });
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
    const conesConic = await page.evaluate(() => window.ptsc.app.renderer.coneSides);
    await page.uncheck('#show-cop');
    const legend3d = await page.evaluate(() => ({ cop: window.ptsc.app.renderer.show.cop, items: [...document.querySelectorAll('#overlay-legend li')].map((l) => l.textContent) }));
    await page.check('#show-cop');
    check('[20.9] the cones are the controller’s (μ_ctrl; QP: its pyramid), the 3D overlays have a legend, the CoP can be hidden',
      cones.mu === cones.muCtrl && cones.sides === cones.n && cones.n === 4 && conesConic === 0 && legend3d.cop === false &&
      ['CoM', 'CoP', 'support polygon', 'friction cone', 'world axes'].every((w) => legend3d.items.some((t) => t.includes(w))),
      `μ ${cones.mu} (controller ${cones.muCtrl}), QP ${cones.sides} sides, conic ${conesConic}; ${legend3d.items.length} legend entries`);
    // The squared conic objective: the option reaches the controller, which keeps solving.
    await page.selectOption('#opt-objective', 'squared');
    await sleep(300);
    const sq = await page.evaluate(() => ({ o: window.ptsc.demo.options(), s: window.ptsc.demo.status() }));
    const sqSolved = sq.s.levels.filter((l) => !l.skipped);
    check('"min ½‖We‖²" switches the conic objective and the controller keeps solving', sq.o.conicObjective === 'squared' && sq.s.message === null && !sq.s.fell && sqSolved.length > 0 && sqSolved.every((l) => l.iterations > 0), JSON.stringify({ objective: sq.o.conicObjective, message: sq.s.message, iterations: sqSolved.map((l) => l.iterations) }));
    await page.selectOption('#opt-objective', 'epigraph');
    await page.selectOption('#opt-control-hz', '200');
    await page.uncheck('#opt-arms-locked');

    // Patch μ: on flat ground it resets nothing; the input's range is the library's.
    const mu0 = await page.evaluate(() => window.ptsc.status().time);
    await page.fill('#opt-mu-slippery', '4.5');
    await page.dispatchEvent('#opt-mu-slippery', 'change');
    await sleep(200);
    const mu1 = await page.evaluate(() => ({ t: window.ptsc.status().time, mu: window.ptsc.demo.options().muSlippery, max: document.getElementById('opt-mu-slippery').max, lim: window.ptsc.info.limits.maxFriction }));
    check('[20.7] Patch μ on flat ground resets nothing; its input range is the library’s', mu1.mu === 4.5 && mu1.t >= mu0 && mu1.max === String(mu1.lim) && mu1.lim === 5,
      `μ ${mu1.mu}, t ${mu0.toFixed(2)} → ${mu1.t.toFixed(2)} s, input max ${mu1.max}`);
    // A nonsense value is an error on the page, with the Rust message, and the field is put back.
    await page.fill('#opt-mu-slippery', '-3');
    await page.dispatchEvent('#opt-mu-slippery', 'change');
    await sleep(100);
    const banner = await page.evaluate(() => ({ shown: !document.getElementById('error-banner').hidden, text: document.getElementById('error-text').textContent, field: document.getElementById('opt-mu-slippery').value }));
    check('a bad option shows its error on the page', banner.shown && /muSlippery/.test(banner.text), banner.text);
    check('[20.7] a refused value is put back in the field, with the reason', banner.field === '4.5' && /must be in 0\.\.5/.test(banner.text) && /kept 4\.5/.test(banner.text), `field "${banner.field}"`);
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

    // A blow-up (a 100 kN shove): "Simulation stopped" floats over the page
    // (the layout does not move), offers Reset; Resume does not fail again.
    if (caps.controller) {
      const before = await page.evaluate(() => document.querySelector('.plots').getBoundingClientRect().toJSON());
      await page.evaluate(() => window.ptsc.demo.push('pelvis', [1e5, 0, 0], 0.2));
      const stopped = await waitFor(page, () => window.ptsc.app.stopped !== null, null, { timeout: 5000 });
      await page.screenshot({ path: path.join(SHOTS, 'demo-stopped.png') });
      const t0 = await page.evaluate(() => window.ptsc.status().time);
      const nMsg = await page.evaluate(() => window.ptsc.messages.length);
      await page.evaluate(() => window.ptsc.app.setPaused(false)); // Resume (the button itself is disabled)
      await sleep(300);
      const st = await page.evaluate(() => ({
        plots: document.querySelector('.plots').getBoundingClientRect().toJSON(),
        banner: document.getElementById('error-text').textContent,
        shown: !document.getElementById('error-banner').hidden,
        reset: !document.getElementById('error-reset').hidden,
        pauseDisabled: document.getElementById('btn-pause').disabled,
        paused: window.ptsc.app.paused,
        t: window.ptsc.status().time,
        errs: window.ptsc.messages.slice(-1)[0],
        n: window.ptsc.messages.length,
      }));
      check('[20.2] after "Simulation stopped", Resume does not run into the error again; the banner offers Reset',
        !!stopped && st.shown && st.reset && st.pauseDisabled && st.paused && st.t === t0 && st.n === nMsg + 1 && /Press Reset/.test(st.errs.message) && /blew up/.test(st.banner),
        `${st.banner.slice(0, 90)}…`);
      check('[20.2] the banner floats: the layout and the plots do not move', Math.abs(st.plots.top - before.top) < 0.5 && Math.abs(st.plots.height - before.height) < 0.5,
        `plots top ${before.top} → ${st.plots.top}`);
      await page.click('#error-reset');
      await sleep(400);
      const back = await page.evaluate(() => ({ s: window.ptsc.status(), stopped: window.ptsc.app.stopped, paused: window.ptsc.app.paused }));
      check('[20.2] the banner’s Reset starts again (and runs)', back.stopped === null && back.s.time < 1 && !back.s.message && !back.paused, `t = ${back.s.time.toFixed(2)} s, paused ${back.paused}`);
      if (back.paused) await page.click('#btn-pause');
    }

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
      let deferred = null;
      if (name === 'jump') {
        // Arms locked ticked in flight: applied back in Balance, not mid-air (that fell).
        const inFlight = await waitFor(page, () => window.ptsc.status().state === 'Flight', null, { timeout: 5000, interval: 10 });
        // Ticked in the page's own task, so that it is still Flight when it happens.
        deferred = await page.evaluate(() => {
          const state = window.ptsc.status().state;
          document.getElementById('opt-arms-locked').click();
          return { arms: window.ptsc.demo.options().armsLocked, state, note: document.getElementById('view-note').textContent };
        });
        deferred.flight = !!inFlight && deferred.state === 'Flight';
      }
      if (name === 'kick') {
        // Jump pressed during the kick: queued, the kick goes on.
        await page.click('#btn-jump');
        deferred = await page.evaluate(() => ({ queued: window.ptsc.app.queued, behavior: window.ptsc.status().behavior, banner: document.getElementById('error-banner').textContent }));
      }
      const back = await waitFor(page, () => {
        const s = window.ptsc.status();
        return s.fell || s.state.toLowerCase() === 'balance';
      }, null, { timeout: 20000 });
      await sleep(2000);
      await page.screenshot({ path: path.join(SHOTS, `demo-${name}.png`) });
      if (name === 'kick') {
        // The queued jump started after the kick; let it finish before the checks.
        const jumped = await waitFor(page, () => window.ptsc.status().behavior === 'jump' || window.ptsc.status().fell, null, { timeout: 3000 });
        await waitFor(page, () => { const x = window.ptsc.status(); return x.fell || (x.behavior === 'jump' && x.state === 'Balance' && x.stateTime > 1.5); }, null, { timeout: 15000 });
        const after = await page.evaluate(() => window.ptsc.status());
        check('[20.10] Jump pressed during the Kick is queued and starts after it, without a fall', deferred.queued === 'jump' && deferred.behavior === 'kick' && /queued/.test(deferred.banner) && !!jumped && !after.fell,
          `queued ${deferred.queued} during the ${deferred.behavior}; then ${after.behavior}, fell ${after.fell}`);
      }
      const s = await page.evaluate(() => window.ptsc.status());
      check(`${name}: runs and returns to Balance`, !!left && !!back && !s.fell, `state ${s.state}, fell ${s.fell}`);
      if (name === 'jump') {
        const o = await page.evaluate(() => window.ptsc.demo.options());
        check('[20.1] Arms locked ticked during Flight applies back in Balance, and the jump lands', deferred.flight && deferred.arms === false && /applied when the robot is back in Balance/.test(deferred.note) && o.armsLocked === true && !s.fell,
          `in ${deferred.state}: armsLocked ${deferred.arms}; after: ${o.armsLocked}, fell ${s.fell}`);
        // State labels after a jump: every state in the window drawn, the short ones upright.
        const labels = await page.evaluate(() => window.ptsc.app.anglePlot.layout.labels);
        const names = labels.map((l) => l.label);
        check('[20.3] after a jump the state labels stay (short states upright along their line)', ['Squat', 'Thrust', 'Flight', 'Land'].every((n) => names.includes(n)) && labels.every((l) => l.mode === 'top' || l.mode === 'upright'),
          labels.map((l) => `${l.label}:${l.mode}`).join(' '));
        await page.uncheck('#opt-arms-locked');
      }
      check(`${name}: ends upright and balanced`, s.pelvisHeight > 0.75 && s.comInSupport === true && Math.hypot(...s.comVelocity) < 0.1,
        `pelvis ${s.pelvisHeight.toFixed(3)} m, CoM margin ${(s.supportMargin ?? NaN).toFixed(3)} m, |v_G| ${Math.hypot(...s.comVelocity).toFixed(3)} m/s`);
    }
    if (caps.controller) {
      // Arms locked + Kick, the QP at 500 Hz (it fell, then ended in "velocity
      // above max_speed"): never a blow-up, and a fall says why on the page.
      await page.click('#btn-reset');
      await page.selectOption('#opt-formulation', 'qp');
      await page.selectOption('#opt-control-hz', '500');
      await page.check('#opt-arms-locked');
      await page.selectOption('#opt-speed', '2');
      await page.evaluate(() => {
        window.ptsc.app.reset(); // the options above apply from t = 0: the run does not depend on when they were set
        window.ptsc.app.setPaused(true);
        const demo = window.ptsc.demo;
        if (demo.time < 0.5) demo.advance(0.5 - demo.time);
      });
      const stops0 = await page.evaluate(() => window.ptsc.messages.filter((m) => m.title === 'Simulation stopped').length);
      await page.click('#btn-kick');
      const warned = await page.evaluate(() => document.getElementById('view-note').textContent);
      await page.evaluate(() => window.ptsc.app.setPaused(false));
      await waitFor(page, () => { const x = window.ptsc.status(); return x.fell || (x.state === 'Balance' && x.stateTime > 1.5 && x.time > 2); }, null, { timeout: 25000 });
      await sleep(1500);
      const ak = await page.evaluate(() => ({ s: window.ptsc.status(), note: document.getElementById('view-note').textContent, chip: document.getElementById('state-chip').textContent,
        stops: window.ptsc.messages.filter((m) => m.title === 'Simulation stopped').length, stopped: window.ptsc.app.stopped }));
      await page.screenshot({ path: path.join(SHOTS, 'demo-kick-arms-locked.png') });
      const explained = ak.s.fell ? /arms locked/.test(ak.note) && /angular momentum/.test(ak.note) && /Fig\. 6/.test(ak.note) : ak.s.pelvisHeight > 0.75;
      check('[20.1] arms locked + Kick (QP, 500 Hz): no blow-up, and a fall says why on the page (Fig. 6)', ak.stops === stops0 && ak.stopped === null && explained && /arms locked/i.test(warned),
        `${ak.s.fell ? `fell in ${ak.s.state}: "${ak.note.slice(0, 100)}…"` : `stood, state ${ak.s.state}`}; warned "${warned.slice(0, 50)}…"`);
      await page.selectOption('#opt-speed', '1');
      await page.uncheck('#opt-arms-locked');
      await page.selectOption('#opt-formulation', 'conic');
      await page.selectOption('#opt-control-hz', '200');

      // After a fall (a hard sideways shove) the controller is switched off,
      // the page says so, the angles stay unwrapped; Reset stands it up again.
      await page.click('#btn-reset');
      await sleep(300);
      await page.evaluate(() => window.ptsc.app.push('pelvis', [0, 1800, 0], 0.3));
      const fellNow = await waitFor(page, () => window.ptsc.status().fell, null, { timeout: 6000 });
      await sleep(1500);
      const fall = await page.evaluate(() => {
        const p = window.ptsc.app.anglePlot;
        let jump = 0, range = 0;
        for (let s = 0; s < 3; s++) {
          let prev = NaN, lo = Infinity, hi = -Infinity;
          for (let k = 0; k < p.count; k++) {
            const v = p.y[s][(p.head - p.count + k + 8192) % 8192];
            if (!Number.isFinite(v)) continue;
            if (Number.isFinite(prev)) jump = Math.max(jump, Math.abs(v - prev));
            prev = v;
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
          }
          range = Math.max(range, hi - lo);
        }
        return { s: window.ptsc.status(), o: window.ptsc.demo.options(), note: document.getElementById('view-note').textContent, chip: document.getElementById('state-chip').textContent, jump, range, stopped: window.ptsc.app.stopped };
      });
      await page.screenshot({ path: path.join(SHOTS, 'demo-fallen.png') });
      check('[20.10] after a fall the controller is switched off (passive) and the page says why', !!fellNow && !fall.s.controller && fall.o.controller === false && /switched off/.test(fall.note) && /pushed/.test(fall.note) && /passive/i.test(fall.chip) && fall.stopped === null,
        `"${fall.note.slice(0, 80)}…", chip "${fall.chip}"`);
      // Unwrapped: no step between samples beyond 270° (a wrap through ±180° is a ~360° step), and values past ±180° are drawn as they come.
      // And the page's unwrapping on a sequence through ±180° (a somersault): continuous, not wrapped.
      const unwrapped = await page.evaluate(async () => {
        const { unwrapDegrees } = await import('./js/plot.js');
        let prev = NaN;
        return [170, 179, -179, -170, 175, 20, 100, -80].map((v) => (prev = unwrapDegrees(prev, v)));
      });
      check('[20.10] the angle plot is unwrapped (no ±360° wraps)', fall.jump <= 270 && unwrapped.join(',') === '170,179,181,190,175,20,100,-80',
        `after the fall: largest step ${fall.jump.toFixed(1)}°, range ${fall.range.toFixed(0)}°; 170, 179, −179, −170, 175, 20, 100, −80 (a projection flip, kept) → ${unwrapped.join(', ')}`);
      await page.click('#btn-reset');
      await sleep(300);
      const up = await page.evaluate(() => ({ s: window.ptsc.status(), o: window.ptsc.demo.options() }));
      check('[20.10] Reset after a fall turns the controller back on', up.o.controller === true && up.s.controller && !up.s.fell && up.s.pelvisHeight > 0.85, `controller ${up.o.controller}, pelvis ${up.s.pelvisHeight.toFixed(3)} m`);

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
      // Force plot: "m g" clear of the legend, both feet visible while standing (the right dashed over the left).
      const fp = await page.evaluate(() => ({ lay: window.ptsc.app.forcePlot.layout, legend: window.ptsc.app.forcePlot.legendNames, dash: window.ptsc.app.forcePlot.series.map((x) => x.dash ?? null) }));
      const ov = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
      check('[20.5] force plot: the "m g" label is clear of the legend; both feet show when standing', fp.lay.hlineLabels.length === 1 && fp.lay.legend.every((b) => !ov(b, fp.lay.hlineLabels[0])) &&
        fp.legend.includes('left foot') && fp.legend.includes('right foot') && fp.dash[0] === null && Array.isArray(fp.dash[1]),
        `label at ${JSON.stringify(fp.lay.hlineLabels[0])}, legend ${fp.legend.join(', ')}`);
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

    // Accessibility: the focused 3D view shows an outline and takes the keyboard
    // (arrows orbit, +/- zoom); "off" contact rows ≥ 4.5:1; the push-force
    // input's accessible name; the plots' text alternatives.
    await page.keyboard.press('Tab');
    await page.focus('#scene');
    const yaw0 = await page.evaluate(() => ({ yaw: window.ptsc.app.camera.yaw, d: window.ptsc.app.camera.distance }));
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('+');
    const a11y = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const cs = getComputedStyle(c);
      const off = document.querySelector('#ex-contacts .off');
      const bg = getComputedStyle(document.querySelector('.sidebar')).backgroundColor;
      return {
        focused: document.activeElement === c, outline: `${cs.outlineStyle} ${cs.outlineWidth}`,
        yaw: window.ptsc.app.camera.yaw, d: window.ptsc.app.camera.distance,
        off: off ? getComputedStyle(off).color : null, bg,
        plots: ['plot-angles', 'plot-solve', 'plot-forces'].map((id) => document.getElementById(id).getAttribute('aria-label') ?? ''),
        roles: ['plot-angles', 'plot-solve', 'plot-forces'].map((id) => document.getElementById(id).getAttribute('role')),
      };
    });
    const pushName = await page.getByRole('spinbutton', { name: 'Push force, newtons' }).count();
    const ratioOff = a11y.off ? contrast(a11y.off, a11y.bg) : 0;
    check('[20.11] the focused 3D view has a visible outline and arrow keys / + move the camera', a11y.focused && a11y.outline.startsWith('solid') && parseFloat(a11y.outline.split(' ')[1]) >= 2 && a11y.yaw !== yaw0.yaw && a11y.d < yaw0.d,
      `outline ${a11y.outline}, yaw ${yaw0.yaw.toFixed(2)} → ${a11y.yaw.toFixed(2)}, distance ${yaw0.d.toFixed(2)} → ${a11y.d.toFixed(2)}`);
    check('[20.11] contrast of "off" contact rows ≥ 4.5:1; the push-force input is named; the plots have text alternatives', ratioOff >= 4.5 && pushName === 1 &&
      a11y.roles.every((r) => r === 'img') && a11y.plots.every((l) => /now -?\d/.test(l)),
      `contrast ${ratioOff.toFixed(2)}:1, push input by name ${pushName}, "${a11y.plots[1].slice(0, 90)}…"`);

    // Phone (390×844) with touch (Chromium's touch emulation through CDP):
    // the chip is clear of the sim time, the HUD of the head; one finger
    // orbits, two pinch, one on a body pushes it.
    await page.setViewportSize({ width: 390, height: 844 });
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 5 });
    await page.evaluate(() => {
      window.ptsc.app.reset();
      window.scrollTo(0, 0);
    });
    await sleep(1200);
    const phone = await page.evaluate(() => {
      const app = window.ptsc.app;
      const r = (id) => document.getElementById(id).getBoundingClientRect().toJSON();
      const head = app.info.model.geoms.findIndex((g) => g.name === 'head');
      const cv = app.canvas.getBoundingClientRect();
      const hs = app.renderer.screen[head];
      return { chip: r('state-chip'), time: r('hud-time'), hud: r('hud'), headTop: cv.top + hs.ay - hs.r, canvas: cv.toJSON(), touchAction: getComputedStyle(app.canvas).touchAction };
    });
    await page.screenshot({ path: path.join(SHOTS, 'demo-phone.png') });
    check('[20.6] phone 390×844: the state chip is clear of the sim time, the HUD of the robot’s head', !boxesOverlap(phone.chip, phone.time) && phone.hud.bottom < phone.headTop && phone.touchAction === 'none',
      `HUD bottom ${phone.hud.bottom.toFixed(0)} px, head top ${phone.headTop.toFixed(0)} px; chip at ${phone.chip.y.toFixed(0)} px; touch-action ${phone.touchAction}`);
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    const cv = phone.canvas;
    // Orbit: one finger on empty sky (top right of the view).
    const cam0 = await page.evaluate(() => ({ yaw: window.ptsc.app.camera.yaw, d: window.ptsc.app.camera.distance }));
    const ox = cv.x + cv.width - 40, oy = cv.y + 140;
    await touch('touchStart', [[ox, oy]]);
    for (let i = 1; i <= 6; i++) await touch('touchMove', [[ox - 12 * i, oy]]);
    await touch('touchEnd', []);
    // Pinch: two fingers apart.
    const px = cv.x + cv.width / 2, py = cv.y + cv.height - 60;
    await touch('touchStart', [[px - 30, py], [px + 30, py]]);
    for (let i = 1; i <= 6; i++) await touch('touchMove', [[px - 30 - 10 * i, py], [px + 30 + 10 * i, py]]);
    await touch('touchEnd', []);
    const cam1 = await page.evaluate(() => ({ yaw: window.ptsc.app.camera.yaw, d: window.ptsc.app.camera.distance }));
    // Drag-push: one finger on the chest.
    const chest = await page.evaluate(() => {
      const app = window.ptsc.app;
      const k = app.info.model.geoms.findIndex((g) => g.name === 'chest');
      const s = app.renderer.screen[k];
      const rect = app.canvas.getBoundingClientRect();
      return { x: rect.left + s.ax, y: rect.top + s.ay, com0: window.ptsc.status().com };
    });
    await touch('touchStart', [[chest.x, chest.y]]);
    for (let i = 1; i <= 8; i++) {
      await touch('touchMove', [[chest.x + 5 * i, chest.y]]);
      await sleep(30);
    }
    await sleep(250);
    const tp = await page.evaluate(() => ({ drag: !!window.ptsc.app.drag, com: window.ptsc.status().com }));
    await touch('touchEnd', []);
    const tmoved = Math.hypot(tp.com[0] - chest.com0[0], tp.com[1] - chest.com0[1]);
    check('[20.6] touch: one finger orbits, two fingers pinch-zoom, a finger on a body pushes it', cam1.yaw !== cam0.yaw && cam1.d < cam0.d && tp.drag && tmoved > 0.005,
      `yaw ${cam0.yaw.toFixed(2)} → ${cam1.yaw.toFixed(2)}, distance ${cam0.d.toFixed(2)} → ${cam1.d.toFixed(2)}, pushed ${(tmoved * 100).toFixed(1)} cm`);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: false });
    await page.setViewportSize({ width: 1440, height: 900 });

    // --- Teaching tools (issue 20, features 1 and 8) ---------------------

    // Inspect this step: I pauses and opens the drawer with every priority
    // level; its rows name the holds of eq. (22); each level's problem
    // downloads as the dump's JSON; the cone margins are the dump's own rows.
    if (caps.controller) {
      await page.evaluate(() => window.ptsc.app.reset());
      await sleep(1200);
      await page.focus('#scene');
      await page.keyboard.press('i');
      await sleep(200);
      const ins = await page.evaluate(() => {
        const app = window.ptsc.app;
        const sections = [...document.querySelectorAll('#inspect .inspect-level')].map((el) => ({
          priority: Number(el.dataset.priority), variables: Number(el.dataset.variables), constraints: Number(el.dataset.constraints), skipped: el.dataset.skipped === 'true',
          holds: [...el.querySelectorAll('tr[data-role="hold"]')].map((r) => Number(r.dataset.index)),
          friction: [...el.querySelectorAll('tr[data-role="friction"]')].map((r) => ({ start: Number(r.dataset.start), end: Number(r.dataset.end), count: Number(r.dataset.count) })),
          links: [...el.querySelectorAll('a.dump')].map((a) => a.getAttribute('download')),
        }));
        return {
          open: !document.getElementById('inspect').hidden, paused: app.paused, levels: window.ptsc.status().levels.length, sections,
          problems: window.ptsc.demo.levelProblems(),
          margins: [...document.querySelectorAll('#inspect tr.contact')].map((r) => Number(r.dataset.margin)),
          torques: document.querySelector('#inspect .inspect-torques h3').textContent,
          limited: window.ptsc.demo.inspect().torques.filter((t) => t.atLimit).length, nu: window.ptsc.info.model.nu,
        };
      });
      const forms = ins.problems.map((t) => JSON.parse(t));
      const sizesMatch = ins.sections.length === ins.levels && ins.sections.every((s, k) => forms[k] && s.variables === forms[k].A.n && s.constraints === forms[k].A.m && forms[k].x.length === forms[k].A.n && s.links[0] === `level_${k + 1}.json`);
      const holdsNamed = ins.sections.every((s) => s.holds.join(',') === Array.from({ length: s.priority - 1 }, (_, j) => j + 1).join(','));
      await page.screenshot({ path: path.join(SHOTS, 'demo-inspect.png') });
      check('[teach 1] Inspect (key I) pauses and shows every priority level, its variables and rows as in the dump, and which rows hold the levels above (eq. 22)',
        ins.open && ins.paused && sizesMatch && holdsNamed && new RegExp(`^Torques ${ins.limited} of ${ins.nu} at a limit`).test(ins.torques),
        ins.sections.map((s) => `L${s.priority}: ${s.variables} vars, ${s.constraints} rows, holds [${s.holds}]`).join('; ') + `; "${ins.torques}"`);
      // The cone margins μ f_z − ‖f_t‖ the drawer shows are s = b − A x of the
      // friction rows (μ f_z, f_x, f_y) of the applied level's problem.
      const last = ins.sections.length - 1;
      const f = forms[last];
      const ax = new Float64Array(f.A.m);
      for (let j = 0; j < f.A.n; j++) for (let p = f.A.colptr[j]; p < f.A.colptr[j + 1]; p++) ax[f.A.rowval[p]] += f.A.nzval[p] * f.x[j];
      const fromDump = [];
      for (const g of ins.sections[last].friction) for (let r = g.start; r < g.end; r += 3) {
        const s0 = f.b[r] - ax[r], s1 = f.b[r + 1] - ax[r + 1], s2 = f.b[r + 2] - ax[r + 2];
        fromDump.push(s0 - Math.hypot(s1, s2));
      }
      const worst = Math.max(...fromDump.map((m, i) => Math.abs(m - ins.margins[i])));
      check('[teach 1] the contacts’ cone margins are the dump’s friction rows (b − A x), all inside the cone',
        !ins.sections[last].skipped && fromDump.length === ins.margins.length && fromDump.length > 0 && worst < 1e-6 && ins.margins.every((m) => m > -1e-6),
        `${fromDump.length} points, margins ${Math.min(...ins.margins).toFixed(1)}…${Math.max(...ins.margins).toFixed(1)} N, largest difference ${worst.toExponential(1)} N`);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#inspect a.dump >> nth=0')]);
      const dlText = fs.readFileSync(await dl.path(), 'utf8');
      const dlJson = JSON.parse(dlText);
      check('[teach 1] a level downloads as level_k.json, the JSON of `ptsc control --dump` (P, q, A, b, cones, x, status)',
        dl.suggestedFilename() === 'level_1.json' && dlText === ins.problems[0] && ['P', 'q', 'A', 'b', 'cones', 'x', 'status'].every((k) => k in dlJson) && dlJson.cones.some((c) => 'soc' in c),
        `${dl.suggestedFilename()}: ${dlText.length} bytes, ${dlJson.A.m} × ${dlJson.A.n}, status ${dlJson.status}`);
      const t0 = await page.evaluate(() => window.ptsc.app.inspector.data.time);
      await page.click('#inspect-step');
      await sleep(300);
      const t1 = await page.evaluate(() => ({ t: window.ptsc.app.inspector.data.time, when: document.getElementById('inspect-when').textContent }));
      check('[teach 1] Step in the drawer advances one control step and inspects it', Math.abs(t1.t - t0 - info.controlDt) < 1e-9 && t1.when.includes(t1.t.toFixed(3)), `t ${t0.toFixed(4)} → ${t1.t.toFixed(4)} s, "${t1.when}"`);
      await page.keyboard.press('Escape');
      const closed = await page.evaluate(() => document.getElementById('inspect').hidden);
      check('[teach 1] Escape closes the drawer', closed);
      await page.evaluate(() => window.ptsc.app.setPaused(false));
    }

    // Live editing: a slider and a task moved a level down apply at the next
    // control step without a reset; the explainer says what changed.
    if (caps.controller) {
      await page.evaluate(() => window.ptsc.app.reset());
      await sleep(1500);
      await page.evaluate(() => (document.getElementById('live').open = true));
      const kp = () => page.evaluate(() => window.ptsc.demo.inspect().levels.flatMap((l) => l.tasks).find((t) => t.name === 'linear_momentum').kp[0]);
      const kp0 = await kp();
      const e0 = await page.evaluate(() => ({ t: window.ptsc.status().time, steps: window.ptsc.status().controlSteps }));
      await page.$eval('#live-comGain', (el) => {
        el.value = '2';
        el.dispatchEvent(new Event('change', { bubbles: true }));
      });
      await sleep(300);
      const e1 = await page.evaluate(() => ({ t: window.ptsc.status().time, o: window.ptsc.demo.options(), ex: document.getElementById('ex-edits').textContent, note: document.getElementById('view-note').textContent }));
      const kp1 = await kp();
      check('[teach 5] live edit: CoM gains ×2 apply at the next control step without a reset, and the explainer says what changed (eq. 26)',
        e1.o.comGain === 2 && e1.t > e0.t && Math.abs(kp1 - 2 * kp0) < 1e-9 * kp0 && /CoM gains ×2/.test(e1.ex) && /eq\. \(26\)/.test(e1.ex) && /applied from the next control step/.test(e1.note),
        `k_p ${kp0} → ${kp1}, t ${e0.t.toFixed(2)} → ${e1.t.toFixed(2)} s; "${e1.ex.slice(0, 90)}…"`);
      // angular_momentum one level down: into the pose's level.
      await page.selectOption('#live-stack', 'balance');
      await page.click('#live-levels .live-task[data-task="angular_momentum"] button[data-move="1"]');
      await sleep(2000);
      const e2 = await page.evaluate(() => ({ s: window.ptsc.status(), o: window.ptsc.demo.options(), ex: document.getElementById('ex-edits').textContent, rows: [...document.querySelectorAll('#live-levels tr')].map((r) => [...r.querySelectorAll('.live-task')].map((x) => x.dataset.task).join('+')) }));
      const where = e2.s.levels.findIndex((l) => l.tasks.some((t) => t.name === 'angular_momentum'));
      await page.screenshot({ path: path.join(SHOTS, 'demo-live-edit.png') });
      check('[teach 5] moving a task down a level reorders the running stack (no reset), and the robot keeps standing',
        where === 2 && e2.s.levels.length === 3 && e2.o.stackLevels.balance?.[2]?.includes('angular_momentum') && e2.s.time > e1.t && !e2.s.fell && e2.s.pelvisHeight > 0.85 && /balance stack reordered/.test(e2.ex),
        `levels ${e2.s.levels.map((l) => l.tasks.map((t) => t.name).join('+')).join(' | ')}; panel ${e2.rows.join(' | ')}`);
      await page.click('#live-restore');
      await sleep(200);
      const e3 = await page.evaluate(() => ({ o: window.ptsc.demo.options(), ex: document.getElementById('ex-edits') }));
      check('[teach 5] Restore puts every live edit back', e3.o.comGain === 1 && Object.keys(e3.o.stackLevels).length === 0 && Object.keys(e3.o.taskWeights).length === 0,
        JSON.stringify({ comGain: e3.o.comGain, stackLevels: e3.o.stackLevels }));
      // The kick's text names the γ in force: the library's default, then a live edit.
      const g = await page.evaluate(async () => {
        const { explainState } = await import('./js/explain.js');
        const app = window.ptsc.app;
        const before = explainState('Kick', { gamma: app.options.gamma });
        app.demo.setOption('gamma', 1.25);
        app.onOptionChanged('gamma');
        const after = explainState('Kick', { gamma: app.options.gamma });
        app.demo.setOption('gamma', app.demo.options().gamma === 1.25 ? app.live.defaults.gamma : app.demo.options().gamma);
        app.onOptionChanged('gamma');
        return { before, after, restored: app.demo.options().gamma, dflt: app.live.defaults.gamma };
      });
      check('[teach 5] the explainer\'s γ follows a live edit of gamma', g.before.includes(`γ = ${g.dflt},`) && g.after.includes('γ = 1.25,') && g.restored === g.dflt,
        `${g.before.match(/γ = [^,]*/)} → ${g.after.match(/γ = [^,]*/)}, restored ${g.restored}`);

      // Equations: the ones the explainer names for the state, rendered by the
      // vendored KaTeX, the state's terms highlighted (the kick's γ in eq. 27).
      await page.evaluate(() => (document.getElementById('equations').open = true));
      await waitFor(page, () => document.querySelectorAll('#eq-body .eq .katex').length > 0, null, { timeout: 5000 });
      const eqBal = await page.evaluate(async () => {
        const { equationsNamed } = await import('./js/equations.js');
        const { explainState } = await import('./js/explain.js');
        return { shown: [...document.querySelectorAll('#eq-body .eq')].map((e) => Number(e.dataset.eq)), named: equationsNamed(explainState('Balance')), katex: document.querySelectorAll('#eq-body .katex').length };
      });
      await pressAtHalfSecond(page, 'kick');
      const inKick = await waitFor(page, () => window.ptsc.status().state === 'Kick', null, { timeout: 8000, interval: 20 });
      await page.evaluate(() => window.ptsc.app.setPaused(true));
      await waitFor(page, () => document.getElementById('eq-body').dataset.state?.startsWith('Kick|'), null, { timeout: 3000 });
      const eqKick = await page.evaluate(() => {
        const e = document.querySelector('#eq-body .eq[data-eq="27"]');
        return { state: window.ptsc.status().state, has27: !!e, coloured: e ? [...e.querySelectorAll('.katex [style*="color"]')].map((x) => x.textContent).join(' ') : '' };
      });
      await page.screenshot({ path: path.join(SHOTS, 'demo-equations.png') });
      const fonts = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => r.name).filter((n) => /katex/.test(n)).map((n) => n.replace(location.origin, '')));
      check('[teach 7] the equations the explainer names are rendered (vendored KaTeX), the state’s terms highlighted (γ in eq. 27 during the kick)',
        eqBal.shown.join(',') === eqBal.named.join(',') && eqBal.named.length > 0 && eqBal.katex === eqBal.shown.length && !!inKick && eqKick.has27 && /γ/.test(eqKick.coloured) && fonts.every((f) => f.startsWith('/vendor/katex/')),
        `balance: eqs ${eqBal.shown.join(', ')}; kick: coloured "${eqKick.coloured.slice(0, 60)}"; ${fonts.length} KaTeX files, e.g. ${fonts.slice(0, 3).join(', ')}`);
      await page.evaluate(() => {
        document.getElementById('equations').open = false;
        window.ptsc.app.setPaused(false);
      });
      await waitFor(page, () => { const x = window.ptsc.status(); return x.fell || (x.state === 'Balance' && x.stateTime > 1); }, null, { timeout: 15000 });
    }

    // Plot tools: the previous run overlaid after a reset; a jump scrubbed back
    // to its flight apex (the 3D view draws that moment); hover readout; CSV, PNG.
    if (caps.controller) {
      await page.evaluate(() => window.ptsc.app.reset());
      await page.check('#plot-ghost');
      await pressAtHalfSecond(page, 'jump');
      await waitFor(page, () => { const x = window.ptsc.status(); return x.fell || (x.behavior === 'jump' && x.state === 'Balance' && x.stateTime > 0.8 && x.time > 2); }, null, { timeout: 20000 });
      await page.evaluate(() => window.ptsc.app.setPaused(true));
      await sleep(200);
      const ghost = await page.evaluate(() => window.ptsc.app.plots.map((p) => ({ n: p.ghost?.count ?? 0, drawn: p.layout.ghost })));
      check('[teach 4] "overlay the previous run" draws the run before the reset under this one', ghost.every((g) => g.n > 100 && g.drawn), JSON.stringify(ghost));
      await page.uncheck('#plot-ghost');
      const sc0 = await page.evaluate(() => {
        const app = window.ptsc.app, t = app.plotTools;
        let best = -1, bz = -Infinity, lowest = Infinity;
        for (let k = 0; k < t.count; k++) {
          const i = (t.head - 1 - k + 1024) % 1024;
          const z = t.meta[i * 8 + 3];
          lowest = Math.min(lowest, t.meta[i * 8]);
          if (z > bz) { bz = z; best = i; }
        }
        const chest = app.info.model.geoms.findIndex((g) => g.name === 'chest');
        const c = app.status.com, a = [t.meta[best * 8 + 1], t.meta[best * 8 + 2], t.meta[best * 8 + 3]];
        const moved = Math.hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]);
        const hz = app.status.controlHz;
        return { fit: Math.min(app.anglePlot.window, 8192 / hz, window.ptsc.demo.options().telemetryCapacity / hz), tApex: t.meta[best * 8], state: t.state[best], zApex: bz, zNow: app.status.com[2], now: app.status.time, w: t.windowSeconds(), chestX: app.renderer.screen[chest].ax, chestY: app.renderer.screen[chest].ay, chest, moved, oldest: lowest, bar: !document.getElementById('scrub-bar').hidden };
      });
      await page.$eval('#scrub', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, 1 - (sc0.now - sc0.tApex) / sc0.w);
      await sleep(200);
      const sc1 = await page.evaluate((chest) => {
        const app = window.ptsc.app, t = app.plotTools;
        return { shown: t.shown, x: app.renderer.screen[chest].ax, y: app.renderer.screen[chest].ay, cursor: app.anglePlot.cursor, label: document.getElementById('scrub-time').textContent };
      }, sc0.chest);
      await page.screenshot({ path: path.join(SHOTS, 'demo-scrub.png') });
      check('[teach 4] paused, the scrub bar goes back to the jump’s flight apex: the 3D view and the plots’ cursor follow',
        sc0.bar && sc0.w === sc0.fit && sc0.oldest < sc0.tApex && !!sc1.shown && Math.abs(sc1.shown.time - sc0.tApex) < 0.02 && sc1.shown.state === sc0.state && sc0.state === 'Flight' &&
        sc0.moved > 0.05 && Math.hypot(sc1.x - sc0.chestX, sc1.y - sc0.chestY) > 8 && Math.abs(sc1.cursor - sc0.tApex) < 0.02,
        `apex t = ${sc0.tApex.toFixed(3)} s (${sc0.state}), CoM ${(sc0.moved * 100).toFixed(0)} cm from now (z ${sc0.zApex.toFixed(3)} vs ${sc0.zNow.toFixed(3)} m); chest drawn at (${sc0.chestX.toFixed(0)}, ${sc0.chestY.toFixed(0)}) → (${sc1.x.toFixed(0)}, ${sc1.y.toFixed(0)}) px; window ${sc0.w} s; "${sc1.label}"`);
      // Hover readout with units and sign conventions.
      const box = await page.evaluate(() => document.getElementById('plot-angles').getBoundingClientRect().toJSON());
      await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2);
      await sleep(150);
      const hv = await page.evaluate(() => { const app = window.ptsc.app; const v = app.anglePlot.valueAt(app.plotTools.lastHover?.t ?? 0); return { text: document.getElementById('plot-readout').textContent, shown: !document.getElementById('plot-readout').hidden, last: app.plotTools.lastHover, v, torso: app.anglePlot.format(v.values[2]) }; });
      check('[teach 4] hovering a plot reads out the values at that time with units and sign conventions',
        hv.shown && /t = \d+\.\d{3} s/.test(hv.text) && /deg/.test(hv.text) && /positive leaning forward/.test(hv.text) && hv.last && hv.v.values.every((x, k) => Object.is(x, hv.last.values[k])) && hv.text.includes(`torso: ${hv.torso} deg`),
        hv.text.slice(0, 120));
      // Zoom: the wheel over a plot narrows every plot's window, and back.
      await page.mouse.wheel(0, -100);
      await sleep(100);
      const zin = await page.evaluate(() => window.ptsc.app.plots.map((p) => p.window));
      await page.mouse.wheel(0, 100);
      await sleep(100);
      const zout = await page.evaluate(() => window.ptsc.app.plots.map((p) => p.window));
      check('[teach 4] the wheel over a plot zooms the time axis of every plot (and back)', zin.every((w) => Math.abs(w - 6.4) < 1e-9) && zout.every((w) => w === 8), `windows ${zin.join(', ')} s → ${zout.join(', ')} s`);
      await page.mouse.move(5, 5);
      // CSV and PNG.
      const [csvDl] = await Promise.all([page.waitForEvent('download'), page.click('#plot-csv')]);
      const csv = fs.readFileSync(await csvDl.path(), 'utf8').trim().split('\n');
      const head = csv[0].split(',');
      const exp = await page.evaluate(() => {
        const p = window.ptsc.app.anglePlot;
        const [t0] = p.span();
        const snap = p.snapshot();
        const inWin = [...snap.t].filter((t) => t >= t0);
        const mid = inWin[Math.floor(inWin.length / 2)];
        return { n: inWin.length, mid, torso: p.valueAt(mid).values[2] };
      });
      const row = csv.slice(1).map((l) => l.split(',')).find((r) => Number(r[0]) === exp.mid);
      const pngs = [];
      const onDl = (d) => pngs.push(d);
      page.on('download', onDl);
      await page.click('#plot-png');
      for (let i = 0; i < 30 && pngs.length < 3; i++) await sleep(100);
      page.off('download', onDl);
      const png = pngs.length ? fs.readFileSync(await pngs[0].path()) : Buffer.alloc(0);
      check('[teach 4] CSV of the plots’ window (time, state, every series with its unit) and a PNG per plot',
        ['time_s', 'state', 'left_shoulder_deg', 'torso_deg', 'conic_ms', 'qp_ms', 'left_foot_fz_N', 'other_fz_N'].every((h) => head.includes(h)) && csv.length - 1 === exp.n && !!row && Number(row[head.indexOf('torso_deg')]) === exp.torso &&
          pngs.length === 3 && png.subarray(0, 4).toString('latin1') === '\x89PNG',
        `${csv.length - 1} rows × ${head.length} columns (${head.slice(0, 5).join(', ')}, …); ${pngs.map((d) => d.suggestedFilename()).join(', ')}`);
      await page.evaluate(() => window.ptsc.app.setPaused(false));
    }

    // Planned beside simulated: the controller's forces at its support points
    // (they carry the weight, on the ground), the desired CoM drawn.
    if (caps.controller) {
      await page.evaluate(() => window.ptsc.app.reset());
      await sleep(2000);
      await page.check('#show-planned');
      await sleep(1000);
      const pl = await page.evaluate(() => {
        const app = window.ptsc.app, lay = app.info.layout, plan = window.ptsc.demo.planned();
        const f = Object.fromEntries(lay.planFields.map((n, i) => [n, i]));
        let fz = 0, n = 0, zmax = 0;
        for (let o = lay.planHeadFields.length; o < plan.length; o += lay.planStride) {
          if (plan[o + f.support] < 0.5) continue;
          n++;
          fz += plan[o + f.fz];
          zmax = Math.max(zmax, Math.abs(plan[o + f.z]));
        }
        return { n, fz, zmax, weight: app.info.model.totalMass * 9.81, drawn: app.planned.drawn, com: [...plan.subarray(0, 3)], s: window.ptsc.status() };
      });
      await page.screenshot({ path: path.join(SHOTS, 'demo-planned.png') });
      await page.uncheck('#show-planned');
      check('[teach 2] planned vs simulated: the controller’s forces at its support points carry the weight on the ground, drawn with the desired CoM',
        pl.n === 8 && Math.abs(pl.fz - pl.weight) < 0.1 * pl.weight && pl.zmax < 0.02 && pl.drawn.forces === pl.n && !!pl.drawn.com && pl.drawn.trail > 3 && Math.hypot(pl.com[0] - pl.s.com[0], pl.com[1] - pl.s.com[1]) < 0.05,
        `${pl.n} points, Σ f_z ${pl.fz.toFixed(0)} N (m g ${pl.weight.toFixed(0)} N), highest point ${(pl.zmax * 100).toFixed(1)} cm; desired CoM ${pl.com.map((x) => x.toFixed(3)).join(', ')}`);
    }

    // The ground shadow and the camera presets (feature 2): the shadow is on by
    // default, one piece per geom and bone, and its toggle changes the drawing;
    // at the apex of the jump's flight the simulator's sole points are above
    // the terrain height the shadow lies at (the gap shows); keys 1–3 and the
    // buttons set the side, front and follow views, framed to the robot.
    if (caps.controller) {
      await page.evaluate(() => window.ptsc.app.reset());
      await sleep(1500);
      const shadowNow = () => page.evaluate(() => {
        const app = window.ptsc.app, r = app.renderer;
        const expected = app.info.model.geoms.filter((g) => ['capsule', 'cylinder', 'sphere', 'box'].includes(g.shape)).length + r.bones.length;
        return { on: document.getElementById('show-shadow').checked, n: r.shadowDrawn, gap: r.shadowGap, expected };
      });
      const sh0 = await shadowNow();
      await page.uncheck('#show-shadow');
      await sleep(200);
      const sh1 = await shadowNow();
      await page.check('#show-shadow');
      await sleep(200);
      const sh2 = await shadowNow();
      check('[teach 2] the ground shadow is on by default (one piece per geom and bone), its toggle takes it off and back; standing, the soles touch it',
        sh0.on && sh0.n === sh0.expected && sh0.n > 0 && !sh1.on && sh1.n === 0 && sh2.n === sh0.n && Math.abs(sh0.gap) < 0.01,
        `${sh0.n} pieces of ${sh0.expected}, off ${sh1.n}, on again ${sh2.n}; lowest piece ${(sh0.gap * 1000).toFixed(1)} mm over its shadow`);

      // The presets, by key (page keys: not while a checkbox has the focus) and by button.
      await page.focus('#scene');
      const camNow = () => page.evaluate(() => {
        const c = window.ptsc.app.camera, com = window.ptsc.status().com;
        return { yaw: c.yaw, pitch: c.pitch, follow: c.follow, box: document.getElementById('show-follow').checked, d: c.distance, vd: c.viewDistance, scale: c.scale, dxy: Math.hypot(c.target[0] - com[0], c.target[1] - com[1]), z: c.target[2] };
      });
      const { CAMERA_VIEWS, help } = await page.evaluate(async () => {
        const { CAMERA_VIEWS } = await import('./js/camera.js');
        return { CAMERA_VIEWS, help: [...document.querySelectorAll('#help-page-keys tr')].map((r) => r.textContent) };
      });
      // (The follow camera eases its target towards the CoM from the next frame on: its height within its band.)
      const framed = (c, view, follow) => Math.abs(c.yaw - CAMERA_VIEWS[view].yaw) < 1e-9 && Math.abs(c.pitch - CAMERA_VIEWS[view].pitch) < 1e-9 && c.follow === follow && c.box === follow &&
        Math.abs(c.d - c.vd) < 1e-9 && Math.abs(c.vd - 3 * c.scale) < 1e-9 && (follow ? c.z >= 0.4 * c.scale && c.z <= 1.4 * c.scale : Math.abs(c.z - 0.8 * c.scale) < 1e-9) && c.dxy < 0.05;
      await page.keyboard.press('2');
      const pFront = await camNow();
      await page.click('#camera-follow');
      const pFollow = await camNow();
      await page.focus('#scene');
      await page.keyboard.press('1');
      const pSide = await camNow();
      check('[teach 2] camera presets: 1 side (Fig. 6, 9), 2 front (fixed), 3 or the button the follow camera; each frames the robot; listed in the ? overlay',
        framed(pSide, 'side', false) && framed(pFront, 'front', false) && framed(pFollow, 'three', true) && ['1', '2', '3'].every((k) => help.some((t) => t.startsWith(k) && /camera/.test(t))),
        [['side', pSide], ['front', pFront], ['follow', pFollow]].map(([n, c]) => `${n}: yaw ${(c.yaw * 180 / Math.PI).toFixed(0)}°, pitch ${(c.pitch * 180 / Math.PI).toFixed(0)}°, ${c.d.toFixed(2)} m, follow ${c.follow}`).join('; '));

      // The jump in the side view, slowed down, paused at the flight's apex (the CoM's vertical velocity turning negative).
      await page.selectOption('#opt-speed', '0.1');
      await page.evaluate(() => window.ptsc.app.trigger('jump'));
      const apex = await waitFor(page, () => {
        const s = window.ptsc.status();
        if (s.fell) return { fell: true };
        if (s.state !== 'Flight' || s.comVelocity[2] > 0) return null;
        window.ptsc.app.setPaused(true);
        return { fell: false, t: s.time, vz: s.comVelocity[2] };
      }, null, { timeout: 60000, interval: 10 });
      await sleep(250); // a frame drawn paused
      const fl = await page.evaluate(() => {
        const app = window.ptsc.app, r = app.renderer, lay = app.info.layout;
        const f = Object.fromEntries(lay.contactFields.map((n, i) => [n, i]));
        const c = window.ptsc.demo.contacts();
        let lowest = Infinity, active = 0;
        for (let o = 0; o < c.length; o += lay.contactStride) {
          lowest = Math.min(lowest, c[o + f.z] - r.groundHeight(c[o + f.x], c[o + f.y]));
          if (c[o + f.active] > 0.5) active++;
        }
        return { s: window.ptsc.status(), lowest, active, n: r.shadowDrawn, gap: r.shadowGap };
      });
      await page.screenshot({ path: path.join(SHOTS, 'demo-shadow-flight.png') });
      check('[teach 2] in the jump’s flight the feet are above their shadow: at the apex the sole points are > 1 cm over the ground the shadow lies on',
        !!apex && !apex.fell && fl.s.state === 'Flight' && fl.active === 0 && fl.lowest > 0.01 && fl.gap > 0.01 && fl.n === sh0.n,
        `apex t = ${apex?.t?.toFixed(3)} s (v_z ${apex?.vz?.toFixed(3)} m/s): lowest sole point ${(fl.lowest * 100).toFixed(1)} cm up, the lowest piece ${(fl.gap * 100).toFixed(1)} cm over its shadow, ${fl.active} contacts active; demo-shadow-flight.png`);
      await page.selectOption('#opt-speed', '1');
      await page.evaluate(() => window.ptsc.app.setPaused(false));
      await waitFor(page, () => { const x = window.ptsc.status(); return x.fell || (x.state === 'Balance' && x.stateTime > 0.5); }, null, { timeout: 15000 });
      await page.click('#camera-follow');
    }

    // Help: ? lists the keyboard shortcuts (the table the page dispatches) and the link to this view.
    await page.evaluate(() => window.ptsc.demo.setOption('muController', 0.7));
    await page.focus('#scene'); // (keys typed into a checkbox or a field are theirs)
    await page.keyboard.press('?');
    await sleep(100);
    const help = await page.evaluate(async () => {
      const { PAGE_KEYS, VIEW_KEYS } = await import('./js/shortcuts.js');
      return {
        open: !document.getElementById('help').hidden,
        page: [...document.querySelectorAll('#help-page-keys tr')].map((r) => r.cells[0].textContent),
        view: document.querySelectorAll('#help-view-keys tr').length,
        n: [PAGE_KEYS.length, VIEW_KEYS.length],
        link: document.getElementById('help-link').value,
      };
    });
    await page.screenshot({ path: path.join(SHOTS, 'demo-help.png') });
    await page.keyboard.press('Escape');
    const helpClosed = await page.evaluate(() => document.getElementById('help').hidden);
    check('[teach 8] ? opens the shortcuts (every key the page handles) and a link to this view; Escape closes it',
      help.open && helpClosed && help.page.length === help.n[0] && help.view === help.n[1] && ['Space', 'K', 'J', 'I', '?'].every((k) => help.page.includes(k)) && /[?&]muController=0\.7(&|$)/.test(help.link),
      `${help.page.length} page keys, ${help.view} view keys; link ${help.link.replace(server.url, '/')}`);

    // A link a teacher puts on a slide: options by their library names (one
    // without a control, muController), the behavior, speed; the address bar follows.
    await page.goto(`${server.url}?behavior=jump&terrain=slippery&armsLocked=1&speed=0.25&muSlippery=0.3&muController=0.7&controlHz=500&comGain=1.5`, { waitUntil: 'load' });
    await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
    await sleep(300);
    const link = await page.evaluate(() => ({
      o: window.ptsc.demo.options(), s: window.ptsc.status(), speed: window.ptsc.app.speed, link: window.ptsc.link,
      ui: { comGain: document.getElementById('live-comGain').value, terrain: document.getElementById('opt-terrain').value, arms: document.getElementById('opt-arms-locked').checked, speed: document.getElementById('opt-speed').value, hz: document.getElementById('opt-control-hz').value },
      href: location.search,
    }));
    await page.screenshot({ path: path.join(SHOTS, 'demo-link.png') });
    const q = new URLSearchParams(link.href);
    check('[teach 8] ?behavior=jump&terrain=slippery&armsLocked=1&speed=0.25&… sets the options, their controls, the speed, and starts the jump at 0.5 s',
      link.o.terrain === 'slippery' && link.o.armsLocked === true && link.o.muSlippery === 0.3 && link.o.muController === 0.7 && link.o.controlHz === 500 && link.o.comGain === 1.5 && link.ui.comGain === '1.5' &&
      link.ui.terrain === 'slippery' && link.ui.arms && link.ui.speed === '0.25' && link.ui.hz === '500' && link.speed === 0.25 &&
      link.s.behavior === 'jump' && link.link.refused.length === 0 && q.get('behavior') === 'jump' && q.get('armsLocked') === '1' && q.get('speed') === '0.25',
      `options ${JSON.stringify({ terrain: link.o.terrain, arms: link.o.armsLocked, mu: link.o.muSlippery, muCtrl: link.o.muController, hz: link.o.controlHz })}, behavior ${link.s.behavior} (${link.s.state}), address bar ${link.href}`);
    // Bad parameters: each refused with the reason on the page, the rest applied, nothing thrown.
    await page.goto(`${server.url}?controlHz=333&noSuchOption=1&armsLocked=maybe&autoplay=0&formulation=qp`, { waitUntil: 'load' });
    await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
    await sleep(300);
    const bad = await page.evaluate(() => ({ o: window.ptsc.demo.options(), paused: window.ptsc.app.paused, refused: window.ptsc.link.refused, banner: document.getElementById('error-text').textContent, t: window.ptsc.status().time }));
    check('[teach 8] a link’s bad parameters are refused with the library’s reason, the others applied; autoplay=0 starts paused',
      bad.paused && bad.t === 0 && bad.o.formulation === 'qp' && bad.o.controlHz === 200 && bad.o.armsLocked === false && bad.refused.length === 3 &&
      /controlHz/.test(bad.banner) && /noSuchOption: not an option/.test(bad.banner) && /armsLocked.*1 or 0/.test(bad.banner),
      bad.banner.slice(0, 160));

    // Lessons: ?lesson=kick sets the options, the side view, slows down in the
    // swing with its callout, pauses after it with Fig. 6's; every lesson's
    // options are the library's.
    if (caps.controller) {
      await page.goto(`${server.url}?lesson=kick`, { waitUntil: 'load' });
      await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
      const l0 = await page.evaluate(() => ({ lesson: window.ptsc.lesson?.lesson.id, refused: window.ptsc.link.refused, yaw: window.ptsc.app.camera.yaw, o: window.ptsc.demo.options(), s: window.ptsc.status() }));
      const swing = await waitFor(page, () => window.ptsc.status().state === 'Kick' && window.ptsc.app.speed === 0.25 && document.querySelector('#lesson-card .lesson-text').textContent, null, { timeout: 20000, interval: 50 });
      const paused = await waitFor(page, () => window.ptsc.lesson?.waiting && { text: document.querySelector('#lesson-card .lesson-text').textContent, paused: window.ptsc.app.paused, state: window.ptsc.status().state, cont: !document.getElementById('lesson-continue').hidden }, null, { timeout: 30000, interval: 50 });
      await page.screenshot({ path: path.join(SHOTS, 'demo-lesson-kick.png') });
      await page.click('#lesson-continue');
      const ended = await waitFor(page, () => window.ptsc.lesson?.done && window.ptsc.status().state === 'Balance' && { speed: window.ptsc.app.speed, fell: window.ptsc.status().fell }, null, { timeout: 30000 });
      check('[teach 6] ?lesson=kick: the side view, slowed to 0.25× in the swing (eq. 27), paused after it with Fig. 6; Continue runs it to the end',
        l0.lesson === 'kick' && l0.refused.length === 0 && Math.abs(l0.yaw - Math.PI / 2) < 1e-9 && l0.o.armsLocked === false && l0.s.behavior === 'kick' &&
        /eq\. 27/.test(swing || '') && paused && paused.paused && paused.cont && /Fig\. 6/.test(paused.text) && paused.state !== 'Kick' && ended && ended.speed === 1 && !ended.fell,
        `swing: "${String(swing).slice(0, 60)}…"; paused in ${paused?.state}: "${paused?.text?.slice(0, 50)}…"; end ${JSON.stringify(ended)}`);
      const all = await page.evaluate(async () => {
        const { LESSONS } = await import('./js/lessons.js');
        const out = [];
        for (const l of LESSONS) {
          const n = window.ptsc.messages.length;
          window.ptsc.app.lessons.start(l.id);
          const o = window.ptsc.demo.options();
          out.push({ id: l.id, refused: window.ptsc.lesson.refused, errors: window.ptsc.messages.slice(n).map((m) => m.message), set: Object.entries(l.options).every(([k, v]) => o[k] === v) });
          window.ptsc.app.lessons.stop();
        }
        return out;
      });
      check('[teach 6] every lesson sets its options through the library without a refusal', all.length >= 5 && all.every((l) => l.refused.length === 0 && l.errors.length === 0 && l.set),
        all.map((l) => `${l.id}${l.set ? '' : ' (not set)'}${l.errors.length ? `: ${l.errors[0]}` : ''}`).join(', '));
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

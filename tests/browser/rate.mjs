#!/usr/bin/env node
// The page's achieved control rate and real-time factor in headless Chromium
// (`make bench-browser`; not part of `make test`). Serves www/ itself (build it
// first with scripts/build-wasm.sh), sets the control rate and formulation
// through the page's own controls, resets, lets it run --warmup seconds, then
// measures over --window seconds of wall time:
//   RTF        simulated time / wall time (target ≥ 1.0 at speed 1)
//   control    control steps per wall second (the rate set × RTF)
//   fps        animation frames per second
//   step       the page's running estimate of one simulation step's wall cost
//   solve      p50 / p95 / max of the controller's step time from the telemetry
//   busy       fraction of wall time spent inside demo.step()
//   draw       wall ms per frame of everything else the frame does (telemetry, drawing, plots, HUD)
// `balance` measures standing; `kick` and `jump` trigger the behavior at the
// start of the window (at simulated t = 0.5 s after reset, as e2e.mjs does).
//
// Each robot of --robots (ids of www/models/index.json) is measured on its own page (?robot=ID).
//
//   node tests/browser/rate.mjs                          # humanoid26 and G1; 1 kHz and 200 Hz, conic and QP, balance and kick
//   node tests/browser/rate.mjs --hz 1000 --formulation conic --modes balance,kick,jump --window 10
// Prints one line per case and the RTF ≥ 1 verdict; exit status 1 if a 1 kHz case of the default
// configuration (conic, dense solver) is below --min-rtf (default 1.0); the other configurations are reported
// or the page logs a console error.

import path from 'node:path';
import { openPage, pressAtHalfSecond, sleep, waitFor } from './harness.mjs';

function parseArgs(argv) {
  const o = { robots: ['humanoid26', 'unitree_g1'], hz: [1000, 200], formulation: ['conic', 'qp'], solver: ['dense'], modes: ['balance', 'kick'], warmup: 2, window: 6, minRtf: 1.0, verbose: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = argv[i + 1];
    if (a === '--hz') (o.hz = v.split(',').map(Number)), i++;
    else if (a === '--robots') (o.robots = v.split(',')), i++;
    else if (a === '--formulation') (o.formulation = v.split(',')), i++;
    else if (a === '--solver') (o.solver = v.split(',')), i++;
    else if (a === '--modes') (o.modes = v.split(',')), i++;
    else if (a === '--warmup') (o.warmup = Number(v)), i++;
    else if (a === '--window') (o.window = Number(v)), i++;
    else if (a === '--min-rtf') (o.minRtf = Number(v)), i++;
    else if (a === '--verbose') o.verbose = true;
    // Another copy of the page (a directory served as www/, e.g. a snapshot of main's), to compare.
    else if (a === '--root') (o.root = v), i++;
    // The teaching panels open while measuring: equations (KaTeX), live edits, lessons, the planned overlay.
    else if (a === '--panels') o.panels = true;
    else if (a === '-h' || a === '--help') {
      console.log('usage: node tests/browser/rate.mjs [--robots humanoid26,unitree_g1] [--hz 1000,200] [--formulation conic,qp] [--solver clarabel,dense] [--modes balance,kick,jump] [--warmup 2] [--window 6] [--min-rtf 1] [--panels] [--root DIR]');
      process.exit(0);
    } else throw new Error(`unknown argument '${a}' (see --help)`);
  }
  return o;
}

async function measure(page, o, hz, formulation, solver, mode) {
  await page.selectOption('#opt-formulation', formulation);
  await page.selectOption('#opt-solver', solver);
  await page.selectOption('#opt-control-hz', String(hz));
  await page.click('#btn-reset');
  if (mode !== 'balance') {
    // Start the behavior at simulated t = 0.5 s (see e2e.mjs), then measure.
    await pressAtHalfSecond(page, mode);
  } else {
    await sleep(o.warmup * 1000);
  }
  const sample = () =>
    page.evaluate(() => {
      const s = window.ptsc.status();
      const app = window.ptsc.app;
      return { t: s.time, steps: s.controlSteps, wall: performance.now(), frames: window.ptsc.frames, fell: s.fell, hz: s.controlHz, form: s.formulation, stepMs: app.stepCostMs };
    });
  // The page's time inside demo.step(): wrap it for the window.
  await page.evaluate(() => {
    const demo = window.ptsc.demo;
    const app = window.ptsc.app;
    const orig = demo.step.bind(demo);
    const tick = app.tick.bind(app);
    window.__rate = { ms: 0, tickMs: 0, ticks: 0 };
    demo.step = (n) => {
      const t0 = performance.now();
      try {
        return orig(n);
      } finally {
        window.__rate.ms += performance.now() - t0;
      }
    };
    // The whole frame's work (stepping, telemetry, drawing, plots, HUD).
    app.tick = (now, dt) => {
      const t0 = performance.now();
      try {
        return tick(now, dt);
      } finally {
        window.__rate.tickMs += performance.now() - t0;
        window.__rate.ticks++;
      }
    };
    window.ptsc.app.solveCount = 0;
    window.ptsc.app.solveHead = 0;
  });
  const a = await sample();
  await sleep(o.window * 1000);
  const b = await sample();
  const extra = await page.evaluate(() => {
    const app = window.ptsc.app;
    const n = app.solveCount;
    const xs = Array.from(app.solveRing.subarray(0, n)).sort((x, y) => x - y);
    const q = (p) => (n ? xs[Math.min(n - 1, Math.floor((n * p) / 100))] : NaN);
    const { ms, tickMs, ticks } = window.__rate;
    delete window.ptsc.demo.step; // back to the prototypes' methods
    delete app.tick;
    return { p50: q(50), p95: q(95), max: n ? xs[n - 1] : NaN, n, stepMs: ms, otherMs: (tickMs - ms) / Math.max(1, ticks), isolated: window.crossOriginIsolated };
  });
  const wall = (b.wall - a.wall) / 1000;
  return {
    hz, formulation, mode,
    rtf: (b.t - a.t) / wall,
    control: (b.steps - a.steps) / wall,
    fps: (b.frames - a.frames) / wall,
    stepUs: b.stepMs * 1000,
    busy: extra.stepMs / (b.wall - a.wall),
    otherMs: extra.otherMs,
    isolated: extra.isolated,
    solve: extra,
    fell: b.fell,
    set: b.hz,
    form: b.form,
  };
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  let bad = false;
  console.log(`page rate: window ${o.window} s after ${o.warmup} s warm-up (balance) per case, speed 1, headless Chromium`);
  for (const robot of o.robots) {
    const { page, consoleErrors, close } = await openPage({ verbose: o.verbose, query: `?robot=${encodeURIComponent(robot)}`, ...(o.root ? { root: path.resolve(o.root) } : {}) });
    try {
      if (o.panels) {
        await page.evaluate(() => {
          for (const id of ['equations', 'live', 'lessons']) document.getElementById(id).open = true;
        });
        await page.check('#show-planned');
      }
      const got = await page.evaluate(() => window.ptsc.robot?.id);
      if (got !== robot) {
        console.log(`robot ${robot}: the page shows '${got}' instead (see www/models/index.json)`);
        bad = true;
        continue;
      }
      console.log(`robot ${robot}`);
      console.log('CASE                         RTF  CONTROL_HZ   FPS  STEP_US  BUSY  DRAW_MS  SOLVE_MS p50/p95/max  (steps)  FELL');
      for (const hz of o.hz) {
        for (const f of o.formulation) {
          for (const solver of f === 'conic' ? o.solver : ['clarabel'])
          for (const mode of o.modes) {
            const r = await measure(page, o, hz, f, solver, mode);
            const name = `page_${f}${solver === 'clarabel' ? '' : '_' + solver}_${hz}hz_${mode}`;
            const s = r.solve;
            console.log(
              `${name.padEnd(27)} ${r.rtf.toFixed(2).padStart(5)} ${r.control.toFixed(0).padStart(11)} ${r.fps.toFixed(0).padStart(5)} ${r.stepUs.toFixed(0).padStart(8)} ` +
                `${(r.busy * 100).toFixed(0).padStart(4)}% ${r.otherMs.toFixed(1).padStart(8)}  ${s.p50.toFixed(2)}/${s.p95.toFixed(2)}/${s.max.toFixed(2)} (${s.n})  ${r.fell ? 'FELL' : 'no'}`,
            );
            if (!r.isolated) console.log('  note: the page is not cross-origin isolated: performance.now() has 100 µs resolution');
            if (r.set !== hz || r.form !== f) {
              console.log(`  the page did not take the options: set ${r.set} Hz ${r.form}`);
              bad = true;
            }
            // Judged: the page's default configuration (conic, dense solver); the others are reported.
            const judged = f === 'conic' && solver === 'dense';
            if (judged && hz >= 1000 && r.rtf < o.minRtf) bad = true;
          }
        }
      }
      if (consoleErrors.length) {
        console.log(`console errors: ${consoleErrors.slice(0, 3).join(' | ')}`);
        bad = true;
      }
    } finally {
      await close();
    }
  }
  console.log(`verdict: ${bad ? 'FAIL' : 'PASS'} (1 kHz cases of the default configuration, conic with the dense solver, at RTF ≥ ${o.minRtf}, on every robot; the others are reported)`);
  process.exit(bad ? 1 : 0);
}

main().catch((e) => {
  console.error(`rate.mjs: ${e.stack ?? e}`);
  process.exit(1);
});

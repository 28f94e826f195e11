#!/usr/bin/env node
// Where the page's frame time goes besides stepping, in headless Chromium: the
// JS work of each frame split into its parts, timed with performance.now()
// around the page's own methods (the page is cross-origin isolated: 5 µs
// resolution), as ms per frame. Not part of `make test`.
//
// Measures one or more copies of the page (--roots: directories served as
// www/, e.g. this tree's www and a snapshot of main's), alternated round by
// round, so that a loaded machine weighs on both alike; compare them as
// ratios. Each case: the robot at --hz, conic on the dense solver, balance
// (after --warmup s) or kick (pressed at simulated 0.5 s), timed over --window s.
//
//   node tests/browser/profile.mjs                                   # G1, 1 kHz, balance and kick, this tree's www
//   node tests/browser/profile.mjs --roots /tmp/base/www,www --rounds 2
//   node tests/browser/profile.mjs --cpu                             # also V8's CPU profile: self ms per frame of the top functions, GC included
//
// Columns (ms per animation frame unless said):
//   fps, RTF        frames per wall second; simulated time / wall time
//   steps           simulation steps per frame
//   tick            the whole frame callback's work; step: inside demo.step()
//   other           tick − step: what the budget subtracts (drawCostMs)
//   then other's parts: telemetry (consumeTelemetry: plots' pushes), status
//   (demo.status()), after (afterStep), render (renderer.draw, shadow
//   included), shadow (its ground shadow), record (the scrub recorder),
//   planned (the planned overlay), plots (the three TimePlot.draw), rest (HUD,
//   explainer, plot summaries, views, camera: not wrapped).
// Then the main thread's CPU time per frame from Chromium's trace (thread
// time: it holds on a loaded machine, unlike the wall times above): the whole
// frame, the page's JS in it (stepping included), the canvases' raster and
// upload at the commit, the DOM's style, layout and paint.

import path from 'node:path';
import { openPage, pressAtHalfSecond, sleep, ROOT } from './harness.mjs';

function parseArgs(argv) {
  const o = { robot: 'unitree_g1', hz: 1000, modes: ['balance', 'kick'], roots: [path.join(ROOT, 'www')], rounds: 1, warmup: 2, window: 6, cpu: false, speed: 1 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = argv[i + 1];
    if (a === '--robot') (o.robot = v), i++;
    else if (a === '--hz') (o.hz = Number(v)), i++;
    else if (a === '--modes') (o.modes = v.split(',')), i++;
    else if (a === '--roots') (o.roots = v.split(',').map((r) => path.resolve(r))), i++;
    else if (a === '--rounds') (o.rounds = Number(v)), i++;
    else if (a === '--warmup') (o.warmup = Number(v)), i++;
    else if (a === '--window') (o.window = Number(v)), i++;
    else if (a === '--cpu') o.cpu = true;
    // A slow simulation (the page's speed menu, e.g. 0.1): the frames do the same drawing with little stepping,
    // so that the main thread's CPU per frame is the drawing's.
    else if (a === '--speed') (o.speed = Number(v)), i++;
    else if (a === '-h' || a === '--help') {
      console.log('usage: node tests/browser/profile.mjs [--robot unitree_g1] [--hz 1000] [--modes balance,kick] [--roots DIR,DIR] [--rounds 1] [--warmup 2] [--window 6] [--cpu] [--speed 1]');
      process.exit(0);
    } else throw new Error(`unknown argument '${a}' (see --help)`);
  }
  return o;
}

const PARTS = ['telemetry', 'status', 'after', 'render', 'shadow', 'record', 'planned', 'plots', 'rest'];

/** Wraps the page's methods with timers (instance properties over the prototypes'; removed by `unwrap`). */
function wrap() {
  const app = window.ptsc.app, demo = window.ptsc.demo;
  const acc = { step: 0, tick: 0, ticks: 0, steps: 0, telemetry: 0, status: 0, after: 0, render: 0, shadow: 0, record: 0, planned: 0, plots: 0 };
  const wrapped = [];
  const timed = (obj, name, key, count) => {
    if (!obj || typeof obj[name] !== 'function') return;
    const orig = obj[name];
    wrapped.push([obj, name]);
    obj[name] = function (...args) {
      const t0 = performance.now();
      try {
        return orig.apply(this, args);
      } finally {
        acc[key] += performance.now() - t0;
        if (count) count(args);
      }
    };
  };
  timed(demo, 'step', 'step', (a) => (acc.steps += a[0]));
  timed(app, 'tick', 'tick', () => acc.ticks++);
  timed(app, 'consumeTelemetry', 'telemetry');
  timed(demo, 'status', 'status');
  timed(app, 'afterStep', 'after');
  timed(app.renderer, 'draw', 'render');
  timed(app.renderer, 'drawShadow', 'shadow');
  timed(app.plotTools, 'record', 'record');
  timed(app.planned, 'draw', 'planned');
  for (const p of app.plots) timed(p, 'draw', 'plots');
  const r = app.renderer;
  window.__profile = { acc, wrapped, t0: performance.now(), sim0: demo.time, frames0: window.ptsc.frames, copies0: r.backdropCopies ?? 0, paints0: r.backdropPaints ?? 0 };
}

function unwrap() {
  const { acc, wrapped, t0, sim0, frames0, copies0, paints0 } = window.__profile;
  for (const [obj, name] of wrapped) delete obj[name];
  const app = window.ptsc.app;
  const r = app.renderer;
  return { copies: (r.backdropCopies ?? 0) - copies0, paints: (r.backdropPaints ?? 0) - paints0, acc, wall: performance.now() - t0, sim: window.ptsc.demo.time - sim0, frames: window.ptsc.frames - frames0, drawCostMs: app.drawCostMs, stepCostMs: app.stepCostMs, fell: window.ptsc.status().fell };
}

/** Self time per function of a V8 CPU profile (ms), by "name url:line". */
function selfTimes(profile) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const self = new Map();
  const dt = profile.timeDeltas;
  for (let i = 0; i < profile.samples.length; i++) {
    const n = byId.get(profile.samples[i]);
    const cf = n.callFrame;
    const file = cf.url ? cf.url.split('/').slice(-1)[0] : '';
    const key = `${cf.functionName || '(anonymous)'}${file ? ` ${file}:${cf.lineNumber + 1}` : ''}`;
    self.set(key, (self.get(key) ?? 0) + (dt[i + 1] ?? 0) / 1000);
  }
  return self;
}

// The trace events whose thread time (tdur) is summed, by what they are.
const TRACED = {
  frame: 'ProxyMain::BeginMainFrame', // the whole frame on the main thread
  callback: 'FunctionCall', // the page's JS (the rAF callback: stepping included), and event handlers
  canvas: 'LayerTreeHost::DoUpdateLayers', // rasterizing and handing over the canvases that changed
  dom: 'WebFrameWidgetImpl::UpdateLifecycle', // style, layout, paint of the DOM
  gc: ['MinorGC', 'MajorGC', 'V8.GCScavenger'],
};

/** Main-thread (CrRendererMain) CPU ms over the trace, per TRACED entry. */
function mainThreadCpu(events) {
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const out = Object.fromEntries(Object.keys(TRACED).map((k) => [k, 0]));
  for (const e of events) {
    if (e.ph !== 'X' || names.get(`${e.pid}:${e.tid}`) !== 'CrRendererMain') continue;
    for (const [k, n] of Object.entries(TRACED)) {
      if (n === e.name || (Array.isArray(n) && n[0] === e.name)) out[k] += (e.tdur ?? e.dur) / 1000;
    }
  }
  return out;
}

async function measure(page, cdp, o, mode) {
  await page.selectOption('#opt-formulation', 'conic');
  await page.selectOption('#opt-solver', 'dense');
  await page.selectOption('#opt-control-hz', String(o.hz));
  await page.selectOption('#opt-speed', String(o.speed));
  await page.click('#btn-reset');
  if (mode === 'balance') await sleep(o.warmup * 1000);
  else await pressAtHalfSecond(page, mode);
  await page.evaluate(wrap);
  // Chromium's trace of the window: the main thread's CPU time (not wall time: it survives a loaded machine).
  const events = [];
  const onData = (e) => events.push(...e.value);
  cdp.on('Tracing.dataCollected', onData);
  const traced = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline,blink,cc,toplevel,v8', transferMode: 'ReportEvents' });
  if (o.cpu) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
  }
  await sleep(o.window * 1000);
  const profile = o.cpu ? (await cdp.send('Profiler.stop')).profile : null;
  const r = await page.evaluate(unwrap);
  await cdp.send('Tracing.end');
  await traced;
  cdp.off('Tracing.dataCollected', onData);
  const cpu = mainThreadCpu(events);
  const F = Math.max(1, r.acc.ticks);
  const a = r.acc;
  const per = (x) => x / F;
  const other = a.tick - a.step;
  const named = a.telemetry + a.status + a.after + a.render + a.record + a.planned + a.plots;
  const parts = { telemetry: per(a.telemetry), status: per(a.status), after: per(a.after), render: per(a.render), shadow: per(a.shadow), record: per(a.record), planned: per(a.planned), plots: per(a.plots), rest: per(other - named) };
  const perFrame = Object.fromEntries(Object.entries(cpu).map(([k, v]) => [k, v / Math.max(1, r.frames)]));
  return { copies: r.copies, paints: r.paints, cpu: perFrame, fps: (r.frames / r.wall) * 1000, rtf: r.sim / (r.wall / 1000), steps: a.steps / F, tick: per(a.tick), step: per(a.step), other: per(other), parts, budgetOther: r.drawCostMs, stepUs: (a.step / Math.max(1, a.steps)) * 1000, fell: r.fell, frames: r.frames, profile };
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  console.log(`page profile: ${o.robot} at ${o.hz} Hz, conic on the dense solver, speed ${o.speed}; ${o.window} s windows; ${o.rounds} round(s) over ${o.roots.length} root(s), alternated`);
  const head = `${'ROOT'.padEnd(24)} ${'MODE'.padEnd(8)}   fps   RTF steps  tick  step other ${PARTS.map((p) => p.padStart(9)).join('')}  µs/step`;
  const sums = new Map();
  for (let round = 0; round < o.rounds; round++) {
    for (const root of o.roots) {
      const { page, cdp, consoleErrors, close } = await openPage({ root, query: `?robot=${encodeURIComponent(o.robot)}` });
      try {
        console.log(head);
        for (const mode of o.modes) {
          const r = await measure(page, cdp, o, mode);
          const label = path.relative(process.cwd(), root) || root;
          console.log(
            `${label.slice(-24).padEnd(24)} ${mode.padEnd(8)} ${r.fps.toFixed(1).padStart(5)} ${r.rtf.toFixed(2).padStart(5)} ${r.steps.toFixed(1).padStart(5)} ` +
              `${r.tick.toFixed(2).padStart(5)} ${r.step.toFixed(2).padStart(5)} ${r.other.toFixed(2).padStart(5)} ` +
              `${PARTS.map((p) => r.parts[p].toFixed(3).padStart(9)).join('')} ${r.stepUs.toFixed(0).padStart(8)}  budget-other ${r.budgetOther.toFixed(1)}${r.fell ? '  FELL' : ''}`,
          );
          const c = r.cpu;
          console.log(`${''.padEnd(24)} main-thread CPU ms/frame: frame ${c.frame.toFixed(2)} = page JS ${c.callback.toFixed(2)} (stepping in it ${r.step.toFixed(2)} wall) + canvas raster ${c.canvas.toFixed(2)} + DOM ${c.dom.toFixed(2)} + rest; GC ${c.gc.toFixed(2)}; backdrop copied in ${r.copies} of ${r.frames} frames (painted ${r.paints})`);
          const key = `${root}|${mode}`;
          const s = sums.get(key) ?? { n: 0, other: 0, render: 0, shadow: 0, plots: 0, rtf: 0, cpuFrame: 0, cpuCanvas: 0, cpuDom: 0, fps: 0 };
          s.n++;
          s.cpuFrame += c.frame;
          s.cpuCanvas += c.canvas;
          s.cpuDom += c.dom;
          s.fps += r.fps;
          s.other += r.other;
          s.render += r.parts.render;
          s.shadow += r.parts.shadow;
          s.plots += r.parts.plots;
          s.rtf += r.rtf;
          sums.set(key, s);
          if (r.profile) {
            const self = [...selfTimes(r.profile)].sort((x, y) => y[1] - x[1]).slice(0, 25);
            console.log(`  CPU profile, self ms per frame (${r.frames} frames):`);
            for (const [k, ms] of self) console.log(`    ${(ms / r.frames).toFixed(3).padStart(7)}  ${k}`);
          }
        }
        if (consoleErrors.length) console.log(`  console errors: ${consoleErrors.slice(0, 3).join(' | ')}`);
      } finally {
        await close();
      }
    }
  }
  if (o.rounds > 1 || o.roots.length > 1) {
    console.log('means: ROOT MODE | JS wall ms/frame: other render shadow plots | main-thread CPU ms/frame: frame, canvas raster, DOM | fps RTF');
    for (const [key, s] of sums) {
      const [root, mode] = key.split('|');
      const m = (x) => (x / s.n).toFixed(2);
      console.log(`  ${path.relative(process.cwd(), root) || root} ${mode} | ${m(s.other)} ${m(s.render)} ${m(s.shadow)} ${m(s.plots)} | ${m(s.cpuFrame)}, ${m(s.cpuCanvas)}, ${m(s.cpuDom)} | ${(s.fps / s.n).toFixed(1)} ${m(s.rtf)}`);
    }
  }
}

main().catch((e) => {
  console.error(`profile.mjs: ${e.stack ?? e}`);
  process.exit(1);
});

#!/usr/bin/env node
// Memory-growth run of the demo page in headless Chromium (not part of
// `make test`: it takes 10 minutes). Serves www/ itself (build it first with
// scripts/build-wasm.sh), lets the page run in real time and, the whole time,
// kicks, jumps, pushes (the Push button and mouse drags on the chest), the
// teaching tools (a lesson started, in turn each of them, its pauses
// continued; the plots scrubbed back while paused) and resets (whenever the
// robot has fallen, and every tenth action anyway).
// Every --sample seconds it forces a full GC through CDP
// (HeapProfiler.collectGarbage) and records the wasm module's memory
// (memory.buffer.byteLength), the JS heap in use (Performance.getMetrics
// JSHeapUsedSize), DOM nodes and event listeners. Prints a table and a verdict.
//
//   node tests/browser/memory.mjs                     # 10 minutes (make bench-memory)
//   node tests/browser/memory.mjs --duration 30       # smoke run (under 2 min without --warmup:
//                                                     # wasm growth reported, not judged)
//   options: --duration S (600) --sample S (10) --warmup S (120) --action S (3)
//            --control-hz HZ (the page's default, 200) --formulation conic|qp
//            --json FILE (write the samples)
//
// Verdict (after the warm-up, default the first two minutes: 40 actions, so
// that every kind of action and every lesson has run once — the controller
// builds its cached structures the first time it meets a stack and support,
// e.g. the QP on the dense solver in the conic-vs-QP lesson, and wasm memory
// never shrinks, so a first use may grow it once):
//   wasm memory: no growth at all: every sample equals the first one after the warm-up.
//   JS heap:     no upward trend: the least-squares line through the samples after
//                the warm-up rises by less than max(256 KiB, 2 % of their mean)
//                over that window, and the mean of the last quarter of them is
//                not above the mean of the first quarter by more than that bound.
//   DOM nodes and listeners: reported, judged like the JS heap (bound: 2 % or 50).
// Exit status 1 if a check fails or the page logs a console error.

import fs from 'node:fs';
import path from 'node:path';
import { openPage, heapAfterGc, sleep, slope } from './harness.mjs';

function parseArgs(argv) {
  const o = { duration: 600, sample: 10, warmup: 120, action: 3, controlHz: null, formulation: null, json: null, verbose: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = argv[i + 1];
    const num = () => {
      const x = Number(v);
      if (!Number.isFinite(x) || x <= 0) throw new Error(`${a} needs a positive number, got '${v}'`);
      i++;
      return x;
    };
    if (a === '--duration') o.duration = num();
    else if (a === '--sample') o.sample = num();
    else if (a === '--warmup') (o.warmup = num()), (o.warmupGiven = true);
    else if (a === '--action') o.action = num();
    else if (a === '--control-hz') o.controlHz = num();
    else if (a === '--formulation') (o.formulation = v), i++;
    else if (a === '--json') (o.json = v), i++;
    else if (a === '--verbose') o.verbose = true;
    else if (a === '-h' || a === '--help') {
      console.log(fs.readFileSync(new URL(import.meta.url), 'utf8').split('\n').slice(1, 27).map((l) => l.replace(/^\/\/ ?/, '')).join('\n'));
      process.exit(0);
    } else throw new Error(`unknown argument '${a}' (see --help)`);
  }
  // A smoke run (under 2 minutes, no --warmup) checks that the page and the
  // script work; the wasm memory still settles in its first ~20-30 s (the first
  // kick, jump, fall and reset), so its growth is reported, not judged.
  o.smoke = o.duration < 120 && !o.warmupGiven;
  if (o.warmup >= o.duration) o.warmup = o.duration / 2;
  return o;
}

const KiB = 1024, MiB = 1024 * 1024;
const fmtBytes = (b) => (Math.abs(b) >= MiB ? `${(b / MiB).toFixed(2)} MiB` : `${(b / KiB).toFixed(1)} KiB`);

/** One action on the page. Returns a short label for the log. */
async function act(page, k) {
  // A lesson waiting at one of its pauses: Continue, as a student would.
  if (await page.evaluate(() => !!window.ptsc.lesson?.waiting && !window.ptsc.lesson?.done)) {
    await page.click('#lesson-continue');
    return 'continue (a lesson)';
  }
  const s = await page.evaluate(() => window.ptsc.status());
  if (s.fell || k % 10 === 9) {
    await page.click('#btn-reset');
    return s.fell ? 'reset (fallen)' : 'reset';
  }
  const kind = ['kick', 'push', 'jump', 'drag', 'lesson', 'scrub'][k % 6];
  if (kind === 'lesson') {
    const id = await page.evaluate((n) => {
      const ids = [...document.querySelectorAll('[data-lesson]')].map((b) => b.dataset.lesson);
      const id = ids[n % ids.length];
      return window.ptsc.app.lessons.start(id) ? id : null;
    }, Math.floor(k / 6));
    return id ? `lesson ${id}` : 'lesson (none started)';
  }
  if (kind === 'scrub') {
    // Pause, drag the scrub back over the last seconds (the 3D view follows), resume.
    await page.evaluate(() => window.ptsc.app.setPaused(true));
    for (const back of [2.5, 1.5, 0.5]) {
      await page.evaluate((b) => window.ptsc.app.plotTools.scrubTo(window.ptsc.app.status.time - b), back);
      await sleep(150);
    }
    await page.evaluate(() => window.ptsc.app.setPaused(false));
    return 'scrub';
  }
  const busy = s.state.toLowerCase() !== 'balance';
  if ((kind === 'kick' || kind === 'jump') && !busy) {
    await page.click(`#btn-${kind}`);
    return kind;
  }
  if (kind === 'drag') {
    // Pull the chest sideways with the mouse for ~0.4 s, as a user would.
    const grab = await page.evaluate(() => {
      const app = window.ptsc.app;
      const k = app.info.model.geoms.findIndex((g) => g.name === 'chest');
      const sc = app.renderer.screen[k];
      const rect = app.canvas.getBoundingClientRect();
      return sc ? { x: rect.left + sc.ax, y: rect.top + sc.ay } : null;
    });
    if (!grab) return 'drag (chest not on screen)';
    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) {
      await page.mouse.move(grab.x + 4 * i, grab.y);
      await sleep(50);
    }
    await page.mouse.up();
    return 'drag';
  }
  await page.click('#btn-push');
  return busy ? `push (during ${s.state})` : 'push';
}

function trendCheck(name, ts, ys, minBound, relBound, fmt) {
  const mean = ys.reduce((a, b) => a + b, 0) / Math.max(1, ys.length);
  const bound = Math.max(minBound, relBound * mean);
  const window = ts.length > 1 ? ts[ts.length - 1] - ts[0] : 0;
  const rise = slope(ts, ys) * window;
  const q = Math.max(1, Math.floor(ys.length / 4));
  const avg = (a) => a.reduce((x, y) => x + y, 0) / a.length;
  const drift = avg(ys.slice(-q)) - avg(ys.slice(0, q));
  const ok = ys.length >= 2 && rise < bound && drift <= bound;
  return {
    ok,
    line: `${ok ? 'ok  ' : 'FAIL'} - ${name}: trend ${fmt(rise)} over ${window.toFixed(0)} s (slope ${fmt((rise / Math.max(1, window)) * 60)}/min), ` +
      `last-quarter mean − first-quarter mean ${fmt(drift)}; bound ${fmt(bound)} (max(${fmt(minBound)}, ${(relBound * 100).toFixed(0)} % of mean ${fmt(mean)}))`,
  };
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  console.log(`memory run: ${o.duration} s, a sample every ${o.sample} s, an action every ${o.action} s, verdict after ${o.warmup} s`);
  const { page, cdp, consoleErrors, foreign, close } = await openPage({ verbose: o.verbose });
  const samples = [];
  const counts = {};
  let failed = false;
  try {
    if (o.controlHz) await page.selectOption('#opt-control-hz', String(o.controlHz));
    if (o.formulation) await page.selectOption('#opt-formulation', o.formulation);
    const opts = await page.evaluate(() => window.ptsc.demo.options());
    console.log(`page options: control ${opts.controlHz} Hz, ${opts.formulation}, terrain ${opts.terrain}`);

    const t0 = Date.now();
    const wall = () => (Date.now() - t0) / 1000;
    let nextSample = 0, nextAction = o.action, k = 0;
    let last = null;
    console.log('  wall_s   sim_s   rtf  wasm_bytes  js_heap_used  js_heap_total  dom_nodes  listeners  actions  falls');
    // Falls seen by the poll before each action (the action then resets).
    let falls = 0, wasFallen = false;
    for (;;) {
      const now = wall();
      if (now >= nextSample) {
        const h = await heapAfterGc(cdp);
        const p = await page.evaluate(() => ({ wasm: window.ptsc.wasmMemoryBytes(), t: window.ptsc.status().time, fell: window.ptsc.status().fell, frames: window.ptsc.frames }));
        const w = wall();
        const simDt = last ? p.t - last.sim : NaN;
        // Resets jump simulated time back: RTF only over intervals without one.
        const rtf = last && simDt >= 0 ? simDt / (w - last.wall) : NaN;
        const row = { wall: w, sim: p.t, rtf, wasmBytes: p.wasm, ...h, actions: k, falls };
        samples.push(row);
        last = row;
        console.log(
          `${w.toFixed(1).padStart(8)} ${p.t.toFixed(1).padStart(7)} ${Number.isFinite(rtf) ? rtf.toFixed(2).padStart(5) : '    –'} ${String(p.wasm).padStart(11)} ` +
            `${String(h.jsHeapUsed).padStart(13)} ${String(h.jsHeapTotal).padStart(14)} ${String(h.nodes).padStart(10)} ${String(h.listeners).padStart(10)} ${String(k).padStart(8)} ${String(falls).padStart(6)}`,
        );
        nextSample += o.sample;
        if (w >= o.duration) break;
      }
      const fell = await page.evaluate(() => window.ptsc.status().fell);
      if (fell && !wasFallen) falls++;
      wasFallen = fell;
      if (now >= nextAction) {
        const what = await act(page, k++);
        counts[what.split(' ')[0]] = (counts[what.split(' ')[0]] ?? 0) + 1;
        if (o.verbose) console.log(`  ${now.toFixed(1)} s: ${what}`);
        nextAction += o.action;
      }
      await sleep(Math.max(20, Math.min(nextSample, nextAction) * 1000 - (Date.now() - t0)));
    }

    console.log(`actions: ${Object.entries(counts).map(([a, n]) => `${a} ${n}`).join(', ')}; falls ${falls}`);
    const after = samples.filter((s) => s.wall >= o.warmup);
    const ts = after.map((s) => s.wall);
    const w0 = after[0]?.wasmBytes;
    const wmax = Math.max(...after.map((s) => s.wasmBytes));
    const wasmOk = after.length >= 2 && after.every((s) => s.wasmBytes === w0);
    console.log(`wasm memory: ${fmtBytes(samples[0].wasmBytes)} at start, ${fmtBytes(w0)} at ${after[0]?.wall.toFixed(0)} s, max ${fmtBytes(wmax)} after, ${fmtBytes(samples.at(-1).wasmBytes)} at the end`);
    const checks = [
      o.smoke
        ? { ok: true, line: `info - smoke run: wasm memory growth after ${o.warmup} s not judged (${wmax - w0} bytes over ${after.length} samples; it grows at the first use of each feature, in the first two minutes)` }
        : { ok: wasmOk, line: `${wasmOk ? 'ok  ' : 'FAIL'} - wasm memory does not grow after ${o.warmup} s (growth ${wmax - w0} bytes over ${after.length} samples)` },
      trendCheck('JS heap used (after GC)', ts, after.map((s) => s.jsHeapUsed), 256 * KiB, 0.02, fmtBytes),
      trendCheck('DOM nodes (after GC)', ts, after.map((s) => s.nodes), 50, 0.02, (x) => x.toFixed(0)),
      trendCheck('JS event listeners', ts, after.map((s) => s.listeners), 50, 0.02, (x) => x.toFixed(0)),
      { ok: consoleErrors.length === 0, line: `${consoleErrors.length === 0 ? 'ok  ' : 'FAIL'} - no console errors${consoleErrors.length ? ` (${consoleErrors.slice(0, 3).join(' | ')})` : ''}` },
      { ok: foreign.length === 0, line: `${foreign.length === 0 ? 'ok  ' : 'FAIL'} - no requests outside the page's own files` },
    ];
    for (const c of checks) console.log(c.line);
    const rtfs = samples.map((s) => s.rtf).filter(Number.isFinite);
    if (rtfs.length) console.log(`real-time factor over the sample intervals without a reset: min ${Math.min(...rtfs).toFixed(2)}, median ${rtfs.sort((a, b) => a - b)[rtfs.length >> 1].toFixed(2)}`);
    failed = checks.some((c) => !c.ok);
    console.log(`verdict: ${failed ? 'FAIL' : 'PASS'} (${o.smoke ? 'smoke run: ' : 'wasm memory flat, '}no upward trend of JS heap, DOM nodes or listeners after ${o.warmup} s)`);
    if (o.json) fs.mkdirSync(path.dirname(path.resolve(o.json)), { recursive: true });
    if (o.json) fs.writeFileSync(o.json, JSON.stringify({ options: o, counts, falls, samples }, null, 1));
  } finally {
    await close();
  }
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(`memory.mjs: ${e.stack ?? e}`);
  process.exit(1);
});

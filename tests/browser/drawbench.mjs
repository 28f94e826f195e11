#!/usr/bin/env node
// The CPU time of the page's per-frame JS drawing (www/js/render.js and
// plot.js: the 3D view with its shadow, the three plots), in Node on recorded
// frames, for one or more copies of www/ (--roots), alternated pass by pass.
// Process CPU time (process.cpuUsage), not wall time: it holds on a loaded
// machine. The canvas is a 2D context that does nothing, so this is the JS
// side only; what the browser then spends rasterizing the canvases is in
// tests/browser/profile.mjs (Chromium's trace).
//
// Frames: Unitree G1 (or --robot humanoid26) at 1 kHz control, balance then a
// kick, 66 simulation steps a frame (a 30 fps frame in real time); the plots
// get every control step's row as the page pushes them, and are drawn as the
// root's main.js draws them (drawPlots if plot.js has it, else all three
// every frame), a frame every 33.3 ms of page time.
//
//   node tests/browser/drawbench.mjs --roots /tmp/base/www,www [--robot unitree_g1] [--frames 240] [--passes 5]

import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from './harness.mjs';

const o = { roots: [path.join(ROOT, 'www')], robot: 'unitree_g1', frames: 240, passes: 5 };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i++) {
  const a = argv[i], v = argv[i + 1];
  if (a === '--roots') (o.roots = v.split(',').map((r) => path.resolve(r))), i++;
  else if (a === '--robot') (o.robot = v), i++;
  else if (a === '--frames') (o.frames = Number(v)), i++;
  else if (a === '--passes') (o.passes = Number(v)), i++;
  else throw new Error(`unknown argument '${a}' (usage in the file's header)`);
}

// The frames, from this tree's wasm package.
const { initSync, Demo } = await import(path.join(ROOT, 'www/pkg/ptsc.js'));
initSync({ module: fs.readFileSync(path.join(ROOT, 'www/pkg/ptsc_bg.wasm')) });
const G1 = path.join(ROOT, 'models/third_party/unitree_g1');
const robotOptions = o.robot === 'unitree_g1' ? { mjcf: fs.readFileSync(path.join(G1, 'g1.xml'), 'utf8'), robotToml: fs.readFileSync(path.join(G1, 'g1.robot.toml'), 'utf8') } : {};
const demo = new Demo({ controlHz: 1000, ...robotOptions });
const info = demo.info();
const tf = Object.fromEntries(info.telemetryFields.map((n, i) => [n, i]));
const S = info.telemetryFields.length;
const frames = [];
demo.advance(0.5);
demo.telemetry();
for (let k = 0; k < o.frames; k++) {
  if (k === 30) demo.trigger('kick');
  demo.step(66);
  const s = demo.status();
  const tel = demo.telemetry();
  const rows = [];
  for (let r = 0; r < tel.length / S; r++) {
    const x = (f) => tel[r * S + tf[f]];
    rows.push([x('time'), [x('left_shoulder_deg'), x('right_shoulder_deg'), x('torso_pitch_deg')], [x('conic_ms'), x('qp_ms')], [x('left_foot_fz'), x('right_foot_fz'), x('other_fz')]]);
  }
  const contacts = demo.contacts().slice();
  frames.push({
    geomPoses: demo.geomPoses().slice(), bodyPoses: demo.bodyPoses().slice(), contacts, contactCount: contacts.length / info.layout.contactStride,
    support: demo.supportPolygon().slice(), supportHeight: s.supportHeight, com: s.com, comGround: s.comGround, comInside: s.comInSupport, cop: s.cop, drag: null, controller: s.controller, rows,
  });
}
const terrain = demo.terrain();

// A 2D context that does nothing (the JS cost of the drawing calls stays: arguments, strings, gradients).
function nullContext() {
  const nop = () => {};
  const gradient = { addColorStop: nop };
  return {
    setTransform: nop, fillRect: nop, clearRect: nop, beginPath: nop, moveTo: nop, lineTo: nop, closePath: nop, fill: nop, stroke: nop,
    arc: nop, ellipse: nop, rect: nop, clip: nop, save: nop, restore: nop, translate: nop, rotate: nop, fillText: nop, setLineDash: nop, drawImage: nop,
    createLinearGradient: () => gradient, createRadialGradient: () => gradient, measureText: (t) => ({ width: 6 * t.length }),
  };
}
const canvas = (w, h) => ({ width: w, height: h, getContext: nullContext, getBoundingClientRect: () => ({ width: w, height: h }) });
globalThis.window ??= { devicePixelRatio: 1, performance };
// An offscreen canvas as the page has one (render.js keeps its backdrop there while the camera keeps still).
globalThis.OffscreenCanvas ??= class {
  constructor(width, height) {
    this.width = width;
    this.height = height;
  }
  getContext() {
    return nullContext();
  }
};

async function variant(root) {
  const render = await import(path.join(root, 'js/render.js'));
  const plot = await import(path.join(root, 'js/plot.js'));
  const { OrbitCamera } = await import(path.join(root, 'js/camera.js'));
  const r = new render.Renderer(canvas(960, 600), info);
  r.setTerrain(terrain);
  const cam = new OrbitCamera();
  cam.resize(960, 600);
  cam.frameRobot(r.scale);
  const plots = [
    new plot.TimePlot(canvas(420, 170), { series: [{ name: 'l', color: '#fff' }, { name: 'r', color: '#fff' }, { name: 't', color: '#fff', width: 2 }], minSpan: 10 }),
    new plot.TimePlot(canvas(420, 170), { series: [{ name: 'conic', color: '#fff' }, { name: 'QP', color: '#fff' }], yMin: 0, minSpan: 0.5, robust: 0.95 }),
    new plot.TimePlot(canvas(420, 170), { series: [{ name: 'l', color: '#fff', width: 2.5 }, { name: 'r', color: '#fff', dash: [6, 4] }, { name: 'o', color: '#fff' }], yMin: 0, minSpan: 100, hlines: [{ y: 300, label: 'm g' }] }),
  ];
  return { root, r, cam, plots, drawPlots: plot.drawPlots };
}

/** CPU ms per frame of the drawing over all frames: [render, plots]. */
function run(v, clock0) {
  let render = 0, plotting = 0;
  let now = clock0;
  for (const p of v.plots) p.clear();
  for (const f of frames) {
    now += 1000 / 30;
    cam_follow(v.cam, f.com);
    let t0 = process.cpuUsage();
    v.r.draw(v.cam, f);
    let t1 = process.cpuUsage(t0);
    render += (t1.user + t1.system) / 1000;
    t0 = process.cpuUsage();
    for (const [t, a, b, c] of f.rows) {
      v.plots[0].push(t, a);
      v.plots[1].push(t, b);
      v.plots[2].push(t, c);
    }
    if (v.drawPlots) v.drawPlots(v.plots, now, true);
    else for (const p of v.plots) p.draw();
    t1 = process.cpuUsage(t0);
    plotting += (t1.user + t1.system) / 1000;
  }
  return [render / frames.length, plotting / frames.length];
}

function cam_follow(cam, com) {
  cam.followPoint(com, 1 / 30);
}

const variants = [];
for (const root of o.roots) variants.push(await variant(root));
const results = variants.map(() => ({ render: [], plots: [] }));
let clock = 1e6;
for (let pass = 0; pass < o.passes + 1; pass++) {
  for (let i = 0; i < variants.length; i++) {
    const [render, plots] = run(variants[i], clock);
    clock += 1e6;
    if (pass === 0) continue; // the JIT's warm-up
    results[i].render.push(render);
    results[i].plots.push(plots);
  }
}
const median = (xs) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];
console.log(`page drawing in Node, ${o.robot}: ${frames.length} frames (66 steps, 33 control rows each), CPU ms per frame, median of ${o.passes} passes`);
console.log(`${'ROOT'.padEnd(28)} render (shadow incl.)  plots   total`);
for (let i = 0; i < variants.length; i++) {
  const r = median(results[i].render), p = median(results[i].plots);
  console.log(`${(path.relative(process.cwd(), variants[i].root) || variants[i].root).slice(-28).padEnd(28)} ${r.toFixed(3).padStart(12)}  ${p.toFixed(3).padStart(12)} ${(r + p).toFixed(3).padStart(7)}`);
}

#!/usr/bin/env node
// The page's drawing hot paths against the implementations they replaced, in
// Node (no browser). The renderer's ground shadow (www/js/render.js,
// drawShadow): the same two passes of
// outlines, point for point within 0.01 px, on fixed inputs — humanoid26 and
// Unitree G1 (geoms, boxes and bones) standing and mid-kick from the wasm
// package, seen from the page's camera views and from close up (outlines
// clipped at the near plane), on flat and on uneven ground; and the hull of
// random point sets against the old array-based convex hull. The plots' robust
// range (www/js/plot.js): kthSmallest against the sort it replaced. Exit
// status 1 on a mismatch. Needs www/pkg (scripts/build-wasm.sh).
//
//   node tests/browser/drawing.mjs

import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from './harness.mjs';

// render.js and camera.js are plain modules; the renderer asks its canvas for a 2D context only.
const { Renderer, convexHullXY } = await import(path.join(ROOT, 'www/js/render.js'));
const { OrbitCamera } = await import(path.join(ROOT, 'www/js/camera.js'));
const { kthSmallest } = await import(path.join(ROOT, 'www/js/plot.js'));
const { initSync, Demo } = await import(path.join(ROOT, 'www/pkg/ptsc.js'));
initSync({ module: fs.readFileSync(path.join(ROOT, 'www/pkg/ptsc_bg.wasm')) });

// --- the previous implementation (render.js before issue 18's point 6), kept as the reference ---

function clipNear(points, near) {
  const out = [];
  for (let i = 0; i < points.length; i++) {
    const a = points[i], b = points[(i + 1) % points.length];
    const ina = a[2] > near, inb = b[2] > near;
    if (ina) out.push(a);
    if (ina !== inb) {
      const t = (near - a[2]) / (b[2] - a[2]);
      out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), near + 1e-6]);
    }
  }
  return out;
}

function convexHull(points) {
  const p = points.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [], upper = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

function oldScreenPolygon(cam, pts) {
  const camPts = pts.map((p) => cam.toCamera(p[0], p[1], p[2], [0, 0, 0]));
  const clipped = camPts.some((c) => c[2] <= cam.near) ? clipNear(camPts, cam.near) : camPts;
  if (clipped.length < 3) return null;
  return clipped.map((c) => cam.projectCamera(c, [0, 0, 0]));
}

function oldFootprints(r, geomPoses, bodyPoses) {
  const out = [];
  const lowest = (pts, zs, rad) => {
    let k = 0;
    for (let i = 1; i < zs.length; i++) if (zs[i] < zs[k]) k = i;
    return { x: pts[2 * k], y: pts[2 * k + 1], z: zs[k] - rad };
  };
  for (let g = 0; g < r.geoms.length; g++) {
    const geom = r.geoms[g];
    const o = g * 12;
    const R = geomPoses.subarray(o, o + 9);
    const px = geomPoses[o + 9], py = geomPoses[o + 10], pz = geomPoses[o + 11];
    if (geom.shape === 'capsule' || geom.shape === 'cylinder') {
      const [rad, hl] = geom.size;
      const pts = [px - R[6] * hl, py - R[7] * hl, px + R[6] * hl, py + R[7] * hl];
      out.push({ pts, r: rad, low: lowest(pts, [pz - R[8] * hl, pz + R[8] * hl], rad) });
    } else if (geom.shape === 'sphere') {
      const pts = [px, py];
      out.push({ pts, r: geom.size[0], low: lowest(pts, [pz], geom.size[0]) });
    } else if (geom.shape === 'box') {
      const [hx, hy, hz] = geom.size;
      const pts = [], zs = [];
      for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) {
        pts.push(px + sx * hx * R[0] + sy * hy * R[3] + sz * hz * R[6], py + sx * hx * R[1] + sy * hy * R[4] + sz * hz * R[7]);
        zs.push(pz + sx * hx * R[2] + sy * hy * R[5] + sz * hz * R[8]);
      }
      out.push({ pts, r: 0, low: lowest(pts, zs, 0) });
    }
  }
  for (const { body, parent } of r.bones) {
    const a = 12 * parent + 9, b = 12 * body + 9;
    const pts = [bodyPoses[a], bodyPoses[a + 1], bodyPoses[b], bodyPoses[b + 1]];
    out.push({ pts, r: r.boneRadius, low: lowest(pts, [bodyPoses[a + 2], bodyPoses[b + 2]], r.boneRadius) });
  }
  return out;
}

function oldOutline(r, cam, hull, rad) {
  const n = hull.length;
  const world = [];
  const step = (2 * Math.PI) / 12;
  for (let i = 0; i < n; i++) {
    const p = hull[i], prev = hull[(i + n - 1) % n], next = hull[(i + 1) % n];
    if (rad <= 0) {
      world.push([p[0], p[1], r.groundHeight(p[0], p[1]) + 0.002]);
      continue;
    }
    const a0 = n === 1 ? 0 : Math.atan2(-(p[0] - prev[0]), p[1] - prev[1]);
    let a1 = n === 1 ? 2 * Math.PI : Math.atan2(-(next[0] - p[0]), next[1] - p[1]);
    while (a1 < a0) a1 += 2 * Math.PI;
    if (n === 2 && a1 - a0 < 1e-9) a1 += Math.PI;
    const k = Math.max(1, Math.ceil((a1 - a0) / step));
    for (let j = 0; j <= k; j++) {
      if (n === 1 && j === k) break;
      const t = a0 + ((a1 - a0) * j) / k;
      const x = p[0] + rad * Math.cos(t), y = p[1] + rad * Math.sin(t);
      world.push([x, y, r.groundHeight(x, y) + 0.002]);
    }
  }
  if (world.length < 3) return null;
  return oldScreenPolygon(cam, world);
}

/** The old drawShadow's two passes: [pass][subpath] = screen points; and the gap. */
function oldShadow(r, cam, geomPoses, bodyPoses) {
  const pieces = oldFootprints(r, geomPoses, bodyPoses);
  const passes = [[], []];
  let gap = Infinity;
  for (const p of pieces) {
    const above = p.low.z - r.groundHeight(p.low.x, p.low.y);
    gap = Math.min(gap, above);
    const soft = r.scale * 0.012 + 0.05 * Math.max(0, above);
    const xy = [];
    for (let k = 0; k < p.pts.length; k += 2) xy.push([p.pts[k], p.pts[k + 1]]);
    const hull = convexHull(xy);
    const o0 = oldOutline(r, cam, hull, p.r + soft), o1 = oldOutline(r, cam, hull, p.r);
    if (o0) passes[0].push(o0);
    if (o1) passes[1].push(o1);
  }
  return { passes, gap };
}

// --- a 2D context that records the paths filled ---

function recordingContext() {
  const fills = [];
  let path = [];
  let sub = null;
  return {
    fills,
    beginPath() {
      path = [];
      sub = null;
    },
    moveTo(x, y) {
      sub = [[x, y]];
      path.push(sub);
    },
    lineTo(x, y) {
      sub.push([x, y]);
    },
    closePath() {},
    fill() {
      fills.push(path);
    },
    setTransform() {},
  };
}

// --- the cases ---

let bad = 0, checks = 0;
const check = (what, ok, detail = '') => {
  checks++;
  if (!ok) bad++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
};

function compare(label, r, cam, geomPoses, bodyPoses) {
  const ctx = recordingContext();
  r.ctx = ctx;
  r.drawShadow(cam, geomPoses, bodyPoses);
  const old = oldShadow(r, cam, geomPoses, bodyPoses);
  let maxErr = 0, shape = ctx.fills.length === 2;
  for (let pass = 0; pass < 2 && shape; pass++) {
    const a = ctx.fills[pass], b = old.passes[pass];
    if (a.length !== b.length) {
      shape = false;
      break;
    }
    for (let i = 0; i < a.length && shape; i++) {
      if (a[i].length !== b[i].length) shape = false;
      else for (let k = 0; k < a[i].length; k++) maxErr = Math.max(maxErr, Math.abs(a[i][k][0] - b[i][k][0]), Math.abs(a[i][k][1] - b[i][k][1]));
    }
  }
  const pieces = old.passes[1].length;
  check(`${label}: ${pieces} pieces, the same outlines`, shape && maxErr < 0.01 && r.shadowDrawn === pieces && Math.abs(r.shadowGap - old.gap) < 1e-12,
    shape ? `max difference ${maxErr.toExponential(1)} px, gap ${r.shadowGap.toFixed(4)} m` : 'a different number of outlines or points');
}

function robotCases(label, demoOptions) {
  const demo = new Demo({ controlHz: 1000, ...demoOptions });
  const info = demo.info();
  const canvas = { getContext: () => recordingContext(), getBoundingClientRect: () => ({ width: 960, height: 640 }) };
  const r = new Renderer(canvas, info);
  const bodies = demo.bodyPoses();
  const com = demo.status().com;
  let h = -Infinity, lo = Infinity;
  for (let b = 1; b < bodies.length / 12; b++) {
    h = Math.max(h, bodies[12 * b + 11]);
    lo = Math.min(lo, bodies[12 * b + 11]);
  }
  r.setRobotSize({ height: h - lo }, info.model.totalMass);
  const cam = new OrbitCamera();
  cam.resize(960, 640);
  cam.frameRobot(r.scale);
  const frames = [];
  demo.advance(0.5);
  frames.push(['standing', demo.geomPoses().slice(), demo.bodyPoses().slice()]);
  demo.trigger('kick');
  demo.advance(0.6);
  frames.push(['mid-kick', demo.geomPoses().slice(), demo.bodyPoses().slice()]);
  for (const [terrain, t] of [['flat', demo.terrain()], ['uneven', unevenTerrain()]]) {
    r.setTerrain(t);
    for (const [what, g, b] of frames) {
      for (const view of ['three', 'side', 'front']) {
        cam.setView(view, com);
        compare(`${label} ${what}, ${view} view, ${terrain}`, r, cam, g, b);
      }
      // Close up and low: outlines reach behind the near plane (the clipped path).
      cam.setView('three', com);
      cam.target = [com[0], com[1], 0.05];
      cam.distance = 0.3 * r.scale;
      cam.pitch = 0.05;
      cam.update();
      compare(`${label} ${what}, close up, ${terrain}`, r, cam, g, b);
    }
  }
  demo.free?.();
}

/** A bumpy grid around the origin (2.5 cm cells), as demo.terrain() gives one. */
function unevenTerrain() {
  const nx = 121, ny = 121, dx = 0.025, x0 = -1.5, y0 = -1.5;
  const heights = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) heights[j * nx + i] = 0.02 * Math.sin(i * 0.7) * Math.cos(j * 0.45);
  return { nx, ny, dx, x0, y0, heights, mu: new Float64Array(nx * ny).fill(1), muBase: 1 };
}

robotCases('humanoid26', {});
const g1 = path.join(ROOT, 'models/third_party/unitree_g1');
robotCases('G1', { mjcf: fs.readFileSync(path.join(g1, 'g1.xml'), 'utf8'), robotToml: fs.readFileSync(path.join(g1, 'g1.robot.toml'), 'utf8') });

// The hull of random point sets (duplicates and collinear points included), against the old one.
let seed = 7;
const rand = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
let hullOk = true;
for (let trial = 0; trial < 2000; trial++) {
  const n = 1 + (trial % 8);
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < 2 * n; k++) xy[k] = trial % 3 === 0 ? Math.round(rand() * 3) : rand();
  const out = new Float64Array(16);
  const m = convexHullXY(xy, n, out);
  const ref = convexHull(Array.from({ length: n }, (_, k) => [xy[2 * k], xy[2 * k + 1]]));
  if (m !== ref.length || ref.some((p, k) => p[0] !== out[2 * k] || p[1] !== out[2 * k + 1])) hullOk = false;
}
check('convexHullXY equals the array-based hull on 2000 random point sets', hullOk);

// The robust range's percentile: the k-th smallest, as the sorted array's k-th element (ties, constant runs, one value).
let kOk = true;
for (let trial = 0; trial < 3000 && kOk; trial++) {
  const n = 1 + Math.floor(rand() * 400);
  const a = new Float64Array(n + 3);
  for (let i = 0; i < n; i++) a[i] = trial % 4 === 0 ? Math.floor(rand() * 5) : trial % 4 === 1 ? 1 : rand() * 100 - 50;
  const k = Math.floor(rand() * n);
  if (kthSmallest(a.slice(), n, k) !== a.slice(0, n).sort()[k]) kOk = false;
}
check('kthSmallest equals the sorted samples’ k-th on 3000 random sets', kOk);

console.log(`${checks - bad}/${checks} checks passed`);
process.exit(bad ? 1 : 0);

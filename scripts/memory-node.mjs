#!/usr/bin/env node
// wasm memory of the `Demo` loop in Node, without a browser: N cycles of
// reset, terrain(), info(), 1 s of balance, then a kick, a jump or a pelvis
// push hard enough to fall (in turn) and 3 s more, with the page's per-frame
// calls (status, telemetry and the typed-array views) every 33 steps. Prints
// the memory each time it grows. Uses the Node package that
// scripts/bench-wasm-node.mjs builds (target/wasm-node/pkg).
//
//   node scripts/memory-node.mjs [--cycles 60]

import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const PKG = path.join(ROOT, 'target', 'wasm-node', 'pkg');
const i = process.argv.indexOf('--cycles');
const cycles = i > 0 ? Number(process.argv[i + 1]) : 60;
if (!Number.isInteger(cycles) || cycles < 1) throw new Error(`--cycles must be a whole number ≥ 1`);
if (!fs.existsSync(path.join(PKG, 'ptsc.js'))) throw new Error(`${PKG}/ptsc.js is missing: run node scripts/bench-wasm-node.mjs first`);
fs.writeFileSync(path.join(PKG, 'package.json'), '{ "type": "commonjs" }\n');
const m = createRequire(import.meta.url)(path.join(PKG, 'ptsc.js'));

const d = new m.Demo({});
const frame = () => {
  d.step(33);
  d.status();
  d.telemetry();
  d.geomPoses();
  d.contacts();
  d.supportPolygon();
};
let last = m.wasmMemoryBytes(), lastGrowth = -1, falls = 0;
console.log(`start: ${last} bytes`);
const t0 = Date.now();
for (let c = 0; c < cycles; c++) {
  d.reset();
  d.terrain();
  d.info();
  d.options();
  for (let k = 0; k < 30; k++) frame();
  const what = ['kick', 'jump', 'push', 'push'][c % 4];
  if (what === 'push') d.push('pelvis', [500 * Math.cos(c), 500 * Math.sin(c), 0], 0.2);
  else d.trigger(what);
  for (let k = 0; k < 90; k++) frame();
  const fell = d.status().fell;
  if (fell) falls++;
  const b = m.wasmMemoryBytes();
  if (b !== last) {
    console.log(`cycle ${c} (${what}, fell ${fell}): ${b} bytes (+${b - last})`);
    lastGrowth = c;
  }
  last = b;
}
console.log(`${cycles} cycles (${falls} falls) in ${((Date.now() - t0) / 1000).toFixed(0)} s: ${last} bytes; last growth in cycle ${lastGrowth}`);

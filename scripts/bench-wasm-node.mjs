#!/usr/bin/env node
// The control step as wasm in Node beside the native one, from the same source
// tree (`make bench-wasm`).
//
//   node scripts/bench-wasm-node.mjs              # build both, run both, print the table
//   node scripts/bench-wasm-node.mjs --no-build   # use the existing builds
//   node scripts/bench-wasm-node.mjs --committed  # build HEAD as committed (git archive into
//                                                 # target/bench-committed/), not the working tree
//   options: --passes N (6, as `ptsc bench control`), --only conic|qp|conic_dense|qp_dense,
//            --rounds R (1: native then wasm; R > 1 alternates them R times and
//            reports the median of the per-round medians, which evens out a busy machine)
//
// 1. Builds the wasm package for Node (`wasm-pack build --release --target nodejs`)
//    into target/wasm-node/pkg, not www/pkg. Same crate features as the page's
//    `--target web` build, so it shares target/ (only wasm-bindgen's output differs).
// 2. Builds the native CLI (`cargo build --release --bin ptsc`) and runs
//    `target/release/ptsc bench control --passes N`.
// 3. Runs the same recorded sequences (ptsc::control::presets::reference_sequence,
//    kick and balance, 1.2 s at 200 Hz; first pass untimed) through the wasm export
//    `benchControl(sequence, formulation, passes)`, which times each step inside
//    wasm with web_time::Instant (performance.now() in Node), as the native bench
//    times it with std's Instant.
// 4. Steps the page's `Demo` class (the whole simulate-control loop, no drawing)
//    flat out for 3 simulated seconds at 1 kHz and 200 Hz, in each configuration
//    of step 2 (as Demo options: formulation and solver): the ceiling of the
//    page's real-time factor on this machine.
// Prints `NAME MEDIAN_US P95_US` lines: native_*, wasm_*, then ratio_* (wasm/native),
// each with the medians of the step's parts (dynamics, operational, assembly, solves).
// p95 is sensitive to other processes on the machine (a preempted step); the
// medians are what to compare.

import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..');
// Where the sources, the wasm package and the native binary are (see --committed).
let SRC = ROOT;
let PKG = path.join(ROOT, 'target', 'wasm-node', 'pkg');
// cargo puts the native binary under CARGO_TARGET_DIR when that is set (as the
// wasm build's target dir too); the Node package goes to target/wasm-node/pkg regardless.
let NATIVE = path.join(process.env.CARGO_TARGET_DIR ? path.resolve(process.env.CARGO_TARGET_DIR) : path.join(ROOT, 'target'), 'release', 'ptsc');
let BUILD_ENV = null;
const CARGO_BIN = path.join(process.env.CARGO_HOME ?? path.join(os.homedir(), '.cargo'), 'bin');
const ENV = { ...process.env, PATH: `${CARGO_BIN}${path.delimiter}${process.env.PATH ?? ''}` };
const SEQUENCES = ['kick', 'balance'];

function parseArgs(argv) {
  const o = { build: true, passes: 6, only: null, rounds: 1, committed: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = argv[i + 1];
    if (a === '--no-build') o.build = false;
    else if (a === '--committed') o.committed = true;
    else if (a === '--passes') (o.passes = Number(v)), i++;
    else if (a === '--rounds') (o.rounds = Number(v)), i++;
    else if (a === '--only') (o.only = v), i++;
    else if (a === '-h' || a === '--help') {
      console.log('usage: node scripts/bench-wasm-node.mjs [--no-build] [--committed] [--passes 6] [--rounds 1] [--only conic|qp|conic_dense|qp_dense]');
      process.exit(0);
    } else fail(`unknown argument '${a}' (see --help)`);
  }
  if (!Number.isInteger(o.passes) || o.passes < 2 || o.passes > 100) fail(`--passes must be a whole number in 2..100, got ${o.passes}`);
  if (!Number.isInteger(o.rounds) || o.rounds < 1 || o.rounds > 20) fail(`--rounds must be a whole number in 1..20, got ${o.rounds}`);
  if (o.only !== null && !/^[a-z_]+$/.test(o.only)) fail(`--only must be a configuration name (conic, qp, conic_dense, qp_dense), got '${o.only}'`);
  return o;
}

function fail(msg) {
  console.error(`bench-wasm-node: ${msg}`);
  process.exit(1);
}

function run(cmd, args, { capture = false, env = ENV, cwd = SRC } = {}) {
  const t0 = Date.now();
  const r = spawnSync(cmd, args, { cwd, env, stdio: capture ? ['ignore', 'pipe', 'inherit'] : 'inherit', encoding: 'utf8' });
  if (r.error) fail(`${cmd}: ${r.error.message}`);
  if (r.status !== 0) fail(`${cmd} ${args.join(' ')} exited with ${r.status}`);
  if (!capture) console.log(`    took ${((Date.now() - t0) / 1000).toFixed(0)} s: ${cmd} ${args.join(' ')}`);
  return r.stdout;
}

/** Median and 95th percentile exactly as `ptsc bench control` (sorted; index n/2 and 95n/100). */
function medianP95(values) {
  const s = Float64Array.from(values).sort();
  const n = Math.max(1, s.length);
  return [s[Math.floor(n / 2)], s[Math.min(n - 1, Math.floor((n * 95) / 100))]];
}

const median = (xs) => medianP95(xs)[0];

function native(o) {
  const env = o.only ? { ...ENV, PTSC_BENCH_ONLY: o.only } : ENV;
  const out = run(NATIVE, ['bench', 'control', '--passes', String(o.passes)], { capture: true, env });
  const res = {};
  let lastKey = null;
  for (const line of out.split('\n')) {
    // control_<config>_<sequence>: config conic, qp, and whatever else the native bench runs (conic_dense, ...).
    const m = /^control_([a-z_]+?)_(kick|balance) ([\d.]+) ([\d.]+)\s+\((\d+) steps, (\d+) not/.exec(line);
    if (m) {
      lastKey = `${m[1]}_${m[2]}`;
      res[lastKey] = { median: Number(m[3]), p95: Number(m[4]), steps: Number(m[5]), notOk: Number(m[6]), parts: null };
    }
    const p = /^\s+profile: dynamics ([\d.]+) operational ([\d.]+) assembly ([\d.]+) solves ([\d.]+)/.exec(line);
    if (p && lastKey) res[lastKey].parts = p.slice(1, 5).map(Number);
  }
  if (!Object.keys(res).length) fail(`could not read the native bench's output:\n${out}`);
  return res;
}

/** The same configurations as the native run found (conic, qp, conic_dense, ...), where this wasm build has them. */
function wasm(o, mod, configs) {
  const res = {};
  for (const seq of SEQUENCES) {
    for (const form of configs) {
      if (o.only && o.only !== form) continue;
      let r;
      try {
        r = mod.benchControl(seq, form, o.passes);
      } catch (e) {
        if (/unknown configuration/.test(e.message)) continue;
        throw e;
      }
      const [med, p95] = medianP95(r.totalUs);
      const parts = ['dynamicsUs', 'operationalUs', 'assemblyUs', 'solveUs'].map((k) => median(r[k]));
      res[`${form}_${seq}`] = { median: med, p95, steps: r.totalUs.length, notOk: r.notOk, parts };
    }
  }
  return res;
}

/**
 * The whole simulate-control loop as wasm (the page's `Demo` class, no drawing), stepped flat out:
 * simulated seconds per wall second, the ceiling of the page's real-time factor on this machine.
 * `configs`: the configurations of the control section (`conic`, `qp` on Clarabel; `conic_dense`,
 * `qp_dense` on the dense solver), each mapped to the Demo's options; `--only` narrows them as it
 * narrows the control section (it used to be compared with the bare formulation, so that
 * `--only conic_dense` left this section empty).
 */
function demoCeiling(mod, configs) {
  const lines = [];
  for (const hz of [1000, 200]) {
    for (const config of configs) {
      const opts = DEMO_OPTIONS[config];
      if (!opts) continue;
      for (const mode of ['balance', 'kick']) {
        const demo = new mod.Demo({ controlHz: hz, ...opts });
        try {
          demo.advance(0.5);
          if (mode !== 'balance') demo.trigger(mode);
          const t0 = performance.now();
          const sim0 = demo.time;
          demo.advance(3.0);
          const wall = (performance.now() - t0) / 1000;
          const s = demo.status();
          lines.push({ name: `wasm_demo_${config}_${hz}hz_${mode}`, rtf: (demo.time - sim0) / wall, note: s.fell ? 'FELL' : 'upright' });
        } finally {
          demo.free();
        }
      }
    }
  }
  return lines;
}

/** The Demo options of each configuration of `ptsc bench control` (the page's default is conic_dense). */
const DEMO_OPTIONS = {
  conic: { formulation: 'conic', solver: 'clarabel' },
  qp: { formulation: 'qp', solver: 'clarabel' },
  conic_dense: { formulation: 'conic', solver: 'dense' },
  qp_dense: { formulation: 'qp', solver: 'dense', denseEqualityRows: true },
};

/** A fingerprint of the uncommitted source changes (tracked diff + untracked files under src/). */
function treeState() {
  const diff = spawnSync('git', ['diff', 'HEAD', '--', 'src', 'Cargo.toml', 'Cargo.lock', 'models'], { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 }).stdout ?? '';
  const untracked = (spawnSync('git', ['ls-files', '--others', '--exclude-standard', '--', 'src'], { cwd: ROOT, encoding: 'utf8' }).stdout ?? '').split('\n').filter(Boolean);
  const h = createHash('sha1').update(diff);
  for (const f of untracked) h.update(f).update(fs.readFileSync(path.join(ROOT, f)));
  return h.digest('hex');
}

function main() {
  const o = parseArgs(process.argv.slice(2));
  let treeNote = '';
  if (o.committed) {
    // HEAD exactly as committed: other people's uncommitted edits in the working
    // tree cannot end up in one build and not the other. Own target dir (kept, so
    // a second run is incremental); the tree is exported afresh each time.
    const base = path.join(ROOT, 'target', 'bench-committed');
    SRC = path.join(base, 'tree');
    const targetDir = path.join(base, 'target');
    PKG = path.join(base, 'pkg');
    NATIVE = path.join(targetDir, 'release', 'ptsc');
    if (o.build) {
      fs.rmSync(SRC, { recursive: true, force: true });
      fs.mkdirSync(SRC, { recursive: true });
      const tar = spawnSync('bash', ['-c', `git archive --format=tar HEAD | tar -x -C "${SRC}"`], { cwd: ROOT, stdio: 'inherit' });
      if (tar.status !== 0) fail('git archive HEAD failed');
    }
    BUILD_ENV = { ...ENV, CARGO_TARGET_DIR: targetDir };
    treeNote = ' (committed tree, target/bench-committed)';
  }
  if (o.build) {
    const before = treeState();
    console.log(`==> wasm package for Node: wasm-pack build --release --target nodejs (into ${path.relative(ROOT, PKG)})`);
    run('wasm-pack', ['build', '--release', '--target', 'nodejs', '--out-dir', PKG, '--out-name', 'ptsc', '--no-pack'], { env: BUILD_ENV ?? ENV });
    console.log('==> native CLI: cargo build --release --bin ptsc');
    run('cargo', ['build', '--release', '--bin', 'ptsc'], { env: BUILD_ENV ?? ENV });
    if (!o.committed && treeState() !== before) {
      console.log('    warning: the working tree changed between the two builds (someone is editing): ' +
        'wasm and native may differ in source; use --committed for a clean comparison');
      treeNote = ' (working tree changed during the builds!)';
    }
  }
  if (!fs.existsSync(path.join(PKG, 'ptsc.js'))) fail(`${PKG}/ptsc.js is missing: run without --no-build`);
  if (!fs.existsSync(NATIVE)) fail(`${NATIVE} is missing: run without --no-build`);
  // --target nodejs emits CommonJS; the repo's package.json says "type": "module", so mark the dir.
  fs.writeFileSync(path.join(PKG, 'package.json'), '{ "type": "commonjs" }\n');
  const mod = createRequire(import.meta.url)(path.join(PKG, 'ptsc.js'));
  if (typeof mod.benchControl !== 'function') fail('this wasm package has no benchControl export: rebuild it (run without --no-build)');
  const wasmSize = fs.statSync(path.join(PKG, 'ptsc_bg.wasm')).size;
  const rev = spawnSync('git', ['rev-parse', '--short', 'HEAD'], { cwd: ROOT, encoding: 'utf8' }).stdout?.trim();
  const dirty = o.committed ? '' : spawnSync('git', ['status', '--porcelain', '--untracked-files=no'], { cwd: ROOT, encoding: 'utf8' }).stdout?.trim() ? ' (+ uncommitted changes)' : '';
  console.log(`==> control step, ${o.passes} passes (first untimed), ${o.rounds} round(s); git ${rev}${dirty}${treeNote}; node ${process.version}; ` +
    `${os.cpus().length} CPUs (${os.cpus()[0]?.model?.trim()}); load ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}; wasm ${(wasmSize / 1024).toFixed(0)} KiB`);

  const rounds = { native: [], wasm: [] };
  for (let r = 0; r < o.rounds; r++) {
    const nat = native(o);
    rounds.native.push(nat);
    const configs = [...new Set(Object.keys(nat).map((k) => k.replace(/_(kick|balance)$/, '')))];
    rounds.wasm.push(wasm(o, mod, configs));
  }
  // Per key: the median over rounds of the median and of the p95.
  const combine = (list) => {
    const out = {};
    for (const k of Object.keys(list[0])) {
      const parts = list[0][k].parts ? list[0][k].parts.map((_, j) => median(list.map((x) => x[k].parts?.[j] ?? NaN))) : null;
      out[k] = { ...list[0][k], median: median(list.map((x) => x[k].median)), p95: median(list.map((x) => x[k].p95)), parts };
    }
    return out;
  };
  const profile = (parts) => {
    if (!parts) return '';
    const [d, op, as, so] = parts;
    return `; medians: dynamics ${d.toFixed(1)} operational ${op.toFixed(1)} assembly ${as.toFixed(1)} solves ${so.toFixed(1)} µs`;
  };
  const nat = combine(rounds.native), wa = combine(rounds.wasm);
  const keys = Object.keys(wa).filter((k) => nat[k]);
  const nativeKeys = Object.keys(nat);
  console.log('NAME MEDIAN_US P95_US');
  for (const k of nativeKeys) console.log(`native_control_${k} ${nat[k].median.toFixed(3)} ${nat[k].p95.toFixed(3)}  (${nat[k].steps} steps, ${nat[k].notOk} not all levels solved${profile(nat[k].parts)})`);
  for (const k of keys) console.log(`wasm_control_${k} ${wa[k].median.toFixed(3)} ${wa[k].p95.toFixed(3)}  (${wa[k].steps} steps, ${wa[k].notOk} not all levels solved${profile(wa[k].parts)})`);
  for (const k of keys) console.log(`ratio_control_${k} ${(wa[k].median / nat[k].median).toFixed(3)} ${(wa[k].p95 / nat[k].p95).toFixed(3)}  (wasm/native, median and p95)`);
  console.log(`NAME REAL_TIME_FACTOR  (the Demo class in Node, flat out, no drawing: the ceiling of the page's RTF; median of ${o.rounds} run(s))`);
  const demoConfigs = [...new Set(Object.keys(nat).map((k) => k.replace(/_(kick|balance)$/, '')))].filter((c) => !o.only || c === o.only);
  const ceil = Array.from({ length: o.rounds }, () => demoCeiling(mod, demoConfigs));
  if (!ceil[0].length) console.log(`  (no row: no configuration of ${JSON.stringify(demoConfigs)} has Demo options; known: ${Object.keys(DEMO_OPTIONS).join(', ')})`);
  for (let i = 0; i < ceil[0].length; i++) {
    const { name, note } = ceil[0][i];
    console.log(`${name} ${median(ceil.map((c) => c[i].rtf)).toFixed(2)}  (simulated s per wall s over 3 s, ${ceil.map((c) => c[i].rtf.toFixed(2)).join(' / ')}; ${note})`);
  }
  for (const seq of SEQUENCES) {
    if (wa[`conic_${seq}`] && wa[`qp_${seq}`]) {
      console.log(`wasm_ratio_conic_qp_${seq} ${(wa[`conic_${seq}`].median / wa[`qp_${seq}`].median).toFixed(3)} ${(wa[`conic_${seq}`].p95 / wa[`qp_${seq}`].p95).toFixed(3)}  (conic/QP in wasm, median and p95)`);
    }
  }
}

main();

#!/usr/bin/env node
// The kick and the jump of every robot the page offers, run in the wasm
// build in Node (the page's package, www/pkg, and www/models/ from
// scripts/build-wasm.sh), at 200 Hz and 1 kHz, flat ground, each robot's
// page defaults: one line per run, the state at the end and whether it fell.
// The native runs are `ptsc run --model FILE --behavior kick|jump`; the two
// builds compute the same bits (src/math.rs), so each line here is the
// native run's outcome too (docs/robots.md, "Native and wasm").
//
//   node scripts/robots-wasm.mjs [ROBOT_ID ...]

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const WWW = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', 'www');
const { initSync, Demo } = await import(path.join(WWW, 'pkg', 'ptsc.js'));
initSync({ module: fs.readFileSync(path.join(WWW, 'pkg', 'ptsc_bg.wasm')) });
const { robots } = JSON.parse(fs.readFileSync(path.join(WWW, 'models', 'index.json'), 'utf8'));
const only = process.argv.slice(2);
const text = (rel) => fs.readFileSync(path.join(WWW, rel), 'utf8');
console.log('robot                 behavior  Hz    end state  fell');
for (const r of robots.filter((r) => only.length === 0 || only.includes(r.id))) {
  const files = r.builtin ? {} : {
    mjcf: text(r.file),
    ...(r.robotToml ? { robotToml: text(r.robotToml) } : {}),
    ...(r.includes ? { files: Object.fromEntries(Object.entries(r.includes).map(([name, rel]) => [name, text(rel)])) } : {}),
  };
  for (const behavior of ['kick', 'jump']) {
    for (const controlHz of [200, 1000]) {
      const demo = new Demo({ ...files, ...(r.options ?? {}), controlHz });
      // As the CLI: 0.5 s of balance, the behavior, then up to 8 s.
      demo.advance(0.5);
      demo.trigger(behavior);
      let s = demo.status();
      for (let t = 0; t < 8 && !s.fell; t++) {
        demo.advance(1.0);
        s = demo.status();
      }
      console.log(`${r.id.padEnd(21)} ${behavior.padEnd(9)} ${String(controlHz).padEnd(5)} ${s.state.padEnd(10)} ${s.fell ? 'fell' : 'no'}`);
      demo.free();
    }
  }
}

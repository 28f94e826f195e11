#!/usr/bin/env node
// Copies the robots the demo page offers into www/models/ (the page is served
// from www/ alone) and writes www/models/index.json, the page's robot list:
//
//   node scripts/copy-models.mjs
//
// The list is models/robots.json; for each entry its MJCF file, the side file
// next to it (`<stem>.robot.toml`, read by ptsc::robot exactly as `ptsc run
// --model` reads it) when there is one, and the LICENSE of its directory when
// there is one; the built-in robot (`"builtin": true`, the world `new Demo()`
// builds) is listed without files. The MJCF files an entry `<include>`s
// (recursively, paths relative to the including file as MuJoCo has them) are
// copied too and listed as `includes` (path relative to the entry's file →
// URL): the page hands them to the library as `new Demo({ mjcf, files })`.
// Idempotent: www/models/ is rewritten each time.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const SRC = path.join(ROOT, 'models');
const OUT = path.join(ROOT, 'www', 'models');

const manifest = JSON.parse(fs.readFileSync(path.join(SRC, 'robots.json'), 'utf8'));
fs.rmSync(OUT, { recursive: true, force: true });
/** The files `rel` (a path under models/) includes, recursively: paths under models/. */
function includedFiles(rel, seen = new Set([rel])) {
  const text = fs.readFileSync(path.join(SRC, rel), 'utf8').replace(/<!--[\s\S]*?-->/g, '');
  const out = [];
  for (const m of text.matchAll(/<include\b[^>]*\bfile\s*=\s*("([^"]*)"|'([^']*)')/g)) {
    const inc = path.join(path.dirname(rel), m[2] ?? m[3]);
    if (seen.has(inc)) continue; // the library reports the cycle itself
    seen.add(inc);
    out.push(inc, ...includedFiles(inc, seen));
  }
  return out;
}

const robots = [];
for (const r of manifest.robots) {
  const copy = (rel) => {
    const to = path.join(OUT, rel);
    fs.mkdirSync(path.dirname(to), { recursive: true });
    fs.copyFileSync(path.join(SRC, rel), to);
    return `models/${rel}`;
  };
  // The built-in robot (the library's default world, `new Demo()`): nothing to fetch.
  if (r.builtin) {
    robots.push({ id: r.id, name: r.name, builtin: true });
    continue;
  }
  const entry = { id: r.id, name: r.name, file: copy(r.file) };
  if (r.options) entry.options = r.options;
  const includes = includedFiles(r.file);
  if (includes.length) {
    entry.includes = Object.fromEntries(includes.map((inc) => [path.relative(path.dirname(r.file), inc), copy(inc)]));
  }
  const side = r.file.replace(/\.xml$/, '.robot.toml');
  if (fs.existsSync(path.join(SRC, side))) entry.robotToml = copy(side);
  const licence = path.join(path.dirname(r.file), 'LICENSE');
  if (path.dirname(r.file) !== '.' && fs.existsSync(path.join(SRC, licence))) entry.licence = copy(licence);
  robots.push(entry);
}
fs.writeFileSync(path.join(OUT, 'index.json'), JSON.stringify({ robots }, null, 1) + '\n');
console.log(`www/models/: ${robots.length} robots (${robots.filter((r) => r.robotToml).length} with a side file)`);

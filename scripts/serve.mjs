#!/usr/bin/env node
// A tiny static file server for the demo page (no dependencies).
//
//   node scripts/serve.mjs [--port 8000] [--host 127.0.0.1] [--root www]
//
// Serves files with the right MIME types (application/wasm matters: the page
// uses WebAssembly.instantiateStreaming through wasm-bindgen), no caching, and
// only from inside the root. Also importable: the browser test starts one on
// a free port with `startServer({ port: 0 })`.

import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const DEFAULT_ROOT = path.resolve(HERE, '..', 'www');

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.ts': 'text/plain; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

/**
 * Starts the server; resolves to { server, url, port, close() }.
 * @param {{root?: string, port?: number, host?: string, log?: boolean}} opts
 */
export function startServer({ root = DEFAULT_ROOT, port = 8000, host = '127.0.0.1', log = false } = {}) {
  const base = path.resolve(root);
  const server = http.createServer((req, res) => {
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end();
      return;
    }
    let file = path.resolve(base, '.' + pathname);
    if (file !== base && !file.startsWith(base + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    fs.stat(file, (err, st) => {
      if (!err && st.isDirectory()) {
        file = path.join(file, 'index.html');
      }
      fs.readFile(file, (err2, body) => {
        if (err2) {
          if (log) console.log(`404 ${pathname}`);
          res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end(`not found: ${pathname}\n`);
          return;
        }
        const type = MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
        // COOP + COEP make the page cross-origin isolated, which gives performance.now()
        // (and so the controller's web_time timings) 5 µs resolution instead of 100 µs.
        res.writeHead(200, {
          'Content-Type': type,
          'Content-Length': body.length,
          'Cache-Control': 'no-store',
          'Cross-Origin-Opener-Policy': 'same-origin',
          'Cross-Origin-Embedder-Policy': 'require-corp',
        });
        res.end(req.method === 'HEAD' ? undefined : body);
        if (log) console.log(`200 ${pathname}`);
      });
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const actual = server.address().port;
      const url = `http://${host}:${actual}/`;
      resolve({ server, url, port: actual, close: () => new Promise((r) => server.close(r)) });
    });
  });
}

function parseArgs(argv) {
  const out = { port: Number(process.env.PORT ?? 8000), host: process.env.HOST ?? '127.0.0.1', root: DEFAULT_ROOT };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = argv[i + 1];
    if (a === '--port') (out.port = Number(v)), i++;
    else if (a === '--host') (out.host = v), i++;
    else if (a === '--root') (out.root = path.resolve(v)), i++;
    else if (a === '--help' || a === '-h') {
      console.log('usage: node scripts/serve.mjs [--port 8000] [--host 127.0.0.1] [--root www]');
      process.exit(0);
    } else {
      console.error(`serve.mjs: unknown argument '${a}'`);
      process.exit(2);
    }
  }
  if (!Number.isInteger(out.port) || out.port < 0 || out.port > 65535) {
    console.error(`serve.mjs: --port must be an integer in 0..65535, got '${out.port}'`);
    process.exit(2);
  }
  return out;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = parseArgs(process.argv.slice(2));
  if (!fs.existsSync(path.join(args.root, 'pkg', 'ptsc.js'))) {
    console.warn(`warning: ${path.join(args.root, 'pkg', 'ptsc.js')} is missing: build it with scripts/build-wasm.sh`);
  }
  startServer({ ...args, log: false })
    .then(({ url }) => {
      console.log(`Serving ${args.root} on ${url}  (Ctrl-C to stop)`);
    })
    .catch((e) => {
      console.error(`serve.mjs: ${e.message}`);
      process.exit(1);
    });
}

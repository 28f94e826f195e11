// Shared set-up of the headless-browser scripts (memory.mjs, rate.mjs): serve
// www/ on a free localhost port, start Debian's Chromium through
// playwright-core with the flags ARCHITECTURE.md lists, open the page, keep
// every request on localhost, count console errors, and wait until the page
// says it is ready (window.ptsc.ready). e2e.mjs does the same inline.

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../scripts/serve.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const ROOT = path.resolve(HERE, '..', '..');
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Polls `fn` in the page until it returns something truthy or `timeout` ms pass; returns its last value. */
export async function waitFor(page, fn, arg, { timeout = 10000, interval = 100 } = {}) {
  const t0 = Date.now();
  for (;;) {
    const v = await page.evaluate(fn, arg);
    if (v || Date.now() - t0 > timeout) return v;
    await sleep(interval);
  }
}

/**
 * Serves www/, launches Chromium, opens the page (with the URL `query`, e.g.
 * '?robot=unitree_g1'; `root`: the directory served, www/ by default) and waits for it to boot.
 * Resolves to { page, cdp, server, consoleErrors, foreign, close() }; throws
 * with the page's banner text if it does not start.
 */
export async function openPage({ verbose = false, viewport = { width: 1440, height: 900 }, query = '', root = path.join(ROOT, 'www') } = {}) {
  if (!fs.existsSync(path.join(root, 'pkg', 'ptsc.js'))) {
    throw new Error('www/pkg/ptsc.js is missing: build the wasm package first (scripts/build-wasm.sh)');
  }
  if (!fs.existsSync(CHROMIUM)) throw new Error(`no Chromium at ${CHROMIUM}: apt-get install chromium, or set CHROMIUM`);
  const server = await startServer({ root, port: 0 });
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'ptsc-browser-'));
  let context;
  const close = async () => {
    await context?.close().catch(() => {});
    await server.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  };
  try {
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: CHROMIUM,
      headless: true,
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
      viewport,
    });
    const page = context.pages()[0] ?? (await context.newPage());
    const consoleErrors = [];
    const foreign = [];
    page.on('console', (msg) => {
      if (verbose) console.log(`  [console.${msg.type()}] ${msg.text()}`);
      if (msg.type() === 'error') consoleErrors.push(msg.text());
    });
    page.on('pageerror', (err) => consoleErrors.push(`uncaught: ${err.message}`));
    await page.route('**/*', (route) => {
      const url = route.request().url();
      if (!url.startsWith(server.url)) {
        foreign.push(url);
        return route.abort();
      }
      return route.continue();
    });
    await page.goto(server.url + query, { waitUntil: 'load' });
    await waitFor(page, () => window.ptsc && (window.ptsc.ready || window.ptsc.failed), null, { timeout: 20000 });
    if (!(await page.evaluate(() => !!window.ptsc?.ready))) {
      const banner = await page.textContent('#error-banner').catch(() => '');
      throw new Error(`the page did not start: ${banner?.trim() || 'timed out'}`);
    }
    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
    return { page, cdp, server, consoleErrors, foreign, close };
  } catch (e) {
    await close();
    throw e;
  }
}

/** Forces a full garbage collection, then reads Chromium's own counters (JS heap bytes, DOM nodes, listeners). */
export async function heapAfterGc(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { metrics } = await cdp.send('Performance.getMetrics');
  const m = Object.fromEntries(metrics.map((x) => [x.name, x.value]));
  return { jsHeapUsed: m.JSHeapUsedSize, jsHeapTotal: m.JSHeapTotalSize, nodes: m.Nodes, listeners: m.JSEventListeners, documents: m.Documents };
}

/** Least-squares slope of y over x. */
export function slope(xs, ys) {
  const n = xs.length;
  if (n < 2) return 0;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0, sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) ** 2;
  }
  return sxx > 0 ? sxy / sxx : 0;
}

/** Median and 95th percentile as `ptsc bench control` computes them (sorted, index n/2 and 95n/100). */
export function medianP95(values) {
  const s = Float64Array.from(values).sort();
  const n = Math.max(1, s.length);
  return [s[Math.floor(n / 2)], s[Math.min(n - 1, Math.floor((n * 95) / 100))]];
}

/** Presses a behavior's button at 0.5 s of simulated time after the last reset (the native scenarios' warm-up), not after a wall-clock delay, then runs on. */
export async function pressAtHalfSecond(page, name) {
  await page.evaluate(() => {
    window.ptsc.app.setPaused(true);
    const demo = window.ptsc.demo;
    if (demo.time < 0.5) demo.advance(0.5 - demo.time);
  });
  await page.click(`#btn-${name}`);
  await page.evaluate(() => window.ptsc.app.setPaused(false));
}

#!/usr/bin/env node
// The page with every robot it offers (www/models/index.json, from
// models/robots.json), in headless Chromium:
//
//   node tests/browser/robots.mjs        (after scripts/build-wasm.sh)
//   ROBOTS=pal_talos,unitree_g1 node tests/browser/robots.mjs   (only those)
//
// For each robot: the page opened with ?robot=ID loads it (the picker shows
// it, no banner, no console error, no outside request); it is drawn (geoms or
// skeleton bones on screen, the camera and overlays scaled to its height);
// the plots and the HUD fill; it balances 3 s, takes a push on its trunk
// (backward, 0.15 m/s of velocity change, in proportion to its mass; the
// largest each robot takes is the CLI's `ptsc run --push-sweep`) and is back in
// Balance, not fallen, 3 s later; the state is the simulator's, read from
// window.ptsc. Then the robot runs the behaviors of BEHAVIORS from the page's
// buttons, each ending balanced. A screenshot per robot goes to target/browser-test/robot-ID.png.
// Prints one line per check and "N passed, M failed".

import fs from 'node:fs';
import path from 'node:path';
import { openPage, ROOT, sleep, waitFor } from './harness.mjs';

// The behaviors each robot's page runs from its buttons and must end
// balanced: those that stand at the page's defaults natively and in wasm
// (the page computes the native bits; `node scripts/robots-wasm.mjs` lists
// the outcomes, docs/robots.md the table). Issue 18 asks for Kick and Jump on
// G1, OP3 and the dm_control humanoid (the dm_control humanoid's jump is a
// short hop, OP3's has no flight: docs/robots.md says why).
const BEHAVIORS = {
  kick: new Set(['humanoid26', 'unitree_g1', 'robotis_op3', 'dm_control_humanoid']),
  jump: new Set(['humanoid26', 'unitree_g1', 'robotis_op3', 'dm_control_humanoid']),
};
const SHOTS = path.resolve(ROOT, process.env.SCREENSHOT_DIR ?? 'target/browser-test');
let passed = 0, failed = 0;
function check(name, ok, detail = '') {
  ok ? passed++ : failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} - ${name}${detail ? ` (${detail})` : ''}`);
  return ok;
}

/** Steps the paused page's Demo by `seconds` of simulated time, in one-call chunks; returns the status. */
async function simulate(page, seconds) {
  return page.evaluate((sec) => {
    const app = window.ptsc.app;
    app.setPaused(true);
    const n = Math.round(sec / app.simDt);
    for (let done = 0; done < n; ) done += app.demo.step(Math.min(20000, n - done));
    return app.demo.status();
  }, seconds);
}

const index = JSON.parse(fs.readFileSync(path.join(ROOT, 'www', 'models', 'index.json'), 'utf8'));
fs.mkdirSync(SHOTS, { recursive: true });
const only = process.env.ROBOTS ? new Set(process.env.ROBOTS.split(',')) : null;
for (const robot of index.robots.filter((r) => !only || only.has(r.id))) {
  const tag = `[${robot.id}]`;
  let session;
  try {
    session = await openPage({ query: `?robot=${robot.id}` });
  } catch (e) {
    check(`${tag} the page starts`, false, e.message);
    continue;
  }
  const { page, consoleErrors, foreign, close } = session;
  try {
    const boot = await page.evaluate((defaults) => ({
      defaults: Object.entries(defaults).every(([k, v]) => window.ptsc.demo.options()[k] === v && document.querySelector(`[data-option="${k}"]`)?.[typeof v === 'boolean' ? 'checked' : 'value'] == v),
      id: window.ptsc.robot?.id,
      picked: document.getElementById('opt-robot').value,
      options: document.getElementById('opt-robot').options.length,
      banner: document.getElementById('error-banner').hidden ? '' : document.getElementById('error-banner').textContent.trim(),
      title: document.getElementById('robot-title').textContent,
      model: window.ptsc.info.model.name,
      mass: window.ptsc.info.model.totalMass,
      hasArms: window.ptsc.info.hasArms,
      trunk: window.ptsc.info.pushBody,
    }), robot.options ?? {});
    check(`${tag} loaded and picked, its page defaults applied and shown`, boot.id === robot.id && boot.picked === robot.id && boot.options === index.robots.length && !boot.banner && boot.defaults, JSON.stringify(boot));
    // Let it run a second in real time: drawn, plotted, HUD filled.
    await page.evaluate(() => window.ptsc.app.setPaused(false));
    await sleep(1500);
    const drawn = await page.evaluate(() => {
      const app = window.ptsc.app;
      const r = app.renderer;
      const visible = r.screen.filter((s) => s.visible).length;
      return { visible, records: r.screen.length, bones: r.bones.length, scale: r.scale, cam: app.camera.distance, plotted: app.forcePlot.count ?? null, hud: document.getElementById('hud-time').textContent };
    });
    check(`${tag} drawn (geoms or skeleton on screen) and framed`, drawn.visible >= Math.min(5, drawn.records) && drawn.scale > 0.1 && drawn.scale < 2 && drawn.hud !== '–', JSON.stringify(drawn));
    await page.screenshot({ path: path.join(SHOTS, `robot-${robot.id}.png`) });
    let s = await simulate(page, 3);
    check(`${tag} balances 3 s`, !s.fell && s.state === 'Balance', `state ${s.state}, fell ${s.fell}, message ${s.message ?? ''}`);
    // A push on the trunk: 0.15 m/s of the whole robot's velocity, backward, over 0.1 s.
    const force = (0.15 * boot.mass) / 0.1;
    await page.evaluate(([body, f]) => window.ptsc.app.push(body, [-f, 0, 0], 0.1), [boot.trunk, force]);
    s = await simulate(page, 3);
    check(`${tag} recovers a ${(force * 0.1).toFixed(1)} N·s push backward`, !s.fell && s.state === 'Balance', `state ${s.state}, fell ${s.fell}`);
    for (const [behavior, robots] of Object.entries(BEHAVIORS)) {
      if (!robots.has(robot.id)) continue;
      // As `ptsc run --behavior B` runs it: from the initial stance (Reset),
      // 0.5 s of balance, then the button; the page computes the CLI's bits.
      await page.click('#btn-reset');
      await simulate(page, 0.5);
      await page.click(`#btn-${behavior}`);
      s = await simulate(page, 8);
      check(`${tag} the ${behavior} button: the ${behavior} ends balanced`, !s.fell && s.state === 'Balance' && s.behavior === behavior, `state ${s.state}, behavior ${s.behavior}, fell ${s.fell}`);
    }
    const arms = await page.evaluate(() => document.getElementById('opt-arms-locked').disabled);
    check(`${tag} arms lock offered only with arms`, arms === !boot.hasArms, `hasArms ${boot.hasArms}, disabled ${arms}`);
    check(`${tag} no console errors, no outside requests`, consoleErrors.length === 0 && foreign.length === 0, [...consoleErrors, ...foreign].join(' | '));
  } catch (e) {
    check(`${tag} ran`, false, e.stack ?? String(e));
  } finally {
    await close();
  }
}
// An unknown robot: said on the page, the built-in robot shown.
{
  const { page, close } = await openPage({ query: '?robot=no_such_robot' });
  const r = await waitFor(page, () => !document.getElementById('error-banner').hidden && document.getElementById('error-banner').textContent);
  const id = await page.evaluate(() => window.ptsc.robot.id);
  check('an unknown ?robot= is named on the page, the built-in robot shown', /no robot 'no_such_robot'/.test(r || '') && id === index.robots.find((x) => x.builtin).id, r);
  await close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);

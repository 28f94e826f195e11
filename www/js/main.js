// The demo page: loads the wasm package (wasm-pack --target web, in ../pkg),
// runs the simulate-control loop in requestAnimationFrame with a fixed
// simulation step and a clamped accumulator, and draws the scene, the plots,
// the HUD and the explainer.
//
// Everything the page knows about the robot comes from the wasm side:
// `demo.info()` (model geoms, contact points, state names, data layouts) once,
// `demo.terrain()` after each reset, typed-array views over wasm memory every
// frame (`geomPoses`, `contacts`, `supportPolygon`, `telemetry`), and a small
// `demo.status()` record. Views are fetched again after every call that may
// grow wasm memory (any step), never kept across frames.

import { OrbitCamera } from './camera.js';
import { Renderer } from './render.js';
import { TimePlot, percentiles } from './plot.js';
import { explainState } from './explain.js';

const $ = (id) => document.getElementById(id);

// --- errors on the page, not only in the console ---------------------------

function showError(title, err, level = 'error') {
  const msg = err instanceof Error ? err.message : String(err);
  const banner = $('error-banner');
  banner.classList.toggle('warn', level === 'warn');
  $('error-title').textContent = title;
  $('error-text').textContent = msg;
  banner.hidden = false;
  window.ptsc.messages.push({ level, title, message: msg });
  clearTimeout(showError.timer);
  if (level === 'warn') showError.timer = setTimeout(() => (banner.hidden = true), 6000);
}
$('error-close').addEventListener('click', () => ($('error-banner').hidden = true));
window.addEventListener('error', (e) => showError('Script error', e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => showError('Script error', e.reason));

// State the end-to-end test (tests/browser/e2e.mjs) and curious users can read.
window.ptsc = { ready: false, messages: [], frames: 0 };

/** Runs a call into wasm; a Rust error (a JS exception with the Rust message) goes to the banner. */
function guarded(title, fn, level = 'error') {
  try {
    return fn();
  } catch (e) {
    showError(title, e, level);
    return undefined;
  }
}

// --- boot ------------------------------------------------------------------

async function boot() {
  let mod;
  try {
    mod = await import('../pkg/ptsc.js');
  } catch (e) {
    throw new Error(
      `could not load the wasm package (www/pkg/ptsc.js): ${e.message}. ` +
        'Build it first with scripts/build-wasm.sh (or make demo), then reload.',
    );
  }
  const wasm = await mod.default();
  const options = readOptions();
  let demo;
  try {
    demo = new mod.Demo(options);
  } catch (e) {
    throw new Error(`the simulation could not start: ${e.message ?? e}`);
  }
  return { mod, wasm, demo };
}

// Every control with a data-option attribute is bound to the Demo option of
// that name (`DemoOptions` in pkg/ptsc.d.ts): a checkbox gives a boolean, a
// number input (or a select of numbers, data-type="number") a number, the rest
// a string. Adding a control for an option needs only its element in index.html.
const optionControls = () => [...document.querySelectorAll('[data-option]')];

function controlValue(el) {
  if (el.type === 'checkbox') return el.checked;
  if (el.type === 'number' || el.dataset.type === 'number') return Number(el.value);
  return el.value;
}

function readOptions() {
  return Object.fromEntries(optionControls().map((el) => [el.dataset.option, controlValue(el)]));
}

// --- the app ---------------------------------------------------------------

class App {
  constructor(demo, wasm) {
    this.demo = demo;
    this.wasm = wasm;
    this.info = demo.info();
    this.simDt = this.info.simDt;
    this.canvas = $('scene');
    this.camera = new OrbitCamera();
    this.renderer = new Renderer(this.canvas, this.info);
    this.tf = Object.fromEntries(this.info.telemetryFields.map((n, i) => [n, i]));
    this.tstride = this.info.telemetryFields.length;
    this.geomBody = this.info.model.geoms.map((g) => this.info.model.bodies[g.body].name);

    this.paused = false;
    this.speed = 1;
    this.acc = 0;
    this.lastFrame = performance.now();
    this.stepCostMs = 0.05; // running estimate of one simulation step's wall time
    this.drawCostMs = 3; // running estimate of a frame's work besides stepping (telemetry, drawing, plots, HUD)
    this.lastState = -1;
    this.status = null;
    this.drag = null;
    // HUD statistics over a sliding second.
    this.rate = { wall0: performance.now(), sim0: 0, ctrl: 0, rtf: NaN, hz: NaN, frames: 0, fps: NaN };
    this.solveRing = new Float64Array(4096);
    this.solveCount = 0;
    this.solveHead = 0;
    this.lastHud = 0;
    this.lastExplain = 0;

    this.makePlots();
    this.bindControls();
    this.bindPointer();
    this.onReset();
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    for (const p of this.plots) new ResizeObserver(() => p.resize()).observe(p.canvas);
    this.resize();
    window.ptsc.demo = demo;
    window.ptsc.app = this;
    window.ptsc.info = this.info;
    window.ptsc.status = () => demo.status();
    // The module's linear memory (bytes); tests/browser/memory.mjs watches it for growth.
    window.ptsc.wasmMemoryBytes = () => wasm.memory.buffer.byteLength;
    window.ptsc.ready = true;
    requestAnimationFrame((t) => this.frame(t));
  }

  makePlots() {
    const mass = this.info.model.totalMass;
    const weight = mass * 9.81;
    this.anglePlot = new TimePlot($('plot-angles'), {
      series: [
        { name: 'left shoulder', color: '#5fb3ff' },
        { name: 'right shoulder', color: '#ff8a5c' },
        { name: 'torso', color: '#e8e8e8', width: 2 },
      ],
      minSpan: 10,
      format: (v) => v.toFixed(0),
    });
    this.solvePlot = new TimePlot($('plot-solve'), {
      series: [
        { name: 'conic', color: 'rgba(82,209,138,0.9)', width: 1.2 },
        { name: 'QP', color: 'rgba(255,107,107,0.75)', width: 1.2 },
      ],
      yMin: 0,
      minSpan: 0.5,
      robust: true,
      format: (v) => (v < 1 ? v.toFixed(2) : v.toFixed(1)),
    });
    this.forcePlot = new TimePlot($('plot-forces'), {
      series: [
        { name: 'left foot', color: '#5fb3ff' },
        { name: 'right foot', color: '#ff8a5c' },
        { name: 'other', color: '#ff5db1' },
      ],
      yMin: 0,
      minSpan: 100,
      format: (v) => v.toFixed(0),
      hlines: [{ y: weight, label: 'm g', color: '#6d7b8b' }],
    });
    this.plots = [this.anglePlot, this.solvePlot, this.forcePlot];
  }

  resize() {
    const { width, height } = this.renderer.resize();
    this.camera.resize(width, height);
  }

  // --- controls ------------------------------------------------------------

  bindControls() {
    const caps = this.info.capabilities;
    for (const btn of document.querySelectorAll('button.behavior')) {
      const name = btn.dataset.behavior;
      if (!caps.behaviors.includes(name)) {
        btn.classList.add('unavailable');
        btn.title += ' — not available yet in this build';
      }
      btn.addEventListener('click', () => this.trigger(name));
    }
    $('btn-pause').addEventListener('click', () => this.setPaused(!this.paused));
    $('btn-step').addEventListener('click', () => this.singleStep());
    $('btn-reset').addEventListener('click', () => this.reset());
    $('btn-push').addEventListener('click', () => this.pushTorso());
    $('opt-speed').addEventListener('change', (e) => (this.speed = Number(e.target.value)));
    for (const el of optionControls()) {
      const name = el.dataset.option;
      el.addEventListener('change', () => {
        const didReset = guarded(`Option ${name}`, () => this.demo.setOption(name, controlValue(el)));
        if (didReset) this.onReset();
        else this.info = this.demo.info(); // the control period may have changed
      });
    }
    const toggle = (id, key) => $(id).addEventListener('change', (e) => (this.renderer.show[key] = e.target.checked));
    toggle('show-cones', 'cones');
    toggle('show-forces', 'forces');
    toggle('show-support', 'support');
    toggle('show-com', 'com');
    $('show-follow').addEventListener('change', (e) => (this.camera.follow = e.target.checked));
    window.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
      const k = e.key.toLowerCase();
      if (k === ' ') {
        e.preventDefault();
        this.setPaused(!this.paused);
      } else if (k === 'r') this.reset();
      else if (k === 'b') this.trigger('balance');
      else if (k === 'k') this.trigger('kick');
      else if (k === 'j') this.trigger('jump');
      else if (k === 'p') this.pushTorso();
      else if (k === '.') this.singleStep();
      else if (k === 'f') {
        this.camera.follow = !this.camera.follow;
        $('show-follow').checked = this.camera.follow;
      }
    });
  }

  trigger(name) {
    const ok = guarded(`${name[0].toUpperCase()}${name.slice(1)}`, () => (this.demo.trigger(name), true), 'warn');
    if (ok) {
      for (const b of document.querySelectorAll('button.behavior')) b.classList.toggle('active', b.dataset.behavior === name);
    }
  }

  setPaused(p) {
    this.paused = p;
    $('btn-pause').textContent = p ? 'Resume' : 'Pause';
    this.acc = 0;
    this.rate.sim0 = NaN; // restart the HUD's rate window
  }

  singleStep() {
    if (!this.paused) this.setPaused(true);
    const n = Math.max(1, Math.round(this.info.controlDt / this.simDt));
    guarded('Step', () => this.demo.step(n));
  }

  reset() {
    guarded('Reset', () => this.demo.reset());
    this.onReset();
  }

  pushTorso() {
    const f = Number($('opt-push-force').value) || 0;
    guarded('Push', () => this.demo.push(this.info.pushBody, [f, 0, 0], 0.1));
  }

  /** After the world was rebuilt (reset, terrain change): new terrain, empty plots. */
  onReset() {
    this.info = this.demo.info();
    this.muController = this.demo.options().muController;
    this.simDt = this.info.simDt;
    guarded('Terrain', () => this.renderer.setTerrain(this.demo.terrain()));
    for (const p of this.plots) p.clear();
    this.lastState = -1;
    this.solveCount = 0;
    this.solveHead = 0;
    this.acc = 0;
    this.drag = null;
    for (const b of document.querySelectorAll('button.behavior')) b.classList.toggle('active', b.dataset.behavior === 'balance');
    this.rate.sim0 = NaN;
  }

  // --- pointer: orbit, pan, zoom, drag a body to push it --------------------

  bindPointer() {
    const c = this.canvas;
    let mode = null, lx = 0, ly = 0;
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      const { x, y } = this.local(e);
      lx = x;
      ly = y;
      const hit = e.button === 0 && !e.shiftKey ? this.renderer.pick(x, y) : null;
      if (hit) {
        mode = 'push';
        this.startDrag(hit.geom, x, y);
      } else {
        mode = e.button === 2 || e.shiftKey ? 'pan' : 'orbit';
      }
      c.classList.add('dragging');
    });
    c.addEventListener('pointermove', (e) => {
      const { x, y } = this.local(e);
      if (mode === 'orbit') this.camera.orbit(-(x - lx) * 0.008, (y - ly) * 0.006);
      else if (mode === 'pan') {
        this.camera.pan(x - lx, y - ly);
        this.camera.follow = false;
        $('show-follow').checked = false;
      } else if (mode === 'push' && this.drag) {
        this.drag.mx = x;
        this.drag.my = y;
      } else if (!mode) c.classList.toggle('over-body', !!this.renderer.pick(x, y));
      lx = x;
      ly = y;
    });
    const end = () => {
      mode = null;
      this.drag = null;
      $('drag-readout').hidden = true;
      c.classList.remove('dragging');
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        this.camera.zoom(Math.exp(e.deltaY * 0.0012));
      },
      { passive: false },
    );
  }

  local(e) {
    const r = this.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  startDrag(geom, x, y) {
    const poses = this.demo.geomPoses();
    const o = geom * 12;
    const R = poses.slice(o, o + 9), p = poses.slice(o + 9, o + 12);
    const world = this.camera.pointOnViewPlane(x, y, p);
    // Remember the grab point in the geom's frame, so it moves with the body.
    const d = [world[0] - p[0], world[1] - p[1], world[2] - p[2]];
    const local = [0, 1, 2].map((k) => R[3 * k] * d[0] + R[3 * k + 1] * d[1] + R[3 * k + 2] * d[2]);
    this.drag = { geom, body: this.geomBody[geom], local, mx: x, my: y, from: world, to: world, force: [0, 0, 0] };
  }

  /** The spring force of the mouse drag, from the current pose: F = k (mouse point − grab point), capped. */
  updateDrag(poses) {
    const d = this.drag;
    const o = d.geom * 12;
    const R = poses.subarray(o, o + 9);
    const p = [poses[o + 9], poses[o + 10], poses[o + 11]];
    const l = d.local;
    d.from = [0, 1, 2].map((k) => p[k] + R[k] * l[0] + R[3 + k] * l[1] + R[6 + k] * l[2]);
    d.to = this.camera.pointOnViewPlane(d.mx, d.my, d.from);
    const K = 600, FMAX = 800; // N/m, N
    let f = [0, 1, 2].map((k) => K * (d.to[k] - d.from[k]));
    const n = Math.hypot(...f);
    if (n > FMAX) f = f.map((v) => (v * FMAX) / n);
    d.force = f;
    const ro = $('drag-readout');
    ro.hidden = false;
    ro.style.left = `${d.mx}px`;
    ro.style.top = `${d.my}px`;
    ro.textContent = `${d.body}: ${Math.hypot(...f).toFixed(0)} N`;
  }

  // --- the main loop -------------------------------------------------------

  frame(now) {
    requestAnimationFrame((t) => this.frame(t));
    const wallDt = Math.min(0.1, Math.max(0, (now - this.lastFrame) / 1000));
    this.lastFrame = now;
    try {
      this.tick(now, wallDt);
    } catch (e) {
      // A failure inside one frame must not stop the page: pause and say why.
      this.setPaused(true);
      showError('Simulation stopped', e);
    }
    window.ptsc.frames++;
  }

  tick(now, wallDt) {
    const demo = this.demo;
    const tickStart = performance.now();
    let stepMs = 0;
    let steps = 0;
    if (!this.paused) {
      // Fixed step, clamped accumulator: never more than 0.1 s of backlog, and
      // never more stepping per frame than ~30 ms of wall time, so a slow
      // frame (or a slow machine) makes the sim run slower, never spiral.
      this.acc = Math.min(this.acc + wallDt * this.speed, 0.1);
      steps = Math.floor(this.acc / this.simDt + 1e-9);
      // Budget: what fits in two 60 Hz frames beside the drawing, with a margin
      // (a frame that just misses its vsync waits a whole frame more).
      const budgetMs = Math.min(30, Math.max(4, 2000 / 60 - this.drawCostMs - 3));
      const budget = Math.max(1, Math.floor(budgetMs / Math.max(1e-3, this.stepCostMs)));
      if (steps > budget) {
        steps = budget;
        this.acc = 0;
      } else this.acc -= steps * this.simDt;
      if (steps > 0) {
        if (this.drag) {
          this.updateDrag(demo.geomPoses());
          demo.push(this.drag.body, this.drag.force, steps * this.simDt + 1e-9, this.drag.from);
        }
        const t0 = performance.now();
        demo.step(steps);
        stepMs = performance.now() - t0;
        this.stepCostMs += (stepMs / steps - this.stepCostMs) * 0.1;
      }
    }
    this.consumeTelemetry();
    this.status = demo.status();

    // Views after stepping (memory may have grown).
    const poses = demo.geomPoses();
    const contacts = demo.contacts();
    const support = demo.supportPolygon();
    const s = this.status;
    if (this.drag && this.paused) this.updateDrag(poses);
    if (this.camera.follow) this.camera.followPoint(s.com, wallDt);
    this.renderer.draw(this.camera, {
      geomPoses: poses,
      contacts,
      contactCount: contacts.length / this.info.layout.contactStride,
      support,
      supportHeight: s.supportHeight,
      com: s.com,
      comGround: s.comGround,
      comInside: s.comInSupport,
      cop: s.cop,
      drag: this.drag,
    });
    for (const p of this.plots) p.draw();
    this.updateHud(now, s);
    if (now - this.lastExplain > 120) {
      this.lastExplain = now;
      this.updateExplainer(s, contacts);
    }
    this.drawCostMs += (performance.now() - tickStart - stepMs - this.drawCostMs) * 0.1;
  }

  consumeTelemetry() {
    const tel = this.demo.telemetry();
    const S = this.tstride, f = this.tf;
    const names = this.info.stateNames;
    const n = tel.length / S;
    for (let r = 0; r < n; r++) {
      const o = r * S;
      const t = tel[o + f.time];
      const state = tel[o + f.state];
      if (state !== this.lastState) {
        const label = names[state] ?? `state ${state}`;
        for (const p of this.plots) p.mark(t, label);
        this.lastState = state;
      }
      this.anglePlot.push(t, [tel[o + f.left_shoulder_deg], tel[o + f.right_shoulder_deg], tel[o + f.torso_pitch_deg]]);
      const conic = tel[o + f.conic_ms], qp = tel[o + f.qp_ms];
      this.solvePlot.push(t, [conic, qp]);
      this.forcePlot.push(t, [tel[o + f.left_foot_fz], tel[o + f.right_foot_fz], tel[o + f.other_fz]]);
      const mine = tel[o + f.solve_ms];
      if (Number.isFinite(mine)) {
        this.solveRing[this.solveHead] = mine;
        this.solveHead = (this.solveHead + 1) % this.solveRing.length;
        this.solveCount = Math.min(this.solveRing.length, this.solveCount + 1);
      }
    }
    this.rate.ctrl += n;
  }

  updateHud(now, s) {
    const r = this.rate;
    r.frames++;
    if (!Number.isFinite(r.sim0)) {
      r.sim0 = s.time;
      r.wall0 = now;
      r.ctrl = 0;
      r.frames = 0;
    }
    const wall = (now - r.wall0) / 1000;
    if (wall >= 1) {
      r.rtf = (s.time - r.sim0) / wall;
      r.hz = r.ctrl / wall;
      r.fps = r.frames / wall;
      r.sim0 = s.time;
      r.wall0 = now;
      r.ctrl = 0;
      r.frames = 0;
    }
    if (now - this.lastHud < 250) return;
    this.lastHud = now;
    $('hud-time').textContent = `${s.time.toFixed(2)} s`;
    const rtf = $('hud-rtf');
    if (this.paused) {
      rtf.textContent = 'paused';
      rtf.className = 'warn';
    } else {
      rtf.textContent = Number.isFinite(r.rtf) ? `${r.rtf.toFixed(2)} (target ${this.speed})` : '–';
      rtf.className = Number.isFinite(r.rtf) && r.rtf < 0.95 * this.speed ? 'bad' : 'good';
    }
    const want = this.status.controlHz;
    $('hud-rate').textContent = Number.isFinite(r.hz) ? `${r.hz.toFixed(0)} Hz (set ${want} Hz)` : '–';
    if (this.solveCount) {
      const [p50, p95, mx] = percentiles(this.solveRing, this.solveCount, [50, 95, 100]);
      $('hud-solve').textContent = `${s.formulation}: ${p50.toFixed(2)} / ${p95.toFixed(2)} / ${mx.toFixed(2)} ms`;
    } else {
      $('hud-solve').textContent = s.controller ? '–' : 'no controller';
    }
    $('hud-fps').textContent = Number.isFinite(r.fps) ? `${r.fps.toFixed(0)} fps, ${(this.stepCostMs * 1000).toFixed(0)} µs/step` : '–';
    const chip = $('state-chip');
    const label = s.fell ? `${s.state} · fallen` : s.state;
    chip.textContent = this.paused ? `${label} (paused)` : label;
    chip.classList.toggle('paused', this.paused);
    chip.classList.toggle('fallen', s.fell);
  }

  updateExplainer(s, contacts) {
    $('ex-state').textContent = s.state;
    $('ex-state-time').textContent = `${s.stateTime.toFixed(2)} s`;
    let text = explainState(s.fell ? 'fallen' : s.state, { armsLocked: $('opt-arms-locked').checked });
    if (s.message) text = `${text} ${s.message}`;
    $('ex-text').textContent = text;

    const tbody = $('ex-levels').tBodies[0];
    const rows = [];
    if (!s.levels.length) {
      rows.push('<tr><td class="prio">–</td><td class="muted" colspan="2">no task hierarchy: the controller is not running</td></tr>');
    }
    for (const lvl of s.levels) {
      const tasks = lvl.tasks
        .map((t) => `<div>${escapeHtml(t.name)}</div>`)
        .join('');
      const errs = lvl.tasks
        .map((t) => {
          const w = Math.max(1, Math.min(50, (50 * Math.log10(1 + Math.abs(t.error))) / 3));
          return `<div>${fmtErr(t.error)}<span class="bar" style="width:${w.toFixed(0)}px"></span></div>`;
        })
        .join('');
      // How the level was settled at the last step: an exact level is held at zero error
      // by the next one instead of being solved (ControllerSettings::skip_achieved_levels).
      const how = lvl.skipped
        ? '<div class="muted" title="Exact at the previous step: not solved, held at zero error (within its ε) by the next level, whose solve proves it">exact, held</div>'
        : `<div class="muted" title="Interior-point iterations of this level's solve (${escapeHtml(lvl.solver)})">${lvl.iterations} it</div>`;
      rows.push(`<tr><td class="prio">${lvl.priority}${how}</td><td>${tasks}</td><td class="err">${errs}</td></tr>`);
    }
    tbody.innerHTML = rows.join('');

    // Contact points: the sole corners one by one (they carry the robot), the
    // rest of the body grouped by geom (any of those touching means a fall).
    const S = this.info.layout.contactStride, cf = this.renderer.cf;
    const pts = this.info.contactPoints;
    const soles = new Map();
    const touching = new Map();
    for (let k = 0; k < pts.length && (k + 1) * S <= contacts.length; k++) {
      const on = contacts[k * S + cf.active] > 0.5;
      const slip = cf.slip !== undefined && contacts[k * S + cf.slip] > 0.5;
      const fz = contacts[k * S + cf.fz];
      if (pts[k].sole) {
        if (!soles.has(pts[k].bodyName)) soles.set(pts[k].bodyName, []);
        soles.get(pts[k].bodyName).push({ name: pts[k].name, on, slip, fz });
      } else if (on) {
        const g = pts[k].name.split(':')[0];
        touching.set(g, (touching.get(g) ?? 0) + 1);
      }
    }
    const items = [];
    for (const [foot, corners] of soles) {
      const n = corners.filter((c) => c.on).length;
      items.push(`<div class="foot"><span class="k">${escapeHtml(foot.replace('_', ' '))}</span> ${n}/${corners.length} touching</div>`);
      for (const c of corners) {
        const cls = c.on ? (c.slip ? 'slip' : 'on') : 'off';
        const label = c.on ? `${c.fz.toFixed(0)} N${c.slip ? ' slipping' : ''}` : 'in the air';
        const corner = c.name.replace(`${foot}_`, '').replace('_', ' ');
        items.push(`<div class="${cls}" title="${escapeHtml(c.name)}">${c.on ? '●' : '○'} ${escapeHtml(corner)}: ${label}</div>`);
      }
    }
    const others = [...touching].map(([g, n]) => `${escapeHtml(g)} (${n})`).join(', ');
    items.push(
      touching.size
        ? `<div class="bad wide">● touching the ground elsewhere: ${others}</div>`
        : `<div class="off wide">hands, knees, pelvis, head: clear of the ground</div>`,
    );
    $('ex-contacts').innerHTML = items.join('');

    const bal = $('ex-balance');
    if (s.comInSupport === null || s.comInSupport === undefined) {
      bal.innerHTML = '<span class="bad">no support: the robot is in the air or down</span>';
    } else {
      const cls = s.comInSupport ? 'good' : 'bad';
      bal.innerHTML =
        `CoM ground projection <span class="${cls}">${s.comInSupport ? 'inside' : 'outside'}</span> the support polygon ` +
        `(margin ${(s.supportMargin * 100).toFixed(1)} cm) · pelvis height ${s.pelvisHeight.toFixed(3)} m`;
    }
    if (s.controller) {
      bal.innerHTML += `<br><span class="k">friction: the controller assumes μ = ${this.muController}; cones drawn with the simulator's μ under each point</span>`;
    }
  }
}

function fmtErr(e) {
  const a = Math.abs(e);
  return a === 0 ? '0' : a < 0.01 ? e.toExponential(1) : a < 100 ? e.toFixed(2) : e.toFixed(0);
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
}

boot()
  .then(({ demo, wasm }) => {
    $('loading').hidden = true;
    new App(demo, wasm);
  })
  .catch((e) => {
    $('loading').textContent = 'The demo could not start (see the message above).';
    showError('Startup failed', e);
    window.ptsc.failed = true;
  });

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
import { $, showError, guarded } from './errors.js';
import { bindControls, readOptions } from './controls.js';
import { bindPointer, updateDrag } from './drag.js';
import { updateHud, updateExplainer } from './hud.js';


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
    bindControls(this);
    bindPointer(this);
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

  /** The spring force of the mouse drag, from the current pose: F = k (mouse point − grab point), capped. */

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
          updateDrag(this, demo.geomPoses());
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
    if (this.drag && this.paused) updateDrag(this, poses);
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
    updateHud(this, now, s);
    if (now - this.lastExplain > 120) {
      this.lastExplain = now;
      updateExplainer(this, s, contacts);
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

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
import { TimePlot, drawPlots, unwrapDegrees } from './plot.js';
import { $, showError, guarded } from './errors.js';
import { bindControls, readOptions } from './controls.js';
import { bindPointer, updateDrag } from './drag.js';
import { updateHud, updateExplainer, updatePlotSummaries } from './hud.js';
import { fallReason, solverNames } from './explain.js';
import { applyUrl } from './url.js';
import { Help } from './help.js';
import { Inspector } from './inspect.js';
import { LivePanel } from './live.js';
import { EquationsPanel } from './equations.js';
import { PlotTools } from './plottools.js';
import { Lessons } from './lessons.js';
import { PlannedOverlay } from './planned.js';
import { loadRobotList, requestedRobot, robotOptions, withRobotDefaults, bindRobotPicker, robotSize } from './robots.js';


// The frame the loop aims at: two 60 Hz vsyncs (30 fps), stepping and drawing.
const FRAME_MS = 2000 / 60;
// The explainer's refresh (ms), as the HUD's: each rewrite of its table and
// contact list re-lays out the sidebar (~2 ms a frame at the 120 ms it had).
const EXPLAIN_MS = 250;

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
  const list = await loadRobotList();
  let { robot, problem } = requestedRobot(list.robots);
  const options = withRobotDefaults(readOptions(), robot);
  const problems = [list.problem, problem].filter(Boolean);
  let demo;
  try {
    demo = new mod.Demo({ ...options, ...(await robotOptions(robot)) });
  } catch (e) {
    if (robot.builtin) throw new Error(`the simulation could not start: ${e.message ?? e}`);
    // A robot the library cannot drive (its file or description refused): say why, and show the built-in one.
    problems.push(`${robot.name} could not be loaded: ${e.message ?? e}`);
    robot = list.robots.find((r) => r.builtin) ?? { id: 'humanoid26', name: 'humanoid26', builtin: true };
    demo = new mod.Demo(readOptions());
  }
  bindRobotPicker($('opt-robot'), list.robots, robot);
  return { mod, wasm, demo, robot, problems };
}

// --- the app ---------------------------------------------------------------

class App {
  constructor(demo, wasm, robot) {
    this.demo = demo;
    this.wasm = wasm;
    this.robot = robot;
    this.info = demo.info();
    this.simDt = this.info.simDt;
    this.canvas = $('scene');
    this.camera = new OrbitCamera();
    this.renderer = new Renderer(this.canvas, this.info);
    // The camera and the overlays sized for this robot (a 0.5 m OP3 and a 1.75 m humanoid26 alike).
    this.size = robotSize(demo.bodyPoses(), demo.status().com);
    this.renderer.setRobotSize(this.size, this.info.model.totalMass);
    this.camera.frameRobot(this.renderer.scale);
    $('robot-title').textContent = `${robot.builtin ? 'a' : robot.name + ', a'} ${this.info.model.nv - 6}-DoF humanoid`;
    $('robot-note').textContent = `${this.info.model.totalMass.toFixed(1)} kg, nq ${this.info.model.nq}, nv ${this.info.model.nv}, nu ${this.info.model.nu}${this.info.hasArms ? '' : ', no arms'}`;
    // The push button's default in proportion to the robot's mass (250 N for humanoid26's 75 kg).
    $('opt-push-force').value = String(Math.max(1, Math.round((250 * this.info.model.totalMass) / 75 / 5) * 5));
    if (!this.info.hasArms) {
      const arms = $('opt-arms-locked');
      arms.dataset.noArms = '1';
      arms.title = 'This robot has no arms: nothing to lock';
    }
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
    this.lastSummary = 0;
    // Running median of conic/QP solve time (Compare on): per-step ratios outside warm-up.
    this.ratioRing = new Float64Array(2048);
    this.ratioCount = 0;
    this.ratioHead = 0;
    // The simulation's failure (set when a step threw): Resume is refused until a reset.
    this.stopped = null;
    // A behavior pressed while another runs: started when the robot is back in Balance.
    this.queued = null;
    // "Arms locked" ticked during a behavior: applied when the robot is back in Balance
    // (the change rebuilds the controller, which would abort the behavior mid-air).
    this.pendingArms = null;
    // After a fall the controller is switched off (a passive robot), once; Reset turns it back on.
    this.fallHandled = false;
    this.fellWhy = '';
    this.fallbackSince = null;
    this.lastPushTime = -Infinity;
    this.triggered = { name: 'balance', armsLocked: false };
    this.angleUnwrap = [NaN, NaN, NaN];
    this.firstWarmup = true;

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
    window.ptsc.robot = robot;
    window.ptsc.status = () => demo.status();
    // The module's linear memory (bytes); tests/browser/memory.mjs watches it for growth.
    window.ptsc.wasmMemoryBytes = () => wasm.memory.buffer.byteLength;
    // The controls stay disabled until the module has loaded (index.html).
    for (const el of document.querySelectorAll('[data-needs-module]')) el.disabled = !!el.dataset.noArms;
    window.ptsc.ready = true;
    requestAnimationFrame((t) => this.frame(t));
  }

  makePlots() {
    const mass = this.info.model.totalMass;
    const weight = mass * 9.81;
    // A robot without arms has no shoulder angles (NaN, not drawn): the legend says so.
    const noArms = this.info.hasArms ? '' : ' (no arms)';
    this.anglePlot = new TimePlot($('plot-angles'), {
      series: [
        { name: `left shoulder${noArms}`, color: '#5fb3ff' },
        { name: `right shoulder${noArms}`, color: '#ff8a5c' },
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
      robust: 0.95,
      format: (v) => (v < 1 ? v.toFixed(2) : v.toFixed(1)),
    });
    this.forcePlot = new TimePlot($('plot-forces'), {
      series: [
        // Standing, the two feet carry the same force: the right one dashed over the left, so both show.
        { name: 'left foot', color: '#5fb3ff', width: 2.5 },
        { name: 'right foot', color: '#ff8a5c', width: 1.5, dash: [6, 4] },
        { name: 'other', color: '#ff5db1' },
      ],
      yMin: 0,
      // The force axis spans at least 1.5 m g (100 N for humanoid26's 75 kg): a 3 kg OP3 too.
      minSpan: Math.max(1, 0.136 * weight),
      format: (v) => (weight < 100 ? v.toFixed(1) : v.toFixed(0)),
      hlines: [{ y: weight, label: 'm g', color: '#6d7b8b' }],
    });
    this.plots = [this.anglePlot, this.solvePlot, this.forcePlot];
  }

  resize() {
    const { width, height } = this.renderer.resize();
    this.camera.resize(width, height);
    // A tall, narrow view (a phone): step back once, so that the head stays clear of the HUD.
    if (width > 0 && width / height < 0.9 && !this.portraitFit) {
      this.portraitFit = true;
      this.camera.distance = Math.max(this.camera.distance, 4.4 * this.camera.scale);
      this.camera.update();
    }
    // The distance the camera presets frame the robot from: further while the view is tall.
    if (width > 0) this.camera.viewDistance = (width / height < 0.9 ? 4.4 : 3.0) * this.camera.scale;
  }

  // --- controls ------------------------------------------------------------

  trigger(name) {
    if (this.stopped) return this.refuseStopped();
    const s = this.status;
    if (s?.fell && name !== 'balance') {
      showError(`${name[0].toUpperCase()}${name.slice(1)}`, 'the robot is down (and the controller off): press Reset to stand it up first', 'warn');
      return;
    }
    // A behavior while another one runs (Jump during a Kick falls): queue it.
    if (name !== 'balance' && s && s.state !== 'Balance' && !s.fell) {
      this.queued = name;
      showError(`${name[0].toUpperCase()}${name.slice(1)} queued`, `the ${s.behavior} is still running (${s.state}); the ${name} starts when the robot is back in Balance`, 'warn');
      return;
    }
    this.queued = null;
    const ok = guarded(`${name[0].toUpperCase()}${name.slice(1)}`, () => (this.demo.trigger(name), true), 'warn');
    if (ok) {
      this.triggered = { name, armsLocked: this.demo.options().armsLocked, time: this.demo.time };
      for (const b of document.querySelectorAll('button.behavior')) b.classList.toggle('active', b.dataset.behavior === name);
      if (name === 'kick' && this.triggered.armsLocked) {
        this.note('Kick with the arms locked: nothing balances the kicking leg’s angular momentum (the arms do that in Fig. 6), so the robot is likely to fall.', 'warn');
        this.triggered.warned = true;
      }
    }
  }

  refuseStopped() {
    showError('Simulation stopped', `${this.stopped}. Press Reset to start again.`, 'error', { reset: true });
  }

  /** A sentence over the 3D view (why the robot fell, what was deferred); '' hides it. */
  note(text, level = 'info', ms = 0) {
    const el = $('view-note');
    el.textContent = text;
    el.className = `view-note ${level}`;
    el.hidden = !text;
    // A passing note goes after `ms`, unless another one took its place.
    if (ms > 0) setTimeout(() => el.textContent === text && this.note(''), ms);
  }

  /** Options that rebuild the controller: its solvers start cold (Fig. 7 marks it). */
  markWarmup(seconds) {
    const t = this.demo.time;
    this.solvePlot.markWarmup(t, t + seconds);
    this.warmupEnd = t + seconds;
  }

  /** The solve plot's legend and the solver note name the solver each formulation runs on. */
  updateSolverLabels() {
    const o = this.demo.options();
    const names = solverNames(o);
    this.solvePlot.setSeriesName(0, `conic (${names.conic})`);
    this.solvePlot.setSeriesName(1, `QP (${names.qp})`);
    $('solver-note').textContent = `conic on ${names.conic}, QP on ${names.qp}` + (o.compare ? ` · applied: ${o.formulation === 'qp' ? 'QP' : 'conic'}, the other solved in the shadow` : '');
    $('solve-ratio').hidden = !o.compare;
    this.options = o;
  }

  setPaused(p) {
    if (!p && this.stopped) return this.refuseStopped();
    this.paused = p;
    $('btn-pause').textContent = p ? 'Resume' : 'Pause';
    this.acc = 0;
    this.rate.sim0 = NaN; // restart the HUD's rate window
  }

  singleStep() {
    if (this.stopped) return this.refuseStopped();
    if (!this.paused) this.setPaused(true);
    const n = Math.max(1, Math.round(this.info.controlDt / this.simDt));
    guarded('Step', () => this.demo.step(n));
  }

  reset() {
    if (this.pendingArms !== null) {
      guarded('Reset', () => this.demo.setOption('armsLocked', this.pendingArms));
      this.pendingArms = null;
    }
    guarded('Reset', () => this.demo.reset());
    this.onReset();
    $('error-banner').hidden = true;
  }

  pushTorso() {
    const f = Number($('opt-push-force').value) || 0;
    this.push(this.info.pushBody, [f, 0, 0], 0.1);
  }

  /** Pushes a body (the button, the drag, the tests); a fall soon after is put down to it. */
  push(body, force, duration, point) {
    guarded('Push', () => this.demo.push(body, force, duration, point));
    this.lastPushTime = this.demo.time + duration;
  }

  /** After the world was rebuilt (reset, terrain change): new terrain, empty plots. */
  onReset() {
    // After a fall the page switched the controller off: back on for the new start
    // (a reset, or an option that rebuilt the world).
    if (!this.demo.options().controller) guarded('Reset', () => this.demo.setOption('controller', true));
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
    this.stopped = null;
    this.queued = null;
    this.fallHandled = false;
    this.fellWhy = '';
    this.fallbackSince = null;
    this.lastPushTime = -Infinity;
    this.triggered = { name: 'balance', armsLocked: this.demo.options().armsLocked };
    this.angleUnwrap = [NaN, NaN, NaN];
    this.ratioCount = 0;
    this.ratioHead = 0;
    this.note('');
    $('btn-pause').disabled = false;
    $('btn-step').disabled = false;
    if (this.paused) $('btn-pause').textContent = 'Resume';
    // The solvers' first steps (and, at page load, the wasm engine's tier-up) are slow.
    this.markWarmup(this.firstWarmup ? 2.0 : 0.5);
    this.firstWarmup = false;
    this.renderer.setFriction(this.muController, this.demo.options().formulation === 'qp' ? this.info.limits.pyramidSides : 0);
    this.updateSolverLabels();
  }

  /** After an option that keeps the world (no reset): the controller may have been rebuilt. */
  onOptionChanged(name) {
    this.info = this.demo.info(); // the control period may have changed
    this.muController = this.demo.options().muController;
    this.renderer.setFriction(this.muController, this.demo.options().formulation === 'qp' ? this.info.limits.pyramidSides : 0);
    if (name !== 'muSlippery') this.markWarmup(0.5);
    this.updateSolverLabels();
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
      // A failure inside one frame must not stop the page: pause, say why, offer Reset.
      this.setPaused(true);
      const msg = e instanceof Error ? e.message : String(e);
      this.stopped = msg;
      $('btn-pause').disabled = true;
      $('btn-step').disabled = true;
      $('btn-pause').textContent = 'Stopped';
      showError('Simulation stopped', explainStop(msg, this.options, this.status), 'error', { reset: true });
      this.note('The simulation stopped (see the message above). Press Reset to start again.', 'bad');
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
      // machine makes the sim run slower, never spiral.
      this.acc = Math.min(this.acc + wallDt * this.speed, 0.1);
      steps = Math.floor(this.acc / this.simDt + 1e-9);
      // Budget: what fits in two 60 Hz frames beside the drawing, with a margin
      // (a frame that just misses its vsync waits a whole frame more).
      const budgetMs = Math.min(30, Math.max(4, FRAME_MS - this.drawCostMs - 3));
      const budget = Math.max(1, Math.floor(budgetMs / Math.max(1e-3, this.stepCostMs)));
      // Over the budget, the rest waits for the next frame (the accumulator's
      // 0.1 s clamp keeps a machine that is too slow from spiralling): a frame
      // that just misses the budget no longer throws its backlog away.
      steps = Math.min(steps, budget);
      this.acc -= steps * this.simDt;
      if (steps > 0) {
        if (this.drag) {
          updateDrag(this);
          demo.push(this.drag.body, this.drag.force, steps * this.simDt + 1e-9, this.drag.from);
          this.lastPushTime = demo.time + steps * this.simDt;
        }
        const t0 = performance.now();
        demo.step(steps);
        stepMs = performance.now() - t0;
        this.stepCostMs += (stepMs / steps - this.stepCostMs) * 0.1;
      }
    }
    this.consumeTelemetry();
    this.status = demo.status();
    this.afterStep(this.status);

    // Views after stepping (memory may have grown).
    const poses = demo.geomPoses();
    const contacts = demo.contacts();
    const support = demo.supportPolygon();
    const s = this.status;
    if (this.drag && this.paused) updateDrag(this);
    if (this.camera.follow) this.camera.followPoint(s.com, wallDt);
    const bodyPoses = demo.bodyPoses();
    if (steps > 0) this.plotTools?.record(s, poses, bodyPoses);
    const frame = {
      geomPoses: poses,
      bodyPoses,
      contacts,
      contactCount: contacts.length / this.info.layout.contactStride,
      support,
      supportHeight: s.supportHeight,
      com: s.com,
      comGround: s.comGround,
      comInside: s.comInSupport,
      cop: s.cop,
      drag: this.drag,
      controller: s.controller,
    };
    // Scrubbing (paused): the recorded frame instead of the live one.
    this.renderer.draw(this.camera, this.plotTools ? this.plotTools.view(frame) : frame);
    this.planned?.draw();
    drawPlots(this.plots, performance.now(), !this.paused);
    updateHud(this, now, s);
    if (now - this.lastExplain > EXPLAIN_MS) {
      this.lastExplain = now;
      updateExplainer(this, s, contacts);
    }
    if (now - this.lastSummary > 1000) {
      this.lastSummary = now;
      updatePlotSummaries(this);
    }
    this.drawCostMs += (performance.now() - tickStart - stepMs - this.drawCostMs) * 0.1;
  }

  /** What the page does between frames: fall-safe mode, queued behaviors, deferred arms. */
  afterStep(s) {
    if (s.fell && !this.fallHandled) {
      // Why, from the moment of the first touch (the state it fell in, a recent push).
      this.fellWhy ||= fallReason(s, { triggered: this.triggered, terrain: this.options?.terrain, pushedAgo: s.time - this.lastPushTime, dragging: !!this.drag });
      // At once, at the first touch: a controller left to flail can blow the
      // simulation up within a second (the QP at 500 Hz with the arms locked did).
      this.fallHandled = true;
      const why = this.fellWhy;
      // Stop the controller from flailing on the ground: a passive robot until Reset.
      if (s.controller) guarded('Fall', () => this.demo.setOption('controller', false));
      this.note(`${why} The controller was switched off (a passive robot) so that it stops flailing; press Reset to stand up again.`, 'bad');
      this.status = this.demo.status();
      return;
    }
    if (s.fell) return;
    // The first level (the feet) unsolvable step after step: the controller holds
    // its last good torques, which left alone ends in a blow-up. Switched off
    // after 0.1 s of it, with the reason.
    const fallback = s.controller && /first level could not be solved/.test(s.message ?? '');
    if (!fallback) this.fallbackSince = null;
    else if (this.fallbackSince === null) this.fallbackSince = s.time;
    else if (s.time - this.fallbackSince >= 0.1 && !this.fallHandled) {
      this.fallHandled = true;
      guarded('Controller', () => this.demo.setOption('controller', false));
      const armsKick = this.triggered.name === 'kick' && this.triggered.armsLocked
        ? 'With the arms locked nothing balances the kicking leg’s angular momentum (in Fig. 6 the arms do). '
        : '';
      this.fellWhy = `${armsKick}The controller's first priority level could not be solved for ${(s.time - this.fallbackSince).toFixed(2)} s in ${s.state}: it was holding its last good torques, which can end in a blow-up.`;
      this.note(`${this.fellWhy} The controller was switched off (a passive robot); press Reset to start again.`, 'bad');
      this.status = this.demo.status();
      return;
    }
    if (s.state === 'Balance') {
      if (this.triggered.warned && s.time > this.triggered.time + 1) {
        // The kick with locked arms stood after all: the warning is over.
        this.triggered.warned = false;
        this.note('The kick with the arms locked ended standing this time.', 'info', 4000);
      }
      if (this.pendingArms !== null) {
        const v = this.pendingArms;
        this.pendingArms = null;
        if (guarded('Option armsLocked', () => this.demo.setOption('armsLocked', v)) !== undefined) {
          this.onOptionChanged('armsLocked');
          this.note(`Arms ${v ? 'locked' : 'free'} from now on (applied back in Balance).`, 'info', 3000);
        }
      }
      if (this.queued) {
        const name = this.queued;
        this.queued = null;
        this.trigger(name);
      }
    }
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
      // Angles unwrapped (continuous through ±180°: a fall, a somersault), not wrapped.
      const ang = this.angleScratch ?? (this.angleScratch = [0, 0, 0]);
      const raw = [tel[o + f.left_shoulder_deg], tel[o + f.right_shoulder_deg], tel[o + f.torso_pitch_deg]];
      for (let k = 0; k < 3; k++) {
        const v = unwrapDegrees(this.angleUnwrap[k], raw[k]);
        ang[k] = v;
        this.angleUnwrap[k] = v;
      }
      this.anglePlot.push(t, ang);
      const conic = tel[o + f.conic_ms], qp = tel[o + f.qp_ms];
      this.solvePlot.push(t, [conic, qp]);
      if (conic > 0 && qp > 0 && !(t <= this.warmupEnd)) {
        this.ratioRing[this.ratioHead] = conic / qp;
        this.ratioHead = (this.ratioHead + 1) % this.ratioRing.length;
        this.ratioCount = Math.min(this.ratioRing.length, this.ratioCount + 1);
      }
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

/** The banner's text when a step failed: the library's message, and what it means here. */
function explainStop(msg, o, s) {
  if (/max_speed|blew up|non-finite|NaN/i.test(msg)) {
    let hint = 'The simulation blew up: a body moved faster than the simulator allows (its max_speed), so the state is no longer physical.';
    if (o?.formulation === 'qp' && o?.armsLocked && o?.controlHz >= 500) {
      hint += ' The QP with the arms locked at 500 Hz and above has ended like this (after its first level could not be solved); the conic formulation, 200 Hz or free arms avoid it.';
    } else if (s?.fell) {
      hint += ' It happened after a fall.';
    }
    return `${hint}\n(${msg})`;
  }
  return msg;
}

boot()
  .then(({ demo, wasm, robot, problems }) => {
    $('loading').hidden = true;
    const app = new App(demo, wasm, robot);
    if (problems.length) showError('Robot', problems.join('\n'), 'warn');
    // The teaching tools (new modules), then the link's options, speed and behavior.
    app.help = new Help(app);
    app.inspector = new Inspector(app);
    app.equations = new EquationsPanel(app);
    app.plotTools = new PlotTools(app);
    app.planned = new PlannedOverlay(app);
    app.lessons = new Lessons(app);
    applyUrl(app);
    app.live = new LivePanel(app);
  })
  .catch((e) => {
    $('loading').textContent = 'The demo could not start (see the message above).';
    showError('Startup failed', e);
    window.ptsc.failed = true;
  });

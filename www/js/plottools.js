// Plot tools: pause and scrub through the last seconds (the 3D view follows:
// it draws the frame recorded then), a hover readout with units and sign
// conventions, zoom (the wheel over a plot: its time window), "overlay the previous run" (Fig. 9: free against locked arms),
// and CSV / PNG export of the plots.
//
// The scrub window is what both the plots and the library keep: at most the
// plots' 8 s window, their ring (CAPACITY rows) and the world's telemetry
// buffer (telemetryCapacity rows, src/world/telemetry.rs and settings.rs) at
// the control rate. Frames are recorded in fixed rings (no growth).

import { $, escapeHtml } from './errors.js';
import { CAPACITY } from './plot.js';

const FRAMES = 1024; // recorded 3D frames, one per ≥ 1/120 s of simulated time: > 8 s
const MIN_FRAME_DT = 1 / 120;
const MAX_WINDOW = 8; // s: the plots' widest window (their ring holds 8.2 s at 1 kHz)

// What each plot's numbers are, for the readout and the CSV header.
const PLOTS = [
  { key: 'anglePlot', id: 'plot-angles', unit: 'deg', column: (n) => `${n.replace(/ /g, '_')}_deg`, sign: 'sagittal plane; torso: pitch to the world, positive leaning forward; shoulders: upper arm to the torso, 0 hanging, positive swung forward (Fig. 6)', file: 'fig6-angles' },
  { key: 'solvePlot', id: 'plot-solve', unit: 'ms', column: (n) => `${n.split(' ')[0].toLowerCase()}_ms`, sign: 'wall time of the control step’s solves (Fig. 7)', file: 'fig7-solve-time' },
  { key: 'forcePlot', id: 'plot-forces', unit: 'N', column: (n) => `${n.replace(/ /g, '_')}_fz_N`, sign: 'vertical force of the ground on the robot, positive up; "other": every point but the soles (a fall)', file: 'contact-forces' },
];

export class PlotTools {
  constructor(app) {
    this.app = app;
    const nPose = app.info.model.geoms.length * app.info.layout.poseStride;
    this.poses = new Float32Array(FRAMES * nPose);
    this.nPose = nPose;
    // Body poses too: robots drawn from a skeleton (mesh links, render.js) need them.
    const nBody = app.info.model.bodies.length * app.info.layout.poseStride;
    this.bodies = new Float32Array(FRAMES * nBody);
    this.nBody = nBody;
    this.meta = new Float64Array(FRAMES * 8); // time, com xyz, cop xyz (NaN: none), support height
    this.state = new Array(FRAMES).fill('');
    this.head = 0;
    this.count = 0;
    this.scrubTime = null;
    this.shown = null;

    // The scrub bar over the bottom of the 3D view, shown while paused.
    const bar = document.createElement('div');
    bar.className = 'scrub-bar';
    bar.id = 'scrub-bar';
    bar.hidden = true;
    bar.innerHTML = `<label>scrub <input type="range" id="scrub" min="0" max="1" step="0.001" value="1" aria-label="Scrub back through the last seconds (the 3D view and the plots follow)"></label> <span id="scrub-time" class="scrub-time"></span> <button id="scrub-live" title="Back to now">now</button>`;
    document.querySelector('.viewport').append(bar);
    $('scrub').addEventListener('input', () => this.scrubTo(this.timeOfSlider()));
    $('scrub-live').addEventListener('click', () => this.scrubTo(null));

    // The tools row above the plots.
    const tools = document.createElement('div');
    tools.className = 'plot-tools';
    tools.innerHTML = `<label title="Each plot also shows the run before the last reset, faded and dotted: press Reset, run again with another option (Fig. 9: arms free, then locked)"><input type="checkbox" id="plot-ghost"> overlay the previous run</label>
      <button id="plot-csv" title="The plotted samples of the window as CSV (one row per control step)">CSV</button>
      <button id="plot-png" title="Each plot as a PNG">PNG</button>
      <span class="hint">paused: scrub below the 3D view, or hover a plot</span>`;
    document.querySelector('.plots').prepend(tools);
    $('plot-ghost').addEventListener('change', (e) => app.plots.forEach((p) => p.setGhost(e.target.checked)));
    $('plot-csv').addEventListener('click', () => download('ptsc-plots.csv', new Blob([this.csv()], { type: 'text/csv' })));
    $('plot-png').addEventListener('click', () => {
      for (const d of PLOTS) app[d.key].canvas.toBlob((b) => b && download(`${d.file}.png`, b), 'image/png');
    });

    // Hover readout.
    const readout = document.createElement('div');
    readout.id = 'plot-readout';
    readout.className = 'plot-readout';
    readout.hidden = true;
    document.body.append(readout);
    for (const d of PLOTS) {
      const plot = app[d.key];
      // Zoom: the wheel over a plot narrows or widens the time window of every plot (1–8 s; they share the time axis).
      plot.canvas.addEventListener('wheel', (e) => {
        e.preventDefault();
        const w = Math.min(MAX_WINDOW, Math.max(1, plot.window * (e.deltaY > 0 ? 1.25 : 0.8)));
        for (const p of app.plots) {
          p.window = w;
          p.dirty = true;
        }
      }, { passive: false });
      plot.canvas.addEventListener('pointermove', (e) => this.hover(d, plot, e));
      plot.canvas.addEventListener('pointerleave', () => {
        readout.hidden = true;
        if (this.scrubTime === null) app.plots.forEach((p) => p.setCursor(null));
      });
    }
  }

  /** The scrub window (s): what the plots and the world's telemetry buffer both hold. */
  windowSeconds() {
    const hz = this.app.status?.controlHz ?? 200;
    const capacity = this.app.options?.telemetryCapacity ?? CAPACITY;
    return Math.min(this.app.anglePlot.window, CAPACITY / hz, capacity / hz);
  }

  /** Records the frame just drawn-to-be (after stepping). */
  record(s, poses, bodyPoses) {
    const last = this.count ? this.meta[((this.head - 1 + FRAMES) % FRAMES) * 8] : -Infinity;
    if (s.time < last) this.count = 0; // a reset
    else if (s.time - last < MIN_FRAME_DT) return;
    const i = this.head;
    this.poses.set(poses.subarray(0, this.nPose), i * this.nPose);
    if (bodyPoses) this.bodies.set(bodyPoses.subarray(0, this.nBody), i * this.nBody);
    const m = i * 8;
    this.meta[m] = s.time;
    this.meta.set(s.com, m + 1);
    if (s.cop) this.meta.set(s.cop, m + 4);
    else this.meta.fill(NaN, m + 4, m + 7);
    this.meta[m + 7] = s.supportHeight;
    this.state[i] = s.state;
    this.head = (i + 1) % FRAMES;
    this.count = Math.min(FRAMES, this.count + 1);
  }

  /** Index of the recorded frame nearest to t. */
  frameIndex(t) {
    let best = -1, bd = Infinity;
    for (let k = 0; k < this.count; k++) {
      const i = (this.head - 1 - k + FRAMES) % FRAMES;
      const d = Math.abs(this.meta[i * 8] - t);
      if (d < bd) {
        bd = d;
        best = i;
      }
    }
    return best;
  }

  /** The frame the 3D view draws: the live one, or while scrubbing the recorded one. */
  view(live) {
    const bar = $('scrub-bar');
    bar.hidden = !this.app.paused || !this.count;
    if (!this.app.paused && this.scrubTime !== null) this.scrubTo(null);
    if (this.scrubTime === null) {
      this.shown = null;
      return live;
    }
    const i = this.frameIndex(this.scrubTime);
    if (i < 0) return live;
    const m = i * 8;
    const cop = Number.isFinite(this.meta[m + 4]) ? [this.meta[m + 4], this.meta[m + 5], this.meta[m + 6]] : null;
    const com = [this.meta[m + 1], this.meta[m + 2], this.meta[m + 3]];
    this.shown = { time: this.meta[m], state: this.state[i], index: i };
    return {
      geomPoses: this.poses.subarray(i * this.nPose, (i + 1) * this.nPose),
      bodyPoses: this.bodies.subarray(i * this.nBody, (i + 1) * this.nBody),
      contacts: live.contacts.subarray(0, 0),
      contactCount: 0,
      support: null,
      supportHeight: this.meta[m + 7],
      com,
      comGround: [com[0], com[1], this.meta[m + 7]],
      comInside: true,
      cop,
      drag: null,
      controller: live.controller,
    };
  }

  timeOfSlider() {
    const now = this.app.status?.time ?? 0;
    const w = this.windowSeconds();
    const v = Number($('scrub').value);
    return v >= 1 ? null : now - w * (1 - v);
  }

  /** Shows time `t` (null: now) in the 3D view and the plots. */
  scrubTo(t) {
    const now = this.app.status?.time ?? 0;
    if (t !== null) t = Math.max(now - this.windowSeconds(), Math.min(now, t));
    this.scrubTime = t;
    this.app.plots.forEach((p) => p.setCursor(t));
    if (t === null) $('scrub').value = '1';
    else $('scrub').value = String(1 - (now - t) / this.windowSeconds());
    const i = t === null ? -1 : this.frameIndex(t);
    $('scrub-time').textContent = t === null ? '' : `t = ${(i >= 0 ? this.meta[i * 8] : t).toFixed(3)} s (${(now - t).toFixed(2)} s ago), ${i >= 0 ? this.state[i] : ''}`;
  }

  hover(d, plot, e) {
    const r = plot.canvas.getBoundingClientRect();
    const x = e.clientX - r.left;
    const lay = plot.layout.x;
    if (!lay || x < lay.L || x > lay.L + lay.pw) return;
    const t = lay.tStart + ((x - lay.L) / lay.pw) * (lay.tEnd - lay.tStart);
    const v = plot.valueAt(t);
    const out = $('plot-readout');
    if (!v) {
      out.hidden = true;
      return;
    }
    const rows = plot.series.map((s, k) => Number.isFinite(v.values[k]) ? `<div><span class="sw" style="background:${s.color}"></span>${escapeHtml(s.name)}: <b>${plot.format(v.values[k])} ${d.unit}</b></div>` : '').join('');
    out.innerHTML = `<div>t = ${v.t.toFixed(3)} s${v.state ? ` · ${escapeHtml(v.state)}` : ''}</div>${rows}<div class="hint">${escapeHtml(d.sign)}</div>`;
    out.hidden = false;
    out.style.left = `${Math.min(window.innerWidth - 260, e.clientX + 12)}px`;
    out.style.top = `${Math.max(4, e.clientY - 20 - out.offsetHeight)}px`;
    this.lastHover = { plot: d.id, t: v.t, values: v.values };
    // Paused, hovering scrubs too.
    if (this.app.paused && this.count) this.scrubTo(v.t);
    else this.app.plots.forEach((p) => p.setCursor(v.t));
  }

  /** The plots' samples in their window as CSV: time, state, then every series with its unit. */
  csv() {
    const app = this.app;
    const base = app.anglePlot;
    const [t0] = base.span();
    const snaps = PLOTS.map((d) => ({ d, plot: app[d.key], snap: app[d.key].snapshot() }));
    const header = ['time_s', 'state', ...snaps.flatMap(({ d, plot }) => plot.series.map((s) => d.column(s.name)))];
    const lines = [header.join(',')];
    const ref = snaps[0].snap;
    for (let k = 0; k < ref.count; k++) {
      const t = ref.t[k];
      if (t < t0) continue;
      const state = base.valueAt(t)?.state ?? '';
      const vals = snaps.flatMap(({ snap }) => snap.y.map((y) => (snap.t[k] === t && Number.isFinite(y[k]) ? String(y[k]) : '')));
      lines.push([t, state, ...vals].join(','));
    }
    return `${lines.join('\n')}\n`;
  }
}

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

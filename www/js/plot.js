// A small scrolling time-series plot on a canvas, in the style of the paper's
// figures: several series, a shared time axis, and vertical dotted lines at
// state transitions with the state's name at the top of its section.
//
// Data are kept in fixed-size ring buffers (no growth over a long run).

/** Samples kept per plot (one per control step): 8.2 s at 1 kHz. */
export const CAPACITY = 8192;

/**
 * While the simulation runs, a plot is redrawn at most this often (ms), and
 * one plot a frame (`drawPlots`): a canvas that changed costs the browser a
 * raster and upload of its bitmap at the frame's commit (software raster in
 * headless Chromium: more than the drawing calls themselves), so three plots
 * redrawn every frame took ~6 ms of a 33 ms frame (docs/performance.md).
 * At 30 fps each plot is redrawn at 10 Hz, at 60 fps at 20 Hz.
 */
export const PLOT_INTERVAL_MS = 50;
const FRAME_60 = 1000 / 60;

export class TimePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{series: {name: string, color: string, dash?: number[], width?: number}[],
   *          window?: number, yMin?: number, yMax?: number, symmetric?: boolean,
   *          format?: (v: number) => string, hlines?: {y: number, label: string, color?: string}[]}} opts
   */
  constructor(canvas, opts) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.series = opts.series;
    this.window = opts.window ?? 8;
    this.fixedMin = opts.yMin;
    this.fixedMax = opts.yMax;
    this.minSpan = opts.minSpan ?? 1;
    this.format = opts.format ?? ((v) => (Math.abs(v) >= 100 ? v.toFixed(0) : v.toFixed(1)));
    this.hlines = opts.hlines ?? [];
    // Robust range: scale to a high percentile (`robust`: 0.95 by default when
    // true) of the samples outside warm-up, so that spikes (a slow solve, the
    // solvers' first steps) do not squash the rest; spikes are clipped at the
    // top and marked there with a red tick.
    this.robust = opts.robust === true ? 0.95 : opts.robust ?? false;
    // Log y scale (setLog): every sample visible, nothing clipped.
    this.log = false;
    // Warm-up intervals [t0, t1] (shaded, labelled, left out of the robust range).
    this.warmups = [];
    // Series without a finite sample in the window are left out of the legend.
    this.legendNames = [];
    // What the last draw laid out (for the tests and the text alternative):
    // legend and horizontal-line label boxes, state labels and how each was drawn.
    this.layout = { legend: [], hlineLabels: [], labels: [], clipped: 0 };
    this.scratch = this.robust ? new Float64Array(CAPACITY * this.series.length) : null;
    this.t = new Float64Array(CAPACITY);
    this.y = this.series.map(() => new Float64Array(CAPACITY));
    this.head = 0; // next write index
    this.count = 0;
    this.marks = []; // {t, label}, pruned to the window
    this.lo = 0;
    this.hi = 1;
    this.hidden = new Set();
    this.cursor = null;
    this.ghost = null;
    this.showGhost = false;
    this.dirty = true;
    this.drawnAt = -Infinity; // when drawPlots last drew it (ms, its clock)
    this.dpr = 1;
    this.resize();
  }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    this.dpr = Math.min(2, window.devicePixelRatio || 1);
    this.w = Math.max(1, r.width);
    this.h = Math.max(1, r.height);
    this.canvas.width = Math.round(this.w * this.dpr);
    this.canvas.height = Math.round(this.h * this.dpr);
    this.dirty = true;
  }

  clear() {
    // The run being cleared stays as the "previous run" (overlaid when `showGhost`).
    if (this.count > 0) this.ghost = this.snapshot();
    this.head = 0;
    this.count = 0;
    this.marks = [];
    this.warmups = [];
    this.dirty = true;
  }

  /** The samples in time order: { t, y: [series][k], count } (a copy). */
  snapshot() {
    const n = this.count, first = (this.head - n + CAPACITY) % CAPACITY;
    const t = new Float64Array(n), y = this.series.map(() => new Float64Array(n));
    for (let k = 0; k < n; k++) {
      const i = (first + k) % CAPACITY;
      t[k] = this.t[i];
      for (let s = 0; s < y.length; s++) y[s][k] = this.y[s][i];
    }
    return { t, y, count: n };
  }

  /** The sample nearest to time `t` in the window: { t, values } or null. */
  valueAt(t) {
    const n = this.count;
    if (!n) return null;
    // Binary search over the ring in time order.
    const first = (this.head - n + CAPACITY) % CAPACITY;
    const at = (k) => this.t[(first + k) % CAPACITY];
    let lo = 0, hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (at(mid) < t) lo = mid + 1;
      else hi = mid;
    }
    if (lo > 0 && Math.abs(at(lo - 1) - t) < Math.abs(at(lo) - t)) lo--;
    const i = (first + lo) % CAPACITY;
    const state = [...this.marks].reverse().find((m) => m.t <= this.t[i])?.label ?? null;
    return { t: this.t[i], values: this.series.map((_, s) => this.y[s][i]), state };
  }

  /** A time cursor (scrubbing, hover): a vertical line at `t`, or none. */
  setCursor(t) {
    if (this.cursor !== t) {
      this.cursor = t;
      this.dirty = true;
    }
  }

  /** Shows the previous run (kept at the last clear) dashed and faded under this one. */
  setGhost(on) {
    this.showGhost = !!on;
    this.dirty = true;
  }

  /** The time range drawn: [tStart, tEnd]. */
  span() {
    const tEnd = Math.max(this.window, this.lastTime());
    return [tEnd - this.window, tEnd];
  }

  /** Marks [t0, t1] as warm-up: shaded, and left out of the robust y range. */
  markWarmup(t0, t1) {
    this.warmups.push({ t0, t1 });
    if (this.warmups.length > 16) this.warmups.shift();
    this.dirty = true;
  }

  inWarmup(t) {
    for (const w of this.warmups) if (t >= w.t0 && t <= w.t1) return true;
    return false;
  }

  setLog(on) {
    this.log = !!on;
    // Start the linear range afresh when coming back.
    this.lo = Infinity;
    this.hi = -Infinity;
    this.dirty = true;
  }

  setSeriesName(i, name) {
    if (this.series[i].name !== name) {
      this.series[i].name = name;
      this.dirty = true;
    }
  }

  /** A short text alternative of what is plotted: per series its range and last value in the window. */
  summary(unit) {
    const n = this.count;
    const tEnd = Math.max(this.window, this.lastTime());
    const tStart = tEnd - this.window;
    const first = (this.head - n + CAPACITY) % CAPACITY;
    const parts = [];
    for (let s = 0; s < this.series.length; s++) {
      let lo = Infinity, hi = -Infinity, last = NaN;
      for (let k = 0; k < n; k++) {
        const i = (first + k) % CAPACITY;
        if (this.t[i] < tStart) continue;
        const v = this.y[s][i];
        if (!Number.isFinite(v)) continue;
        if (v < lo) lo = v;
        if (v > hi) hi = v;
        last = v;
      }
      if (Number.isFinite(last)) parts.push(`${this.series[s].name}: now ${this.format(last)} ${unit}, range ${this.format(lo)} to ${this.format(hi)}`);
    }
    const states = this.marks.filter((m) => m.t >= tStart).map((m) => m.label);
    const span = `last ${this.window} s to t = ${tEnd.toFixed(1)} s`;
    return `${span}. ${parts.length ? parts.join('; ') : 'no data yet'}.${states.length ? ` States: ${states.join(', ')}.` : ''}`;
  }

  /** Appends one sample; `values` in series order (NaN = gap). */
  push(t, values) {
    if (this.count > 0) {
      const last = this.t[(this.head - 1 + CAPACITY) % CAPACITY];
      if (t < last) this.clear(); // time went backwards: a reset
    }
    this.t[this.head] = t;
    for (let s = 0; s < this.series.length; s++) this.y[s][this.head] = values[s];
    this.head = (this.head + 1) % CAPACITY;
    this.count = Math.min(CAPACITY, this.count + 1);
    this.dirty = true;
  }

  mark(t, label) {
    this.marks.push({ t, label });
    if (this.marks.length > 64) this.marks.shift();
    this.dirty = true;
  }

  lastTime() {
    return this.count ? this.t[(this.head - 1 + CAPACITY) % CAPACITY] : 0;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    const ctx = this.ctx;
    const { w, h } = this;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const L = 42, R = 8, T = 16, B = 18;
    const pw = w - L - R, ph = h - T - B;
    if (pw < 20 || ph < 20) return;
    const tEnd = Math.max(this.window, this.lastTime());
    const tStart = tEnd - this.window;

    // y range over the visible window, with some hysteresis so it does not jitter.
    let lo = Infinity, hi = -Infinity;
    const n = this.count;
    const first = (this.head - n + CAPACITY) % CAPACITY;
    let m = 0;
    const hasData = this.series.map(() => false);
    let posMin = Infinity;
    const warm = this.warmups.filter((w) => w.t1 >= tStart);
    this.warmups = warm;
    for (let k = 0; k < n; k++) {
      const i = (first + k) % CAPACITY;
      const t = this.t[i];
      if (t < tStart) continue;
      const inWarm = warm.length > 0 && this.inWarmup(t);
      for (let s = 0; s < this.series.length; s++) {
        if (this.hidden.has(s)) continue;
        const v = this.y[s][i];
        if (Number.isFinite(v)) {
          hasData[s] = true;
          if (v < lo) lo = v;
          if (v > hi) hi = v;
          if (v > 0 && v < posMin) posMin = v;
          if (this.scratch && !inWarm) this.scratch[m++] = v;
        }
      }
    }
    let robustHi = Infinity;
    const rawHi = hi;
    if (this.log) {
      // Log scale: every sample shown, spikes and warm-up included (nothing clipped).
    } else if (this.scratch && m > 20) {
      robustHi = kthSmallest(this.scratch, m, Math.floor(this.robust * (m - 1))) * 1.6;
      hi = Math.min(hi, robustHi);
    } else if (this.scratch && m <= 20 && warm.length) {
      // Only warm-up so far: no honest scale yet, do not let its spikes set one.
      hi = Math.min(hi, lo + this.minSpan);
    }
    if (!Number.isFinite(lo)) {
      lo = 0;
      hi = 1;
    }
    if (this.fixedMin !== undefined) lo = Math.min(lo, this.fixedMin);
    if (this.fixedMax !== undefined) hi = Math.max(hi, this.fixedMax);
    if (hi - lo < this.minSpan) {
      const m = (hi + lo) / 2;
      lo = m - this.minSpan / 2;
      hi = m + this.minSpan / 2;
    }
    const pad = (hi - lo) * 0.08;
    lo -= pad;
    hi += pad;
    // Grow at once, shrink slowly: 5 % a 60 Hz frame, whatever the time
    // since the last draw (`drawPlots` draws a plot every few frames).
    const ease = 1 - 0.95 ** (Math.max(FRAME_60, this.drawDt ?? FRAME_60) / FRAME_60);
    this.drawDt = undefined;
    this.lo = lo < this.lo ? lo : this.lo + (lo - this.lo) * ease;
    this.hi = hi > this.hi ? hi : this.hi + (hi - this.hi) * ease;
    if (this.hi - this.lo < 1e-9) this.hi = this.lo + 1;
    const X = (t) => L + ((t - tStart) / this.window) * pw;
    let Y = (v) => T + (1 - (v - this.lo) / (this.hi - this.lo)) * ph;
    let ticks = null;
    if (this.log) {
      const l0 = Math.log10(Math.max(0.01, Number.isFinite(posMin) ? posMin : 0.01)) - 0.05;
      const l1 = Math.max(Math.log10(Math.max(rawHi, 1e-9)), l0 + 1) + 0.05;
      this.lo = 10 ** l0;
      this.hi = 10 ** l1;
      Y = (v) => T + (1 - (Math.log10(Math.max(v, 1e-6)) - l0) / (l1 - l0)) * ph;
      ticks = [];
      const every = l1 - l0 > 3 ? [1] : [1, 2, 5];
      for (let d = Math.floor(l0); d <= Math.ceil(l1); d++) {
        for (const k of every) {
          const v = k * 10 ** d;
          if (Math.log10(v) >= l0 && Math.log10(v) <= l1) ticks.push(v);
        }
      }
    }

    // Axes and grid.
    ctx.font = '10px ui-monospace, Menlo, Consolas, monospace';
    ctx.textBaseline = 'middle';
    ctx.strokeStyle = '#2a3440';
    ctx.fillStyle = '#8a98a8';
    ctx.lineWidth = 1;
    if (!ticks) ticks = niceTicks(this.lo, this.hi, Math.max(2, Math.floor(ph / 28)));
    ctx.textAlign = 'right';
    for (const v of ticks) {
      const y = Math.round(Y(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(L, y);
      ctx.lineTo(L + pw, y);
      ctx.stroke();
      ctx.fillText(this.format(v), L - 4, y);
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    const tStep = this.window > 12 ? 2 : 1;
    for (let t = Math.ceil(tStart / tStep) * tStep; t <= tEnd; t += tStep) {
      const x = Math.round(X(t)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(x, T + ph);
      ctx.lineTo(x, T + ph + 3);
      ctx.stroke();
      ctx.fillText(`${t.toFixed(0)} s`, x, T + ph + 4);
    }
    // Warm-up: shaded and labelled (left out of the robust range above).
    for (const wu of warm) {
      const xa = Math.max(L, X(wu.t0)), xb = Math.min(L + pw, X(wu.t1));
      if (xb <= xa) continue;
      ctx.fillStyle = 'rgba(255,179,71,0.10)';
      ctx.fillRect(xa, T, xb - xa, ph);
      ctx.fillStyle = '#ffb347';
      ctx.textAlign = 'left';
      ctx.textBaseline = 'bottom';
      if (xb - xa > 40) ctx.fillText('warm-up', xa + 3, T + ph - 2);
    }

    // State transitions: dotted verticals, the state's name at the top of its
    // section if it fits there, else written upright along its line (so that
    // short states — Lift, Squat, Thrust, Flight — stay readable).
    this.marks = this.marks.filter((m, i, a) => m.t >= tStart || (a[i + 1] && a[i + 1].t >= tStart));
    const labels = [];
    let lastVertical = -Infinity;
    for (let i = 0; i < this.marks.length; i++) {
      const m = this.marks[i];
      const x = Math.round(X(Math.max(m.t, tStart))) + 0.5;
      if (m.t >= tStart) {
        ctx.strokeStyle = '#6d7b8b';
        ctx.setLineDash([1, 3]);
        ctx.beginPath();
        ctx.moveTo(x, T - 2);
        ctx.lineTo(x, T + ph);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      const next = this.marks[i + 1];
      const room = (next ? X(next.t) : L + pw) - x;
      const tw = ctx.measureText(m.label).width;
      let mode;
      ctx.fillStyle = '#b9c6d3';
      if (room >= tw + 5) {
        mode = 'top';
        ctx.textAlign = 'left';
        ctx.textBaseline = 'top';
        ctx.fillText(m.label, x + 3, 2);
      } else {
        // Upright along the line, below the legend's row, on a dark backing;
        // a second column if the previous upright label is too close.
        const col = x - lastVertical < 11 ? 1 : 0;
        const cx = x + 2 + col * 11;
        lastVertical = cx;
        mode = 'upright';
        ctx.save();
        ctx.translate(cx, T + 16); // below the legend's row
        ctx.rotate(Math.PI / 2);
        ctx.fillStyle = 'rgba(22,28,35,0.8)';
        ctx.fillRect(-1, -11, tw + 2, 11);
        ctx.fillStyle = '#b9c6d3';
        ctx.textAlign = 'left';
        ctx.textBaseline = 'bottom';
        ctx.fillText(m.label, 0, -1);
        ctx.restore();
      }
      labels.push({ label: m.label, t: m.t, mode });
    }
    // Series.
    ctx.save();
    ctx.beginPath();
    ctx.rect(L, T, pw, ph);
    ctx.clip();
    ctx.lineJoin = 'round';
    // The previous run, faded and dotted, on the same time axis (both start at t = 0).
    const g = this.showGhost ? this.ghost : null;
    if (g) {
      ctx.globalAlpha = 0.4;
      for (let s = 0; s < this.series.length; s++) {
        if (this.hidden.has(s)) continue;
        ctx.strokeStyle = this.series[s].color;
        ctx.lineWidth = 1.2;
        ctx.setLineDash([2, 3]);
        ctx.beginPath();
        let pen = false;
        for (let k = 0; k < g.count; k++) {
          const v = g.y[s][k];
          if (g.t[k] < tStart || g.t[k] > tEnd || !Number.isFinite(v)) {
            pen = false;
            continue;
          }
          const x = X(g.t[k]), y = Y(v);
          if (pen) ctx.lineTo(x, y);
          else ctx.moveTo(x, y);
          pen = true;
        }
        ctx.stroke();
      }
      ctx.globalAlpha = 1;
      ctx.setLineDash([]);
    }
    for (let s = 0; s < this.series.length; s++) {
      if (this.hidden.has(s)) continue;
      const ser = this.series[s];
      ctx.strokeStyle = ser.color;
      ctx.lineWidth = ser.width ?? 1.5;
      ctx.setLineDash(ser.dash ?? []);
      ctx.beginPath();
      let pen = false;
      // Decimate to about one point per pixel column (min/max would be better, this is enough).
      let lastX = -1;
      for (let k = 0; k < n; k++) {
        const i = (first + k) % CAPACITY;
        const t = this.t[i];
        if (t < tStart) continue;
        const v = this.y[s][i];
        if (!Number.isFinite(v)) {
          pen = false;
          continue;
        }
        const x = X(t);
        if (pen && x - lastX < 0.5 && k !== n - 1) continue;
        const y = Y(v);
        if (pen) ctx.lineTo(x, y);
        else ctx.moveTo(x, y);
        pen = true;
        lastX = x;
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.restore();

    // The time cursor (scrubbing or hovering).
    if (this.cursor !== null && this.cursor >= tStart && this.cursor <= tEnd) {
      const x = Math.round(X(this.cursor)) + 0.5;
      ctx.strokeStyle = '#ffd166';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x, T);
      ctx.lineTo(x, T + ph);
      ctx.stroke();
    }
    this.layout.x = { L, pw, tStart, tEnd };

    // Clipped spikes (above the robust range): a red tick at the top.
    let clipped = 0;
    if (Number.isFinite(robustHi)) {
      ctx.fillStyle = '#ff6b6b';
      for (let k = 0; k < n; k++) {
        const i = (first + k) % CAPACITY;
        if (this.t[i] < tStart) continue;
        for (let s = 0; s < this.series.length; s++) {
          if (!this.hidden.has(s) && this.y[s][i] > this.hi) {
            clipped++;
            ctx.fillRect(X(this.t[i]) - 0.5, T, 1.5, 4);
          }
        }
      }
    }

    // Legend, top right inside the plot: the series with data in the window.
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    let x = L + pw - 4;
    const legend = [];
    this.legendNames = [];
    for (let s = this.series.length - 1; s >= 0; s--) {
      if (!hasData[s]) continue;
      const ser = this.series[s];
      const label = ser.name;
      const tw = ctx.measureText(label).width;
      ctx.fillStyle = 'rgba(22,28,35,0.75)';
      ctx.fillRect(x - tw - 20, T + 1, tw + 22, 13);
      ctx.fillStyle = this.hidden.has(s) ? '#56616d' : '#d9e1ea';
      ctx.fillText(label, x, T + 3);
      ctx.strokeStyle = ser.color;
      ctx.lineWidth = 2;
      ctx.setLineDash(ser.dash ?? []);
      ctx.beginPath();
      ctx.moveTo(x - tw - 18, T + 8);
      ctx.lineTo(x - tw - 4, T + 8);
      ctx.stroke();
      ctx.setLineDash([]);
      legend.push({ x: x - tw - 20, y: T + 1, w: tw + 22, h: 13 });
      this.legendNames.unshift(label);
      x -= tw + 26;
    }

    // Horizontal reference lines (m g), their label at the left end, above the
    // line, or below it where the legend is.
    const hlineLabels = [];
    for (const hl of this.hlines) {
      if (hl.y < this.lo || hl.y > this.hi) continue;
      const y = Math.round(Y(hl.y)) + 0.5;
      ctx.strokeStyle = hl.color ?? '#56616d';
      ctx.setLineDash([2, 3]);
      ctx.beginPath();
      ctx.moveTo(L, y);
      ctx.lineTo(L + pw, y);
      ctx.stroke();
      ctx.setLineDash([]);
      const tw = ctx.measureText(hl.label).width;
      let box = { x: L + 3, y: y - 12, w: tw + 2, h: 11 };
      if (legend.some((b) => overlaps(b, box)) || box.y < T) box = { ...box, y: y + 1 };
      ctx.fillStyle = hl.color ?? '#56616d';
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
      ctx.fillText(hl.label, box.x + 1, box.y + 1);
      hlineLabels.push(box);
    }
    this.layout = { legend, hlineLabels, labels, clipped, x: this.layout.x, ghost: !!g };
  }
}

/**
 * Draws the plots that changed. `live` (the simulation running): only the one
 * drawn longest ago, if PLOT_INTERVAL_MS have passed since; otherwise (paused:
 * scrubbing, hovering, zooming) every plot that changed, at once.
 */
export function drawPlots(plots, now, live) {
  if (!live) {
    for (const p of plots) {
      if (p.dirty) {
        p.drawDt = Math.min(500, now - p.drawnAt);
        p.drawnAt = now;
      }
      p.draw();
    }
    return;
  }
  let next = null;
  for (const p of plots) if (p.dirty && now - p.drawnAt >= PLOT_INTERVAL_MS && (!next || p.drawnAt < next.drawnAt)) next = p;
  if (next) {
    next.drawDt = Math.min(500, now - next.drawnAt);
    next.drawnAt = now;
    next.draw();
  }
}

/**
 * The k-th smallest (0-based) of the first n values of `a` (finite numbers),
 * as `a.subarray(0, n).sort()[k]` gives it, in O(n) instead of a sort
 * (Hoare's quickselect; `a` is reordered): the robust range's percentile of
 * up to 16 000 samples, every draw.
 */
export function kthSmallest(a, n, k) {
  let lo = 0, hi = n - 1;
  while (hi > lo) {
    // Median of three as the pivot.
    const mid = (lo + hi) >> 1;
    let x = a[lo], y = a[mid], z = a[hi];
    const pivot = x < y ? (y < z ? y : x < z ? z : x) : x < z ? x : y < z ? z : y;
    let i = lo, j = hi;
    while (i <= j) {
      while (a[i] < pivot) i++;
      while (a[j] > pivot) j--;
      if (i <= j) {
        x = a[i];
        a[i] = a[j];
        a[j] = x;
        i++;
        j--;
      }
    }
    if (k <= j) hi = j;
    else if (k >= i) lo = i;
    else return a[k];
  }
  return a[k];
}

function overlaps(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

/**
 * An angle in (−180°, 180°] unwrapped after the previous unwrapped value `prev`:
 * a jump of more than 270° is a wrap through ±180° and adds a turn. Smaller
 * jumps (the sagittal projection flipping when an arm points sideways, after a
 * fall) are kept as they are, so that they do not pile up turns.
 */
export function unwrapDegrees(prev, deg) {
  if (!Number.isFinite(prev) || !Number.isFinite(deg)) return deg;
  const turns = Math.round(prev / 360);
  let prevRaw = prev - 360 * turns;
  let k = turns;
  if (prevRaw > 180) {
    prevRaw -= 360;
    k++;
  } else if (prevRaw <= -180) {
    prevRaw += 360;
    k--;
  }
  const d = deg - prevRaw;
  if (d < -270) k++;
  else if (d > 270) k--;
  return deg + 360 * k;
}

/** Round tick values covering [lo, hi] with about `count` intervals. */
export function niceTicks(lo, hi, count) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const norm = raw / mag;
  const step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

/** Percentile of the finite values in a ring of samples (copied and sorted: call at HUD rate, not per step). */
export function percentiles(values, count, ps) {
  const a = [];
  for (let i = 0; i < count; i++) if (Number.isFinite(values[i])) a.push(values[i]);
  if (!a.length) return ps.map(() => NaN);
  a.sort((x, y) => x - y);
  return ps.map((p) => a[Math.min(a.length - 1, Math.max(0, Math.round((p / 100) * (a.length - 1))))]);
}

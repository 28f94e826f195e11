// The HUD (time, state, rates) and the explainer panel: what the controller
// is doing in this state, with the paper's equations, and the priority table.

import { $, escapeHtml, fmtErr } from './errors.js';
import { explainState } from './explain.js';
import { percentiles } from './plot.js';

// The DOM is written only where the text changed: a write re-lays out the
// sidebar (style, layout, paint), which cost more per frame than the HUD's
// arithmetic.
const shown = new WeakMap();

/** Sets an element's text, unless it already shows it. */
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets an element's HTML, unless it already shows it (what this module last wrote there). */
function setHtml(el, html) {
  if (shown.get(el) !== html) {
    shown.set(el, html);
    el.innerHTML = html;
  }
}

export function updateHud(app, now, s) {
  const r = app.rate;
  r.frames++;
  if (!Number.isFinite(r.sim0)) {
    r.sim0 = s.time;
    r.wall0 = now;
    r.ctrl0 = s.controlSteps;
    r.frames = 0;
  }
  const wall = (now - r.wall0) / 1000;
  if (wall >= 1) {
    // Real-time factor and frames per wall-clock second; the control rate per
    // simulated second (control steps over simulated time): at 0.1× or paused it
    // still says what the controller runs at, not how fast this machine steps it.
    const sim = s.time - r.sim0;
    r.rtf = sim / wall;
    if (sim >= 0.05) r.hz = (s.controlSteps - r.ctrl0) / sim;
    r.fps = r.frames / wall;
    r.sim0 = s.time;
    r.wall0 = now;
    r.ctrl0 = s.controlSteps;
    r.frames = 0;
  }
  if (now - app.lastHud < 250) return;
  app.lastHud = now;
  setText($('hud-time'), `${s.time.toFixed(2)} s`);
  const rtf = $('hud-rtf');
  if (app.paused) {
    setText(rtf, 'paused');
    rtf.className = 'warn';
  } else {
    setText(rtf, Number.isFinite(r.rtf) ? `${r.rtf.toFixed(2)} (target ${app.speed})` : '–');
    rtf.className = Number.isFinite(r.rtf) && r.rtf < 0.95 * app.speed ? 'bad' : 'good';
  }
  const want = app.status.controlHz;
  setText($('hud-rate'), Number.isFinite(r.hz) ? `${r.hz.toFixed(0)} Hz of sim time (set ${want})` : `set ${want} Hz`);
  if (app.solveCount) {
    const [p50, p95, mx] = percentiles(app.solveRing, app.solveCount, [50, 95, 100]);
    setText($('hud-solve'), `${s.formulation}: ${p50.toFixed(2)} / ${p95.toFixed(2)} / ${mx.toFixed(2)} ms`);
    if (app.ratioCount > 20) {
      const [med] = percentiles(app.ratioRing, app.ratioCount, [50]);
      const names = app.solvePlot.series.map((x) => x.name);
      const el = $('solve-ratio');
      setText(el, `conic/QP = ${med.toFixed(2)}`);
      el.title = `Running median over the last ${app.ratioCount} control steps (outside warm-up) of the per-step ratio ${names[0]} / ${names[1]}`;
    }
  } else {
    setText($('hud-solve'), s.controller ? '–' : 'no controller');
  }
  setText($('hud-fps'), Number.isFinite(r.fps) ? `${r.fps.toFixed(0)} fps, ${(app.stepCostMs * 1000).toFixed(0)} µs/step` : '–');
  const chip = $('state-chip');
  const label = s.fell ? `${s.state} · fallen${s.controller || s.state === 'Passive' ? '' : ' · passive'}` : s.state;
  setText(chip, app.paused ? `${label} (paused)` : label);
  chip.classList.toggle('paused', app.paused);
  chip.classList.toggle('fallen', s.fell);
}

export function updateExplainer(app, s, contacts) {
  setText($('ex-state'), s.state);
  setText($('ex-state-time'), `${s.stateTime.toFixed(2)} s`);
  let text = explainState(s.fell ? 'fallen' : s.state, { armsLocked: app.options?.armsLocked ?? $('opt-arms-locked').checked, gamma: app.options?.gamma });
  if (s.fell && app.fellWhy) text = `${app.fellWhy} ${text}`;
  // (After a fall the page switched the controller off itself: the library's "the controller is off" sentence would only repeat it.)
  if (s.message && !(app.fallHandled && !s.controller)) text = `${text} ${s.message}`;
  setText($('ex-text'), text);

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
  setHtml(tbody, rows.join(''));

  // Contact points: the sole corners one by one (they carry the robot), the
  // rest of the body grouped by geom (any of those touching means a fall).
  const S = app.info.layout.contactStride, cf = app.renderer.cf;
  const pts = app.info.contactPoints;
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
  setHtml($('ex-contacts'), items.join(''));

  let balance;
  if (s.comInSupport === null || s.comInSupport === undefined) {
    balance = '<span class="bad">no support: the robot is in the air or down</span>';
  } else {
    const cls = s.comInSupport ? 'good' : 'bad';
    balance =
      `CoM ground projection <span class="${cls}">${s.comInSupport ? 'inside' : 'outside'}</span> the support polygon ` +
      `(margin ${(s.supportMargin * 100).toFixed(1)} cm) · pelvis height ${s.pelvisHeight.toFixed(3)} m`;
  }
  if (s.controller) {
    const qp = app.options?.formulation === 'qp';
    balance += `<br><span class="k">friction: the controller assumes μ = ${app.muController}; drawn at each contact is its ${qp ? `${app.info.limits.pyramidSides}-sided pyramid (QP, eq. 11, inscribed in the cone)` : 'cone (eq. 9)'}, red where the simulator says the point slips</span>`;
  }
  setHtml($('ex-balance'), balance);
}

/** The plots' text alternatives (aria-label), about once a second. */
export function updatePlotSummaries(app) {
  const set = (id, what, plot, unit, extra = '') => $(id).setAttribute('aria-label', `${what}: ${plot.summary(unit)}${extra}`);
  set('plot-angles', 'Shoulder and torso pitch angles', app.anglePlot, 'deg');
  const ratio = $('solve-ratio');
  set('plot-solve', 'Solve time per control step', app.solvePlot, 'ms', !ratio.hidden && ratio.textContent ? ` Running median ${ratio.textContent}.` : '');
  set('plot-forces', 'Vertical contact forces', app.forcePlot, 'N', ` The weight m g is ${(app.info.model.totalMass * 9.81).toFixed(0)} N.`);
}

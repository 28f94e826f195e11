// "Inspect this step": a drawer that takes the current control step apart,
// priority level by priority level (demo.inspect(), src/world/inspect.rs):
// each level's tasks with their rows, weights, e* and e; its problem's
// variables and rows block by block — which rows of eq. (22) hold the levels
// above, the torque limits, the friction cones (23) or the QP's pyramids
// (11) —, z* and ε; the torques at their limits; each contact's cone margin
// μ f_z − ‖f_t‖. Each level's problem downloads as level_k.json, the JSON
// `ptsc control --dump` writes (demo.levelProblems(), the library's dump code).
//
// Opening it pauses the page (the inspection allocates, and a running step
// would move on under it); Step (the button or the period key) refreshes it.

import { $, escapeHtml, everyFrame, fmtErr, guarded } from './errors.js';
import { Overlay } from './help.js';

const norm = (v) => Math.sqrt(v.reduce((a, x) => a + x * x, 0));
const num = (x, d = 2) => (x === null || x === undefined ? '–' : Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(1) : x.toFixed(d));

/** The row blocks of a level, consecutive friction / pyramid blocks folded into one line. */
function foldBlocks(blocks) {
  const out = [];
  for (const b of blocks) {
    const last = out.at(-1);
    if (last && (b.role === 'friction' || b.role === 'pyramid') && last.role === b.role) {
      last.end = b.end;
      last.count++;
    } else out.push({ ...b, count: 1 });
  }
  return out;
}

export class Inspector extends Overlay {
  constructor(app) {
    super();
    this.app = app;
    this.urls = [];
    this.shownStep = -1;
    const btn = document.createElement('button');
    btn.id = 'btn-inspect';
    btn.dataset.needsModule = '';
    btn.title = 'Pause and take this control step apart: every priority level, its problem and its solution (key I)';
    btn.textContent = 'Inspect step';
    btn.addEventListener('click', () => this.toggle());
    $('btn-step').after(btn);

    const el = document.createElement('aside');
    el.id = 'inspect';
    el.className = 'inspect-drawer';
    el.hidden = true;
    el.setAttribute('aria-label', 'Inspect this control step');
    el.innerHTML = `<header><h2>This control step</h2><span id="inspect-when" class="hint"></span>
      <button id="inspect-step" title="One control step, then inspect it (period key)">Step</button>
      <button class="inspect-close" aria-label="Close the inspector">×</button></header>
      <div id="inspect-body"></div>`;
    document.body.append(el);
    this.el = el;
    el.querySelector('.inspect-close').addEventListener('click', () => this.close());
    $('inspect-step').addEventListener('click', () => app.singleStep());
    everyFrame(() => {
      if (!this.open) return;
      const s = app.status;
      if (!s) return;
      // Refreshed while paused when a Step moved on; left as it is while running.
      $('inspect-when').textContent = app.paused ? `t = ${s.time.toFixed(3)} s, ${s.state}` : `running: pause (or Step) to inspect; showing t = ${this.data?.time.toFixed(3) ?? '–'} s`;
      if (app.paused && s.controlSteps !== this.shownStep) this.render();
    });
  }

  show() {
    if (!this.app.paused) this.app.setPaused(true);
    this.el.hidden = false;
    this.render();
  }

  render() {
    const app = this.app;
    this.shownStep = app.status?.controlSteps ?? -1;
    const data = guarded('Inspect', () => app.demo.inspect());
    const problems = guarded('Inspect', () => app.demo.levelProblems()) ?? [];
    this.data = data;
    this.problems = problems;
    for (const u of this.urls) URL.revokeObjectURL(u);
    this.urls = [];
    const body = $('inspect-body');
    if (!data) {
      body.innerHTML = '<p class="muted">No control step to inspect: the controller is off (a passive robot) or has not run yet.</p>';
      return;
    }
    const parts = [];
    parts.push(`<p class="inspect-summary">${escapeHtml(data.formulation === 'qp' ? 'QP, eqs. (10)–(12)' : 'Conic, eqs. (20)–(23)')} · status ${escapeHtml(data.status)} · μ_ctrl = ${data.mu}` +
      `${data.formulation === 'qp' ? ` (${data.pyramidSides}-sided pyramids)` : ''} · ${data.levels.length} levels, solved in order; each holds the ones above (eq. 22).</p>`);
    for (const [k, lvl] of data.levels.entries()) {
      const url = problems[k] ? URL.createObjectURL(new Blob([problems[k]], { type: 'application/json' })) : null;
      if (url) this.urls.push(url);
      const how = lvl.skipped
        ? '<span class="muted" title="Exact at the previous step: not solved now, held at zero error by the next level, whose solve proves it. Its problem below is the one it last solved.">exact, held (not solved this step)</span>'
        : `${escapeHtml(lvl.status)}, ${lvl.iterations} it, ${escapeHtml(lvl.solver)}, ${num(lvl.solveMs, 3)} ms`;
      const tasks = lvl.tasks.map((t) => {
        const w = [...new Set(t.weights.map((x) => num(x)))].join(' / ');
        return `<tr><td>${escapeHtml(t.name)}</td><td>${t.rows}</td><td>${w}</td><td>${fmtErr(norm(t.eStar))}</td><td>${fmtErr(norm(t.error))}</td></tr>`;
      }).join('');
      const vars = lvl.variableBlocks.map(([n, c]) => `${escapeHtml(n)} ${c}`).join(' + ');
      const rows = foldBlocks(lvl.rowBlocks).map((b) => {
        const held = b.role === 'hold' && b.index ? data.levels[b.index - 1] : null;
        const eps = held ? ` (ε = ${fmtErr(held.holdEpsilon)})` : '';
        const what = b.count > 1 ? `${b.count} × ${b.cone}(${(b.end - b.start) / b.count}): ${b.meaning.replace(/, point \d+$/, ', one per support point')}` : `${b.cone}: ${b.meaning}${eps}`;
        return `<tr class="role-${b.role}" data-role="${b.role}" data-index="${b.index ?? ''}" data-start="${b.start}" data-end="${b.end}" data-count="${b.count}"><td>${b.start}–${b.end - 1}</td><td>${escapeHtml(what)}</td></tr>`;
      }).join('');
      parts.push(`<section class="inspect-level" data-priority="${lvl.priority}" data-variables="${lvl.variables}" data-constraints="${lvl.constraints}" data-skipped="${lvl.skipped}">
        <h3>Level ${lvl.priority} <span class="hint">${how}</span></h3>
        <table class="inspect-tasks"><thead><tr><th>task</th><th>rows</th><th>W</th><th title="Its errors at this level's own optimum: what eq. (22) holds the levels below to">‖e*‖</th><th title="Its errors after the whole stack was solved (within ε of e*)">‖e‖</th></tr></thead><tbody>${tasks}</tbody></table>
        <p class="inspect-z">z* = ‖W e*‖ = <b>${fmtErr(lvl.zStar)}</b> · ε = ${fmtErr(lvl.holdEpsilon)} <span class="hint">(how far the levels below may move it, weighted task-rate units)</span></p>
        <p>${lvl.variables} variables (${vars}) · ${lvl.constraints} rows${url ? ` · <a class="dump" download="level_${k + 1}.json" href="${url}" title="This level's problem in Clarabel's standard form with its solution, as ptsc control --dump writes it">level_${k + 1}.json</a>` : ''}</p>
        <table class="inspect-rows"><tbody>${rows}</tbody></table>
      </section>`);
    }
    const limited = data.torques.filter((t) => t.atLimit);
    parts.push(`<section class="inspect-torques"><h3>Torques <span class="hint">${limited.length} of ${data.torques.length} at a limit</span></h3>` +
      (limited.length
        ? `<table><tbody>${limited.map((t) => `<tr class="at-limit"><td>${escapeHtml(t.name)}</td><td>${num(t.tau, 1)} N·m</td><td>limits ${num(t.lower, 0)} … ${num(t.upper, 0)}</td></tr>`).join('')}</tbody></table>`
        : '<p class="muted">none: every τ is inside its limits</p>') +
      `<details><summary>all ${data.torques.length}</summary><table><tbody>${data.torques.map((t) => `<tr${t.atLimit ? ' class="at-limit"' : ''}><td>${escapeHtml(t.name)}</td><td>${num(t.tau, 1)}</td><td>${num(t.lower, 0)} … ${num(t.upper, 0)}</td></tr>`).join('')}</tbody></table></details></section>`);
    const pyr = data.formulation === 'qp';
    parts.push(`<section class="inspect-contacts"><h3>Planned contact forces <span class="hint">cone margin μ f_z − ‖f_t‖ (N), ≥ 0 inside the cone (eq. 23)${pyr ? '; the QP keeps the pyramid’s margin ≥ 0 (eq. 11)' : ''}</span></h3>
      <table><thead><tr><th>point</th><th>f_x, f_y, f_z (N)</th><th>margin</th>${pyr ? '<th>pyramid</th>' : ''}</tr></thead><tbody>${data.contacts.map((c) => c.inSupport
        ? `<tr class="contact" data-margin="${c.coneMargin}"><td>${escapeHtml(c.name)}</td><td>${c.force.map((x) => x.toFixed(1)).join(', ')}</td><td class="${c.coneMargin < -1e-6 * Math.max(1, Math.abs(c.force[2])) ? 'bad' : ''}">${c.coneMargin.toFixed(2)}</td>${pyr ? `<td>${num(c.pyramidMargin)}</td>` : ''}</tr>`
        : `<tr class="off"><td>${escapeHtml(c.name)}</td><td colspan="${pyr ? 3 : 2}">not in support (no force)</td></tr>`).join('')}</tbody></table></section>`);
    body.innerHTML = parts.join('');
  }
}

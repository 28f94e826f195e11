// "Edit the controller live": sliders for the library's live-edit options
// (comGain, angularMomentumGain, poseWeight, armWeight, gamma: the options
// table, src/world/options.rs), per-task weights (taskWeights) and the task
// order of each behavior stack (stackLevels: move a task up or down a level).
// Each edit goes through demo.setOption and applies at the next control step
// without a reset; the explainer says what changed (#ex-edits).

import { $, escapeHtml } from './errors.js';
import { setOption } from './controls.js';

// The sliders: option, label, range, and what it changes (with the paper's equation).
const SLIDERS = [
  { option: 'comGain', label: 'CoM gains ×', min: 0, max: 4, step: 0.1, what: (v) => `CoM gains ×${v}: k_p × ${v}, k_d × ${Math.sqrt(v).toFixed(2)} (the same damping ratio) in the linear momentum task, eq. (26)` },
  { option: 'angularMomentumGain', label: 'k_G damping ×', min: 0, max: 4, step: 0.1, what: (v) => `angular-momentum damping k_d ×${v}, eq. (27)` },
  { option: 'poseWeight', label: 'pose weight ×', min: 0, max: 4, step: 0.1, what: (v) => `pose task weights W ×${v} on the legs and trunk (eq. 16)` },
  { option: 'armWeight', label: 'arm weight ×', min: 0, max: 4, step: 0.1, what: (v) => `pose task weights W ×${v} on the arms (eq. 16): ${v < 1 ? 'freer' : 'stiffer'} arms` },
  { option: 'gamma', label: 'kick γ', min: 0, max: 2, step: 0.05, what: (v) => `the kick's γ = ${v} in k_G = [0, γ I_yy θ̇_d, 0] (Fig. 6)` },
];

export class LivePanel {
  constructor(app) {
    this.app = app;
    this.defaults = Object.fromEntries(SLIDERS.map((s) => [s.option, app.linkBaseline?.options?.[s.option] ?? app.demo.options()[s.option]]));
    const panel = document.createElement('details');
    panel.className = 'panel live-panel';
    panel.id = 'live';
    panel.innerHTML = `<summary>Edit the controller live</summary>
      <div class="live">
        <p class="hint">Applied at the next control step, without a reset: the behavior goes on.</p>
        ${SLIDERS.map((s) => `<label class="slider">${escapeHtml(s.label)} <input type="range" id="live-${s.option}" data-option="${s.option}" data-type="number" min="${s.min}" max="${s.max}" step="${s.step}"> <output id="live-${s.option}-value"></output></label>`).join('')}
        <h3>Priority levels <span class="hint">(move a task up or down a level; each level holds the ones above, eq. 22)</span></h3>
        <label>Stack <select id="live-stack"></select> <span id="live-stack-active" class="hint"></span></label>
        <table id="live-levels" class="levels"><tbody></tbody></table>
        <div class="buttons"><button id="live-restore" title="Every live edit back to the behaviors' own values">Restore all</button></div>
      </div>`;
    // After the Controls panel (the sidebar's first).
    document.querySelector('.sidebar .panel').after(panel);
    const ex = document.createElement('p');
    ex.id = 'ex-edits';
    ex.className = 'ex-edits';
    ex.hidden = true;
    $('ex-text').after(ex);
    for (const s of SLIDERS) {
      const el = $(`live-${s.option}`);
      el.addEventListener('input', () => ($(`live-${s.option}-value`).textContent = el.value));
      el.addEventListener('change', () => this.set(el, s.option, Number(el.value)));
    }
    $('live-stack').addEventListener('change', () => this.renderLevels());
    $('live-restore').addEventListener('click', () => {
      for (const s of SLIDERS) this.set($(`live-${s.option}`), s.option, this.defaults[s.option], false);
      this.set(null, 'taskWeights', {}, false);
      this.set(null, 'stackLevels', {});
    });
    $('live-levels').addEventListener('click', (e) => {
      const b = e.target.closest('button[data-move]');
      if (b) this.move(b.dataset.task, Number(b.dataset.move));
    });
    $('live-levels').addEventListener('change', (e) => {
      const el = e.target.closest('input[data-weight]');
      if (!el) return;
      const w = { ...this.app.demo.options().taskWeights };
      const v = Number(el.value);
      if (v === 1) delete w[el.dataset.weight];
      else w[el.dataset.weight] = v;
      this.set(el, 'taskWeights', w);
    });
    panel.addEventListener('toggle', () => panel.open && this.refresh());
    // The stack in use changes with the state (kick, flight): shown about once a second.
    setInterval(() => panel.open && this.showActive(), 1000);
    this.refresh();
  }

  /** Sets a live-edit option (an element's or a record) and says on the page what changed. */
  set(el, name, value, refresh = true) {
    const app = this.app;
    if (el && el.dataset.option) setOption(app, el, name, value);
    else {
      try {
        app.demo.setOption(name, value);
        app.onOptionChanged(name);
      } catch (e) {
        app.note(`Not applied: ${e.message ?? e}`, 'warn', 6000);
      }
    }
    if (refresh) this.refresh();
    app.updateLink?.();
    const t = app.demo.time;
    app.note(`Edited live at t = ${t.toFixed(3)} s, applied from the next control step: ${this.describe().join('; ') || 'back to the behaviors’ own values'}.`, 'info', 5000);
  }

  /** The edits in force, one sentence each (the explainer's #ex-edits). */
  describe() {
    const o = this.app.demo.options();
    const out = [];
    for (const s of SLIDERS) if (o[s.option] !== this.defaults[s.option]) out.push(s.what(o[s.option]));
    for (const [task, w] of Object.entries(o.taskWeights)) out.push(`${task}'s weights ×${w} against the other tasks of its level (W, eq. 16)`);
    const st = this.app.demo.stacks();
    for (const [name, levels] of Object.entries(o.stackLevels)) {
      const moved = levels.map((l, k) => `(${k + 1}) ${l.join(', ')}`).join(' ');
      const preset = st?.presets[name]?.map((l, k) => `(${k + 1}) ${l.join(', ')}`).join(' ');
      out.push(`the ${name} stack reordered: ${moved}, instead of ${preset}`);
    }
    return out;
  }

  refresh() {
    const o = this.app.demo.options();
    for (const s of SLIDERS) {
      $(`live-${s.option}`).value = String(o[s.option]);
      $(`live-${s.option}-value`).textContent = String(o[s.option]);
    }
    const st = this.app.demo.stacks();
    const sel = $('live-stack');
    if (st && !sel.options.length) for (const name of Object.keys(st.stacks)) sel.add(new Option(name, name));
    if (st && !this.chosen) {
      sel.value = st.active;
      this.chosen = true;
    }
    this.renderLevels();
    const lines = this.describe();
    const ex = $('ex-edits');
    ex.hidden = !lines.length;
    ex.textContent = lines.length ? `Edited live: ${lines.join('; ')}.` : '';
  }

  showActive() {
    const st = this.app.demo.stacks();
    $('live-stack-active').textContent = st ? `(in use now: ${st.active})` : '(no controller)';
  }

  renderLevels() {
    const st = this.app.demo.stacks();
    const tbody = $('live-levels').tBodies[0];
    this.showActive();
    if (!st) {
      tbody.innerHTML = '<tr><td class="muted">no controller</td></tr>';
      return;
    }
    const name = $('live-stack').value || st.active;
    const levels = st.stacks[name];
    const weights = this.app.demo.options().taskWeights;
    tbody.innerHTML = levels.map((l, k) => `<tr data-level="${k + 1}"><td class="prio">${k + 1}</td><td>${l.map((t) =>
      `<div class="live-task" data-task="${escapeHtml(t)}"><button data-move="-1" data-task="${escapeHtml(t)}" title="Up a level (a higher priority)" aria-label="Move ${escapeHtml(t)} up a level">↑</button><button data-move="1" data-task="${escapeHtml(t)}" title="Down a level (a lower priority)" aria-label="Move ${escapeHtml(t)} down a level">↓</button> ${escapeHtml(t)}` +
      ` <label class="inline" title="Scale of this task's weights, against the other tasks of its level">W× <input type="number" data-weight="${escapeHtml(t)}" min="0" max="10" step="0.1" value="${weights[t] ?? 1}" aria-label="Weight scale of ${escapeHtml(t)}"></label></div>`).join('')}</td></tr>`).join('');
  }

  /** Moves `task` of the shown stack one level up (dir −1) or down (+1): into the next level, or a new one past the end. */
  move(task, dir) {
    const st = this.app.demo.stacks();
    const name = $('live-stack').value;
    const levels = st.stacks[name].map((l) => [...l]);
    const k = levels.findIndex((l) => l.includes(task));
    if (k < 0) return;
    levels[k] = levels[k].filter((t) => t !== task);
    const to = k + dir;
    if (to < 0) levels.unshift([task]);
    else if (to >= levels.length) levels.push([task]);
    else levels[to].push(task);
    const next = levels.filter((l) => l.length);
    const edits = { ...this.app.demo.options().stackLevels };
    if (JSON.stringify(next) === JSON.stringify(st.presets[name])) delete edits[name];
    else edits[name] = next;
    this.set(null, 'stackLevels', edits);
  }
}

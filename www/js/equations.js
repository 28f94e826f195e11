// "Equations": the paper's equations that the explainer names for the
// current state ("eq. (26)", "eqs. (20)–(23)" in explain.js's text), rendered
// with the vendored KaTeX (www/vendor/katex, loaded when the panel is first
// opened: no cost at page load, no network), the terms the state drives
// highlighted; a glossary of the page's words and a link to the paper.
//
// The forms are the ones the library implements (src/control/: conic.rs,
// qp.rs, hold.rs; src/behavior/ for (24)–(27)), in the paper's numbering.

import { $, escapeHtml, everyFrame } from './errors.js';
import { explainState } from './explain.js';

// \hl{key}{...} marks a term; it is coloured when the state lists `key`.
const EQUATIONS = {
  2: { what: 'Floating-base dynamics with the support forces', tex: 'H(q)\\,\\ddot q + C(q,\\dot q)\\,\\dot q + G(q) = S_a^{\\top}\\tau + J_{sp}^{\\top} F_{sp}' },
  9: { what: 'Friction cone at a contact point (the controller’s μ)', tex: '\\sqrt{f_x^2 + f_y^2} \\le \\mu\\, f_z' },
  10: { what: 'QP baseline: one level’s objective over (q̈, τ, f)', tex: '\\min_{\\ddot q,\\,\\tau,\\,f}\\ \\tfrac12 \\left\\| W\\,(A\\ddot q + \\dot A\\dot q - \\dot r_c) \\right\\|^2 \\quad\\text{s.t. (2), (11), (12)}' },
  11: { what: 'The QP’s N-sided pyramid inscribed in the cone', tex: 'n_s \\cdot (f_x, f_y) \\le \\mu \\cos(\\pi/N)\\, f_z, \\quad s = 1, \\dots, N' },
  12: { what: 'Support feet do not accelerate', tex: 'J_s\\,\\ddot q + \\dot J_s\\,\\dot q = 0' },
  13: { what: 'Centroidal momentum', tex: 'h_G = \\begin{bmatrix} \\hl{k}{k_G} \\\\ \\hl{l}{l_G} \\end{bmatrix} = A_G(q)\\,\\dot q' },
  14: { what: 'Task error', tex: 'e = \\dot r_c - (A\\ddot q + \\dot A\\dot q)' },
  16: { what: 'Weighted error of a level', tex: '\\| W e \\|, \\quad W = \\operatorname{diag}(w_1, \\dots, w_m)' },
  17: { what: 'Error as a function of τ and F_sp (q̈ eliminated with H⁻¹)', tex: 'e = b_t - \\Lambda_{t\\tau}^{-1}\\tau - \\Lambda_{ts}^{-1} F_{sp}, \\quad b_t = \\dot r_c - \\dot A\\dot q + A H^{-1}(C\\dot q + G)' },
  18: { what: '', tex: '\\Lambda_{t\\tau}^{-1} = A H^{-1} S_a^{\\top}' },
  19: { what: '', tex: '\\Lambda_{ts}^{-1} = A H^{-1} J_{sp}^{\\top}' },
  20: { what: 'Conic level k: a linear objective', tex: '\\min_{\\tau,\\,F_{sp},\\,z}\\ z' },
  21: { what: 'The level’s own cone', tex: '\\left\\| W_k\\, e_k \\right\\| \\le z' },
  22: { what: 'The levels above held (the paper: exactly; here within ε_j of their own optimum)', tex: '\\hl{hold}{\\left\\| W_j\\,(e_j - e_j^{*}) \\right\\| \\le \\varepsilon_j}, \\quad j < k' },
  23: { what: 'Friction cone per contact point, about world z', tex: '\\left\\| (f_x, f_y) \\right\\| \\le \\hl{mu}{\\mu}\\, f_z' },
  24: { what: 'Foot orientation PD', tex: '\\dot\\omega_{des} = \\hl{foot}{\\dot\\omega_d + K_d(\\omega_d - \\omega) + K_p \\log(R_d R^{\\top})}' },
  25: { what: 'Foot position PD', tex: '\\ddot p_{des} = \\hl{foot}{\\ddot p_d + K_d(\\dot p_d - \\dot p) + K_p(p_d - p)}' },
  26: { what: 'Linear momentum: the CoM PD', tex: '\\dot l_{G,des} = m\\left(\\hl{acc}{\\ddot r_{G,d}} + K_d(\\hl{vel}{\\dot r_{G,d}} - \\dot r_G) + K_p(\\hl{pos}{r_{G,d}} - r_G)\\right)' },
  27: { what: 'Angular momentum: damping to k_G,d', tex: '\\dot k_{G,des} = \\dot k_{G,d} + K_d(\\hl{kgd}{k_{G,d}} - k_G), \\quad \\hl{gamma}{k_{G,d} = [\\,0,\\ \\gamma I_{yy,0}\\dot\\theta_d,\\ 0\\,]^{\\top}\\ \\text{(kick)}}' },
};

// What each state drives, by explain.js's state keys: the terms coloured.
const ACTIVE = {
  balance: ['pos', 'kgd', 'hold', 'mu'],
  shift: ['pos', 'vel', 'acc', 'mu'],
  lift: ['foot'],
  kick: ['gamma', 'kgd', 'foot'],
  retract: ['foot'],
  return: ['foot'],
  lower: ['foot'],
  squat: ['pos', 'vel', 'acc', 'k', 'l'],
  thrust: ['pos', 'vel', 'k', 'l', 'mu'],
  flight: ['foot'],
  land: ['pos', 'mu'],
};

// The page's words, briefly.
const GLOSSARY = [
  ['exact, held', 'a level whose error was zero (within its ε) at the previous step is not solved again: the next level holds it at zero error (eq. 22) and its solve proves it.'],
  ['it (iterations)', 'interior-point iterations of a level’s solve; a few per level when warm-started from the previous step.'],
  ['error units', 'a task’s ‖e‖ is in its rate units: m/s² for positions, rad/s² for orientations and joints, N and N·m for the momentum rates l̇_G and k̇_G (eq. 13).'],
  ['z*, e*, ε', 'z* = ‖W e*‖ is a level’s optimum; e* its errors there, which eq. (22) holds every lower level to, within ε.'],
  ['μ_ctrl, μ_sim', 'the friction coefficient the controller assumes (its cones, eq. 23) and the one of the simulated ground; on the slippery patch μ_sim < μ_ctrl.'],
  ['support polygon, CoP', 'the convex hull of the sole points in contact; the centre of pressure is where the resultant vertical force acts, always inside it.'],
  ['warm-up', 'the solvers’ first steps after a reset or a change of controller (and the first seconds after the page loads) are slow: shaded in Fig. 7 and left out of its scale.'],
  ['conic vs QP', 'the paper’s conic levels use exact friction cones and the error norm (eqs. 20–23); the QP baseline squares the error and inscribes a pyramid in each cone (eqs. 10–12).'],
];

export const PAPER = 'P. M. Wensing and D. E. Orin, “Generation of dynamic humanoid behaviors through task-space control with conic optimization,” IEEE ICRA 2013';
const PAPER_LINK = `https://scholar.google.com/scholar?q=${encodeURIComponent('Wensing Orin Generation of dynamic humanoid behaviors through task-space control with conic optimization')}`;

/** The equation numbers a text names: "eq. (26)", "eqs. (20)–(23)", "(24)–(25)" (ranges expanded). */
export function equationsNamed(text) {
  const out = new Set();
  for (const m of text.matchAll(/eqs?\.\s*\((\d+)\)(?:\s*[–-]\s*\((\d+)\))?/g)) {
    const a = Number(m[1]), b = m[2] ? Number(m[2]) : a;
    for (let k = a; k <= Math.min(b, a + 10); k++) out.add(k);
  }
  for (const m of text.matchAll(/(?<!eqs?\.\s*)\((\d+)\)\s*[–-]\s*\((\d+)\)/g)) {
    for (let k = Number(m[1]); k <= Math.min(Number(m[2]), Number(m[1]) + 10); k++) out.add(k);
  }
  return [...out].filter((k) => EQUATIONS[k]).sort((x, y) => x - y);
}

/** The LaTeX of equation k with the terms of `active` coloured. */
export function texFor(k, active) {
  return expandHighlights(EQUATIONS[k].tex, active);
}

function expandHighlights(tex, active) {
  // \hl{key}{body}, with balanced braces in body.
  let out = '';
  let i = 0;
  for (;;) {
    const j = tex.indexOf('\\hl{', i);
    if (j < 0) return out + tex.slice(i);
    out += tex.slice(i, j);
    const keyEnd = tex.indexOf('}', j + 4);
    const key = tex.slice(j + 4, keyEnd);
    let depth = 0, k = keyEnd + 1;
    const start = k + 1;
    for (; k < tex.length; k++) {
      if (tex[k] === '{') depth++;
      else if (tex[k] === '}' && --depth === 0) break;
    }
    const body = expandHighlights(tex.slice(start, k), active);
    out += active.includes(key) ? `\\textcolor{#ffb347}{${body}}` : body;
    i = k + 1;
  }
}

let katexLoading = null;
/** Loads the vendored KaTeX (script and style) once. */
function loadKatex() {
  katexLoading ??= new Promise((resolve, reject) => {
    const css = document.createElement('link');
    css.rel = 'stylesheet';
    css.href = 'vendor/katex/katex.min.css';
    document.head.append(css);
    const s = document.createElement('script');
    s.src = 'vendor/katex/katex.min.js';
    s.onload = () => resolve(window.katex);
    s.onerror = () => reject(new Error('could not load www/vendor/katex/katex.min.js'));
    document.head.append(s);
  });
  return katexLoading;
}

export class EquationsPanel {
  constructor(app) {
    this.app = app;
    this.key = null;
    const el = document.createElement('details');
    el.id = 'equations';
    el.className = 'equations';
    el.innerHTML = `<summary>Equations of this state <span class="hint">(the ones named above; highlighted: what this state drives)</span></summary>
      <div id="eq-body" class="eq-body" aria-live="polite"></div>
      <details class="glossary"><summary>Glossary</summary><dl>${GLOSSARY.map(([t, d]) => `<dt>${escapeHtml(t)}</dt><dd>${escapeHtml(d)}</dd>`).join('')}</dl></details>
      <p class="paper">After ${escapeHtml(PAPER)}: <a href="${PAPER_LINK}" target="_blank" rel="noopener noreferrer">find the paper</a>. Equation numbers are the paper’s.</p>`;
    $('ex-text').after(el);
    this.el = el;
    el.addEventListener('toggle', () => el.open && this.update(true));
    everyFrame(() => el.open && this.update(false));
  }

  /** The state key explain.js uses, and its text (with the arms' variant). */
  stateText() {
    const s = this.app.status;
    const name = s ? (s.fell ? 'fallen' : s.state) : 'balance';
    const armsLocked = !!this.app.options?.armsLocked;
    const gamma = this.app.options?.gamma;
    return { key: `${name}|${armsLocked}|${gamma}`, state: name.toLowerCase(), text: explainState(name, { armsLocked, gamma }) };
  }

  async update(force) {
    const { key, state, text } = this.stateText();
    if (!force && key === this.key) return;
    this.key = key;
    const body = $('eq-body');
    let katex;
    try {
      katex = await loadKatex();
    } catch (e) {
      body.textContent = e.message;
      return;
    }
    if (key !== this.key) return; // the state moved on while KaTeX loaded
    body.dataset.state = key;
    const active = ACTIVE[state] ?? [];
    const named = equationsNamed(text);
    body.innerHTML = named.length ? '' : '<p class="muted">The explainer names no equation in this state.</p>';
    for (const k of named) {
      const row = document.createElement('div');
      row.className = 'eq';
      row.dataset.eq = String(k);
      const tex = texFor(k, active);
      row.dataset.active = String(tex.includes('\\textcolor'));
      const math = document.createElement('div');
      math.className = 'eq-math';
      katex.render(tex, math, { displayMode: true, throwOnError: false, output: 'html' });
      const label = document.createElement('div');
      label.className = 'eq-label';
      label.textContent = `(${k})${EQUATIONS[k].what ? ` ${EQUATIONS[k].what}` : ''}`;
      row.append(label, math);
      body.append(row);
    }
  }
}

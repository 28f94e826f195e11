// The controls panel: every [data-option] element bound to its Demo option,
// the buttons, the view toggles and the keyboard.

import { $, guarded, showError } from './errors.js';
import { PAGE_KEYS, VIEW_KEYS, CAMERA_PRESETS, cameraPreset, dispatchKey } from './shortcuts.js';

// Every control with a data-option attribute is bound to the Demo option of
// that name (`DemoOptions` in pkg/ptsc.d.ts): a checkbox gives a boolean, a
// number input (or a select of numbers, data-type="number") a number, the rest
// a string. Adding a control for an option needs only its element in index.html.
export const optionControls = () => [...document.querySelectorAll('[data-option]')];

export function controlValue(el) {
  if (el.type === 'checkbox') return el.checked;
  if (el.type === 'number' || el.dataset.type === 'number') return Number(el.value);
  return el.value;
}

export function readOptions() {
  return Object.fromEntries(optionControls().map((el) => [el.dataset.option, controlValue(el)]));
}


export function bindControls(app) {
  const caps = app.info.capabilities;
  for (const btn of document.querySelectorAll('button.behavior')) {
    const name = btn.dataset.behavior;
    if (!caps.behaviors.includes(name)) {
      btn.classList.add('unavailable');
      btn.title += ' — not available in this build';
    }
    btn.addEventListener('click', () => app.trigger(name));
  }
  $('btn-pause').addEventListener('click', () => app.setPaused(!app.paused));
  $('btn-step').addEventListener('click', () => app.singleStep());
  $('btn-reset').addEventListener('click', () => app.reset());
  $('btn-push').addEventListener('click', () => app.pushTorso());
  $('opt-speed').addEventListener('change', (e) => (app.speed = Number(e.target.value)));
  // Bounds the library defines (friction coefficients 0..maxFriction).
  const maxMu = app.info.limits.maxFriction;
  $('opt-mu-slippery').min = '0';
  $('opt-mu-slippery').max = String(maxMu);
  $('opt-mu-slippery').title = `Friction coefficient of the slippery patch in the simulator, 0–${maxMu} (the library's range); the controller keeps assuming its own μ. Changing it resets only on the slippery terrain.`;
  $('legend-sides').textContent = String(app.info.limits.pyramidSides);
  // Set by the user (not by Compare): "QP on it too" is then left as they chose.
  let denseChosen = false;
  for (const el of optionControls()) {
    const name = el.dataset.option;
    el.addEventListener('change', () => {
      if (name === 'denseEqualityRows') denseChosen = true;
      setOption(app, el, name, controlValue(el));
      // Compare: both formulations on one solver by default (the applied conic
      // solve is unchanged; only the shadow QP moves to the dense solver).
      if (name === 'compare' && el.checked && !denseChosen && app.options.solver === 'dense' && app.options.formulation === 'conic' && !app.options.denseEqualityRows) {
        $('opt-dense-qp').checked = true;
        setOption(app, $('opt-dense-qp'), 'denseEqualityRows', true);
      }
    });
  }
  const toggle = (id, key) => $(id).addEventListener('change', (e) => (app.renderer.show[key] = e.target.checked));
  toggle('show-cones', 'cones');
  toggle('show-forces', 'forces');
  toggle('show-support', 'support');
  toggle('show-com', 'com');
  toggle('show-cop', 'cop');
  toggle('show-shadow', 'shadow');
  $('show-follow').addEventListener('change', (e) => (app.camera.follow = e.target.checked));
  // The camera presets' buttons, from the table the keys 1–3 use.
  Object.entries(CAMERA_PRESETS).forEach(([name, p], k) => {
    const b = document.createElement('button');
    b.id = `camera-${name}`;
    b.textContent = name;
    b.title = `${p.what} (key ${k + 1})`;
    b.addEventListener('click', () => cameraPreset(app, name));
    $('camera-presets').append(' ', b);
  });
  $('solve-log').addEventListener('change', (e) => app.solvePlot.setLog(e.target.checked));
  // Keyboard: the camera keys on the focused 3D view, the page keys anywhere
  // but in a field (the table in shortcuts.js, which the help overlay lists).
  app.canvas.addEventListener('keydown', (e) => {
    if (dispatchKey(VIEW_KEYS, app, e)) {
      e.preventDefault();
      e.stopPropagation();
    }
  });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (dispatchKey(PAGE_KEYS, app, e) && e.key === ' ') e.preventDefault();
  });
}

/** Sets one option from its control; a refused value is put back in the control, with the reason on the page. */
export function setOption(app, el, name, value) {
  // Arms locked rebuilds the controller, which would abort a running behavior
  // (mid-flight: a fall). Applied when the robot is back in Balance.
  const s = app.status;
  if (name === 'armsLocked' && s && !s.fell && s.state !== 'Balance') {
    app.pendingArms = value;
    app.note(`Arms ${value ? 'locked' : 'free'}: applied when the robot is back in Balance (now in ${s.state}; changing it rebuilds the controller, which would abort the ${s.behavior}).`, 'info');
    return;
  }
  if (name === 'armsLocked') app.pendingArms = null;
  let didReset;
  try {
    didReset = app.demo.setOption(name, value);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    const current = app.demo.options()[name];
    if (el.type === 'checkbox') el.checked = !!current;
    else el.value = String(current);
    showError(`Option ${name}`, `${msg} — kept ${JSON.stringify(current)}`);
    el.setAttribute('aria-invalid', 'true');
    setTimeout(() => el.removeAttribute('aria-invalid'), 4000);
    return;
  }
  el.removeAttribute('aria-invalid');
  if (didReset) app.onReset();
  else app.onOptionChanged(name);
}

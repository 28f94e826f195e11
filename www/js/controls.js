// The controls panel: every [data-option] element bound to its Demo option,
// the buttons, the view toggles and the keyboard.

import { $, guarded } from './errors.js';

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
  for (const el of optionControls()) {
    const name = el.dataset.option;
    el.addEventListener('change', () => {
      const didReset = guarded(`Option ${name}`, () => app.demo.setOption(name, controlValue(el)));
      if (didReset) app.onReset();
      else app.info = app.demo.info(); // the control period may have changed
    });
  }
  const toggle = (id, key) => $(id).addEventListener('change', (e) => (app.renderer.show[key] = e.target.checked));
  toggle('show-cones', 'cones');
  toggle('show-forces', 'forces');
  toggle('show-support', 'support');
  toggle('show-com', 'com');
  $('show-follow').addEventListener('change', (e) => (app.camera.follow = e.target.checked));
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    const k = e.key.toLowerCase();
    if (k === ' ') {
      e.preventDefault();
      app.setPaused(!app.paused);
    } else if (k === 'r') app.reset();
    else if (k === 'b') app.trigger('balance');
    else if (k === 'k') app.trigger('kick');
    else if (k === 'j') app.trigger('jump');
    else if (k === 'p') app.pushTorso();
    else if (k === '.') app.singleStep();
    else if (k === 'f') {
      app.camera.follow = !app.camera.follow;
      $('show-follow').checked = app.camera.follow;
    }
  });
}

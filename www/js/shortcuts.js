// The keyboard shortcuts, defined once: controls.js dispatches them and the
// help overlay (help.js) lists them. `page` keys work anywhere but in a text
// field or a menu; `view` keys when the 3D view has the focus.

import { $ } from './errors.js';
import { CAMERA_VIEWS } from './camera.js';

const followToggle = (app) => {
  app.camera.follow = !app.camera.follow;
  $('show-follow').checked = app.camera.follow;
};

/**
 * Camera presets (keys 1–3 and the camera buttons): side and front are fixed
 * views (the follow camera off, so that a jump is seen travelling, as in the
 * paper's figures), follow is the follow camera from the three-quarter start
 * view. Each frames the robot over its CoM (the distance scaled to the robot).
 */
export const CAMERA_PRESETS = {
  side: { view: 'side', follow: false, what: `side view, ${CAMERA_VIEWS.side.what} (fixed)` },
  front: { view: 'front', follow: false, what: 'front view (fixed)' },
  follow: { view: 'three', follow: true, what: 'follow camera, three-quarter view (the start)' },
};

export function cameraPreset(app, name) {
  const p = CAMERA_PRESETS[name];
  if (!p) return false;
  app.camera.follow = p.follow;
  $('show-follow').checked = p.follow;
  app.camera.setView(p.view, app.status?.com);
  return true;
}

// A view key that pans turns the follow camera off (it would pull the view back).
const pan = (dx, dy) => (app) => {
  app.camera.pan(dx, dy);
  app.camera.follow = false;
  $('show-follow').checked = false;
};

export const PAGE_KEYS = [
  { label: 'Space', match: (e) => e.key === ' ', what: 'pause / resume', run: (app) => app.setPaused(!app.paused) },
  { label: '.', match: (e) => e.key === '.', what: 'one control step (pauses)', run: (app) => app.singleStep() },
  { label: 'R', match: (e) => e.key.toLowerCase() === 'r', what: 'reset to the initial stance', run: (app) => app.reset() },
  { label: 'B', match: (e) => e.key.toLowerCase() === 'b', what: 'Balance', run: (app) => app.trigger('balance') },
  { label: 'K', match: (e) => e.key.toLowerCase() === 'k', what: 'Kick (Fig. 5)', run: (app) => app.trigger('kick') },
  { label: 'J', match: (e) => e.key.toLowerCase() === 'j', what: 'Jump (Fig. 8)', run: (app) => app.trigger('jump') },
  { label: 'P', match: (e) => e.key.toLowerCase() === 'p', what: 'push the torso forward (0.1 s, the force in the N field)', run: (app) => app.pushTorso() },
  { label: 'F', match: (e) => e.key.toLowerCase() === 'f', what: 'follow camera on / off', run: followToggle },
  // 1, 2, 3: the camera presets, in their table's order.
  ...Object.entries(CAMERA_PRESETS).map(([name, p], k) => ({ label: String(k + 1), match: (e) => e.key === String(k + 1), what: `camera: ${p.what}`, run: (app) => cameraPreset(app, name) })),
  { label: 'I', match: (e) => e.key.toLowerCase() === 'i', what: 'inspect this step (pauses; the drawer with every priority level)', run: (app) => app.inspector?.toggle() },
  { label: '?', match: (e) => e.key === '?', what: 'this help', run: (app) => app.help?.toggle() },
  { label: 'Esc', match: (e) => e.key === 'Escape', what: 'close the help or the inspector', run: (app) => (app.help?.close() || app.inspector?.close()) },
];

export const VIEW_KEYS = [
  { label: '← →', match: (e) => !e.shiftKey && (e.key === 'ArrowLeft' || e.key === 'ArrowRight'), what: 'orbit around the robot', run: (app, e) => app.camera.orbit(e.key === 'ArrowLeft' ? 0.08 : -0.08, 0) },
  { label: '↑ ↓', match: (e) => !e.shiftKey && (e.key === 'ArrowUp' || e.key === 'ArrowDown'), what: 'tilt the view', run: (app, e) => app.camera.orbit(0, e.key === 'ArrowUp' ? 0.08 : -0.08) },
  { label: 'Shift + arrows', match: (e) => e.shiftKey && e.key.startsWith('Arrow'), what: 'pan (turns the follow camera off)', run: (app, e) => pan(...{ ArrowLeft: [-30, 0], ArrowRight: [30, 0], ArrowUp: [0, -30], ArrowDown: [0, 30] }[e.key])(app) },
  { label: '+ −', match: (e) => ['+', '=', '-', '_'].includes(e.key), what: 'zoom in / out', run: (app, e) => app.camera.zoom(e.key === '+' || e.key === '=' ? 1 / 1.12 : 1.12) },
];

/** Runs the first shortcut of `table` that matches the key event; true if one did. */
export function dispatchKey(table, app, e) {
  const k = table.find((s) => s.match(e));
  if (!k) return false;
  k.run(app, e);
  return true;
}

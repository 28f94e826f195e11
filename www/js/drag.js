// Drag-pushing: pick a body under the pointer, pull it with a spring force
// while the pointer moves (and orbit the camera otherwise).

import { $, guarded } from './errors.js';

export function bindPointer(app) {
  const c = app.canvas;
  let mode = null, lx = 0, ly = 0;
  // Active pointers (touch: several fingers); two fingers pinch-zoom.
  const pointers = new Map();
  let pinch = 0;
  const spread = () => {
    const [a, b] = [...pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  };
  c.addEventListener('contextmenu', (e) => e.preventDefault());
  c.addEventListener('pointerdown', (e) => {
    c.setPointerCapture(e.pointerId);
    const { x, y } = local(app, e);
    pointers.set(e.pointerId, { x, y });
    if (pointers.size === 2) {
      // A second finger: stop orbiting or pushing, pinch from here.
      mode = 'pinch';
      app.drag = null;
      $('drag-readout').hidden = true;
      pinch = spread();
      return;
    }
    if (pointers.size > 2) return;
    lx = x;
    ly = y;
    const hit = e.button === 0 && !e.shiftKey ? app.renderer.pick(x, y) : null;
    if (hit) {
      mode = 'push';
      startDrag(app, hit, x, y);
    } else {
      mode = e.button === 2 || e.shiftKey ? 'pan' : 'orbit';
    }
    c.classList.add('dragging');
  });
  c.addEventListener('pointermove', (e) => {
    const { x, y } = local(app, e);
    if (pointers.has(e.pointerId)) pointers.set(e.pointerId, { x, y });
    if (mode === 'pinch') {
      if (pointers.size === 2) {
        const d = spread();
        if (pinch > 0 && d > 0) app.camera.zoom(pinch / d);
        pinch = d;
      }
      return;
    }
    if (mode === 'orbit') app.camera.orbit(-(x - lx) * 0.008, (y - ly) * 0.006);
    else if (mode === 'pan') {
      app.camera.pan(x - lx, y - ly);
      app.camera.follow = false;
      $('show-follow').checked = false;
    } else if (mode === 'push' && app.drag) {
      app.drag.mx = x;
      app.drag.my = y;
    } else if (!mode) c.classList.toggle('over-body', !!app.renderer.pick(x, y));
    lx = x;
    ly = y;
  });
  const end = (e) => {
    pointers.delete(e.pointerId);
    if (mode === 'pinch' && pointers.size === 1) {
      // One finger left: go on orbiting from where it is.
      const [p] = pointers.values();
      mode = 'orbit';
      lx = p.x;
      ly = p.y;
      return;
    }
    if (pointers.size > 0) return;
    mode = null;
    app.drag = null;
    $('drag-readout').hidden = true;
    c.classList.remove('dragging');
  };
  c.addEventListener('pointerup', end);
  c.addEventListener('pointercancel', end);
  c.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      app.camera.zoom(Math.exp(e.deltaY * 0.0012));
    },
    { passive: false },
  );
}

export function local(app, e) {
  const r = app.canvas.getBoundingClientRect();
  return { x: e.clientX - r.left, y: e.clientY - r.top };
}

/** The poses a drag follows and its index there: a geom's, or for a skeleton bone its body's. */
function dragFrame(app, hit) {
  return hit.geom !== undefined ? { poses: app.demo.geomPoses(), index: hit.geom } : { poses: app.demo.bodyPoses(), index: hit.body };
}

/** Starts pulling the geom or bone `hit` (from `renderer.pick`) at pixel (x, y). */
export function startDrag(app, hit, x, y) {
  const { poses, index } = dragFrame(app, hit);
  const o = index * 12;
  const R = poses.slice(o, o + 9), p = poses.slice(o + 9, o + 12);
  const world = app.camera.pointOnViewPlane(x, y, p);
  // Remember the grab point in the geom's (body's) frame, so it moves with the body.
  const d = [world[0] - p[0], world[1] - p[1], world[2] - p[2]];
  const local = [0, 1, 2].map((k) => R[3 * k] * d[0] + R[3 * k + 1] * d[1] + R[3 * k + 2] * d[2]);
  const body = hit.geom !== undefined ? app.geomBody[hit.geom] : app.info.model.bodies[hit.body].name;
  app.drag = { hit, body, local, mx: x, my: y, from: world, to: world, force: [0, 0, 0] };
}

export function updateDrag(app) {
  const d = app.drag;
  const { poses, index } = dragFrame(app, d.hit);
  const o = index * 12;
  const R = poses.subarray(o, o + 9);
  const p = [poses[o + 9], poses[o + 10], poses[o + 11]];
  const l = d.local;
  d.from = [0, 1, 2].map((k) => p[k] + R[k] * l[0] + R[3 + k] * l[1] + R[6 + k] * l[2]);
  d.to = app.camera.pointOnViewPlane(d.mx, d.my, d.from);
  // N/m and N for humanoid26's 75 kg, in proportion to the robot's mass.
  const m = app.info.model.totalMass / 75;
  const K = 600 * m, FMAX = 800 * m;
  let f = [0, 1, 2].map((k) => K * (d.to[k] - d.from[k]));
  const n = Math.hypot(...f);
  if (n > FMAX) f = f.map((v) => (v * FMAX) / n);
  d.force = f;
  const ro = $('drag-readout');
  ro.hidden = false;
  ro.style.left = `${d.mx}px`;
  ro.style.top = `${d.my}px`;
  ro.textContent = `${d.body}: ${Math.hypot(...f).toFixed(0)} N`;
}

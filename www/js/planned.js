// What the controller plans beside what the simulator does: at each of the
// controller's contact points the force it planned (cyan, beside the
// simulator's orange force), the desired CoM of eq. (26) (a cyan ring) and each swinging foot's desired position (eqs. 24–25, a cyan
// square), with their desired paths over the last seconds (dotted), from `demo.planned()` (src/world/views.rs). Drawn over the 3D view
// after the renderer, with the renderer's scale of metres per newton.

import { $ } from './errors.js';

const COLOR = '#5fd3ff';
const TRAIL = 240; // the desired paths' last points (one per drawn frame: ~4 s at 60 fps)

export class PlannedOverlay {
  constructor(app) {
    this.app = app;
    this.show = false;
    const lay = app.info.layout;
    this.head = lay.planHeadFields.length;
    this.stride = lay.planStride;
    this.f = Object.fromEntries(lay.planFields.map((n, i) => [n, i]));
    const label = document.createElement('label');
    label.title = 'The controller’s plan: its contact forces (cyan, beside the simulator’s orange ones), the desired CoM (ring) and the swinging foot’s target (square)';
    label.innerHTML = '<input id="show-planned" type="checkbox"> planned (controller)';
    document.querySelector('.view-toggles').append(label);
    $('show-planned').addEventListener('change', (e) => (this.show = e.target.checked));
    const li = document.createElement('li');
    li.innerHTML = '<span class="sw planned"></span> planned by the controller: contact forces, desired CoM (ring), swing foot target (square)';
    document.querySelector('#overlay-legend ul').append(li);
    this.drawn = { forces: 0, com: null, trail: 0 };
    // The desired CoM and feet of the last frames (x y z each, NaN: none), a ring.
    this.trail = new Float64Array(TRAIL * 9).fill(NaN);
    this.trailHead = 0;
    this.lastTime = -1;
  }

  /** Keeps the plan's head (desired CoM, foot targets) once per new simulated time; a reset clears it. */
  record(plan, t) {
    if (t < this.lastTime) this.trail.fill(NaN);
    if (t === this.lastTime) return;
    this.lastTime = t;
    this.trail.set(plan.subarray(0, 9), this.trailHead * 9);
    this.trailHead = (this.trailHead + 1) % TRAIL;
  }

  /** The desired paths: a dotted polyline per target over the kept points. */
  drawTrail(r, cam, ctx) {
    let drawn = 0;
    ctx.strokeStyle = COLOR;
    ctx.lineWidth = 1;
    ctx.setLineDash([2, 3]);
    for (let q = 0; q < 3; q++) {
      ctx.beginPath();
      let pen = false;
      for (let k = 0; k < TRAIL; k++) {
        const o = ((this.trailHead + k) % TRAIL) * 9 + 3 * q;
        const p = this.trail.subarray(o, o + 3);
        const c = p.every(Number.isFinite) ? cam.project(p[0], p[1], p[2], [0, 0, 0]) : null;
        if (!c || c[2] <= cam.near) {
          pen = false;
          continue;
        }
        if (pen) ctx.lineTo(c[0], c[1]);
        else ctx.moveTo(c[0], c[1]);
        pen = true;
        drawn++;
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    return drawn;
  }

  /** Draws the plan of the last control step (nothing while scrubbing: it is not recorded). */
  draw() {
    this.drawn = { forces: 0, com: null, trail: 0 };
    const app = this.app;
    if (!this.show || app.plotTools?.scrubTime != null) return;
    const plan = app.demo.planned();
    if (!plan.length) return;
    this.record(plan, app.status.time);
    const r = app.renderer, cam = app.camera, ctx = r.ctx, f = this.f;
    ctx.setTransform(r.dpr, 0, 0, r.dpr, 0, 0);
    this.drawn.trail = this.drawTrail(r, cam, ctx);
    const n = (plan.length - this.head) / this.stride;
    for (let k = 0; k < n; k++) {
      const o = this.head + k * this.stride;
      if (plan[o + f.support] < 0.5) continue;
      const p = [plan[o + f.x], plan[o + f.y], plan[o + f.z]];
      const force = [plan[o + f.fx], plan[o + f.fy], plan[o + f.fz]];
      const fn = Math.hypot(...force);
      if (fn < 1) continue;
      // The renderer's arrow scale for this robot (render.js: scaled to its size and mass).
      const s = Math.min(fn * r.forceScale, r.forceMaxLen) / fn;
      // Offset a little so that it does not hide the simulator's arrow.
      const a = [p[0] + 0.01, p[1] + 0.01, p[2]];
      r.drawArrow(cam, a, [a[0] + force[0] * s, a[1] + force[1] * s, a[2] + force[2] * s], COLOR, 1.5);
      this.drawn.forces++;
    }
    const com = [plan[0], plan[1], plan[2]];
    if (com.every(Number.isFinite)) {
      const c = cam.project(com[0], com[1], com[2], [0, 0, 0]);
      if (c[2] > cam.near) {
        ctx.strokeStyle = COLOR;
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(c[0], c[1], 9, 0, 2 * Math.PI);
        ctx.stroke();
        this.drawn.com = [c[0], c[1]];
      }
    }
    for (let k = 0; k < 2; k++) {
      const t = [plan[3 + 3 * k], plan[4 + 3 * k], plan[5 + 3 * k]];
      if (!t.every(Number.isFinite)) continue;
      const c = cam.project(t[0], t[1], t[2], [0, 0, 0]);
      if (c[2] <= cam.near) continue;
      ctx.strokeStyle = COLOR;
      ctx.lineWidth = 2;
      ctx.strokeRect(c[0] - 6, c[1] - 6, 12, 12);
    }
  }
}

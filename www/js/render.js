// Canvas-2D renderer of the scene: floor and terrain, the humanoid from the
// model's geoms (capsules, spheres, boxes) and, where a body has none (a
// published robot whose links are meshes, which the page does not ship), a
// skeleton of bones between body origins; and the overlays that show what
// the simulator and controller are doing (contact forces, friction cones,
// CoM and its ground projection, support polygon, centre of pressure).
//
// The terrain is depth-sorted back to front (painter's algorithm) and drawn
// first, then the robot's ground shadow over it, then the robot, depth-sorted;
// overlays are drawn last, on top, because they are annotations.

const LIGHT = normalize([-0.35, -0.55, 0.76]);
// Sizes for humanoid26; `setRobotSize` scales them to the robot shown.
const FORCE_SCALE = 0.001; // metres of arrow per newton (standing: ~9 cm per sole corner)
const FORCE_MAX_LEN = 0.45; // longer arrows (impacts) are capped and drawn dashed
const CONE_HEIGHT = 0.09; // metres
const BONE_RADIUS = 0.025; // metres, the skeleton's bones
// humanoid26's size as `robotSize` (robots.js) measures it (its body origins span
// 1.43 m of its 1.75 m), and its mass: the scale is exactly 1 for it.
export const REFERENCE = { height: 1.4315, mass: 75 };
const GRID_EXTENT = 7; // metres around the camera target
// The ground shadow: points of the disc a round footprint is drawn with, and
// its penumbra (the faint widened pass), metres at humanoid26's size plus a
// share of the piece's height over the ground (higher: softer, as under a sun).
const SHADOW_DISC = 12;
const SHADOW_SOFT = 0.012;
const SHADOW_SOFT_PER_HEIGHT = 0.05;
const TMP = [0, 0, 0];

function normalize(v) {
  const n = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / n, v[1] / n, v[2] / n];
}

function rgb(c, shade, alpha = 1) {
  const r = Math.round(Math.min(255, c[0] * 255 * shade));
  const g = Math.round(Math.min(255, c[1] * 255 * shade));
  const b = Math.round(Math.min(255, c[2] * 255 * shade));
  return alpha >= 1 ? `rgb(${r},${g},${b})` : `rgba(${r},${g},${b},${alpha})`;
}

function lambert(n) {
  const d = n[0] * LIGHT[0] + n[1] * LIGHT[1] + n[2] * LIGHT[2];
  return 0.5 + 0.55 * Math.max(0, d);
}

/** Clips a polygon given in camera coordinates against the near plane; returns camera points. */
function clipNear(points, near) {
  const out = [];
  for (let i = 0; i < points.length; i++) {
    const a = points[i], b = points[(i + 1) % points.length];
    const ina = a[2] > near, inb = b[2] > near;
    if (ina) out.push(a);
    if (ina !== inb) {
      const t = (near - a[2]) / (b[2] - a[2]);
      out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), near + 1e-6]);
    }
  }
  return out;
}

const HULL_IDX = new Int32Array(16);
const HULL_LO = new Int32Array(16);
const HULL_UP = new Int32Array(16);

/**
 * Convex hull (Andrew's monotone chain) of n ≤ 16 points given as xy pairs
 * in a flat array, without allocating: the hull's points, counter-clockwise,
 * into `out`; returns their number (fewer than three points: them, sorted).
 */
export function convexHullXY(xy, n, out) {
  const idx = HULL_IDX;
  // Sorted by x, then y (insertion sort, stable: as Array.prototype.sort).
  for (let i = 0; i < n; i++) {
    const v = i, vx = xy[2 * v], vy = xy[2 * v + 1];
    let j = i - 1;
    while (j >= 0 && (xy[2 * idx[j]] - vx || xy[2 * idx[j] + 1] - vy) > 0) {
      idx[j + 1] = idx[j];
      j--;
    }
    idx[j + 1] = v;
  }
  if (n < 3) {
    for (let i = 0; i < n; i++) {
      out[2 * i] = xy[2 * idx[i]];
      out[2 * i + 1] = xy[2 * idx[i] + 1];
    }
    return n;
  }
  const cross = (o, a, b) => (xy[2 * a] - xy[2 * o]) * (xy[2 * b + 1] - xy[2 * o + 1]) - (xy[2 * a + 1] - xy[2 * o + 1]) * (xy[2 * b] - xy[2 * o]);
  let nl = 0, nu = 0;
  for (let i = 0; i < n; i++) {
    const q = idx[i];
    while (nl >= 2 && cross(HULL_LO[nl - 2], HULL_LO[nl - 1], q) <= 0) nl--;
    HULL_LO[nl++] = q;
  }
  for (let i = n - 1; i >= 0; i--) {
    const q = idx[i];
    while (nu >= 2 && cross(HULL_UP[nu - 2], HULL_UP[nu - 1], q) <= 0) nu--;
    HULL_UP[nu++] = q;
  }
  let m = 0;
  for (let i = 0; i < nl - 1; i++, m++) {
    out[2 * m] = xy[2 * HULL_LO[i]];
    out[2 * m + 1] = xy[2 * HULL_LO[i] + 1];
  }
  for (let i = 0; i < nu - 1; i++, m++) {
    out[2 * m] = xy[2 * HULL_UP[i]];
    out[2 * m + 1] = xy[2 * HULL_UP[i] + 1];
  }
  return m;
}

// The backdrop is copied from its offscreen canvas while no ground point in
// view has moved by more than this on screen since it was painted (CSS px).
const BACKDROP_TOLERANCE_PX = 0.25;
const KEY_LENGTH = 20;

/**
 * Whether two camera keys (Renderer.cameraKey) show the ground within
 * BACKDROP_TOLERANCE_PX of each other: the same grid, canvas and terrain; the
 * camera's axes turned by less than the tolerance over the focal length; its
 * eye moved by less than the tolerance at the nearest ground point in view (at
 * least the eye's height away: a ground point's shift is the eye's over its
 * depth, times the focal length).
 */
function sameView(a, b, cam, tolerance = BACKDROP_TOLERANCE_PX) {
  for (let k = 12; k < KEY_LENGTH; k++) if (a[k] !== b[k]) return false;
  const f = a[12];
  let turn = 0;
  for (let k = 3; k < 12; k++) turn = Math.max(turn, Math.abs(a[k] - b[k]));
  if (turn * f > tolerance) return false;
  const shift = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  const nearest = Math.max(cam.near, Math.min(a[2], b[2]));
  return (shift * f) / nearest <= tolerance;
}

export class Renderer {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {object} info   Demo.info(): model geoms, contact layout
   */
  constructor(canvas, info) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.info = info;
    this.dpr = 1;
    this.show = { cones: true, forces: true, support: true, com: true, cop: true, shadow: true };
    // The last frame's ground shadow, for the tests: pieces drawn (0 when hidden)
    // and the smallest height of a piece's lowest point over the ground under it (m).
    this.shadowDrawn = 0;
    this.shadowGap = NaN;
    // The friction the cones are drawn with: the controller's μ (not the
    // simulator's), and in QP mode its N-sided pyramid (0: the cone).
    this.coneMu = 0.6;
    this.coneSides = 0;
    this.geoms = info.model.geoms.map((g) => ({
      ...g,
      color: [g.rgba[0], g.rgba[1], g.rgba[2]],
      alpha: g.rgba[3],
    }));
    // The skeleton: a bone from a body's parent to it wherever one of the two has no geom to draw.
    const drawn = new Set(info.model.geoms.map((g) => g.body));
    this.bones = [];
    info.model.bodies.forEach((b, i) => {
      if (i > 0 && b.parent > 0 && (!drawn.has(i) || !drawn.has(b.parent))) this.bones.push({ body: i, parent: b.parent });
    });
    // Per-frame screen-space records of the geoms, then of the bones, for picking.
    this.screen = [...this.geoms, ...this.bones].map(() => ({ visible: false, kind: 'none', ax: 0, ay: 0, bx: 0, by: 0, r: 0, depth: 0 }));
    this.setRobotSize(REFERENCE, REFERENCE.mass);
    const f = info.layout.contactFields;
    this.cf = Object.fromEntries(f.map((name, i) => [name, i]));
    this.contactStride = info.layout.contactStride;
    this.terrainQuads = [];
    this.terrainBase = { mu: 1, color: [0.78, 0.82, 0.86] };
  }

  /** Scales the overlays to the robot: lengths with its height, force arrows with its weight. */
  setRobotSize(size, mass) {
    const s = size.height / REFERENCE.height;
    this.scale = s;
    this.forceScale = (FORCE_SCALE * s * REFERENCE.mass) / Math.max(mass, 1e-3);
    this.forceMaxLen = FORCE_MAX_LEN * s;
    this.coneHeight = CONE_HEIGHT * s;
    this.boneRadius = BONE_RADIUS * s;
  }

  /** The controller's friction model, for the cones: μ_ctrl, and the QP pyramid's sides (0 = the cone). */
  setFriction(mu, sides) {
    this.coneMu = mu;
    this.coneSides = sides;
  }

  resize() {
    const rect = this.canvas.getBoundingClientRect();
    this.dpr = Math.min(2, window.devicePixelRatio || 1);
    this.canvas.width = Math.max(1, Math.round(rect.width * this.dpr));
    this.canvas.height = Math.max(1, Math.round(rect.height * this.dpr));
    return { width: rect.width, height: rect.height };
  }

  /**
   * Builds the terrain's drawable quads from the sampled grid exported by the
   * wasm side: vertex heights and friction on a regular grid. Flat cells with
   * the base friction are not drawn (the floor and its grid show them); flat
   * runs of equal friction are merged so that a slippery patch is a few quads.
   */
  setTerrain(t) {
    this.terrain = t;
    this.terrainVersion = (this.terrainVersion ?? 0) + 1; // the backdrop is painted again
    // Flat ground (every sample at 0): the shadow's heights need no lookup.
    this.terrainFlat = t.heights.every((z) => z === 0);
    this.terrainQuads = [];
    this.terrainBase = { mu: t.muBase };
    const { nx, ny, dx, x0, y0 } = t;
    const h = t.heights, mu = t.mu;
    const H = (i, j) => h[j * nx + i];
    const cellMu = (i, j) => Math.min(mu[j * nx + i], mu[j * nx + i + 1], mu[(j + 1) * nx + i], mu[(j + 1) * nx + i + 1]);
    const muColor = (m) => {
      if (m >= t.muBase - 1e-9) return [0.74, 0.71, 0.64];
      // Slippery: from pale ice blue (slightly) to saturated cyan (very).
      const s = Math.max(0, Math.min(1, (t.muBase - m) / t.muBase));
      return [0.55 - 0.25 * s, 0.78 + 0.08 * s, 0.92 + 0.06 * s];
    };
    for (let j = 0; j + 1 < ny; j++) {
      let i = 0;
      while (i + 1 < nx) {
        const z00 = H(i, j), z10 = H(i + 1, j), z01 = H(i, j + 1), z11 = H(i + 1, j + 1);
        const m = cellMu(i, j);
        const flat = Math.abs(z00 - z10) < 1e-6 && Math.abs(z00 - z01) < 1e-6 && Math.abs(z00 - z11) < 1e-6;
        if (flat && Math.abs(z00) < 1e-6 && Math.abs(m - t.muBase) < 1e-9) {
          i++;
          continue;
        }
        if (flat) {
          // Merge a run of flat cells at the same height and friction.
          let k = i + 1;
          while (k + 1 < nx) {
            const same = [H(k, j), H(k + 1, j), H(k, j + 1), H(k + 1, j + 1)].every((z) => Math.abs(z - z00) < 1e-6);
            if (!same || Math.abs(cellMu(k, j) - m) > 1e-9) break;
            k++;
          }
          const xa = x0 + i * dx, xb = x0 + k * dx, ya = y0 + j * dx, yb = y0 + (j + 1) * dx;
          this.terrainQuads.push({
            pts: [[xa, ya, z00], [xb, ya, z00], [xb, yb, z00], [xa, yb, z00]],
            fill: rgb(muColor(m), lambert([0, 0, 1])),
            slippery: m < t.muBase - 1e-9,
          });
          i = k;
          continue;
        }
        const xa = x0 + i * dx, xb = xa + dx, ya = y0 + j * dx, yb = ya + dx;
        // Normal from the cell's two diagonals.
        const n = normalize([-(z10 - z00 + z11 - z01) / (2 * dx), -(z01 - z00 + z11 - z10) / (2 * dx), 1]);
        this.terrainQuads.push({
          pts: [[xa, ya, z00], [xb, ya, z10], [xb, yb, z11], [xa, yb, z01]],
          fill: rgb(muColor(m), lambert(n)),
          slippery: m < t.muBase - 1e-9,
        });
        i++;
      }
    }
  }

  /**
   * Draws one frame.
   * @param {OrbitCamera} cam
   * @param {object} f  { geomPoses, contacts, contactCount, support, com, comGround, cop, comInside, drag }
   */
  draw(cam, f) {
    const ctx = this.ctx;
    const w = cam.width, h = cam.height;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    this.drawBackdrop(cam);
    if (this.show.shadow) this.drawShadow(cam, f.geomPoses, f.bodyPoses);
    else this.shadowDrawn = 0;
    const prims = [];
    this.collectGeoms(cam, f.geomPoses, prims);
    this.collectBones(cam, f.bodyPoses, prims);
    prims.sort((a, b) => b.depth - a.depth);
    for (const p of prims) p.draw(ctx);

    if (this.show.support && f.support && f.support.length >= 2) this.drawSupport(cam, f);
    if (this.show.cones || this.show.forces) this.drawContacts(cam, f);
    if (this.show.com && f.com) this.drawCom(cam, f);
    if (this.show.cop && f.cop) this.drawCop(cam, f.cop);
    if (f.drag) this.drawDrag(cam, f.drag);
  }

  // --- the backdrop: sky, floor, terrain -------------------------------------

  /** Sky, floor and grid, then the terrain (its bumps are a few centimetres: the robot is in front of them). */
  paintBackdrop(cam) {
    const ctx = this.ctx;
    const sky = ctx.createLinearGradient(0, 0, 0, cam.height);
    sky.addColorStop(0, '#1b2430');
    sky.addColorStop(1, '#2c3744');
    ctx.fillStyle = sky;
    ctx.fillRect(0, 0, cam.width, cam.height);
    this.drawFloor(cam);
    const ground = [];
    this.collectTerrain(cam, ground);
    ground.sort((a, b) => b.depth - a.depth);
    for (const p of ground) p.draw(ctx);
  }

  /**
   * The backdrop, first (the shadow lies on it, the robot over both). While
   * the camera keeps still — within BACKDROP_TOLERANCE_PX of where it was when
   * the backdrop was last painted, at every point of the ground in view — it
   * is copied from an offscreen canvas instead of painted again: a standing
   * robot's follow camera moves by less than that, and the sky gradient, the
   * floor, its 57 grid lines and the terrain's quads (a thousand on uneven
   * ground) cost the browser far more to rasterize than one copy. A camera
   * that moved since the last frame by more than a quarter of the tolerance
   * (orbiting, following a kick) paints straight onto the view, as before.
   * Counted for the tests: backdropCopies (frames copied), backdropPaints
   * (of which painted into the offscreen canvas first).
   */
  drawBackdrop(cam) {
    const key = this.cameraKey(cam, this.keyNow ?? (this.keyNow = new Float64Array(KEY_LENGTH)));
    // Moving: by more than a quarter of the tolerance since the last frame (a
    // backdrop painted now would be stale within a few frames: not worth its copy).
    const moving = !this.keyLast || !sameView(key, this.keyLast, cam, BACKDROP_TOLERANCE_PX / 4);
    (this.keyLast ??= new Float64Array(KEY_LENGTH)).set(key);
    const c = this.backdrop ?? (this.backdrop = this.offscreen());
    if (!c) return this.paintBackdrop(cam);
    const ctx = this.ctx;
    if (!(this.backdropKey && sameView(key, this.backdropKey, cam))) {
      if (moving) return this.paintBackdrop(cam);
      // Settled: paint the backdrop once into the offscreen canvas.
      if (c.width !== this.canvas.width || c.height !== this.canvas.height) {
        c.width = this.canvas.width;
        c.height = this.canvas.height;
      }
      c.ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      this.ctx = c.ctx;
      try {
        this.paintBackdrop(cam);
      } finally {
        this.ctx = ctx;
      }
      (this.backdropKey ??= new Float64Array(KEY_LENGTH)).set(key);
      this.backdropPaints = (this.backdropPaints ?? 0) + 1;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(c.canvas, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    this.backdropCopies = (this.backdropCopies ?? 0) + 1;
  }

  /** An offscreen canvas for the backdrop ({ canvas, ctx, width, height }), or null where there is none (Node). */
  offscreen() {
    let canvas = null;
    if (typeof OffscreenCanvas !== 'undefined') canvas = new OffscreenCanvas(1, 1);
    else if (typeof document !== 'undefined') canvas = document.createElement('canvas');
    const ctx = canvas?.getContext('2d', { alpha: false });
    if (!ctx) return null;
    return {
      canvas, ctx,
      get width() { return canvas.width; },
      set width(v) { canvas.width = v; },
      get height() { return canvas.height; },
      set height(v) { canvas.height = v; },
    };
  }

  /** What the backdrop depends on: the camera's frame, focal length and view size, the grid's origin, the canvas, the terrain. */
  cameraKey(cam, out) {
    const put = (k, v) => {
      out[k] = v[0];
      out[k + 1] = v[1];
      out[k + 2] = v[2];
    };
    put(0, cam.eye);
    put(3, cam.forward);
    put(6, cam.right);
    put(9, cam.up);
    out[12] = cam.focal;
    out[13] = cam.width;
    out[14] = cam.height;
    out[15] = Math.round(cam.target[0]);
    out[16] = Math.round(cam.target[1]);
    out[17] = this.canvas.width;
    out[18] = this.canvas.height;
    out[19] = this.terrainVersion ?? 0;
    return out;
  }

  // --- floor -----------------------------------------------------------------

  drawFloor(cam) {
    const ctx = this.ctx;
    const cx = Math.round(cam.target[0]), cy = Math.round(cam.target[1]);
    const E = GRID_EXTENT;
    const corners = [[cx - E, cy - E, 0], [cx + E, cy - E, 0], [cx + E, cy + E, 0], [cx - E, cy + E, 0]];
    this.fillWorldPolygon(cam, corners, '#3a4652');
    // Grid lines every 0.25 m, stronger every metre: one path per kind (two strokes, not 114).
    const step = 0.25;
    const n = Math.round(E / step);
    for (const major of [false, true]) {
      ctx.strokeStyle = major ? 'rgba(210,225,240,0.22)' : 'rgba(210,225,240,0.08)';
      ctx.lineWidth = major ? 1.1 : 0.8;
      ctx.beginPath();
      for (let k = -n; k <= n; k++) {
        if ((k % 4 === 0) !== major) continue;
        this.worldSegment(cam, cx + k * step, cy - E, cx + k * step, cy + E);
        this.worldSegment(cam, cx - E, cy + k * step, cx + E, cy + k * step);
      }
      ctx.stroke();
    }
    // World axes at the origin, as a reference for x forward / y left.
    ctx.lineWidth = 2;
    ctx.strokeStyle = 'rgba(255,110,110,0.7)';
    this.worldLine(cam, [0, 0, 0.002], [0.4, 0, 0.002]);
    ctx.strokeStyle = 'rgba(110,230,130,0.7)';
    this.worldLine(cam, [0, 0, 0.002], [0, 0.4, 0.002]);
  }

  /** Adds the ground segment (x0, y0, 0)–(x1, y1, 0), clipped at the near plane, to the current path. */
  worldSegment(cam, x0, y0, x1, y1) {
    const ca = cam.toCamera(x0, y0, 0, this.segA ?? (this.segA = [0, 0, 0]));
    const cb = cam.toCamera(x1, y1, 0, this.segB ?? (this.segB = [0, 0, 0]));
    const near = cam.near;
    if (ca[2] <= near && cb[2] <= near) return;
    if (ca[2] <= near || cb[2] <= near) {
      const t = (near - ca[2]) / (cb[2] - ca[2]);
      const p = ca[2] <= near ? ca : cb;
      p[0] = ca[0] + t * (cb[0] - ca[0]);
      p[1] = ca[1] + t * (cb[1] - ca[1]);
      p[2] = near + 1e-6;
    }
    const s = cam.focal / ca[2], u = cam.focal / cb[2];
    this.ctx.moveTo(cam.width / 2 + ca[0] * s, cam.height / 2 - ca[1] * s);
    this.ctx.lineTo(cam.width / 2 + cb[0] * u, cam.height / 2 - cb[1] * u);
  }

  worldLine(cam, a, b) {
    const ca = cam.toCamera(a[0], a[1], a[2], [0, 0, 0]);
    const cb = cam.toCamera(b[0], b[1], b[2], [0, 0, 0]);
    const near = cam.near;
    if (ca[2] <= near && cb[2] <= near) return;
    if (ca[2] <= near || cb[2] <= near) {
      const t = (near - ca[2]) / (cb[2] - ca[2]);
      const p = [ca[0] + t * (cb[0] - ca[0]), ca[1] + t * (cb[1] - ca[1]), near + 1e-6];
      if (ca[2] <= near) ca.splice(0, 3, ...p);
      else cb.splice(0, 3, ...p);
    }
    const pa = cam.projectCamera(ca, [0, 0, 0]), pb = cam.projectCamera(cb, [0, 0, 0]);
    const ctx = this.ctx;
    ctx.beginPath();
    ctx.moveTo(pa[0], pa[1]);
    ctx.lineTo(pb[0], pb[1]);
    ctx.stroke();
  }

  /** Screen points of a world polygon clipped at the near plane, or null. */
  screenPolygon(cam, pts) {
    const camPts = pts.map((p) => cam.toCamera(p[0], p[1], p[2], [0, 0, 0]));
    let depth = 0;
    for (const c of camPts) depth += c[2];
    depth /= camPts.length;
    const clipped = camPts.some((c) => c[2] <= cam.near) ? clipNear(camPts, cam.near) : camPts;
    if (clipped.length < 3) return null;
    return { screen: clipped.map((c) => cam.projectCamera(c, [0, 0, 0])), depth };
  }

  fillWorldPolygon(cam, pts, fill, stroke) {
    const sp = this.screenPolygon(cam, pts);
    if (!sp) return;
    const ctx = this.ctx;
    ctx.beginPath();
    sp.screen.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
    ctx.closePath();
    ctx.fillStyle = fill;
    ctx.fill();
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.stroke();
    }
  }

  collectTerrain(cam, prims) {
    for (const q of this.terrainQuads) {
      const sp = this.screenPolygon(cam, q.pts);
      if (!sp) continue;
      const s = sp.screen;
      prims.push({
        depth: sp.depth + 0.02, // a hair behind anything standing on it
        draw(ctx) {
          ctx.beginPath();
          s.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
          ctx.closePath();
          ctx.fillStyle = q.fill;
          ctx.fill();
          ctx.strokeStyle = q.fill;
          ctx.lineWidth = 0.6;
          ctx.stroke();
        },
      });
    }
  }

  // --- the ground shadow ----------------------------------------------------

  /** The terrain's height at (x, y): bilinear on the sampled grid, 0 off it (flat ground). */
  groundHeight(x, y) {
    const t = this.terrain;
    if (!t || this.terrainFlat) return 0;
    const u = (x - t.x0) / t.dx, v = (y - t.y0) / t.dx;
    if (!(u >= 0 && v >= 0 && u <= t.nx - 1 && v <= t.ny - 1)) return 0;
    const i = Math.min(t.nx - 2, Math.floor(u)), j = Math.min(t.ny - 2, Math.floor(v));
    const a = u - i, b = v - j, h = t.heights, n = t.nx;
    const z0 = h[j * n + i] * (1 - a) + h[j * n + i + 1] * a;
    const z1 = h[(j + 1) * n + i] * (1 - a) + h[(j + 1) * n + i + 1] * a;
    return z0 * (1 - b) + z1 * b;
  }

  /**
   * Each piece's footprint straight down (a light from above), into reused
   * records (nothing allocated per frame): the xy points whose hull, widened
   * by `r`, is its shadow — a capsule's (or bone's) two ends, a sphere's
   * centre, a box's eight corners —, that hull (counter-clockwise), and its
   * lowest point. Returns the number of pieces.
   */
  shadowFootprints(geomPoses, bodyPoses) {
    const pieces = this.shadowPieces ?? (this.shadowPieces = []);
    let n = 0;
    const piece = () => (pieces[n] ??= { n: 0, xy: new Float64Array(16), z: new Float64Array(8), r: 0, hull: new Float64Array(16), hn: 0, lowX: 0, lowY: 0, lowZ: 0 });
    const finish = (p, r) => {
      p.r = r;
      let k = 0;
      for (let i = 1; i < p.n; i++) if (p.z[i] < p.z[k]) k = i;
      p.lowX = p.xy[2 * k];
      p.lowY = p.xy[2 * k + 1];
      p.lowZ = p.z[k] - r;
      p.hn = convexHullXY(p.xy, p.n, p.hull);
      n++;
    };
    if (geomPoses) {
      for (let g = 0; g < this.geoms.length; g++) {
        const geom = this.geoms[g];
        const o = g * 12;
        const px = geomPoses[o + 9], py = geomPoses[o + 10], pz = geomPoses[o + 11];
        if (geom.shape === 'capsule' || geom.shape === 'cylinder') {
          const r = geom.size[0], hl = geom.size[1];
          const p = piece();
          const ax = geomPoses[o + 6] * hl, ay = geomPoses[o + 7] * hl, az = geomPoses[o + 8] * hl;
          p.n = 2;
          p.xy[0] = px - ax; p.xy[1] = py - ay; p.xy[2] = px + ax; p.xy[3] = py + ay;
          p.z[0] = pz - az; p.z[1] = pz + az;
          finish(p, r);
        } else if (geom.shape === 'sphere') {
          const p = piece();
          p.n = 1;
          p.xy[0] = px; p.xy[1] = py; p.z[0] = pz;
          finish(p, geom.size[0]);
        } else if (geom.shape === 'box') {
          const hx = geom.size[0], hy = geom.size[1], hz = geom.size[2];
          const p = piece();
          p.n = 0;
          for (let sx = -1; sx <= 1; sx += 2) for (let sy = -1; sy <= 1; sy += 2) for (let sz = -1; sz <= 1; sz += 2) {
            const ex = sx * hx, ey = sy * hy, ez = sz * hz;
            p.xy[2 * p.n] = px + ex * geomPoses[o] + ey * geomPoses[o + 3] + ez * geomPoses[o + 6];
            p.xy[2 * p.n + 1] = py + ex * geomPoses[o + 1] + ey * geomPoses[o + 4] + ez * geomPoses[o + 7];
            p.z[p.n++] = pz + ex * geomPoses[o + 2] + ey * geomPoses[o + 5] + ez * geomPoses[o + 8];
          }
          finish(p, 0);
        }
      }
    }
    if (bodyPoses) {
      for (const { body, parent } of this.bones) {
        const a = 12 * parent + 9, b = 12 * body + 9;
        const p = piece();
        p.n = 2;
        p.xy[0] = bodyPoses[a]; p.xy[1] = bodyPoses[a + 1]; p.xy[2] = bodyPoses[b]; p.xy[3] = bodyPoses[b + 1];
        p.z[0] = bodyPoses[a + 2]; p.z[1] = bodyPoses[b + 2];
        finish(p, this.boneRadius);
      }
    }
    return n;
  }

  /**
   * The ground shadow: every piece's footprint laid on the terrain under it,
   * filled as one path (overlapping pieces do not darken), twice: widened and
   * faint (the penumbra, wider the higher the piece), then at its size. Two
   * fills of a few dozen small polygons a frame, no per-pixel work; each
   * piece's hull is found once, the outlines go straight into the path.
   */
  drawShadow(cam, geomPoses, bodyPoses) {
    const ctx = this.ctx;
    const count = this.shadowFootprints(geomPoses, bodyPoses);
    const pieces = this.shadowPieces;
    let gap = Infinity;
    for (let i = 0; i < count; i++) {
      const p = pieces[i];
      const above = p.lowZ - this.groundHeight(p.lowX, p.lowY);
      gap = Math.min(gap, above);
      p.soft = this.scale * SHADOW_SOFT + SHADOW_SOFT_PER_HEIGHT * Math.max(0, above);
    }
    let drawn = 0;
    for (let pass = 0; pass < 2; pass++) {
      ctx.beginPath();
      for (let i = 0; i < count; i++) {
        const p = pieces[i];
        const ok = this.shadowOutline(cam, p.hull, p.hn, pass === 0 ? p.r + p.soft : p.r, ctx);
        if (ok && pass === 1) drawn++;
      }
      ctx.fillStyle = pass === 0 ? 'rgba(6,9,14,0.22)' : 'rgba(6,9,14,0.42)';
      ctx.fill();
    }
    this.shadowDrawn = drawn;
    this.shadowGap = count ? gap : NaN;
  }

  /**
   * Adds to the current path (`ctx`: moveTo, lineTo, closePath) the screen
   * outline of the convex polygon `hull` (n xy pairs, counter-clockwise; one
   * or two points too) widened by `r` — an arc around each corner between its
   * edges' outward normals, a vertex every 2π/SHADOW_DISC — laid on the
   * terrain (2 mm above it). False if nothing was added (clipped away).
   */
  shadowOutline(cam, hull, n, r, ctx) {
    const w = this.shadowWorld ?? (this.shadowWorld = new Float64Array(3 * 8 * (SHADOW_DISC + 2)));
    let m = 0;
    const put = (x, y) => {
      w[m] = x;
      w[m + 1] = y;
      w[m + 2] = this.groundHeight(x, y) + 0.002;
      m += 3;
    };
    const step = (2 * Math.PI) / SHADOW_DISC;
    for (let i = 0; i < n; i++) {
      const x = hull[2 * i], y = hull[2 * i + 1];
      if (r <= 0) {
        put(x, y);
        continue;
      }
      const ip = (i + n - 1) % n, inx = (i + 1) % n;
      // Outward normals of the edge into this corner and the edge out of it (a lone point: all round).
      const a0 = n === 1 ? 0 : Math.atan2(-(x - hull[2 * ip]), y - hull[2 * ip + 1]);
      let a1 = n === 1 ? 2 * Math.PI : Math.atan2(-(hull[2 * inx] - x), hull[2 * inx + 1] - y);
      while (a1 < a0) a1 += 2 * Math.PI;
      if (n === 2 && a1 - a0 < 1e-9) a1 += Math.PI; // two points: a half circle at each end
      const k = Math.max(1, Math.ceil((a1 - a0) / step));
      for (let j = 0; j <= k; j++) {
        if (n === 1 && j === k) break;
        const t = a0 + ((a1 - a0) * j) / k;
        put(x + r * Math.cos(t), y + r * Math.sin(t));
      }
    }
    const count = m / 3;
    if (count < 3) return false;
    // Camera space, then the screen; a polygon reaching behind the near plane is clipped (rare: the generic path).
    const e = cam.eye, R = cam.right, U = cam.up, F = cam.forward;
    for (let q = 0; q < m; q += 3) {
      const d = (w[q] - e[0]) * F[0] + (w[q + 1] - e[1]) * F[1] + (w[q + 2] - e[2]) * F[2];
      if (d <= cam.near) {
        const pts = [];
        for (let c = 0; c < m; c += 3) pts.push([w[c], w[c + 1], w[c + 2]]);
        const sp = this.screenPolygon(cam, pts);
        if (!sp) return false;
        sp.screen.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
        ctx.closePath();
        return true;
      }
    }
    const cx = cam.width / 2, cy = cam.height / 2, f = cam.focal;
    for (let q = 0; q < m; q += 3) {
      const dx = w[q] - e[0], dy = w[q + 1] - e[1], dz = w[q + 2] - e[2];
      const s = f / (dx * F[0] + dy * F[1] + dz * F[2]);
      const sx = cx + (dx * R[0] + dy * R[1] + dz * R[2]) * s;
      const sy = cy - (dx * U[0] + dy * U[1] + dz * U[2]) * s;
      if (q === 0) ctx.moveTo(sx, sy);
      else ctx.lineTo(sx, sy);
    }
    ctx.closePath();
    return true;
  }

  // --- the humanoid ---------------------------------------------------------

  collectGeoms(cam, poses, prims) {
    if (!poses) return;
    const self = this;
    for (let g = 0; g < this.geoms.length; g++) {
      const geom = this.geoms[g];
      const scr = this.screen[g];
      scr.visible = false;
      const o = g * 12;
      const R = poses.subarray(o, o + 9);
      const px = poses[o + 9], py = poses[o + 10], pz = poses[o + 11];
      if (geom.shape === 'capsule' || geom.shape === 'cylinder') {
        const [r, hl] = geom.size;
        const ax = R[6], ay = R[7], az = R[8];
        const a = cam.toCamera(px - ax * hl, py - ay * hl, pz - az * hl, [0, 0, 0]);
        const b = cam.toCamera(px + ax * hl, py + ay * hl, pz + az * hl, [0, 0, 0]);
        if (a[2] <= cam.near || b[2] <= cam.near) continue;
        const pa = cam.projectCamera(a, [0, 0, 0]), pb = cam.projectCamera(b, [0, 0, 0]);
        const depth = (a[2] + b[2]) / 2;
        const rs = r * cam.scaleAt(depth);
        Object.assign(scr, { visible: true, kind: 'segment', ax: pa[0], ay: pa[1], bx: pb[0], by: pb[1], r: rs, depth });
        // Shade by how much the axis faces the light (a cylinder's best side).
        const dot = ax * LIGHT[0] + ay * LIGHT[1] + az * LIGHT[2];
        const shade = 0.62 + 0.45 * Math.sqrt(Math.max(0, 1 - dot * dot));
        prims.push({ depth, draw: (ctx) => self.drawCapsule(ctx, pa, pb, rs, geom, shade) });
      } else if (geom.shape === 'sphere') {
        const [r] = geom.size;
        const c = cam.toCamera(px, py, pz, [0, 0, 0]);
        if (c[2] <= cam.near) continue;
        const p = cam.projectCamera(c, [0, 0, 0]);
        const rs = r * cam.scaleAt(c[2]);
        Object.assign(scr, { visible: true, kind: 'disc', ax: p[0], ay: p[1], bx: p[0], by: p[1], r: rs, depth: c[2] });
        prims.push({ depth: c[2], draw: (ctx) => self.drawSphere(ctx, p, rs, geom) });
      } else if (geom.shape === 'box') {
        const [hx, hy, hz] = geom.size;
        const ex = [R[0] * hx, R[1] * hx, R[2] * hx], ey = [R[3] * hy, R[4] * hy, R[5] * hy], ez = [R[6] * hz, R[7] * hz, R[8] * hz];
        const c = cam.toCamera(px, py, pz, [0, 0, 0]);
        if (c[2] <= cam.near) continue;
        const faces = [];
        const axes = [ex, ey, ez];
        for (let k = 0; k < 3; k++) {
          for (const s of [1, -1]) {
            const nrm = [axes[k][0] * s, axes[k][1] * s, axes[k][2] * s];
            const fc = [px + nrm[0], py + nrm[1], pz + nrm[2]];
            // Visible if the face's outward normal points at the eye.
            const toEye = [cam.eye[0] - fc[0], cam.eye[1] - fc[1], cam.eye[2] - fc[2]];
            if (nrm[0] * toEye[0] + nrm[1] * toEye[1] + nrm[2] * toEye[2] <= 0) continue;
            const u = axes[(k + 1) % 3], v = axes[(k + 2) % 3];
            const corners = [
              [fc[0] + u[0] + v[0], fc[1] + u[1] + v[1], fc[2] + u[2] + v[2]],
              [fc[0] - u[0] + v[0], fc[1] - u[1] + v[1], fc[2] - u[2] + v[2]],
              [fc[0] - u[0] - v[0], fc[1] - u[1] - v[1], fc[2] - u[2] - v[2]],
              [fc[0] + u[0] - v[0], fc[1] + u[1] - v[1], fc[2] + u[2] - v[2]],
            ];
            const sp = this.screenPolygon(cam, corners);
            if (sp) faces.push({ screen: sp.screen, fill: rgb(geom.color, lambert(normalize(nrm)), geom.alpha) });
          }
        }
        const p = cam.projectCamera(c, [0, 0, 0]);
        const rs = Math.max(hx, hy, hz) * cam.scaleAt(c[2]);
        Object.assign(scr, { visible: true, kind: 'disc', ax: p[0], ay: p[1], bx: p[0], by: p[1], r: rs * 0.8, depth: c[2] });
        const outline = rgb(geom.color, 0.45, geom.alpha);
        prims.push({
          depth: c[2],
          draw(ctx) {
            ctx.lineJoin = 'round';
            ctx.lineWidth = 0.8;
            ctx.strokeStyle = outline;
            for (const fc of faces) {
              ctx.beginPath();
              fc.screen.forEach((q, i) => (i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
              ctx.closePath();
              ctx.fillStyle = fc.fill;
              ctx.fill();
              ctx.stroke();
            }
          },
        });
      }
    }
  }

  /** The skeleton's bones (capsules between body origins) and joints. */
  collectBones(cam, poses, prims) {
    if (!poses || this.bones.length === 0) return;
    const base = this.geoms.length;
    const bone = { color: [0.62, 0.68, 0.76], alpha: 1 };
    const joint = { color: [0.85, 0.78, 0.55], alpha: 1 };
    for (let k = 0; k < this.bones.length; k++) {
      const { body, parent } = this.bones[k];
      const scr = this.screen[base + k];
      scr.visible = false;
      const pa = poses.subarray(12 * parent + 9, 12 * parent + 12), pb = poses.subarray(12 * body + 9, 12 * body + 12);
      const a = cam.toCamera(pa[0], pa[1], pa[2], [0, 0, 0]);
      const b = cam.toCamera(pb[0], pb[1], pb[2], [0, 0, 0]);
      if (a[2] <= cam.near || b[2] <= cam.near) continue;
      const sa = cam.projectCamera(a, [0, 0, 0]), sb = cam.projectCamera(b, [0, 0, 0]);
      const depth = (a[2] + b[2]) / 2;
      const rs = this.boneRadius * cam.scaleAt(depth);
      Object.assign(scr, { visible: true, kind: 'segment', ax: sa[0], ay: sa[1], bx: sb[0], by: sb[1], r: rs, depth });
      prims.push({ depth, draw: (ctx) => this.drawCapsule(ctx, sa, sb, rs, bone, 0.9) });
      const rj = 1.3 * this.boneRadius * cam.scaleAt(b[2]);
      prims.push({ depth: b[2] - 1e-4, draw: (ctx) => this.drawSphere(ctx, sb, rj, joint) });
    }
  }

  drawCapsule(ctx, pa, pb, rs, geom, shade) {
    let nx = -(pb[1] - pa[1]), ny = pb[0] - pa[0];
    const len = Math.hypot(nx, ny);
    if (len < 0.5) {
      this.drawSphere(ctx, pa, rs, geom);
      return;
    }
    nx /= len;
    ny /= len;
    // Light comes from the upper left on screen: put the highlight on that side.
    if (nx + ny > 0) {
      nx = -nx;
      ny = -ny;
    }
    const mx = (pa[0] + pb[0]) / 2, my = (pa[1] + pb[1]) / 2;
    const grad = ctx.createLinearGradient(mx + nx * rs, my + ny * rs, mx - nx * rs, my - ny * rs);
    grad.addColorStop(0, rgb(geom.color, shade * 1.18, geom.alpha));
    grad.addColorStop(0.45, rgb(geom.color, shade, geom.alpha));
    grad.addColorStop(1, rgb(geom.color, shade * 0.55, geom.alpha));
    ctx.lineCap = 'round';
    // Dark rim first, then the body, for a crisp silhouette.
    ctx.strokeStyle = rgb(geom.color, 0.35, geom.alpha);
    ctx.lineWidth = 2 * rs + 1.2;
    ctx.beginPath();
    ctx.moveTo(pa[0], pa[1]);
    ctx.lineTo(pb[0], pb[1]);
    ctx.stroke();
    ctx.strokeStyle = grad;
    ctx.lineWidth = 2 * rs;
    ctx.stroke();
  }

  drawSphere(ctx, p, rs, geom) {
    const grad = ctx.createRadialGradient(p[0] - rs * 0.35, p[1] - rs * 0.4, rs * 0.1, p[0], p[1], rs);
    grad.addColorStop(0, rgb(geom.color, 1.2, geom.alpha));
    grad.addColorStop(0.7, rgb(geom.color, 0.92, geom.alpha));
    grad.addColorStop(1, rgb(geom.color, 0.6, geom.alpha));
    ctx.beginPath();
    ctx.arc(p[0], p[1], Math.max(0.5, rs), 0, 2 * Math.PI);
    ctx.fillStyle = grad;
    ctx.fill();
    ctx.strokeStyle = rgb(geom.color, 0.35, geom.alpha);
    ctx.lineWidth = 0.8;
    ctx.stroke();
  }

  // --- overlays -------------------------------------------------------------

  drawSupport(cam, f) {
    const z = f.supportHeight + 0.003;
    const pts = [];
    for (let i = 0; i + 1 < f.support.length; i += 2) pts.push([f.support[i], f.support[i + 1], z]);
    if (pts.length >= 3) {
      this.fillWorldPolygon(cam, pts, 'rgba(82,209,138,0.22)', 'rgba(82,209,138,0.85)');
    } else if (pts.length === 2) {
      this.ctx.strokeStyle = 'rgba(82,209,138,0.85)';
      this.ctx.lineWidth = 2;
      this.worldLine(cam, pts[0], pts[1]);
    }
  }

  drawContacts(cam, f) {
    if (!f.contacts) return;
    const ctx = this.ctx;
    const cf = this.cf, S = this.contactStride;
    const c = f.contacts;
    for (let k = 0; k < f.contactCount; k++) {
      const o = k * S;
      const active = c[o + cf.active] > 0.5;
      if (!active) continue;
      const p = [c[o + cf.x], c[o + cf.y], c[o + cf.z]];
      const n = [c[o + cf.nx], c[o + cf.ny], c[o + cf.nz]];
      const force = [c[o + cf.fx], c[o + cf.fy], c[o + cf.fz]];
      const slipping = cf.slip !== undefined && c[o + cf.slip] > 0.5;
      // The controller's cone (μ_ctrl) or QP pyramid; with no controller, the simulator's μ there.
      // (The controller writes its cones about world z, eq. 23; the simulator's are about the terrain normal.)
      const ctrl = f.controller !== false;
      const mu = ctrl ? this.coneMu : c[o + cf.mu];
      if (this.show.cones) this.drawCone(cam, p, ctrl ? [0, 0, 1] : n, mu, slipping, ctrl ? this.coneSides : 0);
      if (this.show.forces) {
        const fn = Math.hypot(force[0], force[1], force[2]);
        const len = Math.min(fn * this.forceScale, this.forceMaxLen);
        if (fn > 1e-6) {
          const s = len / fn;
          const tip = [p[0] + force[0] * s, p[1] + force[1] * s, p[2] + force[2] * s];
          if (len >= this.forceMaxLen) ctx.setLineDash([5, 3]);
          this.drawArrow(cam, p, tip, slipping ? '#ff6b6b' : '#ffb347', 2);
          ctx.setLineDash([]);
        }
      }
      const s = cam.project(p[0], p[1], p[2], TMP);
      if (s[2] > cam.near) {
        ctx.beginPath();
        ctx.arc(s[0], s[1], 2.6, 0, 2 * Math.PI);
        ctx.fillStyle = slipping ? '#ff6b6b' : '#52d18a';
        ctx.fill();
      }
    }
  }

  /**
   * Friction cone, eq. (9): apex at the contact, axis along the normal, half-angle atan(μ).
   * `sides` > 0: the QP's pyramid, eq. (11), inscribed in the cone — its faces
   * normal to the world directions 2πs/N (as in control/qp.rs), its edges on the cone.
   * The controller's cones and pyramids are about world z (control/conic.rs, qp.rs).
   */
  drawCone(cam, p, n, mu, slipping, sides = 0) {
    // Two unit vectors orthogonal to n (for the pyramid: world x and y, as the QP writes it).
    let u, v;
    if (sides > 0) {
      u = [1, 0, 0];
      v = [0, 1, 0];
    } else {
      const a = Math.abs(n[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
      u = normalize([n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]]);
      v = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]];
    }
    const hgt = this.coneHeight, rad = mu * this.coneHeight;
    const rim = [];
    const N = sides > 0 ? sides : 18;
    const phase = sides > 0 ? Math.PI / sides : 0;
    for (let i = 0; i < N; i++) {
      const t = phase + (2 * Math.PI * i) / N;
      const ct = Math.cos(t) * rad, st = Math.sin(t) * rad;
      rim.push([p[0] + n[0] * hgt + u[0] * ct + v[0] * st, p[1] + n[1] * hgt + u[1] * ct + v[1] * st, p[2] + n[2] * hgt + u[2] * ct + v[2] * st]);
    }
    const apex = cam.project(p[0], p[1], p[2], [0, 0, 0]);
    if (apex[2] <= cam.near) return;
    const sr = rim.map((q) => cam.project(q[0], q[1], q[2], [0, 0, 0]));
    if (sr.some((q) => q[2] <= cam.near)) return;
    const ctx = this.ctx;
    const color = slipping ? '255,107,107' : '95,179,255';
    ctx.fillStyle = `rgba(${color},0.10)`;
    ctx.strokeStyle = `rgba(${color},0.45)`;
    ctx.lineWidth = 0.8;
    // Side surface as a fan of triangles, then the rim.
    ctx.beginPath();
    for (let i = 0; i < N; i++) {
      const q = sr[i], r = sr[(i + 1) % N];
      ctx.moveTo(apex[0], apex[1]);
      ctx.lineTo(q[0], q[1]);
      ctx.lineTo(r[0], r[1]);
      ctx.closePath();
    }
    ctx.fill();
    ctx.beginPath();
    sr.forEach((q, i) => (i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
    ctx.closePath();
    ctx.stroke();
    // Silhouette generators: the leftmost and rightmost rim points on screen.
    let lo = 0, hi = 0;
    for (let i = 1; i < N; i++) {
      if (sr[i][0] < sr[lo][0]) lo = i;
      if (sr[i][0] > sr[hi][0]) hi = i;
    }
    ctx.beginPath();
    ctx.moveTo(sr[lo][0], sr[lo][1]);
    ctx.lineTo(apex[0], apex[1]);
    ctx.lineTo(sr[hi][0], sr[hi][1]);
    ctx.stroke();
  }

  drawArrow(cam, from, to, color, width) {
    const a = cam.project(from[0], from[1], from[2], [0, 0, 0]);
    const b = cam.project(to[0], to[1], to[2], [0, 0, 0]);
    if (a[2] <= cam.near || b[2] <= cam.near) return;
    const ctx = this.ctx;
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (len < 1) return;
    const ux = dx / len, uy = dy / len;
    const head = Math.min(10, len * 0.4);
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = width;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0] - ux * head * 0.8, b[1] - uy * head * 0.8);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(b[0], b[1]);
    ctx.lineTo(b[0] - ux * head - uy * head * 0.45, b[1] - uy * head + ux * head * 0.45);
    ctx.lineTo(b[0] - ux * head + uy * head * 0.45, b[1] - uy * head - ux * head * 0.45);
    ctx.closePath();
    ctx.fill();
  }

  drawCom(cam, f) {
    const ctx = this.ctx;
    const color = f.comInside === false ? '#ff6b6b' : '#ffe066';
    const c = f.com, g = f.comGround;
    // Dashed plumb line to the ground projection.
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.2;
    this.worldLine(cam, c, g);
    ctx.setLineDash([]);
    const sg = cam.project(g[0], g[1], g[2] + 0.003, [0, 0, 0]);
    if (sg[2] > cam.near) {
      const r = Math.max(3, 0.03 * this.scale * cam.scaleAt(sg[2]));
      ctx.beginPath();
      ctx.ellipse(sg[0], sg[1], r, r * Math.max(0.25, Math.abs(Math.sin(cam.pitch))), 0, 0, 2 * Math.PI);
      ctx.strokeStyle = color;
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    // The usual CoM symbol: a disc with alternating quadrants.
    const sc = cam.project(c[0], c[1], c[2], [0, 0, 0]);
    if (sc[2] > cam.near) {
      const r = Math.max(4, 0.035 * this.scale * cam.scaleAt(sc[2]));
      for (let q = 0; q < 4; q++) {
        ctx.beginPath();
        ctx.moveTo(sc[0], sc[1]);
        ctx.arc(sc[0], sc[1], r, (q * Math.PI) / 2, ((q + 1) * Math.PI) / 2);
        ctx.closePath();
        ctx.fillStyle = q % 2 ? '#111' : color;
        ctx.fill();
      }
      ctx.beginPath();
      ctx.arc(sc[0], sc[1], r, 0, 2 * Math.PI);
      ctx.strokeStyle = '#111';
      ctx.lineWidth = 1;
      ctx.stroke();
    }
  }

  drawCop(cam, p) {
    const s = cam.project(p[0], p[1], p[2] + 0.004, [0, 0, 0]);
    if (s[2] <= cam.near) return;
    const ctx = this.ctx;
    const r = 5;
    ctx.beginPath();
    ctx.moveTo(s[0], s[1] - r);
    ctx.lineTo(s[0] + r, s[1]);
    ctx.lineTo(s[0], s[1] + r);
    ctx.lineTo(s[0] - r, s[1]);
    ctx.closePath();
    ctx.fillStyle = '#ff5db1';
    ctx.fill();
    ctx.strokeStyle = '#2a0a1a';
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  drawDrag(cam, d) {
    this.drawArrow(cam, d.from, d.to, '#ffd28a', 2.5);
    const s = cam.project(d.from[0], d.from[1], d.from[2], [0, 0, 0]);
    if (s[2] > cam.near) {
      this.ctx.beginPath();
      this.ctx.arc(s[0], s[1], 4, 0, 2 * Math.PI);
      this.ctx.fillStyle = '#ffd28a';
      this.ctx.fill();
    }
  }

  /** The geom under a screen point (CSS pixels), nearest first; null if none. */
  pick(sx, sy) {
    let best = null;
    for (let g = 0; g < this.screen.length; g++) {
      const s = this.screen[g];
      if (!s.visible) continue;
      const dx = s.bx - s.ax, dy = s.by - s.ay;
      const l2 = dx * dx + dy * dy;
      let t = l2 > 0 ? ((sx - s.ax) * dx + (sy - s.ay) * dy) / l2 : 0;
      t = Math.max(0, Math.min(1, t));
      const d = Math.hypot(sx - (s.ax + t * dx), sy - (s.ay + t * dy));
      if (d <= Math.max(s.r, 4) && (!best || s.depth < best.depth)) {
        best = g < this.geoms.length ? { geom: g, depth: s.depth } : { bone: g - this.geoms.length, body: this.bones[g - this.geoms.length].body, depth: s.depth };
      }
    }
    return best;
  }
}

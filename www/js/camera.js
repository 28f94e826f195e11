// Orbit camera with perspective projection onto a 2D canvas.
//
// World frame as in the crate: z up, x forward (the robot faces +x), y to the
// robot's left. The camera orbits a target point: `yaw` about z (0 = looking
// along -x from the +x side), `pitch` above the horizon, `distance` in metres.

/**
 * Camera views: yaw about z (0: from the front, +x), pitch above the horizon.
 * Set with `OrbitCamera.setView`, which also frames the robot (distance and
 * target scaled to it); the page's presets (shortcuts.js) and lessons use them.
 */
export const CAMERA_VIEWS = {
  side: { yaw: Math.PI / 2, pitch: 0.12, what: 'from the robot’s left: the sagittal plane of Figs. 6 and 9' },
  front: { yaw: 0, pitch: 0.15, what: 'from the front' },
  three: { yaw: (-62 * Math.PI) / 180, pitch: (14 * Math.PI) / 180, what: 'three-quarter view (the start)' },
};

export class OrbitCamera {
  constructor() {
    this.target = [0.1, 0, 0.8];
    this.yaw = (-62 * Math.PI) / 180;
    this.pitch = (14 * Math.PI) / 180;
    this.distance = 3.0;
    this.fovY = (40 * Math.PI) / 180;
    this.near = 0.05;
    this.follow = true;
    this.width = 1;
    this.height = 1;
    // The robot's size relative to humanoid26's (`frameRobot`): distances, zoom and follow band scale with it.
    this.scale = 1;
    this.viewDistance = this.distance;
    this.update();
  }

  /** Frames a robot `scale` times humanoid26's height (the view humanoid26 gets, scaled). */
  frameRobot(scale) {
    this.scale = scale;
    this.target = [0.1 * scale, 0, 0.8 * scale];
    this.distance = 3.0 * scale;
    // The distance the views (`setView`) frame the robot at (a phone's tall view sets it further).
    this.viewDistance = this.distance;
    this.update();
  }

  /**
   * One of CAMERA_VIEWS, framed as `frameRobot` frames the robot (`viewDistance`
   * and the target height scaled to it), aimed over `point` (the CoM) in x and y;
   * without a point the target stays where it is in x and y.
   */
  setView(name, point) {
    const v = CAMERA_VIEWS[name];
    if (!v) return false;
    this.yaw = v.yaw;
    this.pitch = v.pitch;
    this.distance = this.viewDistance;
    this.target = [point ? point[0] : this.target[0], point ? point[1] : this.target[1], 0.8 * this.scale];
    this.update();
    return true;
  }

  resize(width, height) {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
    this.update();
  }

  orbit(dYaw, dPitch) {
    this.yaw += dYaw;
    this.pitch = Math.min(1.45, Math.max(-0.25, this.pitch + dPitch));
    this.update();
  }

  zoom(factor) {
    this.distance = Math.min(25, Math.max(0.6 * this.scale, this.distance * factor));
    this.update();
  }

  /** Moves the target in the camera's screen plane by (dx, dy) pixels. */
  pan(dx, dy) {
    const s = (this.distance * 2 * Math.tan(this.fovY / 2)) / this.height;
    const r = this.right, u = this.up;
    for (let k = 0; k < 3; k++) this.target[k] += (-dx * r[k] + dy * u[k]) * s;
    this.update();
  }

  /** Eases the target towards `point` (the follow camera), keeping its own height band. */
  followPoint(point, dt) {
    const a = 1 - Math.exp(-dt * 3.0);
    this.target[0] += (point[0] - this.target[0]) * a;
    this.target[1] += (point[1] - this.target[1]) * a;
    const z = Math.min(1.4 * this.scale, Math.max(0.4 * this.scale, point[2]));
    this.target[2] += (z - this.target[2]) * a * 0.5;
    this.update();
  }

  update() {
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const t = this.target;
    this.eye = [t[0] + this.distance * cp * cy, t[1] + this.distance * cp * sy, t[2] + this.distance * sp];
    // forward f = -(offset)/|offset|; right = f × z; up = right × f.
    const f = [-cp * cy, -cp * sy, -sp];
    let r = [f[1], -f[0], 0];
    const rn = Math.hypot(r[0], r[1]) || 1;
    r = [r[0] / rn, r[1] / rn, 0];
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    this.forward = f;
    this.right = r;
    this.up = u;
    this.focal = this.height / 2 / Math.tan(this.fovY / 2);
  }

  /** Camera coordinates of a world point: out = [x right, y up, z depth]. */
  toCamera(x, y, z, out) {
    const e = this.eye;
    const dx = x - e[0], dy = y - e[1], dz = z - e[2];
    const r = this.right, u = this.up, f = this.forward;
    out[0] = dx * r[0] + dy * r[1] + dz * r[2];
    out[1] = dx * u[0] + dy * u[1] + dz * u[2];
    out[2] = dx * f[0] + dy * f[1] + dz * f[2];
    return out;
  }

  /** Screen position (CSS pixels) and depth of a world point: out = [sx, sy, depth]; depth <= near means behind. */
  project(x, y, z, out) {
    this.toCamera(x, y, z, out);
    const d = out[2];
    if (d <= this.near) {
      out[2] = d;
      return out;
    }
    const s = this.focal / d;
    out[0] = this.width / 2 + out[0] * s;
    out[1] = this.height / 2 - out[1] * s;
    return out;
  }

  /** Projects a camera-space point (already known to be in front). */
  projectCamera(c, out) {
    const s = this.focal / c[2];
    out[0] = this.width / 2 + c[0] * s;
    out[1] = this.height / 2 - c[1] * s;
    out[2] = c[2];
    return out;
  }

  /** Pixels per metre at a given depth. */
  scaleAt(depth) {
    return this.focal / Math.max(depth, this.near);
  }

  /** The world ray through a screen pixel: { origin, dir }. */
  ray(sx, sy) {
    const xc = (sx - this.width / 2) / this.focal;
    const yc = -(sy - this.height / 2) / this.focal;
    const r = this.right, u = this.up, f = this.forward;
    const d = [f[0] + xc * r[0] + yc * u[0], f[1] + xc * r[1] + yc * u[1], f[2] + xc * r[2] + yc * u[2]];
    const n = Math.hypot(d[0], d[1], d[2]);
    return { origin: this.eye.slice(), dir: [d[0] / n, d[1] / n, d[2] / n] };
  }

  /** The world point under a pixel on the plane through `point` facing the camera. */
  pointOnViewPlane(sx, sy, point) {
    const { origin, dir } = this.ray(sx, sy);
    const f = this.forward;
    const denom = dir[0] * f[0] + dir[1] * f[1] + dir[2] * f[2];
    const t = ((point[0] - origin[0]) * f[0] + (point[1] - origin[1]) * f[1] + (point[2] - origin[2]) * f[2]) / denom;
    return [origin[0] + t * dir[0], origin[1] + t * dir[1], origin[2] + t * dir[2]];
  }
}

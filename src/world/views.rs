//! Views of the world for drawing: poses of geoms, bodies and sites, the
//! contact points, the support polygon and the terrain, as flat `f64` slices
//! over buffers sized once (valid until the next step).

use super::{invalid, World};
use crate::dynamics::forward_kinematics_pose;
use crate::error::Error;
use crate::geometry;
use crate::sim::ContactKind;
use crate::spatial::{Transform, Vector3};

/// Names of the per-contact-point values of [`World::contact_view`], in order.
pub const CONTACT_FIELDS: [&str; 12] = ["x", "y", "z", "fx", "fy", "fz", "nx", "ny", "nz", "mu", "active", "slip"];
/// Values per contact point.
pub const CONTACT_STRIDE: usize = CONTACT_FIELDS.len();
/// Values per pose: the rotation's 9 entries column by column, then the translation.
pub const POSE_STRIDE: usize = 12;
/// The head of [`World::plan_view`]: the desired CoM (eq. 26) and each foot's
/// desired position while it tracks a path (eqs. 24–25; NaN when held).
pub const PLAN_HEAD_FIELDS: [&str; 9] = ["com_x", "com_y", "com_z", "left_x", "left_y", "left_z", "right_x", "right_y", "right_z"];
/// Then, per contact point of the controller: where it is, the force the controller planned there, in support (0/1).
pub const PLAN_FIELDS: [&str; 7] = ["x", "y", "z", "fx", "fy", "fz", "support"];
/// Values per planned contact point.
pub const PLAN_STRIDE: usize = PLAN_FIELDS.len();

/// The terrain sampled on a regular grid, for drawing (the page has no other view of it).
#[derive(Clone, Debug, PartialEq)]
pub struct TerrainGrid {
    /// Preset name ("flat", "uneven", "slippery").
    pub kind: &'static str,
    /// Friction outside every patch.
    pub mu_base: f64,
    /// Grid origin (m) and spacing (m); node (i, j) is at (x0 + i·dx, y0 + j·dx).
    pub x0: f64,
    pub y0: f64,
    pub dx: f64,
    pub nx: usize,
    pub ny: usize,
    /// Heights (m) and friction at the nodes, x fastest: `heights[j * nx + i]`.
    pub heights: Vec<f64>,
    pub mu: Vec<f64>,
}

impl World {
    // --- views for drawing ---------------------------------------------------

    /// World pose of every geom (`POSE_STRIDE` values each, in `model.geoms` order).
    pub fn geom_poses(&mut self) -> &[f64] {
        forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
        for (k, g) in self.model.geoms.iter().enumerate() {
            let x = self.data.world_from_body[g.body] * g.body_from_geom;
            write_pose(&x, &mut self.geom_poses[k * POSE_STRIDE..(k + 1) * POSE_STRIDE]);
        }
        &self.geom_poses
    }

    /// World pose of every body (`POSE_STRIDE` values each; body 0 is the world).
    pub fn body_poses(&mut self) -> &[f64] {
        forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
        for i in 0..self.model.nbodies() {
            let x = self.data.world_from_body[i];
            write_pose(&x, &mut self.body_poses[i * POSE_STRIDE..(i + 1) * POSE_STRIDE]);
        }
        &self.body_poses
    }

    /// World position of every site (3 values each).
    /// World positions of the robot description's sole points (foot by foot,
    /// in the description's order) at the current pose. Allocates: for reports, not loops.
    pub fn sole_positions(&mut self) -> Vec<[f64; 3]> {
        forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
        let d = &self.description;
        (0..2).flat_map(|k| d.sole_world(&self.data, k).map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>()).collect()
    }

    /// What the controller planned at its last step, beside what the simulator
    /// does: [`PLAN_HEAD_FIELDS`], then [`PLAN_STRIDE`] values per contact point
    /// of the controller (its feet's corners, [`PLAN_FIELDS`]) at the current
    /// pose. Empty without a controller.
    pub fn plan_view(&mut self) -> &[f64] {
        let Some((c, com, feet)) = self.brain.plan() else { return &[] };
        let n = PLAN_HEAD_FIELDS.len() + PLAN_STRIDE * c.output().forces.len();
        if self.plan.len() != n {
            return &[];
        }
        forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
        self.plan[..3].copy_from_slice(&com);
        for (k, f) in feet.iter().enumerate() {
            self.plan[3 + 3 * k..6 + 3 * k].copy_from_slice(&f.unwrap_or([f64::NAN; 3]));
        }
        let active = c.task_space().active_points;
        let mut p = 0;
        for foot in c.feet() {
            let x = &self.data.world_from_body[foot.body];
            for point in &foot.points {
                let w = x.transform_point(point);
                let f = c.output().forces[p];
                let o = PLAN_HEAD_FIELDS.len() + PLAN_STRIDE * p;
                self.plan[o..o + PLAN_STRIDE].copy_from_slice(&[w.x, w.y, w.z, f.x, f.y, f.z, if active.contains(&p) { 1.0 } else { 0.0 }]);
                p += 1;
            }
        }
        &self.plan
    }

    pub fn site_positions(&mut self) -> &[f64] {
        forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
        for (k, s) in self.model.sites.iter().enumerate() {
            let p = self.data.world_from_body[s.body].transform_point(&s.body_from_frame.translation);
            self.site_positions[3 * k..3 * k + 3].copy_from_slice(p.as_slice());
        }
        &self.site_positions
    }

    /// Every contact point of the last step (`CONTACT_STRIDE` values each, see
    /// [`CONTACT_FIELDS`]): position, force on the robot, terrain normal, the
    /// terrain's μ under it, active and slipping flags (0/1).
    pub fn contact_view(&mut self) -> &[f64] {
        let out = self.sim.output();
        let terrain = self.sim.terrain();
        for (k, c) in out.contacts.iter().enumerate() {
            let o = k * CONTACT_STRIDE;
            let row = &mut self.contacts[o..o + CONTACT_STRIDE];
            row[0..3].copy_from_slice(c.position.as_slice());
            row[3..6].copy_from_slice(c.force.as_slice());
            let n = if c.normal.norm() > 0.5 { c.normal } else { Vector3::z() };
            row[6..9].copy_from_slice(n.as_slice());
            row[9] = terrain.friction(c.position.x, c.position.y);
            row[10] = if c.in_contact { 1.0 } else { 0.0 };
            row[11] = if c.slipping { 1.0 } else { 0.0 };
        }
        &self.contacts
    }

    /// The support polygon: convex hull of the active sole points, counter-clockwise,
    /// as x, y pairs (empty without support).
    pub fn support_polygon(&mut self) -> &[f64] {
        self.hull_scratch.clear();
        let out = self.sim.output();
        for (p, c) in self.sim.contact_points().iter().zip(&out.contacts) {
            if p.kind == ContactKind::Sole && c.in_contact {
                self.hull_scratch.push([c.position.x, c.position.y]);
            }
        }
        let n = geometry::convex_hull_in_place(&mut self.hull_scratch);
        self.hull_scratch.truncate(n);
        self.support.clear();
        for p in &self.hull_scratch {
            self.support.extend_from_slice(p);
        }
        &self.support
    }

    /// The terrain sampled every `dx` m over the rectangle [x0, x1] × [y0, y1].
    pub fn terrain_grid(&self, x0: f64, x1: f64, y0: f64, y1: f64, dx: f64) -> Result<TerrainGrid, Error> {
        let ok = [x0, x1, y0, y1, dx].iter().all(|v| v.is_finite()) && x1 > x0 && y1 > y0 && dx > 0.0;
        let nx = ((x1 - x0) / dx).floor() as usize + 1;
        let ny = ((y1 - y0) / dx).floor() as usize + 1;
        if !ok || nx * ny > 1_000_000 {
            return Err(invalid(format!(
                "terrain grid: need x0 < x1, y0 < y1, dx > 0 and at most 1e6 nodes, got [{x0}, {x1}] × [{y0}, {y1}] every {dx}"
            )));
        }
        let terrain = self.sim.terrain();
        let mut heights = Vec::with_capacity(nx * ny);
        let mut mu = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                let (x, y) = (x0 + i as f64 * dx, y0 + j as f64 * dx);
                heights.push(terrain.height(x, y));
                mu.push(terrain.friction(x, y));
            }
        }
        Ok(TerrainGrid {
            kind: self.settings.terrain.name(),
            mu_base: terrain.friction,
            x0,
            y0,
            dx,
            nx,
            ny,
            heights,
            mu,
        })
    }
}

fn write_pose(x: &Transform, out: &mut [f64]) {
    out[0..9].copy_from_slice(x.rotation.as_slice()); // nalgebra stores column-major
    out[9..12].copy_from_slice(x.translation.as_slice());
}

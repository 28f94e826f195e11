//! The world's status for the page's HUD and explainer (`demo.status()`,
//! serialized with camelCase names as `DemoStatus`), built on request.

use super::World;
use crate::behavior::Behavior;
use crate::control::{Formulation, SolverBackend};
use crate::dynamics::{center_of_mass, forward_kinematics};
use crate::geometry;
use crate::sim::ContactKind;
use serde::Serialize;

/// One entry of the priority stack, for the explainer: a task and its current error.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TaskReport {
    pub name: String,
    /// ‖e‖ of the task's rows (task-rate units).
    pub error: f64,
}

/// One priority level (1 = highest) and its tasks.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LevelSummary {
    pub priority: usize,
    pub tasks: Vec<TaskReport>,
    /// The last step's solve of this level: interior-point iterations, and whether it
    /// was skipped as exact (held at zero error by a lower level, see
    /// [`crate::control::ControllerSettings::skip_achieved_levels`]).
    pub iterations: u32,
    pub skipped: bool,
    /// The solver that solved it.
    pub solver: SolverBackend,
}

/// A snapshot for the page's HUD and explainer (built on request, at frame rate;
/// it allocates). Serialized with camelCase names, it is the page's `DemoStatus`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct WorldStatus {
    pub time: f64,
    /// Current state of the state machine (its name), and the time spent in it (s).
    pub state: &'static str,
    pub state_time: f64,
    /// The behavior last triggered.
    pub behavior: Behavior,
    /// True once a point on a body other than the feet (hand, knee, pelvis, head) touched the ground ([`World::fell`]).
    pub fell: bool,
    /// Whether a controller drives the robot (false: zero torques, a passive robot).
    pub controller: bool,
    /// A sentence for the page when something is missing or went wrong, else `None`.
    pub message: Option<String>,
    pub com: [f64; 3],
    pub com_velocity: [f64; 3],
    /// The CoM's vertical projection onto the terrain.
    pub com_ground: [f64; 3],
    /// Centre of pressure of the sole forces (None without vertical force).
    pub cop: Option<[f64; 3]>,
    /// CoM projection inside the support polygon (None without support), and the
    /// signed distance to its boundary (m, positive inside).
    pub com_in_support: Option<bool>,
    pub support_margin: Option<f64>,
    /// Mean height of the active sole points (m), where the polygon is drawn.
    pub support_height: f64,
    pub pelvis_height: f64,
    /// Foot switches as the behavior sees them: any sole point of the foot touching.
    pub foot_contact: [bool; 2],
    pub contacts_active: usize,
    pub sole_contacts_active: usize,
    pub levels: Vec<LevelSummary>,
    pub control_hz: f64,
    pub formulation: Formulation,
    /// Solve time of the last control step (ms), NaN without a controller.
    pub last_solve_ms: f64,
    /// Control steps and simulation steps since the last reset.
    pub control_steps: u64,
    pub sim_steps: u64,
    /// Telemetry rows lost because nobody took them in time.
    pub telemetry_dropped: u64,
}

impl World {
    /// A snapshot for the HUD and the explainer (allocates; call at frame rate).
    pub fn status(&mut self) -> WorldStatus {
        let model = &*self.model;
        forward_kinematics(model, &mut self.data, self.sim.q(), self.sim.v());
        center_of_mass(model, &mut self.data);
        let com = self.data.com;
        let comv = self.data.com_velocity;
        let pelvis_height = self.data.world_from_body[self.landmarks.torso].translation.z;
        let t = self.sim.time();
        let out = self.sim.output();
        let cop = out.center_of_pressure.map(|p| [p.x, p.y, p.z]);
        let (contacts_active, sole_contacts_active) = (out.contacts_active, out.sole_contacts_active);
        let mut zsum = 0.0;
        let mut zn = 0usize;
        for (p, c) in self.sim.contact_points().iter().zip(&out.contacts) {
            if p.kind == ContactKind::Sole && c.in_contact {
                zsum += c.position.z;
                zn += 1;
            }
        }
        let ground = self.sim.terrain().height(com.x, com.y);
        let support_height = if zn > 0 { zsum / zn as f64 } else { ground };
        let foot_contact = self.foot_switches();
        self.support_polygon();
        let (com_in_support, support_margin) = match geometry::polygon_margin(&self.hull_scratch, [com.x, com.y]) {
            Some(m) => (Some(m > 0.0), Some(m)),
            None => (None, None),
        };
        let names = self.brain.state_names();
        let fell = self.body_touched;
        let message = match &self.stopped {
            Some(why) => Some(format!("The simulation stopped: {why}. Reset to go on.")),
            None => self.brain.message(),
        };
        WorldStatus {
            time: t,
            state: names.get(self.brain.state()).copied().unwrap_or("?"),
            state_time: self.brain.state_time(t),
            behavior: self.behavior,
            fell,
            controller: self.has_controller(),
            message,
            com: [com.x, com.y, com.z],
            com_velocity: [comv.x, comv.y, comv.z],
            com_ground: [com.x, com.y, ground],
            cop,
            com_in_support,
            support_margin,
            support_height,
            pelvis_height,
            foot_contact,
            contacts_active,
            sole_contacts_active,
            levels: self.brain.levels(),
            control_hz: self.settings.control_hz,
            formulation: self.settings.controller.formulation,
            last_solve_ms: self.last_report.solve_ms,
            control_steps: self.control_steps,
            sim_steps: self.sim_steps,
            telemetry_dropped: self.telemetry_dropped,
        }
    }
}

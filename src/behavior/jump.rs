//! The standing broad jump (section IV-C, Fig. 8): Balance → Squat → Thrust →
//! Flight → Land → Balance.
//!
//! * Squat: the desired CoM lowers (and moves toward the toes), cubic.
//! * Thrust: the desired CoM steps up and forward and advances at a constant
//!   velocity (eq. 26 with the thrust gains); ends when both knees have
//!   extended past a threshold, both switches open, or on a timeout.
//! * Flight: the desired CoM follows the ballistic path from takeoff; the feet,
//!   ballistic with it, move smoothly to their landing offsets and turn flat.
//!   After a takeoff too slow to bring the CoM back to its landing height
//!   (a weak robot's), the legs do not extend to those offsets: the feet
//!   rise `land_lift` from where they were (docs/robots.md, the dm_control
//!   humanoid's jump).
//! * Land: a softened CoM PD over the middle of the support, below standing
//!   height, on the balance regime's commands (`balance.rs`).
//!
//! Priorities: in the stance states (1) feet, (2) centroidal momentum, (3)
//! pose; in flight (1) feet, (2) pose (Fig. 8); the Balance after a landing on
//! `jump.landed_stack`.

use super::balance::{self, BalanceMemory};
use super::shared::Shared;
use super::spline::{Cubic, Cubic3};
use super::{Commands, FootCommand, Sensors, State};
use crate::control::presets::HumanoidStack;
use crate::control::{FrameTarget, Support};
use crate::dynamics::point_velocity;
use crate::spatial::{axis_angle_rotation, Matrix3, Transform, Vector3};

const GRAVITY: f64 = 9.81;

/// What the jump's states remember from their entries.
#[derive(Clone, Copy, Debug)]
pub(super) struct JumpMemory {
    /// A jump has landed since the behavior started: the feet now stand on
    /// ground of unknown slope, so Balance no longer turns them level (see
    /// `level_kp`), and it turns the body upright and uses `landed_stack`.
    pub landed: bool,
    /// Squat: the CoM spline and the CoM it ends at.
    com_spline: Cubic3,
    com_hold: Vector3<f64>,
    /// Thrust: the desired CoM at entry, and the knee angles then (rad).
    thrust_com: Vector3<f64>,
    thrust_knees: [f64; 2],
    /// Flight: the CoM and its velocity at takeoff, each foot's offset spline
    /// relative to the ballistic CoM.
    takeoff_com: Vector3<f64>,
    takeoff_velocity: Vector3<f64>,
    offsets: [Cubic3; 2],
    /// Flight: each foot's rotation at takeoff, the rotation (body axes,
    /// scaled axis) from it to the landing rotation, and the blend s(t) ∈ [0, 1].
    flight_rot0: [Matrix3<f64>; 2],
    flight_axis: [Vector3<f64>; 2],
    flight_blend: Cubic,
}

impl JumpMemory {
    pub fn new() -> JumpMemory {
        let z = Vector3::zeros();
        JumpMemory {
            landed: false,
            com_spline: Cubic3::rest_to_rest(z, z, 1.0),
            com_hold: z,
            thrust_com: z,
            thrust_knees: [0.0; 2],
            takeoff_com: z,
            takeoff_velocity: z,
            offsets: [Cubic3::rest_to_rest(z, z, 1.0); 2],
            flight_rot0: [Matrix3::identity(); 2],
            flight_axis: [z; 2],
            flight_blend: Cubic::rest_to_rest(0.0, 0.0, 1.0),
        }
    }

    /// Balance → Squat after `balance_time`.
    pub fn leave_balance(core: &Shared, tau: f64) -> Option<State> {
        (tau >= core.settings.jump.balance_time).then_some(State::Squat)
    }

    /// The transition out of `state` (Squat, Thrust, Flight or Land), `tau` s after its entry.
    pub fn next_state(&self, core: &Shared, state: State, s: &Sensors, tau: f64) -> Option<State> {
        let js = &core.settings.jump;
        match state {
            State::Squat if tau >= js.squat_time => Some(State::Thrust),
            State::Thrust => {
                // Straighter than the threshold, and extended by the minimum since
                // the squat (a squat that bent the knees less than the threshold
                // would otherwise end Thrust in its first step).
                let knees = (0..2).all(|k| {
                    let q = core.body.knee_sign[k] * s.q[core.body.knee_q[k]];
                    q < js.knee_threshold && q < self.thrust_knees[k] - js.thrust_min_extension
                });
                let airborne = !s.foot_contact[0] && !s.foot_contact[1];
                (knees || airborne || tau >= js.thrust_timeout).then_some(State::Flight)
            }
            // Touchdown counts once the CoM is coming down: a toe that clips the
            // edge of a step on the way up does not end the flight (Land then
            // would hold the feet still in mid-air).
            State::Flight
                if tau >= js.min_flight_time
                    && core.data.com_velocity.z <= 0.0
                    && (s.foot_contact[0] || s.foot_contact[1]) =>
            {
                Some(State::Land)
            }
            State::Land if tau >= js.land_time => Some(State::Balance),
            _ => None,
        }
    }

    /// Entry into `state` (Squat, Thrust, Flight or Land), with the last step's `commands`.
    pub fn enter(&mut self, core: &Shared, state: State, s: &Sensors, commands: &Commands) {
        let com_d = commands.com;
        let js = &core.settings.jump;
        match state {
            State::Squat => {
                let mut target = core.balance_goal([true, true], js.squat_depth);
                target.x -= js.squat_back;
                self.com_spline = Cubic3::rest_to_rest(com_d, target, js.squat_time);
                self.com_hold = target;
            }
            State::Thrust => {
                self.thrust_com = self.com_hold + Vector3::new(js.thrust_dx, 0.0, js.thrust_dz);
                self.thrust_knees = [0, 1].map(|k| core.body.knee_sign[k] * s.q[core.body.knee_q[k]]);
            }
            State::Flight => {
                let c0 = core.data.com;
                let v0 = core.data.com_velocity;
                self.takeoff_com = c0;
                self.takeoff_velocity = v0;
                // Predicted flight time: the CoM falls back to its landing height.
                let sole = core.support_middle([true, true]).z;
                let land_z = sole + core.stand_height - js.land_lift;
                let drop = c0.z - land_z;
                let disc = (v0.z * v0.z + 2.0 * GRAVITY * drop).max(0.0);
                let tf = ((v0.z + disc.sqrt()) / GRAVITY).max(0.1);
                let weak = !reaches_landing_height(core);
                for k in 0..2 {
                    // From the foot's offset and velocity relative to the CoM at
                    // takeoff (a rest start would ask the level-1 foot task to stop
                    // the still-extending, nearly straight legs at once), to rest at
                    // the landing offset.
                    let o0 = core.foot_pos(k) - c0;
                    let od0 = point_velocity(&core.data, core.body.feet[k], &Transform::IDENTITY).linear - v0;
                    let forward = js.land_forward + js.land_velocity_gain * v0.x;
                    let mut o1 = core.nominal_foot_offset[k] + Vector3::new(forward, 0.0, js.land_lift);
                    if weak {
                        // Too slow to fly: the CoM will not come back down to
                        // the landing height, so the nominal offset would
                        // extend the legs and press the soles back into the
                        // ground. The feet rise `land_lift` from where they are.
                        o1.z = o1.z.max(o0.z + js.land_lift);
                    }
                    self.offsets[k] = Cubic3::new(o0, od0, o1, Vector3::zeros(), js.tuck_fraction * tf);
                    // The sole turns smoothly from its takeoff rotation (often on
                    // the toes) to flat: snapping it flat while the toes still
                    // touch kicks the body into a spin.
                    let r0 = core.data.world_from_body[core.body.feet[k]].rotation;
                    let rel = r0.transpose() * core.nominal_foot_rot[k];
                    self.flight_rot0[k] = r0;
                    self.flight_axis[k] = crate::math::rotation_scaled_axis(&nalgebra::Rotation3::from_matrix_unchecked(rel));
                }
                self.flight_blend = Cubic::rest_to_rest(0.0, 1.0, js.tuck_fraction * tf);
            }
            State::Land => self.landed = true,
            _ => {}
        }
    }

    /// The commands of `state` (Squat, Thrust, Flight or Land), `tau` s after
    /// its entry; Land reads the balance regime's CoM offset.
    #[allow(clippy::too_many_arguments)]
    pub fn command(&self, core: &Shared, balance: &BalanceMemory, state: State, s: &Sensors, tau: f64, switches: Support, c: &mut Commands) {
        let js = &core.settings.jump;
        let z = Vector3::zeros();
        match state {
            State::Squat => {
                let (p, v, a) = self.com_spline.eval(tau);
                c.com = p;
                c.com_velocity = v;
                c.com_acceleration = a;
                c.support = switches;
                c.stack = HumanoidStack::Balance;
            }
            State::Thrust => {
                let v = Vector3::new(js.thrust_vx, 0.0, js.thrust_vz);
                let p = self.thrust_com + v * tau;
                c.com = p;
                c.com_velocity = v;
                c.com_acceleration = z;
                c.com_kp = js.thrust_kp;
                c.com_kd = js.thrust_kd;
                c.support = switches;
                c.angular_momentum = Vector3::new(0.0, js.thrust_pitch_momentum, 0.0);
                c.stack = HumanoidStack::Balance;
            }
            State::Flight => {
                let g = Vector3::new(0.0, 0.0, -GRAVITY);
                let c0 = self.takeoff_com + self.takeoff_velocity * tau + 0.5 * g * tau * tau;
                let v0 = self.takeoff_velocity + g * tau;
                let mut cmds = [FootCommand::Hold; 2];
                let (sb, sbd, sbdd) = self.flight_blend.eval(tau);
                for (k, cmd) in cmds.iter_mut().enumerate() {
                    let (o, od, odd) = self.offsets[k].eval(tau);
                    let (r0, w) = (self.flight_rot0[k], self.flight_axis[k]);
                    let wn = w.norm();
                    let rotation = if wn > 1e-12 { r0 * axis_angle_rotation(&(w / wn), sb * wn) } else { r0 };
                    let (omega, alpha) = (r0 * w * sbd, r0 * w * sbdd);
                    let target = FrameTarget { rotation, position: c0 + o, angular_velocity: omega, linear_velocity: v0 + od };
                    *cmd = FootCommand::Track {
                        target,
                        feedforward: [alpha.x, alpha.y, alpha.z, g.x + odd.x, g.y + odd.y, g.z + odd.z],
                        kp: js.flight_kp,
                        kd: js.flight_kd,
                    };
                }
                c.feet = cmds;
                c.support = Support::NONE;
                c.com = c0;
                c.com_velocity = v0;
                c.com_acceleration = g;
                c.stack = HumanoidStack::Flight;
            }
            State::Land => {
                // The balance regime aiming at the goal (no blend), `land_depth`
                // below standing height over the feet in contact, softened.
                let goal = core.balance_goal(s.foot_contact, js.land_depth);
                balance::regime(core, s, goal, balance.com_offset, (0.0, 0.0, 0.0), switches, true, c);
                c.com_kp = js.land_kp;
                c.com_kd = js.land_kd;
                c.com_velocity = z;
                c.com_acceleration = z;
                c.stack = HumanoidStack::Balance;
            }
            _ => {}
        }
    }
}

/// The CoM, moving up as it is now, rises ballistically to the height it
/// lands at (the stance height less `land_lift` over the soles' middle): a
/// takeoff that does not is too weak to fly with the legs at their landing
/// length (the dm_control humanoid's and OP3's, docs/robots.md).
fn reaches_landing_height(core: &Shared) -> bool {
    let land_z = core.support_middle([true, true]).z + core.stand_height - core.settings.jump.land_lift;
    let (c, v) = (core.data.com.z, core.data.com_velocity.z);
    c >= land_z || (v > 0.0 && v * v >= 2.0 * GRAVITY * (land_z - c))
}

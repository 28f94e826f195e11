//! The dynamic kick (section IV-B, Fig. 5): Balance → Shift → Lift → Kick →
//! Return → Balance, every transition on time except that Return ends when
//! the kicking foot's switch closes.
//!
//! * Shift: the desired CoM moves over the stance foot (cubic); the stance
//!   foot's sole rotation is latched and held (`support_kp`, `support_kd`).
//! * Lift: the kicking foot rises and moves back (cubic) onto the arc of the
//!   virtual leg, centred at the hip.
//! * Kick: the virtual-leg angle θ_d swings back, forward and back in three
//!   cubics (polar to Cartesian on the arc), with the desired angular momentum
//!   k_G,des = [0, γ I_yy,0 θ̇_d, 0] (I_yy,0 from the CCRBA at Kick entry; in
//!   our sign convention for θ a forward swing turns about −y).
//! * Return: the foot back to its place on the ground (cubic).
//!
//! Priorities in Shift … Return: (1) feet, (2) linear momentum, (3) pose and
//! angular momentum (Fig. 5); the Balance before and after is the balance
//! regime's (`balance.rs`).

use super::shared::Shared;
use super::spline::{Cubic, Cubic3};
use super::{Commands, FootCommand, Sensors, State};
use crate::control::presets::HumanoidStack;
use crate::control::{FrameTarget, Support};
use crate::dynamics::ccrba;
use crate::model::Model;
use crate::spatial::{axis_angle_rotation, Matrix3, Vector3};

/// What the kick's states remember from their entries.
#[derive(Clone, Copy, Debug)]
pub(super) struct KickMemory {
    /// Shift: the CoM spline, and the CoM it ends at (held in Lift, Kick, Return).
    com_spline: Cubic3,
    com_hold: Vector3<f64>,
    /// The stance foot's sole rotation at Shift entry (its support orientation).
    stance_rot: Matrix3<f64>,
    /// The kicking foot's place on the ground at Lift entry, and its rotation.
    foot_home: Vector3<f64>,
    foot_home_rot: Matrix3<f64>,
    /// Lift and Return: the foot's position spline and its sole's pitch θ.
    foot_spline: Cubic3,
    angle_spline: Cubic,
    /// The arc: centre (the hip at Lift entry), radius, and θ_d's three cubics.
    arc_center: Vector3<f64>,
    arc_radius: f64,
    theta: [Cubic; 3],
    /// I_yy,0: the centroidal inertia about y at Kick entry.
    iyy0: f64,
}

impl KickMemory {
    pub fn new() -> KickMemory {
        let z = Vector3::zeros();
        KickMemory {
            com_spline: Cubic3::rest_to_rest(z, z, 1.0),
            com_hold: z,
            stance_rot: Matrix3::identity(),
            foot_home: z,
            foot_home_rot: Matrix3::identity(),
            foot_spline: Cubic3::rest_to_rest(z, z, 1.0),
            angle_spline: Cubic::rest_to_rest(0.0, 0.0, 1.0),
            arc_center: z,
            arc_radius: 0.0,
            theta: [Cubic::rest_to_rest(0.0, 0.0, 1.0); 3],
            iyy0: 0.0,
        }
    }

    /// Balance → Shift: once `balance_time` has passed and the robot is settled
    /// (the balance blend done and the CoM nearly still), or waited long enough.
    pub fn leave_balance(core: &Shared, tau: f64) -> Option<State> {
        let ks = &core.settings.kick;
        if tau < ks.balance_time {
            return None;
        }
        let settled = tau >= core.settings.settle_time && core.data.com_velocity.norm() < ks.settle_speed;
        (settled || tau >= ks.balance_time + ks.settle_timeout).then_some(State::Shift)
    }

    /// The transition out of `state` (Shift, Lift, Kick or Return), `tau` s after its entry.
    pub fn next_state(core: &Shared, state: State, s: &Sensors, tau: f64) -> Option<State> {
        let ks = &core.settings.kick;
        let (kick, _) = core.kick_feet();
        match state {
            State::Shift if tau >= ks.shift_time => Some(State::Lift),
            State::Lift if tau >= ks.lift_time => Some(State::Kick),
            State::Kick if tau >= ks.windup_time + ks.swing_time + ks.recover_time => Some(State::Return),
            State::Return
                if (s.foot_contact[kick] && tau >= 0.5 * ks.return_time) || tau >= ks.return_time + ks.return_timeout =>
            {
                Some(State::Balance)
            }
            _ => None,
        }
    }

    /// Entry into `state` (Shift, Lift, Kick or Return), with the last step's `commands`.
    pub fn enter(&mut self, model: &Model, core: &mut Shared, state: State, s: &Sensors, commands: &Commands) {
        let com_d = commands.com;
        let ks = &core.settings.kick;
        match state {
            State::Shift => {
                let (_, stance) = core.kick_feet();
                let middle = core.balance_goal([true, true], 0.0);
                let mut only = [false; 2];
                only[stance] = true;
                let foot = core.support_middle(only);
                self.stance_rot = core.data.world_from_body[core.body.feet[stance]].rotation;
                let mut target = middle + ks.shift_fraction * (foot - middle);
                target.z = middle.z;
                // From the desired CoM's position and velocity now, so the
                // command stays continuous even if the balance blend is still moving.
                let vel = commands.com_velocity;
                self.com_spline = Cubic3::new(com_d, vel, target, Vector3::zeros(), ks.shift_time);
                self.com_hold = target;
            }
            State::Lift => {
                let (kick, _) = core.kick_feet();
                let home = core.foot_pos(kick);
                self.foot_home = home;
                self.foot_home_rot = core.data.world_from_body[core.body.feet[kick]].rotation;
                let top = home + Vector3::new(-ks.lift_back, 0.0, ks.lift_height);
                self.foot_spline = Cubic3::rest_to_rest(home, top, ks.lift_time);
                // The arc: centred at the hip now; the foot ends the lift on it,
                // its sole tangent to it.
                let hip = core.data.world_from_body[core.body.hips[kick]].translation;
                let d = top - hip;
                let theta0 = crate::math::atan2(d.x, -d.z);
                self.arc_center = hip;
                self.arc_radius = (d.x * d.x + d.z * d.z).sqrt();
                self.angle_spline = Cubic::rest_to_rest(0.0, theta0, ks.lift_time);
                self.theta = [
                    Cubic::rest_to_rest(theta0, ks.theta_back, ks.windup_time),
                    Cubic::rest_to_rest(ks.theta_back, ks.theta_forward, ks.swing_time),
                    Cubic::rest_to_rest(ks.theta_forward, theta0, ks.recover_time),
                ];
            }
            State::Kick => {
                // I_yy,0 of k_G,des, from the composite rigid body inertia now.
                ccrba(model, &mut core.data, s.q, s.v);
                self.iyy0 = core.data.centroidal_inertia[(1, 1)];
            }
            State::Return => {
                let theta0 = self.theta[0].p0;
                let r = self.arc_radius;
                let start = self.arc_center + Vector3::new(r * crate::math::sin(theta0), 0.0, -r * crate::math::cos(theta0));
                let mut end = self.foot_home;
                end.z -= 0.005; // aim just below the ground so the switch closes
                self.foot_spline = Cubic3::rest_to_rest(start, end, ks.return_time);
                self.angle_spline = Cubic::rest_to_rest(theta0, 0.0, ks.return_time);
            }
            _ => {}
        }
    }

    /// The commands of `state` (Shift, Lift, Kick or Return), `tau` s after its entry.
    pub fn command(&self, core: &Shared, state: State, tau: f64, c: &mut Commands) {
        let st = &core.settings;
        let ks = &st.kick;
        let z = Vector3::zeros();
        let (kick, stance) = core.kick_feet();
        c.stack = HumanoidStack::Kick;
        if state == State::Shift {
            let (p, v, a) = self.com_spline.eval(tau);
            c.com = p;
            c.com_velocity = v;
            c.com_acceleration = a;
            c.support = Support::all(2);
            c.feet[stance] = FootCommand::Support { rotation: self.stance_rot, kp: st.support_kp, kd: st.support_kd };
            return;
        }
        let home_rot = self.foot_home_rot;
        let y = Vector3::y();
        let (target, acc, ang_acc, theta_dot, theta_ddot) = if state == State::Kick {
            // The arc: θ_d from three cubics; polar to Cartesian.
            let t1 = ks.windup_time;
            let t2 = t1 + ks.swing_time;
            let (th, thd, thdd) = if tau < t1 {
                self.theta[0].eval(tau)
            } else if tau < t2 {
                self.theta[1].eval(tau - t1)
            } else {
                self.theta[2].eval(tau - t2)
            };
            let r = self.arc_radius;
            let (sn, cs) = crate::math::sin_cos(th);
            let radial = Vector3::new(sn, 0.0, -cs); // hip → foot
            let tangent = Vector3::new(cs, 0.0, sn); // d(radial)/dθ
            let p = self.arc_center + r * radial;
            let v = r * thd * tangent;
            // p̈ = r θ̈ e_θ − r θ̇² e_r (polar to Cartesian, r constant).
            let a = r * thdd * tangent - r * thd * thd * radial;
            let target = FrameTarget {
                rotation: axis_angle_rotation(&y, -th) * home_rot,
                position: p,
                angular_velocity: -thd * y,
                linear_velocity: v,
            };
            (target, a, -thdd * y, thd, thdd)
        } else {
            // Lift and Return: the foot's spline, its sole pitched by θ.
            let (p, v, a) = self.foot_spline.eval(tau);
            let (th, thd, thdd) = self.angle_spline.eval(tau);
            let target = FrameTarget {
                rotation: axis_angle_rotation(&y, -th) * home_rot,
                position: p,
                angular_velocity: -thd * y,
                linear_velocity: v,
            };
            (target, a, -thdd * y, 0.0, 0.0)
        };
        let cmd = core.track(target, acc, ang_acc);
        let iyy = self.iyy0;
        c.com = self.com_hold;
        c.com_velocity = z;
        c.com_acceleration = z;
        c.support = Support::only(stance);
        c.feet[kick] = cmd;
        c.feet[stance] = FootCommand::Support { rotation: self.stance_rot, kp: st.support_kp, kd: st.support_kd };
        if state == State::Kick {
            // k_G,des = [0, γ I_yy,0 θ̇_d, 0] with a leg swinging forward turning about −y.
            c.angular_momentum = Vector3::new(0.0, -ks.gamma * iyy * theta_dot, 0.0);
            c.angular_momentum_rate = Vector3::new(0.0, -ks.gamma * iyy * theta_ddot, 0.0);
        }
    }
}

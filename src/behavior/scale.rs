//! The behaviors' settings scaled to the robot (issue 18, item 3) by its
//! [`BodyScale`] (`robot/measures.rs`): the
//! defaults of [`BehaviorSettings`] are humanoid26's, and another humanoid
//! runs them dynamically similar — the same motion in units of its own size.
//!
//! The rule (Froude scaling, gravity fixed): with λ = L / L₂₆ the ratio of
//! the leg lengths and μ = m / m₂₆ the ratio of the masses,
//!
//! * lengths (squat depth, foot lift, thrust offsets, landing offsets) × λ;
//!   the squat's move toward the toes × the ratio of the foot lengths;
//! * times (every duration, timeout and the landing's velocity gain) × √λ
//!   (the time unit √(L/g));
//! * speeds (thrust velocities, touchdown and settle speeds) × √λ (√(gL));
//! * stiffnesses (the PD's kp, 1/s²) ÷ λ, dampings (kd, 1/s) ÷ √λ;
//! * angular momenta (the thrust's pitch momentum, the upright gains, N·m·s)
//!   × μ λ^1.5 (m · L · √(gL));
//! * the k_G rows' weight against the l_G rows (N·m against N) ÷ λ;
//! * angles, fractions (the kick's sole inset among them), γ and the pose
//!   weights unchanged.
//!
//! Forces then scale with m g and torques with m g L, so a robot whose
//! actuators are as strong for its size (torque / (m g L)) as humanoid26's
//! can do what humanoid26 does. On humanoid26 every factor is exactly 1 (the
//! ratios within 1e-9 of 1 are taken as 1), so its runs are bit for bit those
//! of the unscaled defaults.

use super::settings::{BehaviorSettings, JumpSettings, KickSettings};
use crate::robot::BodyScale;

impl BehaviorSettings {
    /// These settings for a robot of `scale` by the rule of the module docs;
    /// unchanged when [`BehaviorSettings::scale_to_robot`] is off. Every field
    /// is named here (a destructuring without `..`), so a new setting does not
    /// compile until its dimension is given.
    pub fn scaled(&self, scale: &BodyScale) -> BehaviorSettings {
        if !self.scale_to_robot {
            return self.clone();
        }
        let lambda = scale.length;
        let root = lambda.sqrt();
        let length = |x: f64| x * lambda;
        let time = |x: f64| x * root;
        let speed = |x: f64| x * root;
        let stiffness = |x: f64| x / lambda;
        let damping = |x: f64| x / root;
        let momentum = |x: f64| x * (scale.mass * lambda * root);
        let BehaviorSettings {
            scale_to_robot,
            nominal_knee,
            nominal_elbow,
            com_kp,
            com_kd,
            angular_momentum_kd,
            angular_momentum_weight,
            pose_kp,
            pose_kd,
            arm_weight,
            arms_locked,
            swing_kp,
            swing_kd,
            settle_time,
            contact_debounce,
            touchdown_speed,
            support_kp,
            support_kd,
            level_kp,
            level_kd,
            level_tilt,
            upright_momentum_gain,
            locked_upright_momentum_gain,
            kick,
            jump,
        } = self.clone();
        let KickSettings {
            foot,
            balance_time,
            settle_speed,
            settle_timeout,
            shift_time,
            shift_fraction,
            lift_time,
            lift_height,
            lift_back,
            theta_back,
            theta_forward,
            windup_time,
            swing_time,
            recover_time,
            gamma,
            sole_inset,
            return_time,
            return_timeout,
        } = kick;
        let kick = KickSettings {
            foot,
            balance_time: time(balance_time),
            settle_speed: speed(settle_speed),
            settle_timeout: time(settle_timeout),
            shift_time: time(shift_time),
            shift_fraction,
            lift_time: time(lift_time),
            lift_height: length(lift_height),
            lift_back: length(lift_back),
            theta_back,
            theta_forward,
            windup_time: time(windup_time),
            swing_time: time(swing_time),
            recover_time: time(recover_time),
            gamma,
            sole_inset,
            return_time: time(return_time),
            return_timeout: time(return_timeout),
        };
        let JumpSettings {
            balance_time,
            squat_time,
            squat_depth,
            squat_back,
            thrust_dx,
            thrust_dz,
            thrust_vx,
            thrust_vz,
            thrust_pitch_momentum,
            thrust_kp,
            thrust_kd,
            knee_threshold,
            thrust_timeout,
            thrust_min_extension,
            land_forward,
            land_velocity_gain,
            land_lift,
            tuck_fraction,
            flight_kp,
            flight_kd,
            min_flight_time,
            land_kp,
            land_kd,
            land_time,
            land_depth,
            landed_stack,
        } = jump;
        let jump = JumpSettings {
            balance_time: time(balance_time),
            squat_time: time(squat_time),
            squat_depth: length(squat_depth),
            squat_back: squat_back * scale.foot,
            thrust_dx: length(thrust_dx),
            thrust_dz: length(thrust_dz),
            thrust_vx: speed(thrust_vx),
            thrust_vz: speed(thrust_vz),
            thrust_pitch_momentum: momentum(thrust_pitch_momentum),
            thrust_kp: stiffness(thrust_kp),
            thrust_kd: damping(thrust_kd),
            knee_threshold,
            thrust_timeout: time(thrust_timeout),
            thrust_min_extension,
            land_forward: length(land_forward),
            land_velocity_gain: time(land_velocity_gain),
            land_lift: length(land_lift),
            tuck_fraction,
            flight_kp: stiffness(flight_kp),
            flight_kd: damping(flight_kd),
            min_flight_time: time(min_flight_time),
            land_kp: stiffness(land_kp),
            land_kd: damping(land_kd),
            land_time: time(land_time),
            land_depth: length(land_depth),
            landed_stack,
        };
        BehaviorSettings {
            scale_to_robot,
            nominal_knee,
            nominal_elbow,
            com_kp: stiffness(com_kp),
            com_kd: damping(com_kd),
            angular_momentum_kd: damping(angular_momentum_kd),
            angular_momentum_weight: angular_momentum_weight / lambda,
            pose_kp: stiffness(pose_kp),
            pose_kd: damping(pose_kd),
            arm_weight,
            arms_locked,
            swing_kp: stiffness(swing_kp),
            swing_kd: damping(swing_kd),
            settle_time: time(settle_time),
            contact_debounce: time(contact_debounce),
            touchdown_speed: speed(touchdown_speed),
            support_kp: stiffness(support_kp),
            support_kd: damping(support_kd),
            level_kp: stiffness(level_kp),
            level_kd: damping(level_kd),
            level_tilt,
            upright_momentum_gain: momentum(upright_momentum_gain),
            locked_upright_momentum_gain: momentum(locked_upright_momentum_gain),
            kick,
            jump,
        }
    }
}

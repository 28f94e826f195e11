//! Every timing, gain, distance and weight of the behaviors, in plain structs
//! with `Default`. The defaults are the ones that reproduce the paper's
//! behaviors on `models/humanoid26.xml` (see the tests `tests/behavior/`);
//! how they were found, with the commands that reproduce the measurements, is
//! in `docs/tuning.md`.

use crate::control::presets::HumanoidStack;
use crate::settings::{self, SettingsError};
use serde::{Deserialize, Serialize};

/// Which foot does something (the kicking foot).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

crate::named_enum!(Side, "side" { Left => "left", Right => "right" });

impl Side {
    /// Index of the foot in the controller (left 0, right 1).
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
}

/// Settings shared by every behavior: the nominal pose, the gains of the
/// balance regime and of swinging feet, the arm weights.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BehaviorSettings {
    /// Scale every number below to the robot ([`BehaviorSettings::scaled`],
    /// `behavior/scale.rs`): the defaults
    /// are humanoid26's, and another humanoid runs them in units of its own
    /// leg length, mass and foot length (Froude scaling; on humanoid26 every
    /// factor is 1). Off: the numbers are taken as they are, in SI units.
    /// Default true.
    pub scale_to_robot: bool,
    /// Knee flexion of the nominal pose (rad, ≥ 0; hips and ankles take −half
    /// each so the feet stay flat under the hips): the crouch's, and the
    /// least a keyframe stance keeps (a keyframe with straighter knees is bent
    /// to it the same way, [`crate::robot::RobotDescription::nominal_stance`]).
    /// Straight knees sit on the joint limit and make the legs singular.
    /// Default 0.3.
    #[serde(deserialize_with = "settings::nonneg")]
    pub nominal_knee: f64,
    /// Elbow flexion of the nominal pose (rad; the elbow's range is 0..150°). Default 0.3.
    #[serde(deserialize_with = "settings::nonneg")]
    pub nominal_elbow: f64,
    /// CoM PD of the balance regime, eq. (26) (1/s², 1/s). Default 40, 12.
    #[serde(deserialize_with = "settings::nonneg")]
    pub com_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub com_kd: f64,
    /// Angular-momentum damping, eq. (27) (1/s). Default 10.
    #[serde(deserialize_with = "settings::nonneg")]
    pub angular_momentum_kd: f64,
    /// Weight of the k_G rows relative to the l_G rows (1) where both share a
    /// level (the stance stack of balance and the jump): the jump's thrust asks
    /// for more linear momentum rate than the feet can give without turning
    /// the body, and this says how much CoM tracking to trade for less
    /// rotation (N·m against N). Set once, constant. Default 10.
    #[serde(deserialize_with = "settings::nonneg")]
    pub angular_momentum_weight: f64,
    /// Pose PD to the nominal pose (1/s², 1/s). Default 60, 15. Constant in every state.
    #[serde(deserialize_with = "settings::nonneg")]
    pub pose_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub pose_kd: f64,
    /// Pose weight of the shoulder and elbow rows, relative to 1 for the other
    /// joints (eq. 16, W): low, so the arms are free to move, but not so low
    /// that they spin as reaction wheels (see docs/tuning.md). Default 0.3.
    /// Constant in every state of every behavior.
    #[serde(deserialize_with = "settings::nonneg")]
    pub arm_weight: f64,
    /// Pin the arms to the nominal pose (Fig. 9's comparison): a joint task on
    /// the shoulders and elbows, PD with the pose gains, in the first priority
    /// level with the feet, so that the momentum tasks below cannot use them.
    /// Default false.
    pub arms_locked: bool,
    /// PD of a foot that follows a trajectory, eqs. (24)-(25) (1/s², 1/s). Default 200, 28.
    #[serde(deserialize_with = "settings::nonneg")]
    pub swing_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub swing_kd: f64,
    /// Time over which the balance regime moves the desired CoM from where it
    /// was at entry to the middle of the support polygon (s, cubic). Default 0.8.
    #[serde(deserialize_with = "settings::positive")]
    pub settle_time: f64,
    /// A change of the foot switches moves the balance regime's CoM goal only
    /// once it has lasted this long (s); the goal then blends to the new
    /// support over `settle_time` from the desired CoM of that instant, never
    /// jumping. A foot that brushes the ground and bounces off (the kick's
    /// returning foot) would otherwise swing the goal between one foot and the
    /// middle of both. Default 0.05.
    #[serde(deserialize_with = "settings::nonneg")]
    pub contact_debounce: f64,
    /// In Balance, a foot whose switch is open is lowered at this speed (m/s),
    /// kept flat, until its switch closes, instead of being held in the air.
    /// Default 0.1.
    #[serde(deserialize_with = "settings::nonneg")]
    pub touchdown_speed: f64,
    /// Orientation PD of a support foot toward its sole rotation latched when
    /// it became the only support (the kick's stance foot, from Shift to the
    /// end of Return) (1/s², 1/s): see [`super::FootCommand::Support`]. 0, 0
    /// is a plain zero-acceleration hold. Default 100, 20.
    #[serde(deserialize_with = "settings::nonneg")]
    pub support_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub support_kd: f64,
    /// In the kick's Balance states, orientation PD of each foot whose switch
    /// is closed toward level (its sole's normal vertical, its yaw kept)
    /// (1/s², 1/s), so a foot left on an edge does not stay there; 0, 0 holds
    /// it as it is. Kick only: after a jump's landing the feet stand on ground
    /// of unknown slope and keep the rotation they landed with. Default 60, 20
    /// (why kick only, and softer gains: see docs/tuning.md).
    #[serde(deserialize_with = "settings::nonneg")]
    pub level_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub level_kd: f64,
    /// Dead band of that levelling (rad): a foot tilted less is held as it is,
    /// one tilted more is turned back to this tilt. Default 0.026 (1.5°).
    #[serde(deserialize_with = "settings::nonneg")]
    pub level_tilt: f64,
    /// After a jump's landing (Land and the Balance that follows): the desired
    /// centroidal angular momentum k_G,d = K ẑ_p × ẑ of eq. (27) (N·m·s per
    /// unit tilt; ẑ_p the pelvis's up axis), which turns a body that landed
    /// tilted back upright through momentum instead of damping k_G to zero (the
    /// paper's k_G,d = 0, which K = 0 restores). Zero when upright. Elsewhere
    /// (the kick, balance before a jump) k_G,d stays 0: with both feet held the
    /// body cannot turn, so a standing tilt would ask the arms to windmill.
    /// Default 5 (sweep results: docs/tuning.md).
    #[serde(deserialize_with = "settings::nonneg")]
    pub upright_momentum_gain: f64,
    /// The same desired k_G,d = K ẑ_p × ẑ with the arms locked
    /// ([`BehaviorSettings::arms_locked`]), and then in every Balance and Land
    /// state, not only after a landing (N·m·s per unit tilt). With the arms
    /// pinned in the first level, double support leaves the pose task no
    /// freedom at all (feet 12 and arms 8 of the 26 DoF, k_G and l_G the other
    /// 6), so the pelvis's pitch is only what momentum control leaves it. The
    /// squat and thrust keep k_G,d = 0, so the Fig. 9 comparison is the
    /// paper's. Default 45 (what k_G,d = 0 does, and the sweep: docs/tuning.md).
    #[serde(deserialize_with = "settings::nonneg")]
    pub locked_upright_momentum_gain: f64,
    pub kick: KickSettings,
    pub jump: JumpSettings,
}

impl Default for BehaviorSettings {
    fn default() -> Self {
        BehaviorSettings {
            scale_to_robot: true,
            nominal_knee: 0.3,
            nominal_elbow: 0.3,
            com_kp: 40.0,
            com_kd: 12.0,
            angular_momentum_kd: 10.0,
            angular_momentum_weight: 10.0,
            pose_kp: 60.0,
            pose_kd: 15.0,
            arm_weight: 0.3,
            arms_locked: false,
            swing_kp: 200.0,
            swing_kd: 28.0,
            settle_time: 0.8,
            contact_debounce: 0.05,
            touchdown_speed: 0.1,
            support_kp: 100.0,
            support_kd: 20.0,
            level_kp: 60.0,
            level_kd: 20.0,
            level_tilt: 0.026,
            upright_momentum_gain: 5.0,
            locked_upright_momentum_gain: 45.0,
            kick: KickSettings::default(),
            jump: JumpSettings::default(),
        }
    }
}

/// The dynamic kick (Fig. 5). All transitions are on time, as in the paper,
/// except that Return ends when the kicking foot's switch closes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KickSettings {
    /// The kicking foot. Default right (the paper's).
    pub foot: Side,
    /// Balance before the kick starts (s). Default 0.3.
    #[serde(deserialize_with = "settings::nonneg")]
    pub balance_time: f64,
    /// After `balance_time`, Shift waits until the robot is settled: CoM speed
    /// below `settle_speed` (m/s) and the balance blend done (`settle_time`),
    /// or until `settle_timeout` s more have passed. Defaults 0.02 m/s, 2 s.
    #[serde(deserialize_with = "settings::nonneg")]
    pub settle_speed: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub settle_timeout: f64,
    /// Shift: CoM to the stance foot's centre, cubic (s). Default 0.8.
    #[serde(deserialize_with = "settings::positive")]
    pub shift_time: f64,
    /// Where over the stance foot the CoM goes: fraction of the way from the
    /// feet's middle to the stance foot's centre (1 = its centre). Default 1.0.
    #[serde(deserialize_with = "settings::nonneg")]
    pub shift_fraction: f64,
    /// Lift: the kicking foot rises by `lift_height` and moves back by `lift_back` (m), cubic (s). Default 0.5 s, 0.12 m, 0.05 m.
    #[serde(deserialize_with = "settings::positive")]
    pub lift_time: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub lift_height: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub lift_back: f64,
    /// Kick: virtual-leg angle θ_d (rad, from the downward vertical, positive
    /// forward) swings back to `theta_back`, forward to `theta_forward`, then
    /// back to where it started, in three rest-to-rest cubics (s). Defaults
    /// −0.35 rad, 0.7 rad; 0.3 s, 0.35 s, 0.5 s.
    #[serde(deserialize_with = "settings::finite")]
    pub theta_back: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub theta_forward: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub windup_time: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub swing_time: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub recover_time: f64,
    /// γ in k_G,des = [0, γ I_yy,0 θ̇_d, 0] (dimensionless). Default 0.8, the paper's.
    #[serde(deserialize_with = "settings::nonneg")]
    pub gamma: f64,
    /// Throughout the kick (its Balance states too), the controller's contact
    /// points of each foot are moved this fraction of the way toward their
    /// centroid ([`crate::control::Controller::set_sole_inset`]), so that the
    /// centre of pressure it plans stays that far inside the sole's edges.
    /// On one foot the swing asks for more moment than the sole can give, and
    /// the solver puts the whole weight on the toe or heel points; a compliant
    /// contact there, on ground that is not flat, rolls the foot about that
    /// edge, which the controller's rigid contact model does not see (the
    /// failures and the sweep over this value: docs/tuning.md). In [0, 0.9].
    /// Default 0.15.
    #[serde(deserialize_with = "settings::nonneg")]
    pub sole_inset: f64,
    /// Return: the foot back to its place on the ground, cubic (s). Default 0.6.
    /// The state also ends after `return_timeout` more seconds without a switch.
    #[serde(deserialize_with = "settings::positive")]
    pub return_time: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub return_timeout: f64,
}

impl Default for KickSettings {
    fn default() -> Self {
        KickSettings {
            foot: Side::Right,
            balance_time: 0.3,
            settle_speed: 0.02,
            settle_timeout: 2.0,
            shift_time: 0.8,
            shift_fraction: 1.0,
            lift_time: 0.5,
            lift_height: 0.12,
            lift_back: 0.05,
            theta_back: -0.35,
            theta_forward: 0.7,
            windup_time: 0.3,
            swing_time: 0.35,
            recover_time: 0.5,
            gamma: 0.8,
            sole_inset: 0.15,
            return_time: 0.6,
            return_timeout: 0.4,
        }
    }
}

/// The standing broad jump (Fig. 8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JumpSettings {
    /// Balance before the squat (s). Default 0.3.
    #[serde(deserialize_with = "settings::nonneg")]
    pub balance_time: f64,
    /// Squat: CoM lowered by `squat_depth` (m) and moved back by `squat_back`
    /// (m; negative: forward, toward the toes, so the thrust's force line can
    /// pass near the CoM), cubic (s). Default 0.6 s, 0.15 m, −0.04 m.
    #[serde(deserialize_with = "settings::positive")]
    pub squat_time: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub squat_depth: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub squat_back: f64,
    /// Thrust: at entry the desired CoM position is incremented by
    /// (`thrust_dx`, 0, `thrust_dz`) (m) and the desired CoM velocity set to
    /// (`thrust_vx`, 0, `thrust_vz`) (m/s); the desired position then advances
    /// with that velocity. Defaults 0.1, 0.1 m; 0.6, 1.6 m/s.
    #[serde(deserialize_with = "settings::finite")]
    pub thrust_dx: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub thrust_dz: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub thrust_vx: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub thrust_vz: f64,
    /// Desired centroidal angular momentum about y during thrust (N·m·s;
    /// negative: backward), tracked with the k_G damping of eq. (27). In
    /// flight k_G is conserved while the feet swing forward for landing, and
    /// that tuck turns the body forward by reaction; taking off with this
    /// backward momentum cancels most of it. Default −5 (torso pitch in flight
    /// against this value: docs/tuning.md).
    #[serde(deserialize_with = "settings::finite")]
    pub thrust_pitch_momentum: f64,
    /// CoM PD during thrust (1/s², 1/s). Default 60, 8 (a softer velocity
    /// gain: the discontinuous velocity step then asks for a force the feet
    /// can give with the CoP inside the soles).
    #[serde(deserialize_with = "settings::nonneg")]
    pub thrust_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub thrust_kd: f64,
    /// Flight begins when both knees are straighter than this (rad), or both
    /// switches open, or after `thrust_timeout` s (Fig. 8's Thrust → Flight).
    /// Default 0.9 rad, 0.5 s. Far from straight on purpose: legs that snap
    /// into their limit and singularity while still pushing whip the free arms
    /// through whole turns and the body tumbles in flight; much straighter
    /// than the default leaves only a hop (sweep over the threshold:
    /// docs/tuning.md).
    #[serde(deserialize_with = "settings::nonneg")]
    pub knee_threshold: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub thrust_timeout: f64,
    /// The knee criterion also needs each knee extended by at least this much
    /// since Thrust began (rad): a squat that leaves the knees straighter than
    /// `knee_threshold` (seen with the arms pinned by a first-level arm task)
    /// would otherwise end Thrust at its first step, with no push. Default 0.2.
    #[serde(deserialize_with = "settings::nonneg")]
    pub thrust_min_extension: f64,
    /// Flight: the feet, ballistic with the CoM, are moved smoothly (cubic over
    /// `tuck_fraction` of the predicted flight time) to `land_forward` +
    /// `land_velocity_gain` · v_x (m; v_x the CoM's forward speed at takeoff,
    /// m/s; the gain in s) ahead of where they sit under the CoM in the
    /// nominal pose, and `land_lift` (m) higher (knees bent for landing).
    /// The speed term puts the soles under the landing's capture point
    /// (x + v_x/ω, ω = √(g/h), 1/ω ≈ 0.3 s at this CoM height), where the
    /// CoM comes to rest over the feet, whatever the takeoff speed;
    /// `land_forward` adds length to the jump. The tuck (and the soles'
    /// turn to flat, `flight_blend`) ends well before the predicted
    /// touchdown: the feet lag their PD targets and a bump comes up early, and
    /// a sole still turning when it touches lands on an edge, which after a
    /// landing is never turned level (`level_kp` is the kick's; G1's jump
    /// fell so at 0.8: docs/robots.md). After a takeoff whose CoM would not
    /// rise back to the landing height (stance height less `land_lift`), the
    /// feet instead end at least `land_lift` above where they were at
    /// takeoff, so the legs never extend into the ground (`jump.rs`). Defaults 0.03 m,
    /// 0.3 s, 0.06 m, 0.6 (what a fixed offset did, and the cost of
    /// `land_forward`: docs/tuning.md).
    #[serde(deserialize_with = "settings::finite")]
    pub land_forward: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub land_velocity_gain: f64,
    #[serde(deserialize_with = "settings::finite")]
    pub land_lift: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub tuck_fraction: f64,
    /// PD of the feet's flight trajectories (1/s², 1/s). Softer than
    /// `swing_kp`/`swing_kd`: at takeoff the legs are nearly straight, and
    /// stiff level-1 foot tasks there make the free arms spin as reaction
    /// wheels. Default 80, 18.
    #[serde(deserialize_with = "settings::nonneg")]
    pub flight_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub flight_kd: f64,
    /// Touchdown is ignored for the first `min_flight_time` s of flight. Default 0.05.
    #[serde(deserialize_with = "settings::nonneg")]
    pub min_flight_time: f64,
    /// Land: softened CoM PD (1/s², 1/s) for `land_time` s, desired CoM over the
    /// middle of the support, `land_depth` (m) below standing height. The
    /// stiffness is what brings a CoM that the touchdown has slowed short of
    /// the heels over them before it stops: once it is behind the heel line
    /// the centre of pressure cannot pass behind it to pull it forward (G1's
    /// landings fell backward so at 15: docs/robots.md). Defaults 30, 10;
    /// 0.7 s; 0.1 m.
    #[serde(deserialize_with = "settings::nonneg")]
    pub land_kp: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub land_kd: f64,
    #[serde(deserialize_with = "settings::positive")]
    pub land_time: f64,
    #[serde(deserialize_with = "settings::nonneg")]
    pub land_depth: f64,
    /// Priorities of the Balance regime after a landing (the other jump states
    /// keep Fig. 8's stance order (1) feet, (2) k_G and l_G, (3) pose).
    /// [`HumanoidStack::Balance`] keeps that order: k_G damped to zero a level
    /// above the pose, so a posture the landing left off comes back only
    /// through motions of zero angular momentum (slowly, the arms creeping).
    /// [`HumanoidStack::Kick`] puts k_G on the pose's level, as in the kick's
    /// Balance, so the feet's moment can restore the pose, at the risk of a
    /// whip when the levels switch at Balance entry. Not
    /// [`HumanoidStack::Flight`] (no momentum task on the ground). Default
    /// [`HumanoidStack::Balance`] (the trade-off, measured: docs/tuning.md).
    pub landed_stack: HumanoidStack,
}

impl Default for JumpSettings {
    fn default() -> Self {
        JumpSettings {
            balance_time: 0.3,
            squat_time: 0.6,
            squat_depth: 0.15,
            squat_back: -0.04,
            thrust_dx: 0.1,
            thrust_dz: 0.1,
            thrust_vx: 0.6,
            thrust_vz: 1.6,
            thrust_pitch_momentum: -5.0,
            thrust_kp: 60.0,
            thrust_kd: 8.0,
            knee_threshold: 0.9,
            thrust_timeout: 0.5,
            thrust_min_extension: 0.2,
            land_forward: 0.03,
            land_velocity_gain: 0.3,
            land_lift: 0.06,
            tuck_fraction: 0.6,
            flight_kp: 80.0,
            flight_kd: 18.0,
            min_flight_time: 0.05,
            land_kp: 30.0,
            land_kd: 10.0,
            land_time: 0.7,
            land_depth: 0.1,
            landed_stack: HumanoidStack::Balance,
        }
    }
}

impl BehaviorSettings {
    /// Sets the number named `name` — a field name, `kick.`/`jump.` for the
    /// nested ones (`ptsc run --set NAME=VALUE`) — and checks every range;
    /// on error nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), SettingsError> {
        settings::set("behavior", self, name, value)
    }

    /// The names [`BehaviorSettings::set`] takes.
    pub fn names(&self) -> Vec<String> {
        settings::number_names(self)
    }

    /// Checks every number is finite and in its range (the rules on the
    /// fields) and the constraints between fields; the error names the field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        settings::validate("behavior", self)?;
        let invalid = |setting: &str, message: &str| SettingsError::Invalid { what: "behavior", setting: setting.into(), message: message.into() };
        if self.jump.landed_stack == HumanoidStack::Flight {
            return Err(invalid("jump.landed_stack", "must be a stance stack (balance or kick), got flight"));
        }
        if self.kick.sole_inset > 0.9 {
            return Err(invalid("kick.sole_inset", "must be at most 0.9"));
        }
        if self.nominal_knee > 2.5 {
            return Err(invalid("nominal_knee", "must be at most 2.5 rad"));
        }
        if self.nominal_elbow > 2.5 {
            return Err(invalid("nominal_elbow", "must be at most 2.5 rad"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod field_tests {
    use super::{BehaviorSettings, HumanoidStack};

    #[test]
    fn settings_are_reachable_by_name() {
        let mut b = BehaviorSettings::default();
        b.set("jump.knee_threshold", 0.7).unwrap();
        b.set("com_kp", 11.0).unwrap();
        assert_eq!((b.jump.knee_threshold, b.com_kp), (0.7, 11.0));
        let err = b.set("jump.no_such_setting", 1.0).unwrap_err().to_string();
        assert!(err.contains("unknown setting 'jump.no_such_setting'") && err.contains("kick.gamma"), "{err}");
        let err = b.set("kick.gamma", f64::NAN).unwrap_err().to_string();
        assert!(err.contains("kick.gamma"), "a NaN set by name is refused, naming it: {err}");
        assert_eq!(b.kick.gamma, BehaviorSettings::default().kick.gamma, "a refused set changes nothing");
        let err = b.set("jump.squat_time", 0.0).unwrap_err().to_string();
        assert!(err.contains("jump.squat_time") && err.contains("> 0"), "{err}");
        assert!(b.set("arms_locked", 1.0).is_err(), "not a number");
        // Every number reachable by name, and set() on the default value leaves the struct as it was.
        let names = BehaviorSettings::default().names();
        assert!(names.len() >= 60, "{names:?}");
        for n in &names {
            let mut c = BehaviorSettings::default();
            let v = serde_json::to_value(&c).unwrap();
            let x = n.split('.').fold(&v, |v, k| &v[k]).as_f64().unwrap();
            c.set(n, x).unwrap();
            assert_eq!(c, BehaviorSettings::default(), "{n}");
        }
    }

    #[test]
    fn validate_names_the_field_of_each_rule() {
        let mut b = BehaviorSettings::default();
        b.com_kp = -1.0;
        assert!(b.validate().unwrap_err().to_string().contains("com_kp"));
        let mut b = BehaviorSettings::default();
        b.jump.land_time = 0.0;
        assert!(b.validate().unwrap_err().to_string().contains("jump.land_time"));
        let mut b = BehaviorSettings::default();
        b.kick.theta_back = f64::INFINITY;
        assert!(b.validate().unwrap_err().to_string().contains("kick.theta_back"));
        let mut b = BehaviorSettings::default();
        b.jump.landed_stack = HumanoidStack::Flight;
        assert!(b.validate().unwrap_err().to_string().contains("jump.landed_stack"));
        assert_eq!(BehaviorSettings::default().validate(), Ok(()));
    }
}

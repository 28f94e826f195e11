//! The balance regime (section IV, Fig. 2): the Balance state every behavior
//! starts and ends in, and the commands it shares with the jump's Land.
//!
//! Priorities (1) feet, (2) centroidal momentum, (3) pose (Fig. 8's stance
//! order). The desired CoM (eq. 26) blends over `settle_time` from where it
//! was at entry to over the middle of the feet whose switches are closed
//! (debounced by `contact_debounce`, so the goal never jumps); k_G is damped
//! toward zero (eq. 27), or toward an upright-turning k_G,d after a landing
//! and with locked arms. A foot in the air is lowered flat until its switch
//! closes; in the kick's Balance a tilted foot on the ground is turned level.

use super::shared::Shared;
use super::spline::Cubic;
use super::{Behavior, Commands, FootCommand, Sensors, State};
use crate::control::presets::HumanoidStack;
use crate::control::{FrameTarget, Support};
use crate::spatial::{axis_angle_rotation, Vector3};

/// What Balance remembers: the blend of the desired CoM toward its goal.
#[derive(Clone, Copy, Debug)]
pub(super) struct BalanceMemory {
    /// The desired CoM at entry (or at the last support change) minus the goal
    /// then: the offset the blend takes to zero.
    pub com_offset: Vector3<f64>,
    /// The switches the CoM goal is computed from (debounced), the last switch
    /// reading and since when it has lasted, and when the current blend toward
    /// the goal began.
    goal_mask: [bool; 2],
    candidate_mask: [bool; 2],
    candidate_since: f64,
    blend_start: f64,
}

impl BalanceMemory {
    pub fn new() -> BalanceMemory {
        BalanceMemory {
            com_offset: Vector3::zeros(),
            goal_mask: [true; 2],
            candidate_mask: [true; 2],
            candidate_since: 0.0,
            blend_start: 0.0,
        }
    }

    /// Balance entry, coming from `previous`, with the last step's `commands`.
    pub fn enter(&mut self, core: &Shared, s: &Sensors, previous: State, commands: &Commands) {
        let t = s.t;
        let com_d = commands.com;
        // The CoM goal starts over the feet in contact; after the kick,
        // over the stance foot alone: the kicking foot, whose switch has
        // just closed, joins the goal after `contact_debounce` like any
        // later touchdown, so the CoM is not sent over a foot that only
        // grazes the ground.
        let mut mask = s.foot_contact;
        if previous == State::Return {
            mask[core.kick_feet().0] = false;
        }
        let goal = core.balance_goal(mask, 0.0);
        self.com_offset = com_d - goal;
        self.goal_mask = mask;
        self.candidate_mask = s.foot_contact;
        self.candidate_since = t;
        self.blend_start = t;
    }

    /// Adopts a new switch reading for the CoM goal once it has lasted
    /// `debounce` s, and restarts the blend from the desired CoM of this
    /// instant to the new goal (over `settle`), so the goal never jumps.
    fn debounce_goal(&mut self, core: &Shared, s: &Sensors, debounce: f64, settle: f64) {
        if s.foot_contact != self.candidate_mask {
            self.candidate_mask = s.foot_contact;
            self.candidate_since = s.t;
        }
        let cand = self.candidate_mask;
        if cand != self.goal_mask && (cand[0] || cand[1]) && s.t - self.candidate_since >= debounce - 1e-9 {
            // The desired CoM now, on the current blend.
            let old = core.balance_goal(self.goal_mask, 0.0);
            let (b, _, _) = Cubic::rest_to_rest(1.0, 0.0, settle).eval(s.t - self.blend_start);
            let com_d = old + self.com_offset * b;
            self.goal_mask = cand;
            self.com_offset = com_d - core.balance_goal(cand, 0.0);
            self.blend_start = s.t;
        }
    }

    /// Balance's commands. `landed`: a jump has landed since the behavior started.
    pub fn command(&mut self, core: &Shared, s: &Sensors, switches: Support, behavior: Behavior, landed: bool, c: &mut Commands) {
        let st = &core.settings;
        self.debounce_goal(core, s, st.contact_debounce, st.settle_time);
        let goal = core.balance_goal(self.goal_mask, 0.0);
        // From the desired CoM at entry (or at the last support change) to the goal.
        let blend = Cubic::rest_to_rest(1.0, 0.0, st.settle_time).eval(s.t - self.blend_start);
        regime(core, s, goal, self.com_offset, blend, switches, landed, c);
        // A foot on the ground is turned level (about the horizontal
        // axis that tilts its sole's normal to vertical; its yaw is
        // kept): a foot left tilted by the start (perturbed joint
        // angles) or by a push stands on an edge, and held with zero
        // acceleration it would stay there.
        for k in 0..2 {
            if behavior == Behavior::Kick && s.foot_contact[k] && !landed && st.level_kp > 0.0 {
                let r = core.data.world_from_body[core.body.feet[k]].rotation;
                let n: Vector3<f64> = r.column(2).into();
                let axis = n.cross(&Vector3::z());
                let sin = axis.norm();
                let excess = crate::math::atan2(sin, n.z) - st.level_tilt;
                if sin > 1e-9 && excess > 0.0 {
                    // Toward the edge of the dead band, so the command is continuous.
                    let rotation = axis_angle_rotation(&(axis / sin), excess) * r;
                    c.feet[k] = FootCommand::Support { rotation, kp: st.level_kp, kd: st.level_kd };
                }
            }
        }
        // The balance priorities, except after a jump's landing (`jump.landed_stack`).
        // The kick's Balance before and after uses them too: with only the linear
        // momentum above the pose, perturbed kicks that came back to Balance on the
        // kick's stack tipped over while the CoM moved back to the middle.
        c.stack = if behavior == Behavior::Jump && landed { st.jump.landed_stack } else { HumanoidStack::Balance };
    }
}

/// The commands Balance and the jump's Land share: the desired CoM `goal +
/// offset · b(t)` with its rates (`blend` = (b, ḃ, b̈); Land passes zero), the
/// feet whose switches are closed as the support, the desired k_G (zero, or
/// turning the pelvis upright with locked arms or `after_landing`), and every
/// foot whose switch is open lowered flat at `touchdown_speed`.
#[allow(clippy::too_many_arguments)]
pub(super) fn regime(
    core: &Shared,
    s: &Sensors,
    goal: Vector3<f64>,
    off: Vector3<f64>,
    blend: (f64, f64, f64),
    switches: Support,
    after_landing: bool,
    c: &mut Commands,
) {
    let st = &core.settings;
    let z = Vector3::zeros();
    let (b, bd, bdd) = blend;
    c.com = goal + off * b;
    c.com_velocity = off * bd;
    c.com_acceleration = off * bdd;
    c.support = switches;
    // Locked arms leave the pose no freedom in double support: the pelvis is
    // turned upright through momentum in every Balance and Land (see
    // `locked_upright_momentum_gain`); free arms only after a landing.
    let upright_gain = if st.arms_locked {
        st.locked_upright_momentum_gain
    } else if after_landing {
        st.upright_momentum_gain
    } else {
        0.0
    };
    if upright_gain != 0.0 {
        // ẑ_p × ẑ: the axis (times the sine of the angle) that turns the pelvis upright.
        let (w, x, y, zq) = (s.q[3], s.q[4], s.q[5], s.q[6]);
        let up = Vector3::new(2.0 * (x * zq + w * y), 2.0 * (y * zq - w * x), 1.0 - 2.0 * (x * x + y * y));
        c.angular_momentum = upright_gain * up.cross(&Vector3::z());
    }
    // A foot in the air (in Balance: the kick's foot that brushed
    // the ground and bounced, a foot lifted by a push; in Land: the
    // foot that has not yet come down, or that bounced off a bump)
    // is lowered, flat, until its switch closes, rather than held
    // where it is.
    for k in 0..2 {
        if !s.foot_contact[k] {
            let target = FrameTarget {
                rotation: core.nominal_foot_rot[k],
                position: core.foot_pos(k),
                angular_velocity: z,
                linear_velocity: Vector3::new(0.0, 0.0, -st.touchdown_speed),
            };
            c.feet[k] = core.track(target, z, z);
        }
    }
}

//! The sizes a humanoid's behaviors scale with (`behavior/scale.rs`, the
//! rule in docs/robots.md): leg length, foot length and mass, measured from
//! the description, and their ratios to humanoid26's.

use super::RobotDescription;
use crate::dynamics::forward_kinematics_pose;
use crate::model::{Data, Model};

/// humanoid26's measures, as [`BodyMeasures::of`] computes them for
/// `models/humanoid26.xml` (`tests/behavior/robots.rs` checks they agree).
pub const HUMANOID26_MEASURES: BodyMeasures = BodyMeasures { leg_length: 0.9275, foot_length: 0.266, mass: 75.0, arm_inertia: 0.014157693209445443 };

/// The sizes the behaviors scale with.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BodyMeasures {
    /// Hip pitch joint → knee → ankle → sole, at the neutral configuration,
    /// mean of the two legs (m): the sum of the distances between the pitch
    /// joints' bodies plus the ankle's height above the foot's lowest sole point.
    pub leg_length: f64,
    /// Extent of the sole points along the robot's forward axis (x), mean of the two feet (m).
    pub foot_length: f64,
    /// Total mass (kg).
    pub mass: f64,
    /// The arms' moment of inertia about the shoulders' pitch axis (world y
    /// through each arm's first body), both arms, over m L² (dimensionless; 0
    /// without arms): how much angular momentum an arm swing gives for its
    /// size, relative to the body's. Printed by `ptsc info`; the scaling rule
    /// does not use it (G1's is humanoid26's, and G1 still needs a heavier arm
    /// pose weight: docs/robots.md).
    pub arm_inertia: f64,
}

impl BodyMeasures {
    /// The measures of the described robot.
    pub fn of(model: &Model, description: &RobotDescription) -> BodyMeasures {
        let mut data = Data::new(model);
        forward_kinematics_pose(model, &mut data, &model.qpos0);
        let at = |b: usize| data.world_from_body[b].translation;
        let (mut leg, mut foot) = (0.0, 0.0);
        for k in 0..2 {
            let l = &description.legs[k];
            let (hip, knee, ankle) = (at(l.hip.body), at(l.knee.body), at(l.ankle.body));
            let (mut lo, mut x0, mut x1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY);
            for p in description.sole_world(&data, k) {
                lo = lo.min(p.z);
                x0 = x0.min(p.x);
                x1 = x1.max(p.x);
            }
            leg += (hip - knee).norm() + (knee - ankle).norm() + (ankle.z - lo);
            foot += x1 - x0;
        }
        let leg_length = 0.5 * leg;
        let mut arm = 0.0;
        if let Some(arms) = &description.arms {
            for &root in &arms.roots {
                let shoulder = at(root);
                for b in root..model.subtree_end[root] {
                    let i = &model.bodies[b].inertia;
                    if i.mass > 0.0 {
                        let c = data.world_from_body[b].transform_point(&(i.first_moment / i.mass)) - shoulder;
                        arm += i.mass * (c.x * c.x + c.z * c.z);
                    }
                }
            }
        }
        let mass = model.total_mass;
        BodyMeasures { leg_length, foot_length: 0.5 * foot, mass, arm_inertia: arm / (mass * leg_length * leg_length) }
    }
}

/// The robot's measures over humanoid26's (1 exactly for humanoid26).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BodyScale {
    /// λ: leg length ratio.
    pub length: f64,
    /// Foot length ratio.
    pub foot: f64,
    /// μ: mass ratio.
    pub mass: f64,
}

/// `a / b`, or exactly 1 when they agree to 1e-9 (humanoid26 against its own
/// measures, whatever the last bits of the platform's trigonometry).
fn ratio(a: f64, b: f64) -> f64 {
    let r = a / b;
    if (r - 1.0).abs() < 1e-9 {
        1.0
    } else {
        r
    }
}

impl BodyScale {
    /// The scale of the described robot against humanoid26.
    pub fn of(model: &Model, description: &RobotDescription) -> BodyScale {
        BodyScale::between(&BodyMeasures::of(model, description), &HUMANOID26_MEASURES)
    }

    /// The scale of a robot measuring `m` against one measuring `reference`.
    /// A measure that is not positive and finite (a robot without sole points
    /// along x, say) leaves its factor at 1.
    pub fn between(m: &BodyMeasures, reference: &BodyMeasures) -> BodyScale {
        let r = |a: f64, b: f64| if a.is_finite() && a > 0.0 && b > 0.0 { ratio(a, b) } else { 1.0 };
        BodyScale { length: r(m.leg_length, reference.leg_length), foot: r(m.foot_length, reference.foot_length), mass: r(m.mass, reference.mass) }
    }

    /// No scaling.
    pub const ONE: BodyScale = BodyScale { length: 1.0, foot: 1.0, mass: 1.0 };
}


//! The robot description: what the controller, the behaviors, the simulator's
//! contacts and the world need to know about a humanoid beyond its `Model` —
//! which bodies are the feet and where their soles are, the trunk, the arms,
//! the legs' pitch joints, the nominal stance and the torque limits. Read
//! from the model by the rules below and, where the MJCF cannot say it, from
//! an optional side file `<model>.robot.toml` ([`SideFile`], every key in
//! `docs/robots.md`). Where a rule cannot decide, [`RobotError`] names what is
//! missing and the side-file key that fixes it.
//!
//! The rules (the robot faces +x, left is +y, z is up, at the neutral
//! configuration `qpos0`):
//!
//! * **feet**: the bodies whose name has a word `foot`, `feet`, `ankle`,
//!   `ank`, `toe` or `sole` (words split at `_`, `-`, `:`, `.`, digits and
//!   spaces), keeping only the leaf-most of each chain; exactly one with y > 0
//!   (left) and one with y < 0 (right).
//! * **sole points** of a foot: its sites whose name contains `heel` or `toe`
//!   when there are any (named corners; one ending in `_heel_outer`,
//!   `_heel_inner`, `_toe_outer`, `_toe_inner` is that corner); otherwise the
//!   lowest points of its collision geoms at the nominal stance ("lowest":
//!   world −z) — a box's bottom-face corners, a sphere's lowest point, the
//!   lowest points of a capsule's (or cylinder's) two ends — keeping those
//!   within [`SOLE_TOLERANCE`] of the foot's lowest. Mesh geoms are not kept by
//!   the loader: a foot whose collision geometry is only meshes needs
//!   `sole_points` in the side file.
//! * **legs**: the joints from the feet's last common ancestor down to each
//!   foot; its pitch joints (ball joints, and hinges whose axis is within
//!   25° of the world y axis) must be three: hip, knee, ankle.
//! * **trunk**: the free-joint body (the first body of a robot fixed to the world).
//! * **arms**: the branches that leave the body sideways — a body with a
//!   joint, no foot below it, more than [`ARM_OFFSET`] to the side of the
//!   trunk while its parent is within it — exactly one per side; none is
//!   fine (a robot without arms). The elbow is the arm joint with the word
//!   `elbow` or `el` in its name, else the joint of the first body of the
//!   chain whose origin lies more than a quarter of the arm's reach from the
//!   shoulder; the upper arm is the elbow body's parent.
//! * **stance**: the side file's keyframe, else a keyframe named `home` or
//!   `stand`, else a crouch (see [`RobotDescription::nominal_stance`]).
//! * **torque limits** per actuator, in its own units (τ = gear · u): the
//!   intersection of `ctrlrange` (motors), `forcerange` and the joint's
//!   `actuatorfrcrange` / gear. Position servos are turned into torque
//!   sources ([`torque_model`]): the controller commands a torque within
//!   those limits, as for a motor.

mod measures;
mod side_file;

pub use measures::{BodyMeasures, BodyScale, HUMANOID26_MEASURES};
pub use side_file::{ArmsFile, FeetFile, FootFile, SideFile};


use crate::dynamics::forward_kinematics_pose;
use crate::error::ModelError;
use crate::model::{ActuatorKind, Data, GeomShape, JointKind, Model};
use crate::spatial::{Matrix3, Vector3};
use std::path::Path;
use thiserror::Error;

/// The suffixes that name the four sole corners of a foot (`left_foot_heel_outer`, ...),
/// in the order of [`SolePoint::corner`].
pub const FOOT_CORNER_SUFFIXES: [&str; 4] = ["_heel_outer", "_heel_inner", "_toe_outer", "_toe_inner"];

/// Geom sole points at most this far (m) above the foot's lowest sole point at
/// the nominal stance are sole points; higher ones are not (they do not touch
/// when the foot is flat).
pub const SOLE_TOLERANCE: f64 = 0.004;

/// A body this far (m) to the side of the trunk, whose parent is not, starts an arm.
pub const ARM_OFFSET: f64 = 0.03;

/// Names of the foot words (see the module docs).
const FOOT_WORDS: [&str; 6] = ["foot", "feet", "ankle", "ank", "toe", "sole"];

/// A robot that cannot be described, and how to fix it.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RobotError {
    /// A rule could not decide, or the model lacks something a humanoid needs.
    #[error("robot '{model}': {what}; {fix}")]
    Missing { model: String, what: String, fix: String },
    /// The side file names something the model does not have, or is not valid TOML.
    #[error("side file {file}: {message}")]
    SideFile { file: String, message: String },
    /// The model file itself.
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// One sole point of a foot.
#[derive(Clone, Debug, PartialEq)]
pub struct SolePoint {
    /// The site's name, or `geom:bottom0`-style names for points from geoms.
    pub name: String,
    /// Position in the foot body's frame (m).
    pub position: Vector3<f64>,
    /// Which named corner it is (index into [`FOOT_CORNER_SUFFIXES`]), if any.
    pub corner: Option<usize>,
}

/// A foot: its body and its sole points.
#[derive(Clone, Debug, PartialEq)]
pub struct Foot {
    pub body: usize,
    pub sole: Vec<SolePoint>,
}

impl Foot {
    /// The sole points' positions (foot frame).
    pub fn points(&self) -> Vec<Vector3<f64>> {
        self.sole.iter().map(|p| p.position).collect()
    }
}

/// A joint that pitches the leg (about the world y axis at neutral).
#[derive(Clone, Debug, PartialEq)]
pub struct PitchJoint {
    /// The body that carries it.
    pub body: usize,
    pub idx_q: usize,
    /// Hinge: +1 or −1, the sign of its axis along world y (a pitch θ about +y is q = sign·θ).
    /// Ball: the unit world-y axis in the joint's frame.
    pub axis: PitchAxis,
}

/// How a pitch about the world y axis is written into a joint's qpos.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PitchAxis {
    Hinge { sign: f64 },
    Ball { axis: Vector3<f64> },
}

/// A leg: from the trunk's side to the foot.
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    /// The body of the leg's first joint (the thigh, or the first hip link).
    pub hip_body: usize,
    pub hip: PitchJoint,
    pub knee: PitchJoint,
    pub ankle: PitchJoint,
}

/// The arms.
#[derive(Clone, Debug, PartialEq)]
pub struct Arms {
    /// Each arm's first body (left, right).
    pub roots: [usize; 2],
    /// The upper-arm bodies (left, right), for the shoulder angle.
    pub upper_arm: [usize; 2],
    /// The upper arm's direction (shoulder → elbow) as a signed axis of its
    /// body frame: (column 0..3, sign), for the sagittal shoulder angle.
    pub upper_arm_axis: [(usize, f64); 2],
    /// Every degree of freedom of both arms (pose weight, arm lock).
    pub dofs: Vec<usize>,
    /// The elbow hinges (qpos index, flexion sign: the side with more range), if any.
    pub elbows: Vec<(usize, f64)>,
}

/// Everything ptsc needs to know about a humanoid beyond its [`Model`] (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct RobotDescription {
    /// Left then right.
    pub feet: [Foot; 2],
    pub legs: [Leg; 2],
    pub trunk: usize,
    pub arms: Option<Arms>,
    /// The nominal stance's keyframe (name, qpos), or None for the computed crouch.
    pub keyframe: Option<(String, Vec<f64>)>,
    /// Lean the crouch until the CoM is over the middle of the sole points
    /// (the side file's `stance_over_soles`).
    pub lean_over_soles: bool,
    /// Per actuator, the lower and upper limit of its command as a torque source.
    pub torque_limits: Vec<(f64, f64)>,
}

/// A model and its description, ready for [`crate::world::World`].
#[derive(Clone, Debug)]
pub struct Robot {
    /// The model, with position servos turned into torque sources ([`torque_model`]).
    pub model: Model,
    pub description: RobotDescription,
    /// The side file's `[behavior]` settings (name, value), checked when read.
    pub behavior_overrides: Vec<(String, f64)>,
}

impl Robot {
    /// Describes `model` (its servos turned into torque sources) with an optional side file.
    pub fn new(model: Model, side: Option<&SideFile>) -> Result<Robot, RobotError> {
        let model = torque_model(&model);
        let description = RobotDescription::new(&model, side)?;
        let behavior_overrides: Vec<(String, f64)> = side.map_or_else(Vec::new, |s| s.behavior.iter().map(|(k, v)| (k.clone(), *v)).collect());
        let robot = Robot { model, description, behavior_overrides };
        robot.behavior_defaults()?;
        Ok(robot)
    }

    /// `BehaviorSettings::default()` with the side file's `[behavior]` values:
    /// this robot's defaults, for callers that build a world's settings (the
    /// CLI applies `--set` over them). A [`crate::world::World`] takes its
    /// settings as given and does not apply them by itself.
    pub fn behavior_defaults(&self) -> Result<crate::behavior::BehaviorSettings, RobotError> {
        let mut b = crate::behavior::BehaviorSettings::default();
        for (name, value) in &self.behavior_overrides {
            b.set(name, *value).map_err(|e| RobotError::SideFile {
                file: format!("for model '{}'", self.model.name),
                message: format!("[behavior] {name} = {value}: {e}"),
            })?;
        }
        Ok(b)
    }

    /// Loads an MJCF file and the side file next to it (`<model>.robot.toml`), if any.
    pub fn load(path: &Path) -> Result<Robot, RobotError> {
        let model = crate::mjcf::load_file(path)?;
        let side = SideFile::read_for(path)?;
        Robot::new(model, side.as_ref())
    }

    /// The paper's humanoid, `models/humanoid26.xml` (no side file: everything is inferred).
    pub fn humanoid26() -> Result<Robot, RobotError> {
        Robot::new(crate::mjcf::load_str(crate::HUMANOID26_MJCF, "humanoid26.xml")?, None)
    }
}

/// `model` with every position servo turned into a torque source: a motor
/// whose command is the torque (before gear), bounded by the servo's
/// `forcerange` (its `ctrlrange` is a range of angles and is dropped) and by
/// the joint's `actuatorfrcrange` (the simulator and the controller apply
/// both). The controller of this crate commands torques, as the paper's.
pub fn torque_model(model: &Model) -> Model {
    let mut m = model.clone();
    for a in &mut m.actuators {
        if let ActuatorKind::Position { .. } = a.kind {
            a.kind = ActuatorKind::Motor;
            a.ctrl_range = None;
        }
    }
    m
}

/// Lower-case words of a name: split at anything that is not a letter.
fn words(name: &str) -> impl Iterator<Item = String> + '_ {
    name.split(|c: char| !c.is_ascii_alphabetic()).filter(|w| !w.is_empty()).map(|w| w.to_ascii_lowercase())
}

fn is_ancestor(model: &Model, a: usize, b: usize) -> bool {
    // Bodies are in topological order: a's subtree is a..subtree_end[a].
    a <= b && b < model.subtree_end[a]
}

impl RobotDescription {
    /// Describes `model` by the rules of the module docs, with `side` overriding them.
    pub fn new(model: &Model, side: Option<&SideFile>) -> Result<RobotDescription, RobotError> {
        let default_side = SideFile::default();
        let side = side.unwrap_or(&default_side);
        let missing = |what: String, fix: &str| RobotError::Missing { model: model.name.clone(), what, fix: fix.to_string() };
        let side_err = |message: String| RobotError::SideFile { file: format!("for model '{}'", model.name), message };
        let body_named = |key: &str, name: &str| {
            model.body_id(name).map_err(|_| side_err(format!("{key} = \"{name}\": the model has no body of that name")))
        };
        let mut data = Data::new(model);
        forward_kinematics_pose(model, &mut data, &model.qpos0);

        // The trunk: the side file's, else the free-joint body (else the first
        // body: a robot fixed to the world can be described and simulated; the
        // controller refuses it).
        let trunk = match &side.trunk {
            Some(name) => body_named("trunk", name)?,
            None => (1..model.nbodies())
                .find(|&b| matches!(model.bodies[b].joint.kind, JointKind::Free))
                .or((model.nbodies() > 1).then_some(1))
                .ok_or_else(|| missing("the model has no bodies".into(), "add a humanoid"))?,
        };
        let y0 = data.world_from_body[trunk].translation.y;

        // The feet.
        let feet_bodies = find_feet(model, &data, side, y0, &missing, &body_named)?;
        let ancestor = common_ancestor(model, feet_bodies[0], feet_bodies[1]);
        let mut legs = Vec::with_capacity(2);
        for &foot in &feet_bodies {
            legs.push(find_leg(model, &data, ancestor, foot).map_err(|what| {
                missing(what, "ptsc needs a hip, a knee and an ankle pitch joint in each leg (there is no side-file key for them yet)")
            })?);
        }
        let [left_leg, right_leg]: [Leg; 2] = legs.try_into().map_err(|_| missing("two legs".into(), ""))?;
        let legs = [left_leg, right_leg];
        let arms = if side.arms.enabled { find_arms(model, &data, trunk, &feet_bodies, y0, side, &missing, &body_named)? } else { None };

        // The stance's keyframe.
        let keyframe = match side.stance.as_deref() {
            Some("crouch") => None,
            Some(name) => Some(
                model
                    .keyframes
                    .iter()
                    .find(|k| k.name == name)
                    .ok_or_else(|| side_err(format!("stance = \"{name}\": the model has no keyframe of that name")))?,
            ),
            None => model.keyframes.iter().find(|k| k.name == "home" || k.name == "stand"),
        }
        .map(|k| {
            let mut q = k.qpos.clone();
            normalize_quaternions(model, &mut q);
            (k.name.clone(), q)
        });

        let torque_limits = model
            .actuators
            .iter()
            .map(|a| {
                let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
                let motor = matches!(a.kind, ActuatorKind::Motor);
                let ctrl = if motor { a.ctrl_range } else { None };
                for (l, h) in [ctrl, a.force_range].into_iter().flatten() {
                    lo = lo.max(l);
                    hi = hi.min(h);
                }
                let j = &model.bodies[a.body].joint;
                if let (Some((l, h)), JointKind::Hinge { .. }) = (j.actuator_force_range, j.kind) {
                    let g = a.gear[0];
                    if g != 0.0 {
                        let (l, h) = if g > 0.0 { (l / g, h / g) } else { (h / g, l / g) };
                        lo = lo.max(l);
                        hi = hi.min(h);
                    }
                }
                (lo, hi)
            })
            .collect();

        // Sole points: named sites, the side file's, or the geoms' lowest points at the stance.
        let mut desc = RobotDescription {
            feet: feet_bodies.map(|body| Foot { body, sole: Vec::new() }),
            legs,
            trunk,
            arms,
            keyframe,
            lean_over_soles: side.stance_over_soles,
            torque_limits,
        };
        // The feet's rotation at the stance (a lean keeps them flat: none is needed here).
        let stance_rot = RobotDescription { lean_over_soles: false, ..desc.clone() }.stance_joints(model, 0.3, None);
        forward_kinematics_pose(model, &mut data, &stance_rot);
        for k in 0..2 {
            let file = if k == 0 { &side.feet.left } else { &side.feet.right };
            let key = if k == 0 { "feet.left" } else { "feet.right" };
            let body = desc.feet[k].body;
            let sole = if let Some(points) = &file.sole_points {
                points
                    .iter()
                    .enumerate()
                    .map(|(i, p)| {
                        if p.iter().all(|x| x.is_finite()) {
                            Ok(SolePoint { name: format!("{}:sole{i}", model.bodies[body].name), position: Vector3::from(*p), corner: None })
                        } else {
                            Err(side_err(format!("{key}.sole_points[{i}] must be finite numbers")))
                        }
                    })
                    .collect::<Result<Vec<_>, _>>()?
            } else if let Some(sites) = &file.sole_sites {
                sites
                    .iter()
                    .map(|n| {
                        let s = model.site_id(n).map_err(|_| side_err(format!("{key}.sole_sites: the model has no site '{n}'")))?;
                        let site = &model.sites[s];
                        if site.body != body {
                            return Err(side_err(format!("{key}.sole_sites: site '{n}' is not on the foot body '{}'", model.bodies[body].name)));
                        }
                        Ok(SolePoint { name: n.clone(), position: site.body_from_frame.translation, corner: corner_of(n) })
                    })
                    .collect::<Result<Vec<_>, _>>()?
            } else {
                let named = named_sole_sites(model, body);
                if named.is_empty() {
                    geom_sole_points(model, body, &data.world_from_body[body].rotation)
                } else {
                    named
                }
            };
            if sole.is_empty() {
                return Err(missing(
                    format!("foot '{}' has no sole points (no heel/toe sites, no box, sphere, capsule or cylinder geoms: mesh geoms are not read)", model.bodies[body].name),
                    &format!("set `{key}.sole_points` (or `sole_sites`) in the side file"),
                ));
            }
            desc.feet[k].sole = sole;
        }
        Ok(desc)
    }

    /// Every sole point, foot by foot: (foot index, body, point).
    pub fn sole_points(&self) -> impl Iterator<Item = (usize, usize, &SolePoint)> {
        self.feet.iter().enumerate().flat_map(|(k, f)| f.sole.iter().map(move |p| (k, f.body, p)))
    }

    /// Whether `body` is one of the feet.
    pub fn is_foot(&self, body: usize) -> bool {
        self.feet[0].body == body || self.feet[1].body == body
    }

    /// The nominal stance's joints before the base height is set: the keyframe,
    /// or the neutral configuration with each leg pitched by (hip −knee/2, knee
    /// +knee, ankle −knee/2) about the world y axis (the feet stay parallel to
    /// the trunk; for equal thigh and shank lengths they also stay under the
    /// hips) and the elbows flexed by `elbow`. A keyframe whose knee is
    /// straighter than `knee` (G1's `stand` has straight legs, on the knee's
    /// limit) gets the rest the same way, (hip −δ/2, knee +δ, ankle −δ/2) on
    /// top of its own angles: with straight knees the leg is singular, and a
    /// CoM lowered from there (the jump's squat) comes down by pitching the
    /// trunk at the hips, not by bending the knees, and the thrust pushes
    /// through the hips and ankles with the knees on their stop.
    fn stance_joints(&self, model: &Model, knee: f64, elbow: Option<f64>) -> Vec<f64> {
        if let Some((_, q)) = &self.keyframe {
            let mut q = q.clone();
            for leg in &self.legs {
                let delta = knee - read_pitch(&q, &leg.knee);
                if delta > 0.0 {
                    add_pitch(&mut q, &leg.hip, -0.5 * delta);
                    add_pitch(&mut q, &leg.knee, delta);
                    add_pitch(&mut q, &leg.ankle, -0.5 * delta);
                }
            }
            return q;
        }
        let mut q = model.neutral();
        let half = 0.5 * knee;
        for leg in &self.legs {
            write_pitch(&mut q, &leg.hip, -half);
            write_pitch(&mut q, &leg.knee, knee);
            write_pitch(&mut q, &leg.ankle, -half);
        }
        if self.lean_over_soles {
            self.lean(model, &mut q, half);
        }
        if let (Some(arms), Some(elbow)) = (&self.arms, elbow) {
            for &(iq, sign) in &arms.elbows {
                q[iq] = sign * elbow;
            }
        }
        q
    }

    /// Pitches the hips by +δ and the ankles by −δ (on top of −`half` each)
    /// so that the CoM's x is the sole points' mean x: the secant method on δ
    /// from 0 and 0.05 rad, at most 20 steps, |δ| ≤ 0.5 rad.
    fn lean(&self, model: &Model, q: &mut [f64], half: f64) {
        let mut data = Data::new(model);
        let zero = vec![0.0; model.nv];
        let mut offset = |q: &mut [f64], delta: f64| {
            for leg in &self.legs {
                write_pitch(q, &leg.hip, -half + delta);
                write_pitch(q, &leg.ankle, -half - delta);
            }
            crate::dynamics::forward_kinematics(model, &mut data, q, &zero);
            crate::dynamics::center_of_mass(model, &mut data);
            let (mut sum, mut n) = (0.0, 0.0);
            for (_, b, p) in self.sole_points() {
                sum += data.world_from_body[b].transform_point(&p.position).x;
                n += 1.0;
            }
            if n > 0.0 { data.com.x - sum / n } else { 0.0 }
        };
        let (mut d0, mut d1) = (0.0, 0.05);
        let (mut f0, mut f1) = (offset(q, d0), offset(q, d1));
        for _ in 0..20 {
            if f1.abs() < 1e-5 || (f1 - f0).abs() < 1e-12 {
                break;
            }
            let d2 = (d1 - f1 * (d1 - d0) / (f1 - f0)).clamp(-0.5, 0.5);
            (d0, f0) = (d1, f1);
            d1 = d2;
            f1 = offset(q, d1);
        }
        offset(q, d1);
    }

    /// The nominal stance (nq): [`Self::stance_joints`] with the base lowered
    /// (or raised) until the lowest sole point is at z = 0. `knee` and `elbow`
    /// (rad; None leaves the elbows as in the neutral configuration) are the
    /// crouch's; a keyframe stance keeps its elbows, and its knees unless
    /// straighter than `knee`.
    pub fn nominal_stance(&self, model: &Model, knee: f64, elbow: Option<f64>) -> Vec<f64> {
        let mut q = self.stance_joints(model, knee, elbow);
        let mut data = Data::new(model);
        forward_kinematics_pose(model, &mut data, &q);
        let lowest = self
            .sole_points()
            .map(|(_, b, p)| data.world_from_body[b].transform_point(&p.position).z)
            .fold(f64::INFINITY, f64::min);
        if lowest.is_finite() && model.has_floating_base() {
            q[2] -= lowest;
        }
        q
    }

    /// Sole points of foot `k` in world coordinates for body poses in `data`.
    pub fn sole_world<'a>(&'a self, data: &'a Data, k: usize) -> impl Iterator<Item = Vector3<f64>> + 'a {
        let x = &data.world_from_body[self.feet[k].body];
        self.feet[k].sole.iter().map(move |p| x.transform_point(&p.position))
    }
}

/// The pitch (rad, about world y) of a leg joint's qpos: the inverse of
/// [`write_pitch`] (a ball joint's rotation projected on its pitch axis).
fn read_pitch(q: &[f64], j: &PitchJoint) -> f64 {
    match j.axis {
        PitchAxis::Hinge { sign } => sign * q[j.idx_q],
        PitchAxis::Ball { axis } => {
            let v = Vector3::new(q[j.idx_q + 1], q[j.idx_q + 2], q[j.idx_q + 3]);
            2.0 * crate::math::atan2(v.dot(&axis), q[j.idx_q])
        }
    }
}

/// Adds a pitch of `theta` (rad, about world y at neutral) to a leg joint's
/// qpos: a hinge's angle, or a ball joint's rotation followed by the pitch
/// about its axis (in the joint's frame).
fn add_pitch(q: &mut [f64], j: &PitchJoint, theta: f64) {
    match j.axis {
        PitchAxis::Hinge { sign } => q[j.idx_q] += sign * theta,
        PitchAxis::Ball { axis } => {
            let (s, c) = crate::math::sin_cos(0.5 * theta);
            let (w0, v0) = (q[j.idx_q], Vector3::new(q[j.idx_q + 1], q[j.idx_q + 2], q[j.idx_q + 3]));
            let (w1, v1) = (c, axis * s);
            let w = w0 * w1 - v0.dot(&v1);
            let v = v1 * w0 + v0 * w1 + v0.cross(&v1);
            q[j.idx_q..j.idx_q + 4].copy_from_slice(&[w, v.x, v.y, v.z]);
        }
    }
}

/// Writes a pitch of `theta` (rad, about world y) into a leg joint's qpos.
pub fn write_pitch(q: &mut [f64], j: &PitchJoint, theta: f64) {
    match j.axis {
        PitchAxis::Hinge { sign } => q[j.idx_q] = sign * theta,
        PitchAxis::Ball { axis } => {
            let (s, c) = crate::math::sin_cos(0.5 * theta);
            // `+ 0.0` turns a −0 (a zero axis component times a negative sine) into +0.
            q[j.idx_q..j.idx_q + 4].copy_from_slice(&[c, axis.x * s + 0.0, axis.y * s + 0.0, axis.z * s + 0.0]);
        }
    }
}

fn normalize_quaternions(model: &Model, q: &mut [f64]) {
    for b in &model.bodies[1..] {
        let start = match b.joint.kind {
            JointKind::Hinge { .. } => continue,
            JointKind::Ball => b.joint.idx_q,
            JointKind::Free => b.joint.idx_q + 3,
        };
        let n = q[start..start + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.0 && n.is_finite() {
            q[start..start + 4].iter_mut().for_each(|x| *x /= n);
        } else {
            q[start..start + 4].copy_from_slice(&[1.0, 0.0, 0.0, 0.0]);
        }
    }
}

fn corner_of(name: &str) -> Option<usize> {
    FOOT_CORNER_SUFFIXES.iter().position(|s| name.ends_with(s))
}

/// The foot body's sites named like sole corners (`heel`, `toe` in the name), in model order.
fn named_sole_sites(model: &Model, body: usize) -> Vec<SolePoint> {
    model
        .sites
        .iter()
        .filter(|s| s.body == body && (s.name.contains("heel") || s.name.contains("toe")))
        .map(|s| SolePoint { name: s.name.clone(), position: s.body_from_frame.translation, corner: corner_of(&s.name) })
        .collect()
}

/// The lowest points of the foot's geoms, `world_from_foot` its rotation at
/// the stance; those within [`SOLE_TOLERANCE`] of the lowest are kept.
fn geom_sole_points(model: &Model, body: usize, world_from_foot: &Matrix3<f64>) -> Vec<SolePoint> {
    let down_foot = world_from_foot.transpose() * Vector3::new(0.0, 0.0, -1.0);
    let mut out: Vec<SolePoint> = Vec::new();
    for g in model.geoms.iter().filter(|g| g.body == body) {
        let x = &g.body_from_geom;
        let down = x.rotation.transpose() * down_foot; // in the geom frame
        let mut local: Vec<Vector3<f64>> = Vec::new();
        match g.shape {
            GeomShape::Sphere { radius } => local.push(down * radius),
            GeomShape::Capsule { radius, half_length } => {
                for z in [-half_length, half_length] {
                    local.push(Vector3::new(0.0, 0.0, z) + down * radius);
                }
            }
            GeomShape::Cylinder { radius, half_length } => {
                let radial = Vector3::new(down.x, down.y, 0.0);
                let n = radial.norm();
                for z in [-half_length, half_length] {
                    let c = Vector3::new(0.0, 0.0, z);
                    if n > 1e-6 {
                        local.push(c + radial * (radius / n));
                    } else {
                        // Upright: four points of the lower end's rim.
                        if z * down.z > 0.0 {
                            for (a, b) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                                local.push(c + Vector3::new(a * radius, b * radius, 0.0));
                            }
                        }
                    }
                }
            }
            GeomShape::Box { half_extents: e } => {
                // The face whose outward normal points most downward.
                let axis = (0..3).max_by(|&i, &j| down[i].abs().total_cmp(&down[j].abs())).unwrap_or(2);
                let sign = if down[axis] >= 0.0 { 1.0 } else { -1.0 };
                let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                for (a, b) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
                    let mut p = Vector3::zeros();
                    p[axis] = sign * e[axis];
                    p[u] = a * e[u];
                    p[v] = b * e[v];
                    local.push(p);
                }
            }
            GeomShape::Plane => {}
        }
        for (i, p) in local.into_iter().enumerate() {
            let position = x.transform_point(&p);
            if out.iter().all(|o| (o.position - position).norm() > 1e-3) {
                out.push(SolePoint { name: format!("{}:bottom{i}", g.name), position, corner: None });
            }
        }
    }
    // Heights along world −z: keep the points near the lowest.
    let depth = |p: &Vector3<f64>| p.dot(&down_foot);
    let lowest = out.iter().map(|p| depth(&p.position)).fold(f64::NEG_INFINITY, f64::max);
    out.retain(|p| depth(&p.position) >= lowest - SOLE_TOLERANCE);
    out
}

fn find_feet(
    model: &Model,
    data: &Data,
    side: &SideFile,
    y0: f64,
    missing: &dyn Fn(String, &str) -> RobotError,
    body_named: &dyn Fn(&str, &str) -> Result<usize, RobotError>,
) -> Result<[usize; 2], RobotError> {
    let named = [side.feet.left.body.as_deref(), side.feet.right.body.as_deref()];
    if let [Some(l), Some(r)] = named {
        return Ok([body_named("feet.left.body", l)?, body_named("feet.right.body", r)?]);
    }
    let candidates: Vec<usize> =
        (1..model.nbodies()).filter(|&b| words(&model.bodies[b].name).any(|w| FOOT_WORDS.contains(&w.as_str()))).collect();
    let leaves: Vec<usize> =
        candidates.iter().copied().filter(|&b| !candidates.iter().any(|&c| c != b && is_ancestor(model, b, c))).collect();
    let y = |b: usize| data.world_from_body[b].translation.y - y0;
    let mut left: Vec<usize> = leaves.iter().copied().filter(|&b| y(b) > 1e-3).collect();
    let mut right: Vec<usize> = leaves.iter().copied().filter(|&b| y(b) < -1e-3).collect();
    let list = |v: &[usize]| v.iter().map(|&b| format!("'{}'", model.bodies[b].name)).collect::<Vec<_>>().join(", ");
    if let Some(l) = named[0] {
        left = vec![body_named("feet.left.body", l)?];
    }
    if let Some(r) = named[1] {
        right = vec![body_named("feet.right.body", r)?];
    }
    match (left.as_slice(), right.as_slice()) {
        ([l], [r]) => Ok([*l, *r]),
        _ => Err(missing(
            format!(
                "cannot tell the feet: bodies named like feet (words {FOOT_WORDS:?}, leaf-most) on the left (y > 0): [{}], on the right: [{}]",
                list(&left),
                list(&right)
            ),
            "set `feet.left.body` and `feet.right.body` in the side file",
        )),
    }
}

fn common_ancestor(model: &Model, a: usize, b: usize) -> usize {
    let mut x = a;
    while x != 0 && !is_ancestor(model, x, b) {
        x = model.bodies[x].parent;
    }
    x
}

/// The pitch joints of the leg from below `ancestor` down to `foot`.
fn find_leg(model: &Model, data: &Data, ancestor: usize, foot: usize) -> Result<Leg, String> {
    let mut chain = Vec::new();
    let mut b = foot;
    while b != ancestor && b != 0 {
        chain.push(b);
        b = model.bodies[b].parent;
    }
    chain.reverse();
    let hip_body = *chain.first().ok_or_else(|| format!("foot '{}' has no leg joints", model.bodies[foot].name))?;
    let pitch: Vec<PitchJoint> = chain
        .iter()
        .filter_map(|&b| {
            let j = &model.bodies[b].joint;
            let r = &data.world_from_body[b].rotation;
            match j.kind {
                JointKind::Hinge { axis } => {
                    let a = r * axis;
                    (a.y.abs() > crate::math::cos(25f64.to_radians())).then(|| PitchJoint { body: b, idx_q: j.idx_q, axis: PitchAxis::Hinge { sign: a.y.signum() } })
                }
                JointKind::Ball => Some(PitchJoint { body: b, idx_q: j.idx_q, axis: PitchAxis::Ball { axis: r.transpose() * Vector3::y() } }),
                JointKind::Free => None,
            }
        })
        .collect();
    match <[PitchJoint; 3]>::try_from(pitch) {
        Ok([hip, knee, ankle]) => Ok(Leg { hip_body, hip, knee, ankle }),
        Err(p) => Err(format!(
            "the leg of foot '{}' has {} pitch joints (ball joints and hinges about the world y axis), not 3 (hip, knee, ankle)",
            model.bodies[foot].name,
            p.len()
        )),
    }
}

#[allow(clippy::too_many_arguments)]
fn find_arms(
    model: &Model,
    data: &Data,
    trunk: usize,
    feet: &[usize; 2],
    y0: f64,
    side: &SideFile,
    missing: &dyn Fn(String, &str) -> RobotError,
    body_named: &dyn Fn(&str, &str) -> Result<usize, RobotError>,
) -> Result<Option<Arms>, RobotError> {
    let y = |b: usize| data.world_from_body[b].translation.y - y0;
    let roots = match &side.arms.roots {
        Some([l, r]) => [body_named("arms.roots[0]", l)?, body_named("arms.roots[1]", r)?],
        None => {
            let starts: Vec<usize> = (1..model.nbodies())
                .filter(|&b| {
                    let parent = model.bodies[b].parent;
                    b != trunk
                        && !matches!(model.bodies[b].joint.kind, JointKind::Free)
                        && is_ancestor(model, trunk, b)
                        && !feet.iter().any(|&f| is_ancestor(model, b, f))
                        && y(b).abs() > ARM_OFFSET
                        && (parent == 0 || y(parent).abs() <= ARM_OFFSET)
                })
                .collect();
            let left: Vec<usize> = starts.iter().copied().filter(|&b| y(b) > 0.0).collect();
            let right: Vec<usize> = starts.iter().copied().filter(|&b| y(b) < 0.0).collect();
            match (left.as_slice(), right.as_slice()) {
                ([], []) => return Ok(None),
                ([l], [r]) => [*l, *r],
                _ => {
                    let list = |v: &[usize]| v.iter().map(|&b| format!("'{}'", model.bodies[b].name)).collect::<Vec<_>>().join(", ");
                    return Err(missing(
                        format!("cannot tell the arms: branches leaving the body sideways on the left: [{}], on the right: [{}]", list(&left), list(&right)),
                        "set `arms.roots = [\"left\", \"right\"]` (or `arms.enabled = false`) in the side file",
                    ));
                }
            }
        }
    };
    let mut upper_arm = [0; 2];
    let mut upper_arm_axis = [(2, -1.0); 2];
    let mut elbows = Vec::new();
    let mut dofs = Vec::new();
    for (k, &root) in roots.iter().enumerate() {
        let sub = root..model.subtree_end[root];
        let o = data.world_from_body[root].translation;
        // The elbow: the arm joint named with the word `elbow` or `el`; else
        // the first body whose origin lies beyond a quarter of the arm's reach.
        let named = sub.clone().find(|&b| words(&model.bodies[b].joint.name).any(|w| w == "elbow" || w == "el"));
        let reach = sub.clone().map(|b| (data.world_from_body[b].translation - o).norm()).fold(0.0, f64::max);
        let forearm =
            named.or_else(|| sub.clone().find(|&b| reach > 0.0 && (data.world_from_body[b].translation - o).norm() > 0.25 * reach));
        upper_arm[k] = forearm.map_or(root, |f| model.bodies[f].parent);
        if let Some(f) = forearm {
            // The upper arm's body axis nearest its shoulder → elbow direction.
            let d = model.bodies[f].parent_from_joint.translation;
            let i = (0..3).max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs())).unwrap_or(2);
            if d.norm() > 0.0 {
                upper_arm_axis[k] = (i, if d[i] >= 0.0 { 1.0 } else { -1.0 });
                // An upper arm held out sideways at neutral (OP3's) has no sagittal
                // angle along its length (atan2 of two small numbers): take its body
                // axis nearest world −z instead, which the shoulder's pitch turns
                // in the sagittal plane.
                let r = &data.world_from_body[upper_arm[k]].rotation;
                let along = r.column(i);
                if along.y.abs() > along.x.abs().max(along.z.abs()) {
                    let c = (0..3).filter(|&c| c != i).max_by(|&a, &b| r[(2, a)].abs().total_cmp(&r[(2, b)].abs())).unwrap_or(2);
                    upper_arm_axis[k] = (c, if r[(2, c)] <= 0.0 { 1.0 } else { -1.0 });
                }
            }
            let j = &model.bodies[f].joint;
            if let JointKind::Hinge { .. } = j.kind {
                // Flexion is toward the side of the range that is larger.
                let sign = match j.range {
                    Some((lo, hi)) if -lo > hi => -1.0,
                    _ => 1.0,
                };
                elbows.push((j.idx_q, sign));
            }
        }
        for b in sub {
            let j = &model.bodies[b].joint;
            dofs.extend(j.idx_v..j.idx_v + j.kind.nv());
        }
    }
    dofs.sort_unstable();
    Ok(Some(Arms { roots, upper_arm, upper_arm_axis, dofs, elbows }))
}

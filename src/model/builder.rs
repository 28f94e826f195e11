//! Building a [`Model`] from MJCF-like bodies (MuJoCo semantics).
//!
//! Names the builder generates cannot collide with names it is given: an
//! unnamed body is `body#N` (N its MuJoCo body id), the massless links of a
//! body `B` with several joints are `B:J` (J the joint's name, or `#K` for
//! its K-th joint if unnamed), and given body names may not contain `:` or
//! `#`, nor joint names `#`.

use super::{Actuator, ActuatorKind, Body, Equality, EqualityKind, FixedTendon, Frame, Geom, GeomShape, Joint, JointKind, Keyframe, Model};
use crate::error::{clip, ModelError};
use crate::mjcf::stats;
use crate::spatial::{Inertia, Transform, Vector3};
use std::collections::{HashMap, HashSet};

/// Characters a given body name may not contain: they mark generated names.
pub const RESERVED_IN_BODY_NAMES: &[char] = &[':', '#'];
/// Characters a given joint name may not contain (`#K` names an unnamed joint's link).
pub const RESERVED_IN_JOINT_NAMES: &[char] = &['#'];

/// A joint as MJCF declares it, inside its body.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    pub name: String,
    pub kind: JointKind,
    /// Anchor in the body frame (MJCF `pos`); ignored for free joints.
    pub anchor: Vector3<f64>,
    pub range: Option<(f64, f64)>,
    pub damping: f64,
    pub armature: f64,
    /// Hinge reference angle (MJCF `ref`, rad).
    pub reference: f64,
    /// Hinge spring stiffness (N·m/rad) and rest angle (rad).
    pub stiffness: f64,
    pub springref: f64,
    /// Dry friction per degree of freedom (N·m).
    pub frictionloss: f64,
    /// Bounds on the total actuator force per degree of freedom.
    pub actuator_force_range: Option<(f64, f64)>,
}

impl JointSpec {
    pub fn new(name: impl Into<String>, kind: JointKind) -> Self {
        JointSpec {
            name: name.into(),
            kind,
            anchor: Vector3::zeros(),
            range: None,
            damping: 0.0,
            armature: 0.0,
            reference: 0.0,
            stiffness: 0.0,
            springref: 0.0,
            frictionloss: 0.0,
            actuator_force_range: None,
        }
    }
}

/// An MJCF body: its pose in the parent body, its joints in order, its inertia in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    pub name: String,
    pub parent_from_body: Transform,
    pub joints: Vec<JointSpec>,
    pub inertia: Inertia,
}

/// Where an MJCF body ended up: a model body and the MJCF body's frame in it.
#[derive(Clone, Copy, Debug)]
struct Placed {
    link: usize,
    link_from_body: Transform,
}

/// Incremental construction of a [`Model`]. Handles returned by [`ModelBuilder::add_body`]
/// name MJCF bodies; handle 0 is the world.
#[derive(Clone, Debug)]
pub struct ModelBuilder {
    name: String,
    bodies: Vec<Body>,
    placed: Vec<Placed>,
    frames: Vec<Frame>,
    sites: Vec<Frame>,
    geoms: Vec<Geom>,
    actuators: Vec<Actuator>,
    qpos0: Vec<f64>,
    nv: usize,
    gravity: Vector3<f64>,
    timestep: f64,
    /// Every MJCF body name (given or generated), for duplicate checks; chain
    /// links need none, their names contain a character given names may not.
    body_names: HashSet<String>,
    /// Joint name to the model body that carries it.
    joint_bodies: HashMap<String, usize>,
    site_names: HashSet<String>,
    /// Position actuators whose kv comes from a damping ratio (actuator index, ratio).
    equalities: Vec<Equality>,
    tendons: Vec<FixedTendon>,
    warnings: Vec<String>,
    /// Keyframes (name, qpos or None for the neutral configuration), checked in `build`.
    keyframes: Vec<(String, Option<Vec<f64>>)>,
}

const WORLD: usize = 0;

impl ModelBuilder {
    pub fn new(name: impl Into<String>) -> Self {
        let world = Body {
            name: "world".to_string(),
            parent: usize::MAX,
            parent_from_joint: Transform::IDENTITY,
            joint: Joint {
                name: String::new(),
                kind: JointKind::Hinge { axis: Vector3::z() },
                idx_q: 0,
                idx_v: 0,
                range: None,
                damping: 0.0,
                armature: 0.0,
                reference: 0.0,
                stiffness: 0.0,
                springref: 0.0,
                frictionloss: 0.0,
                actuator_force_range: None,
            },
            inertia: Inertia::ZERO,
        };
        ModelBuilder {
            name: name.into(),
            bodies: vec![world],
            placed: vec![Placed {
                link: WORLD,
                link_from_body: Transform::IDENTITY,
            }],
            frames: vec![Frame {
                name: "world".to_string(),
                body: WORLD,
                body_from_frame: Transform::IDENTITY,
            }],
            sites: Vec::new(),
            geoms: Vec::new(),
            actuators: Vec::new(),
            qpos0: Vec::new(),
            nv: 0,
            gravity: Vector3::new(0.0, 0.0, -9.81),
            timestep: 0.002,
            body_names: HashSet::from(["world".to_string()]),
            joint_bodies: HashMap::new(),
            site_names: HashSet::new(),
            equalities: Vec::new(),
            tendons: Vec::new(),
            warnings: Vec::new(),
            keyframes: Vec::new(),
        }
    }

    /// The number of actuators added so far (the index of the next one).
    pub fn actuator_count(&self) -> usize {
        self.actuators.len()
    }

    /// Adds a named configuration (MJCF `<key>`); `qpos` None is the neutral
    /// configuration. Its length is checked against nq in [`ModelBuilder::build`].
    pub fn add_keyframe(&mut self, name: impl Into<String>, qpos: Option<Vec<f64>>) {
        self.keyframes.push((name.into(), qpos));
    }

    /// The range of the named joint, if it is limited.
    pub fn joint_range(&self, joint: &str) -> Option<(f64, f64)> {
        self.joint_bodies.get(joint).and_then(|&b| self.bodies[b].joint.range)
    }

    /// Records something read but not simulated (shown by `ptsc info`).
    pub fn add_warning(&mut self, warning: impl Into<String>) {
        self.warnings.push(warning.into());
    }

    /// The model body that carries the named joint.
    fn joint_body(&self, what: &str, joint: &str) -> Result<usize, ModelError> {
        stats::name_probes(1);
        self.joint_bodies
            .get(joint)
            .copied()
            .ok_or_else(|| ModelError::Invalid(format!("{what}: unknown joint '{}'", clip(joint))))
    }

    /// Adds a joint coupling `q1 − q1⁰ = poly(q2 − q2⁰)` (MuJoCo's `<equality><joint>`), hinges only.
    pub fn add_joint_equality(
        &mut self,
        name: impl Into<String>,
        joint1: &str,
        joint2: Option<&str>,
        polycoef: [f64; 5],
        active: bool,
        solref: (f64, f64),
    ) -> Result<(), ModelError> {
        let name = name.into();
        let what = format!("equality '{}'", clip(&name));
        let j1 = self.joint_body(&what, joint1)?;
        let j2 = joint2.map(|j| self.joint_body(&what, j)).transpose()?;
        for b in std::iter::once(j1).chain(j2) {
            if !matches!(self.bodies[b].joint.kind, JointKind::Hinge { .. }) {
                return Err(ModelError::Invalid(format!("{what}: joint couplings are supported between hinges only")));
            }
        }
        if j2 == Some(j1) {
            return Err(ModelError::Invalid(format!("{what}: joint1 and joint2 are the same joint")));
        }
        if !polycoef.iter().all(|c| c.is_finite()) || !(solref.0 > 0.0 && solref.0.is_finite() && solref.1 > 0.0 && solref.1.is_finite()) {
            return Err(ModelError::Invalid(format!("{what}: polycoef must be finite and solref positive")));
        }
        self.equalities.push(Equality { name, kind: EqualityKind::Joint { joint1: j1, joint2: j2, polycoef }, active, solref });
        Ok(())
    }

    /// Keeps an equality constraint that is not simulated (listed by `ptsc info`, with a warning).
    pub fn add_other_equality(&mut self, name: impl Into<String>, element: &str, description: impl Into<String>, active: bool) {
        let name = name.into();
        let description = description.into();
        self.warnings.push(format!(
            "equality <{element}> '{name}' ({description}) is read but not simulated: the bodies move independently"
        ));
        self.equalities.push(Equality {
            name,
            kind: EqualityKind::NotSimulated { element: element.to_string(), description },
            active,
            solref: (0.02, 1.0),
        });
    }

    /// Adds a fixed tendon over named hinge joints: length Σ coef·q, with optional limits.
    pub fn add_fixed_tendon(
        &mut self,
        name: impl Into<String>,
        joints: &[(&str, f64)],
        range: Option<(f64, f64)>,
    ) -> Result<(), ModelError> {
        let name = name.into();
        let what = format!("tendon '{}'", clip(&name));
        let mut out = Vec::with_capacity(joints.len());
        for (joint, coef) in joints {
            let b = self.joint_body(&what, joint)?;
            if !matches!(self.bodies[b].joint.kind, JointKind::Hinge { .. }) {
                return Err(ModelError::Invalid(format!("{what}: fixed tendons are supported over hinges only")));
            }
            if !coef.is_finite() {
                return Err(ModelError::Invalid(format!("{what}: coef must be finite")));
            }
            out.push((b, *coef));
        }
        if let Some((lo, hi)) = range {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(ModelError::Invalid(format!("{what}: range must be finite with lower < upper")));
            }
        }
        self.tendons.push(FixedTendon { name, joints: out, range });
        Ok(())
    }

    pub fn set_gravity(&mut self, gravity: Vector3<f64>) {
        self.gravity = gravity;
    }

    pub fn set_timestep(&mut self, timestep: f64) {
        self.timestep = timestep;
    }

    fn handle(&self, handle: usize) -> Result<Placed, ModelError> {
        self.placed
            .get(handle)
            .copied()
            .ok_or_else(|| ModelError::Invalid(format!("no body with handle {handle}")))
    }

    /// Adds an MJCF body under the MJCF body `parent` (a handle, 0 = world) and returns its handle.
    /// An empty name is replaced by `body#N`, N being the MuJoCo body id (the handle).
    pub fn add_body(&mut self, parent: usize, mut spec: BodySpec) -> Result<usize, ModelError> {
        let parent_placed = self.handle(parent)?;
        if spec.name.is_empty() {
            spec.name = format!("body#{}", self.placed.len());
        } else if let Some(c) = RESERVED_IN_BODY_NAMES.iter().find(|c| spec.name.contains(**c)) {
            return Err(ModelError::Invalid(format!(
                "body name '{}' contains '{c}', which is reserved for generated names",
                clip(&spec.name)
            )));
        }
        if let Some(js) = spec.joints.iter().find(|js| js.name.contains(RESERVED_IN_JOINT_NAMES)) {
            return Err(ModelError::Invalid(format!(
                "body '{}': joint name '{}' contains '#', which is reserved for generated names",
                clip(&spec.name),
                clip(&js.name)
            )));
        }
        // Every name this body adds (its chain links' and its own) must be new.
        let njoints = spec.joints.len();
        let link_names: Vec<String> = spec
            .joints
            .iter()
            .enumerate()
            .map(|(j, js)| {
                if j + 1 == njoints {
                    spec.name.clone()
                } else if js.name.is_empty() {
                    format!("{}:#{j}", spec.name)
                } else {
                    format!("{}:{}", spec.name, js.name)
                }
            })
            .collect();
        stats::name_probes(1);
        if self.body_names.contains(&spec.name) {
            return Err(ModelError::Invalid(format!("duplicate body name '{}'", clip(&spec.name))));
        }
        for (j, js) in spec.joints.iter().enumerate() {
            self.check_joint(parent, &spec, js)?;
            let later = spec.joints[j + 1..].iter().any(|other| !js.name.is_empty() && other.name == js.name);
            if later {
                return Err(ModelError::Invalid(format!(
                    "body '{}', joint '{}': duplicate joint name",
                    clip(&spec.name),
                    clip(&js.name)
                )));
            }
        }
        // The MJCF body's frame expressed in the parent's model body.
        let mut link = parent_placed.link;
        let mut link_from_body = parent_placed.link_from_body * spec.parent_from_body;
        self.body_names.insert(spec.name.clone());
        for (js, name) in spec.joints.iter().zip(link_names) {
            let (parent_from_joint, anchor) = match js.kind {
                JointKind::Free => {
                    // MuJoCo: the free joint's qpos is the body's pose in the world.
                    let q = link_from_body.rotation;
                    // Shepperd's method (square roots only, see crate::math), not nalgebra's iterative from_matrix.
                    let quat = nalgebra::UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(q));
                    let t = link_from_body.translation;
                    self.qpos0.extend_from_slice(&[t.x, t.y, t.z, quat.w, quat.i, quat.j, quat.k]);
                    (Transform::IDENTITY, Vector3::zeros())
                }
                JointKind::Ball => {
                    self.qpos0.extend_from_slice(&[1.0, 0.0, 0.0, 0.0]);
                    (link_from_body * Transform::from_translation(js.anchor), js.anchor)
                }
                JointKind::Hinge { .. } => {
                    self.qpos0.push(js.reference);
                    (link_from_body * Transform::from_translation(js.anchor), js.anchor)
                }
            };
            let idx_q = self.qpos0.len() - js.kind.nq();
            self.bodies.push(Body {
                name,
                parent: link,
                parent_from_joint,
                joint: Joint {
                    name: js.name.clone(),
                    kind: js.kind,
                    idx_q,
                    idx_v: self.nv,
                    range: js.range,
                    damping: js.damping,
                    armature: js.armature,
                    reference: js.reference,
                    stiffness: js.stiffness,
                    springref: js.springref,
                    frictionloss: js.frictionloss,
                    actuator_force_range: js.actuator_force_range,
                },
                inertia: Inertia::ZERO,
            });
            self.nv += js.kind.nv();
            link = self.bodies.len() - 1;
            if !js.name.is_empty() {
                self.joint_bodies.insert(js.name.clone(), link);
            }
            // The body frame seen from the new joint frame: the joint sits at `anchor`.
            link_from_body = Transform::from_translation(-anchor);
        }
        self.bodies[link].inertia += spec.inertia.transformed(&link_from_body);
        self.placed.push(Placed { link, link_from_body });
        self.frames.push(Frame { name: spec.name, body: link, body_from_frame: link_from_body });
        Ok(self.placed.len() - 1)
    }

    fn check_joint(&self, parent: usize, spec: &BodySpec, js: &JointSpec) -> Result<(), ModelError> {
        let at = |m: String| {
            ModelError::Invalid(format!("body '{}', joint '{}': {m}", clip(&spec.name), clip(&js.name)))
        };
        stats::name_probes(1);
        if !js.name.is_empty() && self.joint_bodies.contains_key(&js.name) {
            return Err(at("duplicate joint name".into()));
        }
        match js.kind {
            JointKind::Free => {
                if spec.joints.len() != 1 {
                    return Err(at("a free joint must be the only joint of its body".into()));
                }
                if parent != WORLD {
                    return Err(at("a free joint is only allowed in a child of the world body".into()));
                }
            }
            JointKind::Hinge { axis } => {
                if !axis.iter().all(|x| x.is_finite()) || (axis.norm() - 1.0).abs() > 1e-9 {
                    return Err(at(format!("hinge axis must be a unit vector, got {axis:?}")));
                }
            }
            JointKind::Ball => {}
        }
        if let Some((lo, hi)) = js.range {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(at(format!("range must be finite with lower < upper, got [{lo}, {hi}]")));
            }
        }
        if !(js.damping >= 0.0 && js.armature >= 0.0 && js.damping.is_finite() && js.armature.is_finite()) {
            return Err(at("damping and armature must be finite and non-negative".into()));
        }
        let finite_non_negative = |x: f64| x.is_finite() && x >= 0.0;
        if !(finite_non_negative(js.stiffness) && finite_non_negative(js.frictionloss) && js.springref.is_finite()) {
            return Err(at("stiffness and frictionloss must be finite and non-negative, springref finite".into()));
        }
        if js.stiffness != 0.0 && !matches!(js.kind, JointKind::Hinge { .. }) {
            return Err(at("joint stiffness is only supported on hinge joints".into()));
        }
        if let Some((lo, hi)) = js.actuator_force_range {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(at(format!("actuator force range must be finite with lower <= upper, got [{lo}, {hi}]")));
            }
            if js.kind == JointKind::Free {
                return Err(at("a free joint has no actuators, so no actuator force range".into()));
            }
        }
        Ok(())
    }

    /// Adds a site fixed to an MJCF body.
    pub fn add_site(&mut self, body: usize, name: impl Into<String>, body_from_site: Transform) -> Result<(), ModelError> {
        let p = self.handle(body)?;
        let name = name.into();
        stats::name_probes(1);
        if !name.is_empty() && !self.site_names.insert(name.clone()) {
            return Err(ModelError::Invalid(format!("duplicate site name '{}'", clip(&name))));
        }
        self.sites.push(Frame { name, body: p.link, body_from_frame: p.link_from_body * body_from_site });
        Ok(())
    }

    /// Adds a geom (for drawing) fixed to an MJCF body.
    pub fn add_geom(
        &mut self,
        body: usize,
        name: impl Into<String>,
        body_from_geom: Transform,
        shape: GeomShape,
        rgba: [f32; 4],
    ) -> Result<(), ModelError> {
        let p = self.handle(body)?;
        if matches!(shape, GeomShape::Plane) && p.link != WORLD {
            return Err(ModelError::Invalid("a plane geom must belong to the world body".into()));
        }
        self.geoms.push(Geom {
            name: name.into(),
            body: p.link,
            body_from_geom: p.link_from_body * body_from_geom,
            shape,
            rgba,
        });
        Ok(())
    }

    /// Adds a motor on the named joint (hinge: `gear[0]` used; ball: `gear` per axis).
    pub fn add_motor(
        &mut self,
        name: impl Into<String>,
        joint: &str,
        gear: [f64; 3],
        ctrl_range: Option<(f64, f64)>,
        force_range: Option<(f64, f64)>,
    ) -> Result<(), ModelError> {
        self.add_actuator(name.into(), ActuatorKind::Motor, joint, gear, ctrl_range, force_range)
    }

    /// Adds a position servo on the named hinge: force = kp·(ctrl − gear·q) − kv·gear·q̇.
    #[allow(clippy::too_many_arguments)]
    pub fn add_position(
        &mut self,
        name: impl Into<String>,
        joint: &str,
        gear: f64,
        kp: f64,
        kv: f64,
        ctrl_range: Option<(f64, f64)>,
        force_range: Option<(f64, f64)>,
    ) -> Result<(), ModelError> {
        let name = name.into();
        if !(kp.is_finite() && kp >= 0.0 && kv.is_finite() && kv >= 0.0) {
            return Err(ModelError::Invalid(format!(
                "position actuator '{}': kp and kv must be finite and non-negative",
                clip(&name)
            )));
        }
        let body = self.joint_body(&format!("position actuator '{}'", clip(&name)), joint)?;
        if !matches!(self.bodies[body].joint.kind, JointKind::Hinge { .. }) {
            return Err(ModelError::Invalid(format!(
                "position actuator '{}': only hinge joints are supported",
                clip(&name)
            )));
        }
        self.add_actuator(name, ActuatorKind::Position { kp, kv }, joint, [gear, 0.0, 0.0], ctrl_range, force_range)
    }

    fn add_actuator(
        &mut self,
        name: String,
        kind: ActuatorKind,
        joint: &str,
        gear: [f64; 3],
        ctrl_range: Option<(f64, f64)>,
        force_range: Option<(f64, f64)>,
    ) -> Result<(), ModelError> {
        stats::name_probes(1);
        let body = self.joint_bodies.get(joint).copied().ok_or_else(|| {
            ModelError::Invalid(format!("motor '{}': unknown joint '{}'", clip(&name), clip(joint)))
        })?;
        if self.bodies[body].joint.kind == JointKind::Free {
            return Err(ModelError::Invalid(format!("motor '{}': free joints cannot be actuated", clip(&name))));
        }
        for (what, r) in [("ctrlrange", ctrl_range), ("forcerange", force_range)] {
            if let Some((lo, hi)) = r {
                if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                    return Err(ModelError::Invalid(format!(
                        "motor '{}': {what} must be finite with lower <= upper",
                        clip(&name)
                    )));
                }
            }
        }
        if !gear.iter().all(|g| g.is_finite()) {
            return Err(ModelError::Invalid(format!("motor '{}': gear must be finite", clip(&name))));
        }
        self.actuators.push(Actuator { name, kind, body, gear, ctrl_range, force_range });
        Ok(())
    }

    /// Finishes the model: derived indices, and a check that every degree of freedom moves some mass.
    pub fn build(self) -> Result<Model, ModelError> {
        let n = self.bodies.len();
        let nv = self.nv;
        let mut dof_body = vec![0; nv];
        let mut dof_parent = vec![usize::MAX; nv];
        let mut dof_armature = vec![0.0; nv];
        let mut dof_damping = vec![0.0; nv];
        for i in 1..n {
            let b = &self.bodies[i];
            let j = &b.joint;
            // The last dof of the parent body precedes this body's first dof.
            let mut prev = if b.parent == WORLD {
                usize::MAX
            } else {
                let pj = &self.bodies[b.parent].joint;
                pj.idx_v + pj.kind.nv() - 1
            };
            for k in 0..j.kind.nv() {
                dof_body[j.idx_v + k] = i;
                dof_parent[j.idx_v + k] = prev;
                dof_armature[j.idx_v + k] = j.armature;
                dof_damping[j.idx_v + k] = j.damping;
                prev = j.idx_v + k;
            }
        }
        let mut subtree_end: Vec<usize> = (1..=n).collect();
        for i in (1..n).rev() {
            let p = self.bodies[i].parent;
            subtree_end[p] = subtree_end[p].max(subtree_end[i]);
        }
        // Composite inertia at the neutral pose, in each body's frame: every
        // degree of freedom must move something, or H is singular.
        let mut composite: Vec<Inertia> = self.bodies.iter().map(|b| b.inertia).collect();
        let mut children = vec![0usize; n];
        for b in &self.bodies[1..] {
            children[b.parent] += 1;
        }
        let mut parent_from_body = vec![Transform::IDENTITY; n];
        for i in 1..n {
            let b = &self.bodies[i];
            let q = &self.qpos0[b.joint.idx_q..b.joint.idx_q + b.joint.kind.nq()];
            parent_from_body[i] = b.parent_from_joint * b.joint.kind.transform(q, b.joint.reference);
        }
        let mut dof_m0 = vec![0.0; nv];
        for i in (1..n).rev() {
            let b = &self.bodies[i];
            for k in 0..b.joint.kind.nv() {
                let s = b.joint.kind.motion_subspace_column(k);
                let m = s.dot(&composite[i].mul_motion(&s));
                dof_m0[b.joint.idx_v + k] = m + b.joint.armature;
                if m <= 1e-12 {
                    return Err(ModelError::Invalid(format!(
                        "joint '{}' of body '{}' moves no mass or inertia (add mass to the body or its children)",
                        clip(&b.joint.name),
                        clip(&b.name)
                    )));
                }
            }
            check_independent_joints(&self.bodies, &children, &parent_from_body, &composite, i)?;
            let p = b.parent;
            let c = composite[i].transformed(&parent_from_body[i]);
            composite[p] += c;
        }
        let total_mass = self.bodies.iter().map(|b| b.inertia.mass).sum::<f64>() - self.bodies[0].inertia.mass;
        for (i, b) in self.bodies.iter().enumerate() {
            if !(b.inertia.mass >= 0.0 && b.inertia.mass.is_finite()) {
                return Err(ModelError::Invalid(format!(
                    "body '{}' (index {i}) has invalid mass {}",
                    clip(&b.name),
                    b.inertia.mass
                )));
            }
        }
        // The dynamics at the neutral pose must be finite: every composite
        // inertia (the diagonal blocks of H) and the total mass (gravity's force).
        if let Some(i) = composite.iter().position(|c| !inertia_is_finite(c)) {
            return Err(ModelError::Invalid(format!(
                "the mass properties of the subtree of body '{}' overflow at the neutral pose",
                clip(&self.bodies[i].name)
            )));
        }
        if !total_mass.is_finite() {
            return Err(ModelError::Invalid(format!("the total mass {total_mass} is not finite")));
        }
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(ModelError::Invalid(format!("gravity must be finite, got {:?}", self.gravity.as_slice())));
        }
        if !(self.timestep > 0.0 && self.timestep.is_finite()) {
            return Err(ModelError::Invalid(format!("the time step must be positive and finite, got {}", self.timestep)));
        }
        let mut keyframes = Vec::with_capacity(self.keyframes.len());
        for (name, qpos) in self.keyframes {
            let qpos = qpos.unwrap_or_else(|| self.qpos0.clone());
            if qpos.len() != self.qpos0.len() {
                return Err(ModelError::Invalid(format!(
                    "keyframe '{}' has {} qpos values, the model has nq = {}",
                    clip(&name),
                    qpos.len(),
                    self.qpos0.len()
                )));
            }
            keyframes.push(Keyframe { name, qpos });
        }
        Ok(Model {
            keyframes,
            name: self.name,
            nq: self.qpos0.len(),
            nv,
            bodies: self.bodies,
            sites: self.sites,
            frames: self.frames,
            geoms: self.geoms,
            actuators: self.actuators,
            gravity: self.gravity,
            timestep: self.timestep,
            qpos0: self.qpos0,
            dof_body,
            dof_parent,
            dof_armature,
            dof_damping,
            subtree_end,
            total_mass,
            dof_m0,
            equalities: self.equalities,
            tendons: self.tendons,
            warnings: self.warnings,
        })
    }
}

fn inertia_is_finite(i: &Inertia) -> bool {
    i.mass.is_finite() && i.first_moment.iter().all(|x| x.is_finite()) && i.inertia_origin.iter().all(|x| x.is_finite())
}

/// Body `i`'s degrees of freedom, with those of the chain of massless,
/// single-child ancestors above it (a body with several joints is such a
/// chain), must move its subtree independently: otherwise the mass matrix is
/// singular (two hinges about one axis, a hinge and a ball joint at one point)
/// and forward dynamics divide by zero. Checked on the block Sᵀ I_c S (plus the
/// joints' armature) at the neutral pose, by a Cholesky factorization with a
/// relative pivot tolerance. At most 6 + 1 columns: O(1) per body.
fn check_independent_joints(
    bodies: &[Body],
    children: &[usize],
    parent_from_body: &[Transform],
    composite: &[Inertia],
    i: usize,
) -> Result<(), ModelError> {
    use crate::spatial::Motion;
    let mut cols: Vec<(Motion, f64, usize)> = Vec::with_capacity(7);
    let mut i_from_j = Transform::IDENTITY;
    let mut j = i;
    loop {
        let b = &bodies[j];
        for k in 0..b.joint.kind.nv() {
            cols.push((i_from_j.act_motion(&b.joint.kind.motion_subspace_column(k)), b.joint.armature, j));
        }
        let p = b.parent;
        let massless = p != WORLD && bodies[p].inertia.mass == 0.0 && bodies[p].inertia.to_matrix().iter().all(|x| *x == 0.0);
        if !massless || children[p] != 1 || cols.len() > 6 {
            break;
        }
        i_from_j = i_from_j * parent_from_body[j].inverse();
        j = p;
    }
    if cols.len() == 1 {
        return Ok(()); // one dof: the check above
    }
    let k = cols.len();
    let mut g = [[0.0f64; 7]; 7];
    for a in 0..k {
        let f = composite[i].mul_motion(&cols[a].0);
        for c in 0..k {
            g[a][c] = cols[c].0.dot(&f);
        }
        g[a][a] += cols[a].1;
    }
    let scale = (0..k).map(|a| g[a][a].abs()).fold(0.0, f64::max);
    // Cholesky in place; a pivot below 1e-10 of the largest diagonal entry is singular.
    let mut singular = k > 6;
    'outer: for a in 0..k.min(6) {
        for c in 0..a {
            let s: f64 = (0..c).map(|m| g[a][m] * g[c][m]).sum();
            g[a][c] = (g[a][c] - s) / g[c][c];
        }
        let d = g[a][a] - (0..a).map(|m| g[a][m] * g[a][m]).sum::<f64>();
        if !(d > 1e-10 * scale) {
            singular = true;
            break 'outer;
        }
        g[a][a] = d.sqrt();
    }
    if singular {
        let mut names: Vec<String> = cols.iter().map(|c| format!("'{}'", clip(&bodies[c.2].joint.name))).collect();
        names.dedup();
        return Err(ModelError::Invalid(format!(
            "the joints {} of body '{}' do not move it independently (two hinges about one axis, or a hinge and a \
             ball joint at one point): the mass matrix is singular; remove the redundant joint or give it armature",
            names.join(", "),
            clip(&bodies[i].name)
        )));
    }
    Ok(())
}

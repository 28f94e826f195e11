//! Passive joint forces read from the model: hinge springs, friction loss,
//! joint couplings (`<equality><joint>`) and fixed-tendon limits. A model
//! without these (humanoid26) has empty lists here, so its steps are
//! unchanged bit for bit.
//!
//! * **Spring** (MuJoCo's `stiffness`, `springref`): τ = k·(q_ref − q).
//! * **Friction loss** (MuJoCo's `frictionloss` F, a dry friction that MuJoCo
//!   solves as a constraint): regularized as τ = −F·tanh(q̇/v₀). Near rest it
//!   is a damper of slope F/v₀, so v₀ = max([`FRICTION_VELOCITY`], F·Δt /
//!   ([`FRICTION_SLOPE_LIMIT`]·M)) with M the dof's effective inertia at qpos0
//!   ([`crate::dynamics::effective_inertia`]): the slope keeps (F/v₀)·Δt/M ≤ 0.25, well inside
//!   the explicit damper's bound of 2. For G1 (F = 0.3 N·m, M ≥ 0.01 kg·m²
//!   with armature) at Δt = 0.5 ms, v₀ ≈ 0.06 rad/s on the wrists, 0.01 elsewhere:
//!   a joint driven below v₀ feels less than the full friction.
//! * **Joint coupling** q₁ − q₁⁰ = p(q₂ − q₂⁰), p(x) = Σ cₖxᵏ: the error
//!   e = q₁ − q₁⁰ − p(x) is pulled to zero by a spring-damper, τ₁ = −(k·e + b·ė),
//!   τ₂ = −p′(x)·τ₁ (the same potential on both joints). Its natural frequency
//!   ω = 1/max(timeconst, Δt/[`COUPLING_OMEGA_DT`]) and damping ratio ζ follow
//!   the constraint's `solref` (MuJoCo's default 0.02 s, 1; the lower bound on
//!   the time constant plays the role of MuJoCo's `refsafe`, tighter here since
//!   the spring is explicit: b·Δt/m ≤ 2ζ·0.2), with k = m·ω², b = 2ζ·m·ω and
//!   m = 1/(1/M₁ + c₁²/M₂) the coupling's inertia at qpos0. Without a second
//!   joint q₁ is held at q₁⁰ + c₀ the same way. Inactive constraints do nothing.
//! * **Fixed-tendon limit** (length L = Σ cᵢqᵢ outside its range): the joint
//!   limit penalty (`JointLimitSettings`) on L, τᵢ += cᵢ·f.

use super::settings::JointLimitSettings;
use crate::model::{EqualityKind, JointKind, Model};

/// The smallest regularization velocity of friction loss (rad/s).
pub const FRICTION_VELOCITY: f64 = 0.01;
/// The largest (F/v₀)·Δt/M of friction loss near rest.
pub const FRICTION_SLOPE_LIMIT: f64 = 0.25;
/// The largest ω·Δt of a joint coupling's spring.
pub const COUPLING_OMEGA_DT: f64 = 0.2;
/// The largest b·Δt/M of a joint's own damping (MJCF `damping`), see [`capped_damping`].
pub const JOINT_DAMPING_DT: f64 = 0.5;

/// The joints' viscous damping per dof, each capped at
/// [`JOINT_DAMPING_DT`]·M/Δt (M the effective inertia, [`crate::dynamics::effective_inertia`]): the explicit damper's
/// bound is b·Δt/M < 2, and the joint's other dampers (friction loss,
/// couplings, limits) need room too. Light joints with much damping (Talos's
/// gripper: b = 1 N·m·s/rad on 3·10⁻⁴ kg·m²) are damped less than the file
/// says; every joint of humanoid26 keeps its value exactly.
pub(crate) fn capped_damping(model: &Model, inertia: &[f64], timestep: f64) -> Vec<f64> {
    model.dof_damping.iter().zip(inertia).map(|(&b, &m)| b.min(JOINT_DAMPING_DT * m / timestep)).collect()
}

#[derive(Clone, Copy, Debug)]
struct Spring {
    coord: usize,
    dof: usize,
    stiffness: f64,
    rest: f64,
}

#[derive(Clone, Copy, Debug)]
struct Friction {
    dof: usize,
    force: f64,
    velocity: f64,
}

#[derive(Clone, Copy, Debug)]
struct Coupling {
    coord1: usize,
    dof1: usize,
    q10: f64,
    /// The second joint's coordinate, dof and q₂⁰.
    second: Option<(usize, usize, f64)>,
    poly: [f64; 5],
    stiffness: f64,
    damping: f64,
}

#[derive(Clone, Debug)]
struct TendonLimit {
    /// (coordinate, dof, coef) per joint.
    joints: Vec<(usize, usize, f64)>,
    lower: f64,
    upper: f64,
}

/// The passive forces of a model, flattened for the step loop.
#[derive(Clone, Debug)]
pub(crate) struct Passive {
    springs: Vec<Spring>,
    friction: Vec<Friction>,
    couplings: Vec<Coupling>,
    tendons: Vec<TendonLimit>,
    limit_stiffness: f64,
    limit_damping: f64,
}

fn poly(c: &[f64; 5], x: f64) -> (f64, f64) {
    let value = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
    let slope = c[1] + x * (2.0 * c[2] + x * (3.0 * c[3] + x * 4.0 * c[4]));
    (value, slope)
}

impl Passive {
    /// `inertia`: per dof, [`crate::dynamics::effective_inertia`].
    pub fn new(model: &Model, inertia: &[f64], timestep: f64, limits: &JointLimitSettings) -> Passive {
        let mut springs = Vec::new();
        let mut friction = Vec::new();
        for b in &model.bodies[1..] {
            let j = &b.joint;
            if j.stiffness != 0.0 {
                if let JointKind::Hinge { .. } = j.kind {
                    springs.push(Spring { coord: j.idx_q, dof: j.idx_v, stiffness: j.stiffness, rest: j.springref });
                }
            }
            if j.frictionloss > 0.0 {
                for k in 0..j.kind.nv() {
                    let dof = j.idx_v + k;
                    let m = inertia.get(dof).copied().unwrap_or(0.0).max(1e-12);
                    let velocity = FRICTION_VELOCITY.max(j.frictionloss * timestep / (FRICTION_SLOPE_LIMIT * m));
                    friction.push(Friction { dof, force: j.frictionloss, velocity });
                }
            }
        }
        let omega_max = COUPLING_OMEGA_DT / timestep;
        let couplings = model
            .equalities
            .iter()
            .filter(|e| e.active)
            .filter_map(|e| match &e.kind {
                EqualityKind::Joint { joint1, joint2, polycoef } => {
                    let j1 = &model.bodies[*joint1].joint;
                    let m1 = inertia[j1.idx_v].max(1e-12);
                    let second = joint2.map(|b| {
                        let j2 = &model.bodies[b].joint;
                        (j2.idx_q, j2.idx_v, model.qpos0[j2.idx_q])
                    });
                    let inv_m = match joint2 {
                        Some(b) => {
                            let m2 = inertia[model.bodies[*b].joint.idx_v].max(1e-12);
                            1.0 / m1 + polycoef[1] * polycoef[1] / m2
                        }
                        None => 1.0 / m1,
                    };
                    let m = 1.0 / inv_m;
                    let omega = (1.0 / e.solref.0).min(omega_max);
                    Some(Coupling {
                        coord1: j1.idx_q,
                        dof1: j1.idx_v,
                        q10: model.qpos0[j1.idx_q],
                        second,
                        poly: *polycoef,
                        stiffness: m * omega * omega,
                        damping: 2.0 * e.solref.1 * m * omega,
                    })
                }
                EqualityKind::NotSimulated { .. } => None,
            })
            .collect();
        let tendons = if limits.enabled {
            model
                .tendons
                .iter()
                .filter_map(|t| {
                    let (lower, upper) = t.range?;
                    let joints = t
                        .joints
                        .iter()
                        .map(|&(b, c)| (model.bodies[b].joint.idx_q, model.bodies[b].joint.idx_v, c))
                        .collect();
                    Some(TendonLimit { joints, lower, upper })
                })
                .collect()
        } else {
            Vec::new()
        };
        Passive {
            springs,
            friction,
            couplings,
            tendons,
            limit_stiffness: limits.stiffness,
            limit_damping: limits.damping,
        }
    }

    /// True if there is nothing to add (the step skips [`Passive::apply`]).
    pub fn is_empty(&self) -> bool {
        self.springs.is_empty() && self.friction.is_empty() && self.couplings.is_empty() && self.tendons.is_empty()
    }

    /// Adds the passive forces into `tau`; returns how many tendons are beyond a limit.
    pub fn apply(&self, q: &[f64], v: &[f64], tau: &mut [f64]) -> usize {
        for s in &self.springs {
            tau[s.dof] += s.stiffness * (s.rest - q[s.coord]);
        }
        for f in &self.friction {
            tau[f.dof] -= f.force * crate::math::tanh(v[f.dof] / f.velocity);
        }
        for c in &self.couplings {
            let (target, slope, rate2) = match c.second {
                Some((coord2, dof2, q20)) => {
                    let (p, dp) = poly(&c.poly, q[coord2] - q20);
                    (p, dp, dp * v[dof2])
                }
                None => (c.poly[0], 0.0, 0.0),
            };
            let error = q[c.coord1] - c.q10 - target;
            let rate = v[c.dof1] - rate2;
            let t1 = -(c.stiffness * error + c.damping * rate);
            tau[c.dof1] += t1;
            if let Some((_, dof2, _)) = c.second {
                tau[dof2] -= slope * t1;
            }
        }
        let mut active = 0;
        for t in &self.tendons {
            let (length, rate) =
                t.joints.iter().fold((0.0, 0.0), |(l, r), &(coord, dof, c)| (l + c * q[coord], r + c * v[dof]));
            let f = if length < t.lower {
                (self.limit_stiffness * (t.lower - length) - self.limit_damping * rate).max(0.0)
            } else if length > t.upper {
                (self.limit_stiffness * (t.upper - length) - self.limit_damping * rate).min(0.0)
            } else {
                continue;
            };
            active += 1;
            for &(_, dof, c) in &t.joints {
                tau[dof] += c * f;
            }
        }
        active
    }
}

/// What the simulator applies differently from the file, for stability with
/// its explicit integration at `timestep` (`ptsc info` prints these): joints
/// whose damping is capped, friction loss regularized over a wider velocity
/// than [`FRICTION_VELOCITY`], joint couplings stiffened less than their
/// `solref` asks. Empty for a model without such joints (humanoid26).
pub fn adjustments(model: &Model, timestep: f64) -> Vec<String> {
    let inertia = crate::dynamics::effective_inertia(model);
    let damping = capped_damping(model, &inertia, timestep);
    let mut out = Vec::new();
    let dof_joint = |d: usize| &model.bodies[model.dof_body[d]].joint.name;
    for (d, (&file, &used)) in model.dof_damping.iter().zip(&damping).enumerate() {
        if used < file {
            out.push(format!(
                "joint '{}': damping {file} capped at {used:.3} N·m·s/rad (effective inertia {:.2e} kg·m²)",
                dof_joint(d),
                inertia[d]
            ));
        }
    }
    for b in &model.bodies[1..] {
        let j = &b.joint;
        if j.frictionloss > 0.0 {
            let m = inertia.get(j.idx_v).copied().unwrap_or(0.0).max(1e-12);
            let velocity = j.frictionloss * timestep / (FRICTION_SLOPE_LIMIT * m);
            if velocity > FRICTION_VELOCITY {
                out.push(format!(
                    "joint '{}': friction loss {} regularized over {velocity:.3} rad/s (not {FRICTION_VELOCITY}): slower motion feels less friction",
                    j.name, j.frictionloss
                ));
            }
        }
    }
    for e in model.equalities.iter().filter(|e| e.active) {
        if let EqualityKind::Joint { .. } = e.kind {
            if 1.0 / e.solref.0 > COUPLING_OMEGA_DT / timestep {
                out.push(format!(
                    "joint coupling '{}': time constant {} s raised to {:.4} s",
                    e.name,
                    e.solref.0,
                    timestep / COUPLING_OMEGA_DT
                ));
            }
        }
    }
    out
}

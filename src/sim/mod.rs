//! The contact simulator: forward dynamics (ABA) with penalty spring-damper
//! contacts against a terrain, joint limits, actuator saturation and pushes.
//!
//! The paper (section IV-A) simulated its humanoid with DynaMechs: the
//! articulated-body algorithm and a penalty-based spring-damper contact model,
//! with no force feedback and no terrain knowledge given to the controller.
//! This module is that simulator. It depends on `model`, `dynamics` and
//! `spatial` only; the controller never sees the terrain or the contact forces.
//!
//! ```text
//! ctrl (nu, held) ─► saturate ─► τ = Bᵀ·f_act − D·v + τ_limits + τ_passive
//! (q, v) ─► kinematics ─► contact points vs terrain ─► body wrenches (+ pushes)
//!        ─► ABA ─► v̇ ─► v⁺ = v + Δt·v̇ ─► q⁺ = q ⊕ Δt·v⁺
//! ```
//!
//! # Command
//!
//! [`Simulator::step`] takes one command per actuator, in `model.actuators`
//! order (MuJoCo's `ctrl`), held over the step (zero-order hold). It is clamped
//! to the actuator's `ctrlrange`, then to its `forcerange`, and applied as
//! `gear · force` (MuJoCo's motor). For `models/humanoid26.xml` actuator i
//! drives dof 6 + i with gear 1, so `ctrl = τ[6..26]`, the joint torques in N·m,
//! saturating at the `ctrlrange`. A NaN or infinite entry, or a wrong length,
//! is an error and the state is left unchanged.
//!
//! Position servos, per-joint actuator force bounds (`model/actuation.rs`),
//! joint springs, friction loss, joint couplings and fixed-tendon limits
//! (`sim/passive.rs`, each with its law and stability bound) come from the
//! model when the file has them; welds, connects and tendon forces other
//! than limits are not simulated (the model's `warnings` say so).
//!
//! # Integrator
//!
//! Semi-implicit (symplectic) Euler at a fixed step, on the configuration
//! manifold: `v⁺ = v + Δt·a(q, v)`, `q⁺ = q ⊕ Δt·v⁺` (quaternions through the
//! exponential map, so they stay unit). Forces (contacts, damping, limits) are
//! evaluated at the start of the step. For a linear spring of natural frequency
//! ω this scheme is stable for ω·Δt < 2 and does not pump energy (it conserves a
//! modified energy); a damper b on mass m adds the condition b·Δt/m < 2, more
//! precisely ω²Δt² + 2(b/m)Δt < 4. One step costs one ABA, split around the
//! contact computation (`dynamics::aba_kinematics`, then the contacts, then
//! `dynamics::aba_accelerations`) so that its first pass (poses, twists) also
//! serves the contacts.
//!
//! # Step size and contact parameters
//!
//! Default Δt = 0.5 ms, k = 1e5 N/m and b = 400 N·s/m per point (normal and
//! tangential). With forces evaluated explicitly, a spring-damper is stable for
//! ω²Δt² + 2(b/m)Δt < 4, and with many points on one light body the binding
//! term is the damping: Δt·λ_max(H⁻¹D) < 2 for the damper matrix D = Σ JᵢᵀbJᵢ.
//!
//! * standing on 8 corners the robot sinks m·g/(8k) = 0.9 mm; bouncing on them
//!   ω = √(8k/m) = 103 rad/s (ω·Δt = 0.05), damping ratio 8b/(2√(8k·m)) = 0.21;
//! * the critical mode is a foot pitching about the ankle (I ≈ 0.026 kg·m² with
//!   armature) on its toe and heel dampers: λ_max ≈ 4.9·b per second, so
//!   Δt·λ = 2.44 at b = 1000, which is unstable, and 0.98 at b = 400, where a
//!   landing does not depend on Δt (tests/sim/humanoid.rs; what was seen at
//!   each: docs/tuning.md);
//! * `ContactSettings::damping_limit` (1.8) caps every body's damping
//!   automatically from λ_max at the neutral pose (with all its points in
//!   contact, a conservative count), so light bodies of other models, or a
//!   denser sole lattice, stay stable; on humanoid26 it only scales the
//!   forearms (hand box + capsules: 10 points on 1.65 kg) to 0.71;
//! * a 0.3 m drop lands at 2.4 m/s with penetrations of a few centimetres, far
//!   less than any body's thickness: nothing tunnels (docs/tuning.md).
//!
//! The joint-limit penalty (k = 1e4 N·m/rad, b = 10 N·m·s/rad) obeys the same
//! bound on the lightest limited joint (ankle roll: ω·Δt ≈ 0.47).
//!
//! # Contacts
//!
//! Each [`ContactPoint`] is a sphere of radius r ≥ 0 fixed to a body (r = 0: a
//! point). Per step and point:
//!
//! * depth d and unit normal n from [`Terrain::penetration`] (the local
//!   surface plane of the ground; for a block, its nearest face, so a foot that
//!   hits a step from the side is pushed back sideways, not up through the top);
//!   the force acts at the sphere's deepest point p = c − r·n, whose velocity is
//!   that of the body's material point there;
//! * normal: f_n = max(0, k·d + b·ḋ) with ḋ = −v·n ([`NormalModel::Linear`]) or
//!   max(0, k·d·(1 + c·ḋ)) ([`NormalModel::HuntCrossley`]): it never pulls;
//! * tangential: a spring-damper to the stick anchor a (a world point set on
//!   first touch), f_t = −k_t·δ − b_t·v_t with δ the tangential part of s − a
//!   (s = p + d·n on the surface). If |f_t| > μ(x, y)·f_n, f_t is scaled onto the
//!   friction cone, the anchor slides to where the spring alone gives exactly
//!   that force (a ← s + f_t/k_t), and the point is flagged `slipping`; the
//!   anchor is forgotten when the point leaves the surface.
//!
//! The linear law is
//! the default because it is what DynaMechs used, its static penetration is
//! exactly m·g/(N·k), and its constant stiffness makes the step-size bound
//! above exact; Hunt–Crossley removes the force jump b·ḋ at first touch, at
//! the price of little damping at millimetre depths (slow settling).
//!
//! The contact points ([`ContactPoints`]) default to the sites named
//! `*_heel_outer`, `*_heel_inner`, `*_toe_outer`, `*_toe_inner` (the sole
//! corners) plus points derived from every drawing geom (spheres at spheres and
//! capsule ends, box corners: 78 more on humanoid26), so that a fall lands on
//! hands, knees, head and pelvis instead of sinking; any of those touching sets
//! `fallen`. Bodies and points clearly above the terrain are skipped with a
//! cheap height bound, so the extra points cost little while standing.
//!
//! # Terrain
//!
//! [`Terrain`]: a ground plane plus seeded bump fields, raised blocks (steps,
//! tilted patches) and friction patches; [`Terrain::uneven`] documents the
//! default course, [`Terrain::slippery`] the μ = 0.4 patch.
//!
//! # Determinism
//!
//! No randomness, threads or clocks: the same model, settings, terrain, state
//! and commands give bit-identical trajectories (the uneven course is generated
//! from its seed with Xoshiro256++, the same generator on every target).
//!
//! # Blow-ups
//!
//! If a step would produce a non-finite state or a speed above
//! `SimSettings::max_speed`, it returns [`SimError::BlewUp`](crate::error::SimError),
//! flags `StepOutput::status`, and keeps the last good state.

mod contact;
mod limits;
mod output;
mod passive;
mod push;
mod settings;
mod simulator;
mod terrain;

pub use contact::{ContactKind, ContactOutput, ContactPoint};
pub use output::{SimStatus, StepOutput};
pub use passive::adjustments;
pub use push::{Push, MAX_PUSHES};
pub use settings::{
    BodyPoints, ContactPoints, ContactSettings, FootPoints, JointLimitSettings, NormalModel, SimSettings, SitePoint,
    SolePointSpec, FOOT_CORNER_SUFFIXES,
};
pub use simulator::Simulator;
pub use terrain::{
    Block, FrictionPatch, HeightField, Plane, Rect, Terrain, TerrainKind, LANDING_ZONE, NOMINAL_FRICTION,
    SLIPPERY_FRICTION,
};

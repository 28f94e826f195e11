//! The workspace of the algorithms: every buffer is sized once in [`Data::new`].

use super::Model;
use crate::spatial::{ArticulatedInertia, Force, Inertia, Matrix3, Motion, Transform, Vector3};
use nalgebra::{DMatrix, DVector};

/// Results and scratch space of the dynamics algorithms for one [`Model`].
///
/// Per-body quantities are in body coordinates unless the name says `world`.
#[derive(Clone, Debug)]
pub struct Data {
    /// Pose of each body's frame relative to its parent's frame.
    pub parent_from_body: Vec<Transform>,
    /// Pose of each body's frame in the world.
    pub world_from_body: Vec<Transform>,
    /// Pose of each site in the world.
    pub world_from_site: Vec<Transform>,
    /// Body twists (body coordinates).
    pub velocity: Vec<Motion>,
    /// Body spatial accelerations (body coordinates) from the last RNEA/ABA.
    pub acceleration: Vec<Motion>,
    /// Body spatial accelerations at q̈ = 0 without gravity (body coordinates): the
    /// velocity-product part, from `forward_kinematics` with velocities.
    pub bias_acceleration: Vec<Motion>,
    /// Net spatial force transmitted by each body's joint (body coordinates), from RNEA.
    pub force: Vec<Force>,
    /// Composite rigid-body inertias of each subtree (body coordinates), from CRBA.
    pub composite_inertia: Vec<Inertia>,
    /// H(q), nv x nv: the joint-space mass matrix (armature included), from CRBA.
    pub mass_matrix: DMatrix<f64>,
    /// Generalized forces τ from RNEA (nv).
    pub tau: DVector<f64>,
    /// Generalized accelerations q̈ from ABA (nv).
    pub qacc: DVector<f64>,
    /// C(q, q̇)q̇ + G (nv), from `nonlinear_effects`.
    pub nonlinear_effects: DVector<f64>,
    /// G(q) (nv), from `gravity_forces`.
    pub gravity_forces: DVector<f64>,
    /// Centre of mass (world), and its velocity.
    pub com: Vector3<f64>,
    pub com_velocity: Vector3<f64>,
    /// A_G(q), 6 x nv: centroidal momentum matrix, rows [angular; linear] about the CoM, world axes (eq. 13).
    pub centroidal_momentum_matrix: DMatrix<f64>,
    /// h_G = A_G q̇ = [k_G; l_G].
    pub centroidal_momentum: Force,
    /// Ȧ_G q̇.
    pub centroidal_momentum_bias: Force,
    /// Composite rigid-body inertia of the whole robot about the CoM, world axes (3x3 rotational block).
    pub centroidal_inertia: Matrix3<f64>,
    /// A body or point Jacobian, 6 x nv, rows [angular; linear], world axes (scratch for callers).
    pub jacobian: DMatrix<f64>,
    // ABA scratch: articulated inertias Iᴬ and bias forces pᴬ, and what pass 2
    // leaves for pass 3, in one array per joint kind (indexed by body) so that
    // no step copies more than its own joint's numbers.
    pub(crate) articulated_inertia: Vec<ArticulatedInertia>,
    pub(crate) articulated_bias: Vec<Force>,
    pub(crate) aba_hinge: Vec<HingeSolve>,
    pub(crate) aba_ball: Vec<BallSolve>,
    pub(crate) aba_free: Vec<FreeSolve>,
    pub(crate) velocity_product: Vec<Motion>,
}

/// ABA, hinge: U = Iᴬ S (angular and linear parts), 1/D, u = τ − Sᵀ pᴬ.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct HingeSolve {
    pub u_ang: Vector3<f64>,
    pub u_lin: Vector3<f64>,
    pub d_inv: f64,
    pub u: f64,
}

/// ABA, ball joint: U = [A; Bᵀ] (6×3, as two 3×3 blocks), D⁻¹, u.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BallSolve {
    pub u_ang: Matrix3<f64>,
    pub u_lin: Matrix3<f64>,
    pub d_inv: Matrix3<f64>,
    pub u: Vector3<f64>,
}

/// ABA, free joint (always a child of the world): Iᴬ, the armature, and u.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FreeSolve {
    pub inertia: ArticulatedInertia,
    pub armature: [f64; 6],
    pub u: Force,
}

impl Data {
    pub fn new(model: &Model) -> Self {
        let n = model.nbodies();
        let nv = model.nv;
        Data {
            parent_from_body: vec![Transform::IDENTITY; n],
            world_from_body: vec![Transform::IDENTITY; n],
            world_from_site: vec![Transform::IDENTITY; model.sites.len()],
            velocity: vec![Motion::ZERO; n],
            acceleration: vec![Motion::ZERO; n],
            bias_acceleration: vec![Motion::ZERO; n],
            force: vec![Force::ZERO; n],
            composite_inertia: vec![Inertia::ZERO; n],
            mass_matrix: DMatrix::zeros(nv, nv),
            tau: DVector::zeros(nv),
            qacc: DVector::zeros(nv),
            nonlinear_effects: DVector::zeros(nv),
            gravity_forces: DVector::zeros(nv),
            com: Vector3::zeros(),
            com_velocity: Vector3::zeros(),
            centroidal_momentum_matrix: DMatrix::zeros(6, nv),
            centroidal_momentum: Force::ZERO,
            centroidal_momentum_bias: Force::ZERO,
            centroidal_inertia: Matrix3::zeros(),
            jacobian: DMatrix::zeros(6, nv),
            articulated_inertia: vec![ArticulatedInertia::ZERO; n],
            articulated_bias: vec![Force::ZERO; n],
            aba_hinge: vec![HingeSolve::default(); n],
            aba_ball: vec![BallSolve::default(); n],
            aba_free: vec![FreeSolve { inertia: ArticulatedInertia::ZERO, armature: [0.0; 6], u: Force::ZERO }; n],
            velocity_product: vec![Motion::ZERO; n],
        }
    }
}

//! Prioritized task-space control (Wensing & Orin 2013, sections II-III).
//!
//! A [`Controller`] owns a list of [`Task`]s, a [`PriorityStack`] of them, the
//! [`ContactFoot`]s that may support the robot, and one workspace. Each
//! [`Controller::step`] takes the robot's state (q, q̇) and which feet are in
//! support, and returns torques τ, contact forces and telemetry
//! ([`ControlOutput`]). The controller sees nothing but the state: it assumes
//! flat ground (friction cones about world z) at the support feet's corner
//! points. [`presets`] builds the 26-DoF humanoid's tasks and stacks.
//!
//! ```
//! use ptsc::control::{presets, ControllerSettings, Support};
//! let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
//! let q = presets::crouched_stance(&model, 0.6).unwrap();
//! let v = vec![0.0; model.nv];
//! let (mut ctrl, ids) = presets::humanoid_controller(
//!     &model, ControllerSettings::default(), &q, &presets::HumanoidGains::default(), presets::HumanoidStack::Balance).unwrap();
//! presets::hold_current_pose(&model, &mut ctrl, &ids, &q, None).unwrap();
//! let out = ctrl.step(&model, &q, &v, Support::all(2)).unwrap();
//! assert_eq!(out.status, ptsc::control::ControlStatus::Ok);
//! assert!((out.total_normal_force() - model.total_mass * 9.81).abs() < 1.0);
//! ```
//!
//! # The pipeline, file by file
//!
//! * `mod.rs` — the [`Controller`], its construction and API.
//! * `layout.rs` — the layout cache: each stack's rows and buffers ([`Controller::set_stack`]).
//! * `step.rs` — [`Controller::step`] top to bottom, and the fallback torques.
//! * `operational.rs` — X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)], Λ and b_t (eqs. 17-19).
//! * `hold.rs` — eq. (22): the holds' ε and scaling, level skipping, e*.
//! * `structure.rs` — the solver cache: level problems and solvers per support set.
//! * `levels.rs` — one level's values written and solved, its report.
//! * `assembly.rs`, `conic.rs`, `qp.rs` — the level problems (one shared context,
//!   one eq. (2) writer).
//! * [`solver`] — the solver layer (validated problems, Clarabel and dense
//!   backends, the fallback chain); [`dump`] — the JSON form of level problems.
//!

//!
//! * **Conic** (the paper, Table I): per level k, min z over (τ, F_sp, z)
//!   subject to ‖W_k e_k‖ ≤ z with e = b_t − Λ_tτ⁻¹τ − Λ_ts⁻¹F (eqs. 16-21),
//!   earlier levels held (eq. 22, see [`PriorityHold`]), one exact friction
//!   cone per contact point (eq. 23) and the actuators' torque limits.
//!   Λ_tτ⁻¹ = A_t H⁻¹ S_aᵀ, Λ_ts⁻¹ = A_t H⁻¹ J_spᵀ and b_t (eq. 17) come from
//!   X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)] by the tree-structured LᵀL factorization of H
//!   ([`TreeCholesky`], no fill-in); H⁻¹ is never formed, and Λ = A_t X runs
//!   over each task row's structural dofs only. Variables `[τ (nu); F (3 nc,
//!   x y z per point, world axes); z]`; cones in row order `[zero (only for
//!   exact holds); nonneg (finite torque limits, upper then lower per actuator);
//!   soc(1 + m_k) (z, W_k e_k); soc(1 + m_j) per earlier level j (c_j ε_j,
//!   c_j W_j(e_j − e*_j)); soc(3) per contact point (μ f_z, f_x, f_y)]`. With
//!   [`ErrorVariables::Explicit`] the errors of every row up to level k are
//!   variables too (between F and z), tied by eq. (21) as zero rows.
//!   [`ErrorVariables::Accelerations`] (not in the paper) keeps q̈ instead.
//!   [`ConicObjective::Squared`] (not the paper's literal form) minimizes
//!   ½‖W_k e_k‖² instead of z, without the level's own cone.
//! * **Joint ranges** (not in the paper; [`ControllerSettings::joint_limits`], off by
//!   default): in every level of both formulations, per limited hinge d one row
//!   s·q̈_d ≤ u on the nearer end of its range, u = max((v̄(d_q − h q̇) − q̇)/h, −2a)
//!   with d_q the distance left to the end less a margin and v̄(x) =
//!   sign(x)(√(2a|x| + (ah)²) − ah) a braking curve (`joint_limits.rs`). The QP's
//!   row is one entry on q̈; the conic's is row d of X (q̈ = X(τ, F) − X_h, eq. 2
//!   eliminated), dense, so it carries only the `joint_limit_slots` tightest.
//! * **QP** (the baseline, eqs. 10-12): per level, min ½‖W(A q̈ + Ȧq̇ − ṙ_c)‖²
//!   over (q̈, τ, f) with eq. (2) and the support constraint as equality rows,
//!   N-sided pyramids inscribed in the cones and the same torque limits; see
//!   the `qp` module for its layout. Both use the same Clarabel settings.
//!
//! Both keep one Clarabel solver per (stack, support set, level), created at the
//! first step that needs it and updated in place afterwards (fixed sparsity
//! patterns written by one assembly function, explicit zeros kept, presolve off).
//! Each stack given to [`Controller::set_stack`] keeps its row layout and the
//! buffers sized by it (up to 8 stacks besides the active one, 16 structures,
//! least recently used evicted), so that a behavior switching back and forth
//! between its stacks allocates nothing and rebuilds no solver; a change of
//! settings or torque limits drops them all.
//!
//! # Eq. (22)
//!
//! An interior-point solver returns e* only to its tolerance, and a level
//! that is exactly achievable has its optimum at the apex of its cone, so an
//! exact hold leaves the next level without a strictly feasible point where
//! an earlier optimum touches a friction or torque limit. The default,
//! [`PriorityHold::Relaxed`], holds each earlier level within ε_j of its own
//! optimum: ε_j = 100 · tol_feas · S_j in that level's units (S_j its rows'
//! magnitude), and the hold cone is scaled by c_j = S/S_j so that, to the
//! solver, it is 100 times its (relative) tolerance thick. The QP uses the
//! same rule on boxes and leaves out the rows eq. (12) already fixes.
//!
//! # Failure handling
//!
//! Bad inputs (wrong lengths, non-finite values, unnormalized quaternions,
//! unknown support bits, bad task parameters, another model) return a
//! [`ControlError`] and leave the controller as it was. A level whose solve
//! fails (infeasible, iteration limit, numerical error, NaN data or solution)
//! is retried once with a fresh solver if the failure was numerical; if it
//! still fails the stack stops there and the solution of the last level that
//! solved is output with [`ControlStatus::Degraded`]. If the first level
//! fails, τ is the last good torques (or gravity compensation, see
//! [`Fallback`]) with [`ControlStatus::Fallback`], the contact forces are
//! reported as zero and q̈ is eq. (2) without contact. Nothing in a step
//! panics on a state that passed validation.
//!
//! # Time
//!
//! [`Timing`] splits each step into dynamics quantities, the operational-space
//! quantities, assembly and solves, with `web_time::Instant` (std's clock
//! natively, `performance.now()` in wasm32).

mod assembly;
mod commands;
mod conic;
mod contacts;
pub mod dump;
mod hold;
mod joint_limits;
mod layout;
mod levels;
mod operational;
mod output;
pub mod presets;
mod qp;
mod settings;
pub mod solver;
mod stack;
mod step;
mod structure;
mod tasks;

pub use commands::{
    angular_momentum_command, joint_command, linear_momentum_command, orientation_command, orientation_error_local,
    orientation_error_world, position_command, rotation_log,
};
pub use contacts::{ContactFoot, Support};
pub use output::{ControlOutput, ControlStatus, LevelReport, Timing};
pub use settings::{ConicObjective, ControllerSettings, ErrorVariables, Fallback, Formulation, JointLimitRows, PriorityHold, SkippedHold, SolverBackend};
pub use solver::{ClarabelFactor, SolveStatus};
pub use stack::PriorityStack;
pub use tasks::{FrameTarget, Task, TaskId, TaskKind};

use crate::dynamics::TreeCholesky;
use joint_limits::{JointRow, LimitedJoint};
use crate::error::ControlError;
use crate::model::{Data, Model};
use crate::spatial::Vector3;
use layout::{LayoutKey, StackLayout};
use nalgebra::{DMatrix, DVector};
use solver::{Cone, LevelSolver};
use std::ops::Range;
use structure::Structure;

/// Task-space quantities of a step, rows in stack order (see [`Controller::task_rows`]).
pub struct TaskSpace<'a> {
    /// A_t (m × nv).
    pub a_t: &'a DMatrix<f64>,
    /// Ȧ_t q̇ (m).
    pub bias: &'a DVector<f64>,
    /// ṙ_t,c (m).
    pub rate: &'a DVector<f64>,
    /// Diagonal of W (m).
    pub weight: &'a DVector<f64>,
    /// Λ_tτ⁻¹ = A_t H⁻¹ S_aᵀ (m × nu), eq. (18).
    pub lambda_tau: nalgebra::DMatrixView<'a, f64>,
    /// Λ_ts⁻¹ = A_t H⁻¹ J_spᵀ (m × 3nc), eq. (19).
    pub lambda_s: nalgebra::DMatrixView<'a, f64>,
    /// b_t, eq. (17) (m).
    pub b_t: &'a DVector<f64>,
    /// J_sp (3nc × nv): linear Jacobians of the support points, world axes.
    pub contact_jacobian: nalgebra::DMatrixView<'a, f64>,
    /// Which of all contact points are in support (indices into [`ControlOutput::forces`]).
    pub active_points: &'a [usize],
}

/// Actuation: the columns of S_aᵀ (nv × nu) and the limits on τ.
#[derive(Clone, Debug)]
struct Actuation {
    /// Per actuator, its (dof, gear) entries.
    columns: Vec<Vec<(usize, f64)>>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Actuation {
    fn new(model: &Model) -> Actuation {
        let mut col = vec![0.0; model.nv];
        let mut columns = Vec::new();
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        for (a, act) in model.actuators.iter().enumerate() {
            model.actuator_moment(a, &mut col);
            columns.push(col.iter().enumerate().filter(|(_, g)| **g != 0.0).map(|(d, g)| (d, *g)).collect());
            // MuJoCo motors: force = ctrl; ctrlrange and forcerange both bound it.
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for (l, h) in [act.ctrl_range, act.force_range].into_iter().flatten() {
                lo = lo.max(l);
                hi = hi.min(h);
            }
            // The joint's `actuatorfrcrange` bounds gear · u (hinges): in the actuator's units.
            let j = &model.bodies[act.body].joint;
            if let (Some((l, h)), crate::model::JointKind::Hinge { .. }) = (j.actuator_force_range, j.kind) {
                let g = act.gear[0];
                if g != 0.0 {
                    let (l, h) = if g > 0.0 { (l / g, h / g) } else { (h / g, l / g) };
                    lo = lo.max(l);
                    hi = hi.min(h);
                }
            }
            lower.push(lo);
            upper.push(hi);
        }
        Actuation { columns, lower, upper }
    }
}

/// Buffers of a step, sized once.
struct Workspace {
    chol: TreeCholesky,
    jac6: DMatrix<f64>,
    a_t: DMatrix<f64>,
    bias: DVector<f64>,
    rate: DVector<f64>,
    weight: DVector<f64>,
    /// Per foot: Jacobian at the body origin (6 × nv) and its bias [ω̇; p̈].
    foot_jac: Vec<DMatrix<f64>>,
    foot_bias: Vec<[f64; 6]>,
    /// Support points' Jacobians, 3·np × nv (the first 3·nc rows used).
    jsp: DMatrix<f64>,
    /// Indices of the support points in the list of all points, and their feet.
    active_points: Vec<usize>,
    point_foot: Vec<usize>,
    /// The feet in support.
    support_feet: Vec<usize>,
    /// H⁻¹ [S_aᵀ  J_spᵀ  (Cq̇+G)], nv × (nu + 3·np + 1).
    x: DMatrix<f64>,
    /// Xᵀ, (nu + 3·np + 1) × nv, and one row of [Λ b_t] being summed.
    xt: DMatrix<f64>,
    row_acc: Vec<f64>,
    /// [Λ_tτ⁻¹ Λ_ts⁻¹], m × (nu + 3·np).
    lambda: DMatrix<f64>,
    b_t: DVector<f64>,
    e_star: DVector<f64>,
    /// [τ; F] of the last solved level (nu + 3·np).
    sol: DVector<f64>,
    qdd: DVector<f64>,
    eps: Vec<f64>,
    /// Per level, the row scaling of its hold cone (conic) or rows (QP).
    hold_scale: Vec<f64>,
    /// Per stack row: implied by eq. (12) at this support (QP).
    implied: Vec<bool>,
    /// Scratch, m × max(nv, nu + 3·np + 1): the QP's W_k A_k, or the squared conic
    /// objective's [W_k Λ_k  W_k b_k]; and the QP's A_kᵀ W² A_k (nv × nv).
    wa: DMatrix<f64>,
    p_dense: DMatrix<f64>,
    b_scratch: Vec<f64>,
    cones_scratch: Vec<Cone>,
    /// The joint-range rows of this step: one per limited hinge when
    /// [`ControllerSettings::joint_limits`] is on, none when off.
    joint_rows: Vec<JointRow>,
    /// The conic formulation's rows: the [`ControllerSettings::joint_limit_slots`]
    /// tightest of `joint_rows` (all of them if fewer), chosen each step.
    joint_slots: Vec<JointRow>,
}

/// The prioritized task-space controller. See the [module docs](self).
pub struct Controller {
    settings: ControllerSettings,
    model_name: String,
    nq: usize,
    nv: usize,
    nu: usize,
    tasks: Vec<Task>,
    tasks_dirty: bool,
    stack: PriorityStack,
    /// Rows of each level in the stacked task vector (contiguous, level order).
    level_rows: Vec<Range<usize>>,
    /// (task, rows) in stack order.
    task_rows: Vec<(TaskId, Range<usize>)>,
    /// Per stack row: its structural dofs (QP patterns).
    row_dofs: Vec<Vec<usize>>,
    feet: Vec<ContactFoot>,
    /// Per foot: dofs on its path (ascending) and a mask over all dofs.
    foot_dofs: Vec<Vec<usize>>,
    foot_masks: Vec<Vec<bool>>,
    /// (foot, point in body frame) of every contact point.
    points: Vec<(usize, Vector3<f64>)>,
    h_pattern: Vec<Vec<usize>>,
    actuation: Actuation,
    data: Data,
    ws: Workspace,
    /// The active layout's key (its buffers are the fields above and in `ws`, `output`).
    layout_key: LayoutKey,
    /// Stack layouts seen before, parked (at most [`MAX_LAYOUTS`]).
    layouts: Vec<StackLayout>,
    next_layout_id: u64,
    /// Use counter for the caches' eviction.
    tick: u64,
    structures: Vec<Structure>,
    current: Option<usize>,
    generation: u64,
    output: ControlOutput,
    last_good_tau: Vec<f64>,
    has_last_good_tau: bool,
    /// [`Controller::set_sole_inset`]'s fraction (0: the feet's own points).
    sole_inset: f64,
    /// The model's limited hinges (the joint-range rows', `joint_limits.rs`).
    limited: Vec<LimitedJoint>,
}

impl Controller {
    /// A controller for `model` with contact `feet` (none for a robot that never touches the ground).
    pub fn new(model: &Model, feet: Vec<ContactFoot>, settings: ControllerSettings) -> Result<Controller, ControlError> {
        validate_settings(&settings)?;
        if feet.len() > 32 {
            return Err(ControlError::Step("at most 32 contact feet".into()));
        }
        for f in &feet {
            if f.body == 0 || f.body >= model.nbodies() || f.points.is_empty() {
                return Err(ControlError::Foot { foot: f.name.clone(), message: "needs a moving body and at least one point".into() });
            }
            if !f.points.iter().all(|p| p.iter().all(|x| x.is_finite())) {
                return Err(ControlError::Foot { foot: f.name.clone(), message: "non-finite point".into() });
            }
        }
        let nv = model.nv;
        let nu = model.nu();
        let foot_dofs: Vec<Vec<usize>> = feet.iter().map(|f| model.path_dofs(f.body)).collect();
        let foot_masks = foot_dofs
            .iter()
            .map(|d| {
                let mut m = vec![false; nv];
                d.iter().for_each(|&i| m[i] = true);
                m
            })
            .collect();
        let points: Vec<(usize, Vector3<f64>)> =
            feet.iter().enumerate().flat_map(|(i, f)| f.points.iter().map(move |p| (i, *p))).collect();
        let np = points.len();
        // H's structural pattern: dofs on a common root path.
        let mut h_pattern = vec![Vec::new(); nv];
        for i in 0..nv {
            let mut j = i;
            while j != usize::MAX {
                h_pattern[i].push(j);
                if j != i {
                    h_pattern[j].push(i);
                }
                j = model.dof_parent[j];
            }
        }
        h_pattern.iter_mut().for_each(|r| r.sort_unstable());
        let limited = joint_limits::limited_joints(model);
        let ws = Workspace {
            chol: TreeCholesky::new(model),
            jac6: DMatrix::zeros(6, nv),
            a_t: DMatrix::zeros(0, nv),
            bias: DVector::zeros(0),
            rate: DVector::zeros(0),
            weight: DVector::zeros(0),
            foot_jac: vec![DMatrix::zeros(6, nv); feet.len()],
            foot_bias: vec![[0.0; 6]; feet.len()],
            jsp: DMatrix::zeros(3 * np, nv),
            active_points: Vec::with_capacity(np),
            point_foot: Vec::with_capacity(np),
            support_feet: Vec::with_capacity(feet.len()),
            x: DMatrix::zeros(nv, nu + 3 * np + 1),
            xt: DMatrix::zeros(nu + 3 * np + 1, nv),
            row_acc: vec![0.0; nu + 3 * np + 1],
            lambda: DMatrix::zeros(0, nu + 3 * np),
            b_t: DVector::zeros(0),
            e_star: DVector::zeros(0),
            sol: DVector::zeros(nu + 3 * np),
            qdd: DVector::zeros(nv),
            eps: Vec::new(),
            hold_scale: Vec::new(),
            implied: Vec::new(),
            wa: DMatrix::zeros(0, nv),
            p_dense: DMatrix::zeros(nv, nv),
            b_scratch: Vec::new(),
            cones_scratch: Vec::new(),
            joint_rows: Vec::with_capacity(limited.len()),
            joint_slots: Vec::with_capacity(limited.len()),
        };
        Ok(Controller {
            settings,
            model_name: model.name.clone(),
            nq: model.nq,
            nv,
            nu,
            tasks: Vec::new(),
            tasks_dirty: false,
            stack: PriorityStack::default(),
            level_rows: Vec::new(),
            task_rows: Vec::new(),
            row_dofs: Vec::new(),
            feet,
            foot_dofs,
            foot_masks,
            points,
            h_pattern,
            actuation: Actuation::new(model),
            data: Data::new(model),
            ws,
            layout_key: LayoutKey::default(),
            layouts: Vec::new(),
            next_layout_id: 1,
            tick: 0,
            structures: Vec::new(),
            current: None,
            generation: 0,
            output: ControlOutput::new(nu, nv, np),
            last_good_tau: vec![0.0; nu],
            has_last_good_tau: false,
            sole_inset: 0.0,
            limited,
        }
        .with_joint_rows())
    }

    /// Sizes the joint-range rows for the settings (one per limited hinge, or none);
    /// their values are written at each step.
    fn with_joint_rows(mut self) -> Controller {
        self.size_joint_rows();
        self
    }

    fn size_joint_rows(&mut self) {
        let n = if self.settings.joint_limits == JointLimitRows::On { self.limited.len() } else { 0 };
        self.ws.joint_rows.clear();
        self.ws.joint_rows.extend(self.limited[..n].iter().map(|j| JointRow { dof: j.dof, sign: 1.0, bound: 0.0 }));
        let slots = n.min(self.settings.joint_limit_slots);
        self.ws.joint_slots.clear();
        self.ws.joint_slots.extend_from_slice(&self.ws.joint_rows[..slots]);
    }

    /// The joint-range rows' (dof, s, u) of the last step in the level problems, in
    /// their order: s·q̈_dof ≤ u (`joint_limits.rs`): one per limited hinge with q̈ as
    /// variables (the QP, [`ErrorVariables::Accelerations`]), else the
    /// [`ControllerSettings::joint_limit_slots`] tightest.
    pub fn joint_limit_rows(&self) -> impl ExactSizeIterator<Item = (usize, f64, f64)> + '_ {
        let rows = if self.uses_accelerations() { &self.ws.joint_rows } else { &self.ws.joint_slots };
        rows.iter().map(|r| (r.dof, r.sign, r.bound))
    }

    pub fn settings(&self) -> &ControllerSettings {
        &self.settings
    }

    /// Replaces the settings (the solvers are rebuilt at the next step).
    pub fn set_settings(&mut self, settings: ControllerSettings) -> Result<(), ControlError> {
        validate_settings(&settings)?;
        self.settings = settings;
        self.size_joint_rows();
        self.invalidate();
        Ok(())
    }

    /// Adds a task (not yet in the stack) and returns its id.
    pub fn add_task(&mut self, model: &Model, task: Task) -> Result<TaskId, ControlError> {
        task.validate(model)?;
        self.tasks.push(task);
        Ok(self.tasks.len() - 1)
    }

    pub fn task(&self, id: TaskId) -> Option<&Task> {
        self.tasks.get(id)
    }

    /// A task to change its targets, gains, weights or feed-forward (checked at the next step).
    /// Its kind and dimension must stay as they are.
    pub fn task_mut(&mut self, id: TaskId) -> Option<&mut Task> {
        self.tasks_dirty = true;
        self.tasks.get_mut(id)
    }

    pub fn tasks(&self) -> &[Task] {
        &self.tasks
    }

    /// The id of the task with this name.
    pub fn task_id(&self, name: &str) -> Option<TaskId> {
        self.tasks.iter().position(|t| t.name == name)
    }

    pub fn feet(&self) -> &[ContactFoot] {
        &self.feet
    }

    /// Names of all contact points, in the order of [`ControlOutput::forces`].
    pub fn point_names(&self) -> Vec<String> {
        self.feet.iter().flat_map(|f| f.point_names.iter().cloned()).collect()
    }

    pub fn stack(&self) -> &PriorityStack {
        &self.stack
    }

    /// Rows of each level in [`ControlOutput::task_errors`].
    pub fn level_rows(&self) -> &[Range<usize>] {
        &self.level_rows
    }

    /// (task, rows) in stack order, rows into [`ControlOutput::task_errors`].
    pub fn task_rows(&self) -> &[(TaskId, Range<usize>)] {
        &self.task_rows
    }

    /// Moves every foot's contact points `inset` of the way (0 ≤ inset < 1)
    /// from their places in the [`ContactFoot`]s toward their centroid (the
    /// mean point), so the centre of pressure the controller plans stays
    /// inside a smaller sole; 0 restores them. No allocation.
    pub fn set_sole_inset(&mut self, inset: f64) -> Result<(), ControlError> {
        if !(0.0..1.0).contains(&inset) {
            return Err(ControlError::Step(format!("sole inset must be in [0, 1), got {inset}")));
        }
        if inset == self.sole_inset {
            return Ok(());
        }
        let mut k = 0;
        for f in &self.feet {
            let centroid = f.points.iter().fold(Vector3::zeros(), |a, p| a + p) / f.points.len() as f64;
            for p in &f.points {
                self.points[k].1 = p + inset * (centroid - p);
                k += 1;
            }
        }
        self.sole_inset = inset;
        Ok(())
    }

    /// The contact points the controller plans with, (foot, point in the foot's
    /// frame), in the order of [`ControlOutput::forces`]: the feet's own points
    /// moved by [`Controller::set_sole_inset`].
    pub fn contact_points(&self) -> &[(usize, Vector3<f64>)] {
        &self.points
    }

    /// The current [`Controller::set_sole_inset`] fraction.
    pub fn sole_inset(&self) -> f64 {
        self.sole_inset
    }

    /// Overrides the torque limits (lower ≤ upper; ±∞ for none). Default: the model's actuators.
    pub fn set_torque_limits(&mut self, lower: &[f64], upper: &[f64]) -> Result<(), ControlError> {
        if lower.len() != self.nu || upper.len() != self.nu {
            return Err(ControlError::Setting { setting: "torque limits", message: format!("expected {} entries", self.nu) });
        }
        if let Some(i) = (0..self.nu).find(|&i| lower[i].is_nan() || upper[i].is_nan() || lower[i] > upper[i]) {
            return Err(ControlError::Setting { setting: "torque limits", message: format!("actuator {i}: need lower <= upper, got [{}, {}]", lower[i], upper[i]) });
        }
        self.actuation.lower.copy_from_slice(lower);
        self.actuation.upper.copy_from_slice(upper);
        self.invalidate();
        Ok(())
    }

    pub fn torque_limits(&self) -> (&[f64], &[f64]) {
        (&self.actuation.lower, &self.actuation.upper)
    }

    /// The output of the last step.
    pub fn output(&self) -> &ControlOutput {
        &self.output
    }

    /// e* of the last step: each stack row's error at the optimum of its own
    /// level (what eq. (22) holds the lower levels to), in stack order (rows as
    /// [`Controller::task_rows`]); 0 for a level skipped as exact.
    pub fn held_errors(&self) -> &[f64] {
        self.ws.e_star.as_slice()
    }

    /// Forgets the last good torques (the fallback then uses gravity compensation).
    pub fn reset(&mut self) {
        self.has_last_good_tau = false;
    }

    /// True if q̈ is a variable (the QP, or the conic with [`ErrorVariables::Accelerations`]).
    fn uses_accelerations(&self) -> bool {
        self.settings.formulation == Formulation::Qp || self.settings.error_variables == ErrorVariables::Accelerations
    }

    /// After a change of settings or torque limits: every solver is rebuilt at
    /// its next use and the parked stack layouts go (the active one stays).
    fn invalidate(&mut self) {
        self.generation += 1;
        self.structures.clear();
        self.layouts.clear();
        self.current = None;
    }

    /// The task-space quantities of the last step (for telemetry and checks).
    /// `lambda_*` and `b_t` are current only after a conic step.
    pub fn task_space(&self) -> TaskSpace<'_> {
        let ncols = self.nu + 3 * self.ws.active_points.len();
        TaskSpace {
            a_t: &self.ws.a_t,
            bias: &self.ws.bias,
            rate: &self.ws.rate,
            weight: &self.ws.weight,
            lambda_tau: self.ws.lambda.columns(0, self.nu),
            lambda_s: self.ws.lambda.columns(self.nu, ncols - self.nu),
            b_t: &self.ws.b_t,
            contact_jacobian: self.ws.jsp.rows(0, ncols - self.nu),
            active_points: &self.ws.active_points,
        }
    }

    /// The dense solver's counters and timers summed over every level of every cached
    /// structure (times only with [`ControllerSettings::solver_profile`]); `reset` zeroes them.
    pub fn solver_profile(&mut self, reset: bool) -> solver::DenseIpmProfile {
        let mut total = solver::DenseIpmProfile::default();
        for s in &mut self.structures {
            for l in s.levels.iter_mut().chain(&mut s.alternates) {
                if let Some(p) = l.dense_profile(reset) {
                    total.add(&p);
                }
            }
        }
        total
    }

    /// Builds the current stack's problems and solvers for each of `supports` ahead
    /// of the steps that will need them, so that those steps allocate nothing (wasm
    /// memory never shrinks: a solver built late shows as growth). At most
    /// 16 (stack, support set) structures are kept; preparing more evicts the least
    /// recently used. The problems' values come from the last step (zero before any).
    pub fn prebuild(&mut self, model: &Model, supports: &[Support]) -> Result<(), ControlError> {
        if self.level_rows.is_empty() {
            return Err(ControlError::Stack("no stack set (call set_stack)".into()));
        }
        let nfeet = self.feet.len();
        for &support in supports {
            if nfeet < 32 && support.0 >> nfeet != 0 {
                return Err(ControlError::Step(format!("support {:#b} names a foot beyond the {nfeet} feet", support.0)));
            }
            // What the assembly reads of the support set (values are the last step's).
            let ws = &mut self.ws;
            ws.support_feet.clear();
            ws.support_feet.extend((0..nfeet).filter(|&f| support.contains(f)));
            ws.active_points.clear();
            ws.point_foot.clear();
            for (p, &(f, _)) in self.points.iter().enumerate() {
                if support.contains(f) {
                    ws.active_points.push(p);
                    ws.point_foot.push(f);
                }
            }
            self.mark_implied_rows(support);
            let nc = self.ws.active_points.len();
            let s = self.structure_for(model, support, nc)?;
            let st = &mut self.structures[s];
            for level in st.levels.iter_mut().chain(st.alternates.iter_mut().filter(|l| l.problem.n() > 0)) {
                level.prepare(&self.settings);
            }
        }
        Ok(())
    }

    /// Clarabel's KKT and factor sizes for every level of the last step's structure
    /// (None for a level Clarabel has not solved or prepared).
    pub fn clarabel_factors(&self) -> Vec<Option<ClarabelFactor>> {
        match self.current {
            Some(s) => self.structures[s].levels.iter().map(|l| l.clarabel_factor()).collect(),
            None => Vec::new(),
        }
    }

    /// Every level's problem and solver of the last step (none before a step);
    /// [`dump::standard_forms`] writes them as JSON.
    pub(crate) fn current_levels(&self) -> &[LevelSolver] {
        match self.current {
            Some(s) => &self.structures[s].levels,
            None => &[],
        }
    }

}

fn validate_settings(s: &ControllerSettings) -> Result<(), ControlError> {
    let bad = |setting: &'static str, message: &str| Err(ControlError::Setting { setting, message: message.to_string() });
    if !(s.friction_coefficient.is_finite() && s.friction_coefficient > 0.0) {
        return bad("friction_coefficient", "must be finite and positive");
    }
    if s.pyramid_sides < 3 {
        return bad("pyramid_sides", "must be at least 3");
    }
    if !(s.tol_gap > 0.0 && s.tol_gap < 1.0 && s.tol_feas > 0.0 && s.tol_feas < 1.0) {
        return bad("tol_gap/tol_feas", "must be in (0, 1)");
    }
    if !(s.static_regularization.is_finite() && s.static_regularization >= 0.0 && s.qp_regularization.is_finite() && s.qp_regularization >= 0.0) {
        return bad("static_regularization/qp_regularization", "must be finite and non-negative");
    }
    if !(s.dense_warm_start >= 0.0 && s.dense_warm_start < 1.0) {
        return bad("dense_warm_start", "must be in [0, 1)");
    }
    if !(s.force_regularization.is_finite() && s.force_regularization >= 0.0) {
        return bad("force_regularization", "must be finite and non-negative");
    }
    if s.conic_objective == ConicObjective::Squared && s.error_variables == ErrorVariables::Accelerations {
        return bad("conic_objective", "Squared needs eliminated or explicit errors");
    }
    if !(s.joint_limit_margin.is_finite() && s.joint_limit_margin >= 0.0) {
        return bad("joint_limit_margin", "must be finite and non-negative");
    }
    if !(s.joint_limit_deceleration.is_finite() && s.joint_limit_deceleration > 0.0) {
        return bad("joint_limit_deceleration", "must be finite and positive");
    }
    if !(s.joint_limit_horizon.is_finite() && s.joint_limit_horizon > 0.0) {
        return bad("joint_limit_horizon", "must be finite and positive");
    }
    if s.max_iter == 0 {
        return bad("max_iter", "must be at least 1");
    }
    if let PriorityHold::Relaxed { tolerance_multiple } = s.priority_hold {
        if !(tolerance_multiple.is_finite() && tolerance_multiple > 0.0) {
            return bad("priority_hold", "tolerance_multiple must be finite and positive");
        }
    }
    Ok(())
}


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
//! # Formulations ([`Formulation`], [`ErrorVariables`])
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

mod commands;
mod conic;
mod contacts;
pub mod dump;
mod operational;
mod output;
pub mod presets;
mod qp;
mod settings;
pub mod solver;
mod stack;
mod tasks;

pub use commands::{
    angular_momentum_command, joint_command, linear_momentum_command, orientation_command, orientation_error_local,
    orientation_error_world, position_command, rotation_log,
};
pub use contacts::{ContactFoot, Support};
pub use operational::TreeCholesky;
pub use output::{ControlOutput, ControlStatus, LevelReport, Timing};
pub use settings::{ConicObjective, ControllerSettings, ErrorVariables, Fallback, Formulation, PriorityHold, SolverBackend};
pub use solver::{ClarabelFactor, SolveStatus};
pub use stack::PriorityStack;
pub use tasks::{FrameTarget, Task, TaskId, TaskKind};

use crate::dynamics::{ccrba, crba, forward_kinematics, frame_acceleration_bias, frame_jacobian, gravity_forces, nonlinear_effects};
use crate::error::{check_vector, ControlError};
use crate::model::{Data, Model};
use crate::spatial::{skew, Transform, Vector3};
use conic::ConicContext;
use nalgebra::{DMatrix, DVector};
use qp::QpContext;
use solver::{Cone, Csc, LevelSolver, PatternRecorder, Problem};
use std::ops::Range;
use web_time::Instant;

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
            lower.push(lo);
            upper.push(hi);
        }
        Actuation { columns, lower, upper }
    }
}

/// Solvers and patterns for one (stack layout, support, settings) structure.
struct Structure {
    /// [`LayoutKey::id`] of the stack layout it was built for.
    layout: u64,
    support: Support,
    generation: u64,
    /// Tick of its last use (least recently used is evicted first).
    last_used: u64,
    levels: Vec<LevelSolver>,
    /// Per level: its last solve found it exact (z* ≤ ε/10), so the next step may skip it.
    exact: Vec<bool>,
    /// The last level's error norm z* at its last solve (1 before the first):
    /// the scale of the squared objective's tie-break (see [`ConicObjective::Squared`]).
    last_error: f64,
}

/// What a stack layout was derived from besides the stack itself: per task (stack
/// order) its shape and per row what the row depends on. A cached layout is reused
/// only if the tasks still have these (a `task_mut` may have moved a frame task).
#[derive(Default)]
struct LayoutKey {
    /// Names the layout in [`Structure::layout`]; unique per controller.
    id: u64,
    shapes: Vec<TaskShape>,
    row_support: Vec<tasks::RowSupport>,
}

/// The parts of a task that fix a layout's rows and its solvers' patterns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct TaskShape {
    dim: usize,
    /// A frame task at its body's origin: that body (the QP leaves out the rows eq. (12) implies).
    origin_of: Option<usize>,
}

impl TaskShape {
    fn of(task: &Task) -> TaskShape {
        let origin_of = match &task.kind {
            TaskKind::Frame { body, body_from_frame, .. } if *body_from_frame == Transform::IDENTITY => Some(*body),
            _ => None,
        };
        TaskShape { dim: task.dim(), origin_of }
    }
}

/// A parked stack layout: the row layout of one priority stack and every buffer
/// sized by its rows or levels. The active layout lives in the controller's own
/// fields (the step reads it there); [`Controller::set_stack`] swaps a parked one
/// in, field by field, which moves no data and allocates nothing.
#[derive(Default)]
struct StackLayout {
    key: LayoutKey,
    /// Tick of its last use (least recently used is evicted first).
    last_used: u64,
    stack: PriorityStack,
    level_rows: Vec<Range<usize>>,
    task_rows: Vec<(TaskId, Range<usize>)>,
    row_dofs: Vec<Vec<usize>>,
    a_t: DMatrix<f64>,
    bias: DVector<f64>,
    rate: DVector<f64>,
    weight: DVector<f64>,
    lambda: DMatrix<f64>,
    b_t: DVector<f64>,
    e_star: DVector<f64>,
    eps: Vec<f64>,
    hold_scale: Vec<f64>,
    implied: Vec<bool>,
    wa: DMatrix<f64>,
    task_errors: Vec<f64>,
    levels: Vec<LevelReport>,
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
}

/// How many structures (support sets × stacks) keep their solvers.
const MAX_STRUCTURES: usize = 16;

/// How many stack layouts besides the active one are kept (the kick and the jump
/// switch between three stacks).
const MAX_LAYOUTS: usize = 8;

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
        let path = |body: usize| -> Vec<usize> {
            let mut dofs = Vec::new();
            let mut b = body;
            while b != 0 {
                let j = &model.bodies[b].joint;
                dofs.extend(j.idx_v..j.idx_v + j.kind.nv());
                b = model.bodies[b].parent;
            }
            dofs.sort_unstable();
            dofs
        };
        let foot_dofs: Vec<Vec<usize>> = feet.iter().map(|f| path(f.body)).collect();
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
        })
    }

    pub fn settings(&self) -> &ControllerSettings {
        &self.settings
    }

    /// Replaces the settings (the solvers are rebuilt at the next step).
    pub fn set_settings(&mut self, settings: ControllerSettings) -> Result<(), ControlError> {
        validate_settings(&settings)?;
        self.settings = settings;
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

    /// Sets the priority levels (highest first). Task dimensions are fixed from here on.
    ///
    /// A stack seen before (same levels of the same tasks, with the same
    /// dimensions and frames) switches back to its cached row layout and
    /// solvers: no allocation and no solver rebuilt (the owned `stack` is only
    /// dropped). A new stack builds its layout here and its solvers at the next
    /// step of each support set. [`Controller::set_stack_levels`] does the same
    /// from borrowed levels, so that a switch back allocates nothing at all.
    pub fn set_stack(&mut self, model: &Model, stack: PriorityStack) -> Result<(), ControlError> {
        if !self.switch_to_cached(&stack.levels)? {
            self.install_layout(model, stack);
        }
        Ok(())
    }

    /// [`Controller::set_stack`] from borrowed levels (`&[&[TaskId]]`, `&[Vec<TaskId>]`, …).
    pub fn set_stack_levels<L: AsRef<[TaskId]>>(&mut self, model: &Model, levels: &[L]) -> Result<(), ControlError> {
        if !self.switch_to_cached(levels)? {
            self.install_layout(model, PriorityStack::new(levels.iter().map(|l| l.as_ref().to_vec()).collect()));
        }
        Ok(())
    }

    /// Validates `levels` and makes the layout for them active if it is the active
    /// one or a parked one that still fits the tasks (true), else does nothing (false).
    fn switch_to_cached<L: AsRef<[TaskId]>>(&mut self, levels: &[L]) -> Result<bool, ControlError> {
        validate_levels(levels, self.tasks.len())?;
        self.tick += 1;
        self.tasks_dirty = true;
        self.current = None;
        if same_levels(&self.stack.levels, levels) && self.layout_fits(&self.layout_key, &self.task_rows) {
            return Ok(true);
        }
        let hit = self.layouts.iter().position(|l| same_levels(&l.stack.levels, levels) && self.layout_fits(&l.key, &l.task_rows));
        if let Some(i) = hit {
            self.swap_layout(i);
            self.layouts[i].last_used = self.tick;
        }
        Ok(hit.is_some())
    }

    /// Builds the layout of a new (validated) `stack` and makes it active, parking
    /// the active one; a layout of the same stack that no longer fits the tasks goes.
    fn install_layout(&mut self, model: &Model, stack: PriorityStack) {
        if let Some(i) = self.layouts.iter().position(|l| l.stack == stack) {
            self.drop_layout(i);
        }
        let park = !self.stack.levels.is_empty() && self.stack != stack;
        if !park {
            let id = self.layout_key.id;
            self.structures.retain(|s| s.layout != id);
        }
        let layout = self.build_layout(model, stack);
        self.layouts.push(layout);
        let i = self.layouts.len() - 1;
        self.swap_layout(i);
        if park {
            self.layouts[i].last_used = self.tick;
        } else {
            self.layouts.pop();
        }
        while self.layouts.len() > MAX_LAYOUTS {
            let lru = (0..self.layouts.len()).min_by_key(|&i| self.layouts[i].last_used).unwrap_or(0);
            self.drop_layout(lru);
        }
    }

    /// True if a layout built with `key` for rows `task_rows` still fits the tasks.
    fn layout_fits(&self, key: &LayoutKey, task_rows: &[(TaskId, Range<usize>)]) -> bool {
        key.shapes.len() == task_rows.len()
            && task_rows.iter().zip(&key.shapes).all(|((t, rows), shape)| {
                let task = &self.tasks[*t];
                TaskShape::of(task) == *shape && rows.clone().enumerate().all(|(r, row)| task.row_support(r) == key.row_support[row])
            })
    }

    /// Removes parked layout `i` and its structures.
    fn drop_layout(&mut self, i: usize) {
        let id = self.layouts[i].key.id;
        self.structures.retain(|s| s.layout != id);
        self.layouts.swap_remove(i);
    }

    /// The row layout and buffers of `stack` (validated) for the current tasks.
    fn build_layout(&mut self, model: &Model, stack: PriorityStack) -> StackLayout {
        let mut level_rows = Vec::new();
        let mut task_rows = Vec::new();
        let mut row_dofs = Vec::new();
        let mut shapes = Vec::new();
        let mut row_support = Vec::new();
        let mut m = 0;
        for level in &stack.levels {
            let start = m;
            for &t in level {
                let task = &self.tasks[t];
                let d = task.dim();
                task_rows.push((t, m..m + d));
                shapes.push(TaskShape::of(task));
                for r in 0..d {
                    let support = task.row_support(r);
                    row_support.push(support);
                    row_dofs.push(match support {
                        tasks::RowSupport::All => (0..self.nv).collect(),
                        tasks::RowSupport::Dof(d) => vec![d],
                        tasks::RowSupport::Path(body) => {
                            let mut dofs = Vec::new();
                            let mut b = body;
                            while b != 0 {
                                let j = &model.bodies[b].joint;
                                dofs.extend(j.idx_v..j.idx_v + j.kind.nv());
                                b = model.bodies[b].parent;
                            }
                            dofs.sort_unstable();
                            dofs
                        }
                    });
                }
                m += d;
            }
            level_rows.push(start..m);
        }
        let nlevels = level_rows.len();
        let (nv, ncols) = (self.nv, self.nu + 3 * self.points.len());
        let id = self.next_layout_id;
        self.next_layout_id += 1;
        StackLayout {
            key: LayoutKey { id, shapes, row_support },
            last_used: self.tick,
            stack,
            level_rows,
            task_rows,
            row_dofs,
            a_t: DMatrix::zeros(m, nv),
            bias: DVector::zeros(m),
            rate: DVector::zeros(m),
            weight: DVector::zeros(m),
            lambda: DMatrix::zeros(m, ncols),
            b_t: DVector::zeros(m),
            e_star: DVector::zeros(m),
            eps: vec![0.0; nlevels],
            hold_scale: vec![1.0; nlevels],
            implied: vec![false; m],
            wa: DMatrix::zeros(m, nv.max(ncols + 1)),
            task_errors: vec![0.0; m],
            levels: vec![LevelReport::default(); nlevels],
        }
    }

    /// Swaps parked layout `i` with the active one (moves no data, allocates nothing).
    fn swap_layout(&mut self, i: usize) {
        use std::mem::swap;
        let l = &mut self.layouts[i];
        let ws = &mut self.ws;
        swap(&mut self.layout_key, &mut l.key);
        swap(&mut self.stack, &mut l.stack);
        swap(&mut self.level_rows, &mut l.level_rows);
        swap(&mut self.task_rows, &mut l.task_rows);
        swap(&mut self.row_dofs, &mut l.row_dofs);
        swap(&mut ws.a_t, &mut l.a_t);
        swap(&mut ws.bias, &mut l.bias);
        swap(&mut ws.rate, &mut l.rate);
        swap(&mut ws.weight, &mut l.weight);
        swap(&mut ws.lambda, &mut l.lambda);
        swap(&mut ws.b_t, &mut l.b_t);
        swap(&mut ws.e_star, &mut l.e_star);
        swap(&mut ws.eps, &mut l.eps);
        swap(&mut ws.hold_scale, &mut l.hold_scale);
        swap(&mut ws.implied, &mut l.implied);
        swap(&mut ws.wa, &mut l.wa);
        swap(&mut self.output.task_errors, &mut l.task_errors);
        swap(&mut self.output.levels, &mut l.levels);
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
            for l in &mut s.levels {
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
            for level in &mut self.structures[s].levels {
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

    /// One control step at state (q, q̇) with the feet in `support` on the ground.
    pub fn step(&mut self, model: &Model, q: &[f64], v: &[f64], support: Support) -> Result<&ControlOutput, ControlError> {
        let t0 = Instant::now();
        self.check_step(model, q, v, support)?;
        self.tick += 1;
        // Dynamics quantities: H, C q̇ + G, kinematics with velocities, A_G.
        let data = &mut self.data;
        crba(model, data, q);
        nonlinear_effects(model, data, q, v);
        let need_momentum = self.task_rows.iter().any(|(t, _)| {
            matches!(self.tasks[*t].kind, TaskKind::AngularMomentum { .. } | TaskKind::LinearMomentum { .. })
        });
        if need_momentum {
            ccrba(model, data, q, v);
        } else {
            forward_kinematics(model, data, q, v);
        }
        let ws = &mut self.ws;
        for &(t, ref rows) in &self.task_rows {
            let task = &self.tasks[t];
            task.evaluate(model, data, q, v, &mut ws.jac6, &mut ws.a_t, &mut ws.bias, &mut ws.rate, rows.start);
            for (k, r) in rows.clone().enumerate() {
                ws.weight[r] = task.weights[k];
            }
        }
        // Support feet and their corner points.
        ws.active_points.clear();
        ws.point_foot.clear();
        ws.support_feet.clear();
        for (f, foot) in self.feet.iter().enumerate() {
            if !support.contains(f) {
                continue;
            }
            ws.support_feet.push(f);
            frame_jacobian(model, data, foot.body, &Transform::IDENTITY, &mut ws.foot_jac[f]);
            let acc = frame_acceleration_bias(data, foot.body, &Transform::IDENTITY);
            ws.foot_bias[f][..3].copy_from_slice(acc.angular.as_slice());
            ws.foot_bias[f][3..].copy_from_slice(acc.linear.as_slice());
        }
        for (p, &(f, point)) in self.points.iter().enumerate() {
            if !support.contains(f) {
                continue;
            }
            let c = ws.active_points.len();
            ws.active_points.push(p);
            ws.point_foot.push(f);
            // v_p = v_o + ω × d = J_lin q̇ − [d]× J_ang q̇, d = R r (world).
            let d = data.world_from_body[self.feet[f].body].rotation * point;
            let dx = skew(&d);
            let jf = &ws.foot_jac[f];
            for &col in &self.foot_dofs[f] {
                let w = Vector3::new(jf[(0, col)], jf[(1, col)], jf[(2, col)]);
                let lin = Vector3::new(jf[(3, col)], jf[(4, col)], jf[(5, col)]) - dx * w;
                for k in 0..3 {
                    ws.jsp[(3 * c + k, col)] = lin[k];
                }
            }
            for col in 0..self.nv {
                if !self.foot_masks[f][col] {
                    for k in 0..3 {
                        ws.jsp[(3 * c + k, col)] = 0.0;
                    }
                }
            }
        }
        let nc = ws.active_points.len();
        let t_dyn = Instant::now();
        self.output.timing = Timing { dynamics: (t_dyn - t0).as_secs_f64(), ..Timing::default() };
        let operational_ok = if self.uses_accelerations() { true } else { self.operational_quantities(nc) };
        let t_op = Instant::now();
        self.output.timing.operational = (t_op - t_dyn).as_secs_f64();
        // The ε of eq. (22), from the data scale (see PriorityHold::Relaxed).
        if let PriorityHold::Relaxed { tolerance_multiple } = self.settings.priority_hold {
            let tol = tolerance_multiple * self.settings.tol_feas;
            match if self.uses_accelerations() { Formulation::Qp } else { Formulation::Conic } {
                Formulation::Conic => {
                    // Each hold is thin in its own level's units (ε_j ∝ S_j) but is
                    // scaled by c_j = S / S_j, so that to the solver, whose tolerance is
                    // relative to the whole problem's scale S, it is 100× its tolerance.
                    let mut global = self.actuation.lower.iter().chain(&self.actuation.upper).filter(|x| x.is_finite()).fold(1.0f64, |m, x| m.max(x.abs()));
                    for (k, rows) in self.level_rows.iter().enumerate() {
                        let sj = rows.clone().fold(1.0f64, |m, r| m.max((self.ws.weight[r] * self.ws.b_t[r]).abs()));
                        let sj = if sj.is_finite() { sj } else { 1.0 };
                        global = global.max(sj);
                        self.ws.eps[k] = tol * sj;
                        self.ws.hold_scale[k] = sj;
                    }
                    for k in 0..self.level_rows.len() {
                        self.ws.hold_scale[k] = global / self.ws.hold_scale[k];
                    }
                }
                Formulation::Qp => {
                    // As for the conic holds, with the QP's rows: level j's scale is
                    // S_j = max(1, w_r·max(|ṙ*_r − Ȧ_r q̇|, ‖a_r‖∞)) and the whole
                    // problem's S also covers eq. (2) (|Cq̇ + G|) and the torque limits.
                    let ws = &mut self.ws;
                    let mut global = self.data.nonlinear_effects.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                    global = self.actuation.lower.iter().chain(&self.actuation.upper).filter(|x| x.is_finite()).fold(global, |m, x| m.max(x.abs()));
                    for (k, rows) in self.level_rows.iter().enumerate() {
                        let mut sj = 1.0f64;
                        for r in rows.clone() {
                            let amax = (0..self.nv).fold(0.0f64, |m, c| m.max(ws.a_t[(r, c)].abs()));
                            sj = sj.max(ws.weight[r] * (ws.rate[r] - ws.bias[r]).abs().max(amax));
                        }
                        let sj = if sj.is_finite() { sj } else { 1.0 };
                        global = global.max(sj);
                        ws.eps[k] = tol * sj;
                        ws.hold_scale[k] = sj;
                    }
                    for k in 0..self.level_rows.len() {
                        ws.hold_scale[k] = global / ws.hold_scale[k];
                    }
                }
            }
        }
        self.mark_implied_rows(support);
        let structure = self.structure_for(model, support, nc)?;
        self.current = Some(structure);
        for l in self.output.levels.iter_mut() {
            *l = LevelReport::default();
        }
        let solved = if operational_ok { self.solve_levels(structure, nc) } else { 0 };
        let relaxed = matches!(self.settings.priority_hold, PriorityHold::Relaxed { .. });
        for (report, &eps) in self.output.levels.iter_mut().zip(&self.ws.eps) {
            report.hold_epsilon = if relaxed { eps } else { 0.0 };
        }
        self.finish(model, q, v, nc, solved, operational_ok);
        self.output.timing.total = t0.elapsed().as_secs_f64();
        Ok(&self.output)
    }

    /// Rows that eq. (12) fixes (QP): 6-D tasks at the origin of a support foot.
    fn mark_implied_rows(&mut self, support: Support) {
        for &(t, ref rows) in &self.task_rows {
            let implied = match &self.tasks[t].kind {
                TaskKind::Frame { body, body_from_frame, .. } => {
                    *body_from_frame == Transform::IDENTITY
                        && self.feet.iter().enumerate().any(|(f, foot)| foot.body == *body && support.contains(f))
                }
                _ => false,
            };
            for r in rows.clone() {
                self.ws.implied[r] = implied;
            }
        }
    }

    /// Solves the levels in order, skipping those found exact at the last step
    /// (see [`ControllerSettings::skip_achieved_levels`]); returns how many levels
    /// hold (solved, or skipped and proven by a later solve).
    fn solve_levels(&mut self, s: usize, nc: usize) -> usize {
        let nlevels = self.level_rows.len();
        let skip = self.settings.skip_achieved_levels && matches!(self.settings.priority_hold, PriorityHold::Relaxed { .. });
        // First skipped level not yet proven by a solve.
        let mut pending: Option<usize> = None;
        let mut k = 0;
        while k < nlevels {
            if skip && k + 1 < nlevels && self.structures[s].exact[k] {
                for r in self.level_rows[k].clone() {
                    self.ws.e_star[r] = 0.0;
                }
                pending.get_or_insert(k);
                k += 1;
                continue;
            }
            let ok = if self.uses_accelerations() { self.solve_qp_level(s, k, nc) } else { self.solve_conic_level(s, k, nc) };
            if !ok {
                match pending.take() {
                    // The guess was wrong: solve the skipped levels after all.
                    Some(first) => {
                        self.structures[s].exact[first..k].iter_mut().for_each(|e| *e = false);
                        k = first;
                        continue;
                    }
                    None => return k,
                }
            }
            self.structures[s].exact[k] = self.output.levels[k].error_norm <= 0.1 * self.ws.eps[k];
            if let Some(first) = pending.take() {
                for j in first..k {
                    let error_norm = self.level_error_norm(j, nc);
                    let LevelReport { status, backend, .. } = self.output.levels[k];
                    self.output.levels[j] = LevelReport { status, backend, error_norm, skipped: true, ..LevelReport::default() };
                }
            }
            k += 1;
        }
        nlevels
    }

    /// e_r at the current solution: conic b_t − Λ[τ; F] (eq. 21, from ws.sol), QP
    /// ṙ_c − (A q̈ + Ȧq̇) (from ws.qdd).
    fn row_error(&self, r: usize, nc: usize) -> f64 {
        let ws = &self.ws;
        if self.uses_accelerations() {
            let mut acc = ws.bias[r];
            for c in 0..self.nv {
                acc += ws.a_t[(r, c)] * ws.qdd[c];
            }
            ws.rate[r] - acc
        } else {
            let mut e = ws.b_t[r];
            for c in 0..self.nu + 3 * nc {
                e -= ws.lambda[(r, c)] * ws.sol[c];
            }
            e
        }
    }

    /// ‖W_j e_j‖ of level j at the current solution.
    fn level_error_norm(&self, j: usize, nc: usize) -> f64 {
        self.level_rows[j].clone().map(|r| (self.ws.weight[r] * self.row_error(r, nc)).powi(2)).sum::<f64>().sqrt()
    }

    /// e*_k of level k from the solution just copied into ws.sol (and ws.qdd), and its norm in the report.
    fn record_level_errors(&mut self, k: usize, nc: usize) {
        let mut z = 0.0;
        for r in self.level_rows[k].clone() {
            let e = self.row_error(r, nc);
            self.ws.e_star[r] = e;
            z += (self.ws.weight[r] * e).powi(2);
        }
        self.output.levels[k].error_norm = z.sqrt();
    }

    fn check_step(&mut self, model: &Model, q: &[f64], v: &[f64], support: Support) -> Result<(), ControlError> {
        if model.nq != self.nq || model.nv != self.nv || model.nu() != self.nu || model.name != self.model_name {
            return Err(ControlError::Step(format!("the model '{}' is not the one this controller was built for ('{}')", model.name, self.model_name)));
        }
        if self.level_rows.is_empty() {
            return Err(ControlError::Stack("no stack set (call set_stack)".into()));
        }
        model.check_configuration(q)?;
        check_vector("v", v, model.nv)?;
        let nfeet = self.feet.len();
        if nfeet < 32 && support.0 >> nfeet != 0 {
            return Err(ControlError::Step(format!("support {:#b} names a foot beyond the {nfeet} feet", support.0)));
        }
        if self.tasks_dirty {
            for &(t, ref rows) in &self.task_rows {
                let task = &self.tasks[t];
                task.validate(model)?;
                if task.dim() != rows.len() {
                    return Err(ControlError::Task { task: task.name.clone(), message: "its dimension changed after set_stack".into() });
                }
            }
            self.tasks_dirty = false;
        }
        Ok(())
    }

    /// X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)], Λ = A_t X[:, ..nu+3nc], b_t (eqs. 17-19). False if H is not positive definite.
    fn operational_quantities(&mut self, nc: usize) -> bool {
        let ws = &mut self.ws;
        let (nv, nu) = (self.nv, self.nu);
        if !ws.chol.factor(&self.data.mass_matrix) {
            return false;
        }
        let ncols = nu + 3 * nc;
        ws.x.fill(0.0);
        for (a, entries) in self.actuation.columns.iter().enumerate() {
            for &(d, g) in entries {
                ws.x[(d, a)] = g;
            }
        }
        for r in 0..3 * nc {
            for c in 0..nv {
                ws.x[(c, nu + r)] = ws.jsp[(r, c)];
            }
        }
        for c in 0..nv {
            ws.x[(c, ncols)] = self.data.nonlinear_effects[c];
        }
        ws.chol.solve_columns(&mut ws.x, ncols + 1);
        // Λ = A_t X over each row's structural dofs (a pose row is one dof, a foot
        // row its leg's path, a momentum row every dof), and eq. (17):
        // b_t = ṙ_c + A_t H⁻¹(Cq̇ + G) − Ȧ_t q̇. Row d of X is copied out contiguous
        // (Xᵀ) first, so that each row of Λ is a sum of contiguous axpys
        // (with the zero-skipping tree solve, 16–20 vs 26 µs for this whole function on
        // the kick sequence, 21 vs 33 µs in balance).
        let stride = ws.xt.nrows();
        for d in 0..nv {
            let xt = &mut ws.xt.as_mut_slice()[d * stride..][..=ncols];
            for (c, v) in xt.iter_mut().enumerate() {
                *v = ws.x[(d, c)];
            }
        }
        for (r, dofs) in self.row_dofs.iter().enumerate() {
            let acc = &mut ws.row_acc[..=ncols];
            acc.fill(0.0);
            for &d in dofs {
                let a = ws.a_t[(r, d)];
                let xt = &ws.xt.as_slice()[d * stride..][..=ncols];
                acc.iter_mut().zip(xt).for_each(|(o, &x)| *o += a * x);
            }
            for c in 0..ncols {
                ws.lambda[(r, c)] = acc[c];
            }
            ws.b_t[r] = ws.rate[r] + acc[ncols] - ws.bias[r];
        }
        true
    }

    /// `rho_scale` multiplies the tie-break ρ (see [`ConicObjective::Squared`]).
    fn conic_context(&self, nc: usize, rho_scale: f64) -> ConicContext<'_> {
        ConicContext {
            nu: self.nu,
            nc,
            level_rows: &self.level_rows,
            weight: &self.ws.weight,
            weighted: &self.ws.wa,
            lambda: &self.ws.lambda,
            b_t: &self.ws.b_t,
            e_star: &self.ws.e_star,
            eps: &self.ws.eps,
            hold_scale: &self.ws.hold_scale,
            lower: &self.actuation.lower,
            upper: &self.actuation.upper,
            mu: self.settings.friction_coefficient,
            hold: self.settings.priority_hold,
            errors: self.settings.error_variables,
            force_regularization: self.settings.force_regularization * rho_scale,
            objective: self.settings.conic_objective,
        }
    }

    /// Finds or makes the solvers for this support set; returns its index.
    fn structure_for(&mut self, model: &Model, support: Support, nc: usize) -> Result<usize, ControlError> {
        let (layout, generation, tick) = (self.layout_key.id, self.generation, self.tick);
        if let Some(i) = self.structures.iter().position(|s| s.layout == layout && s.support == support && s.generation == generation) {
            self.structures[i].last_used = tick;
            return Ok(i);
        }
        if self.structures.len() >= MAX_STRUCTURES {
            let lru = (0..self.structures.len()).min_by_key(|&i| self.structures[i].last_used).unwrap_or(0);
            self.structures.swap_remove(lru);
        }
        let _ = model;
        let nlevels = self.level_rows.len();
        let mut levels = Vec::with_capacity(nlevels);
        for k in 0..nlevels {
            let mut rec = PatternRecorder::default();
            let mut b = Vec::new();
            let mut cones = Vec::new();
            let (p, q, n);
            match self.settings.formulation {
                Formulation::Conic if self.settings.error_variables == ErrorVariables::Accelerations => {
                    let ctx = self.qp_context(nc);
                    ctx.assemble_conic(k, &mut rec, &mut b, &mut cones);
                    n = ctx.nvars() + 1;
                    p = Csc::from_recorder(n, n, &PatternRecorder::default());
                    let mut qv = vec![0.0; n];
                    qv[n - 1] = 1.0;
                    q = qv;
                }
                Formulation::Conic => {
                    let ctx = self.conic_context(nc, 1.0);
                    ctx.assemble(k, &mut rec, &mut b, &mut cones);
                    n = ctx.nvars(k);
                    let mut prec = PatternRecorder::default();
                    let mut qv = vec![0.0; n];
                    ctx.objective(k, &mut prec, &mut qv);
                    p = Csc::from_recorder(n, n, &prec);
                    q = qv;
                }
                Formulation::Qp => {
                    let ctx = self.qp_context(nc);
                    ctx.assemble(k, &mut rec, &mut b, &mut cones);
                    n = ctx.nvars();
                    let mut prec = PatternRecorder::default();
                    for (i, j) in ctx.p_pattern(k) {
                        solver::Sink::entry(&mut prec, i, j, 0.0);
                    }
                    p = Csc::from_recorder(n, n, &prec);
                    q = vec![0.0; n];
                }
            }
            let a = Csc::from_recorder(b.len(), n, &rec);
            levels.push(LevelSolver::new(Problem::new(p, q, a, b, cones)?));
        }
        // The assembly's scratch (b, cones) grows to the largest level once, here.
        let (rows, ncones) = levels.iter().fold((0, 0), |(r, c), l| (r.max(l.problem.m()), c.max(l.problem.cones().len())));
        let ws = &mut self.ws;
        ws.b_scratch.reserve(rows.saturating_sub(ws.b_scratch.len()));
        ws.cones_scratch.reserve(ncones.saturating_sub(ws.cones_scratch.len()));
        self.structures.push(Structure { layout, support, generation, last_used: tick, exact: vec![false; nlevels], last_error: 1.0, levels });
        Ok(self.structures.len() - 1)
    }

    /// Shared tail of both formulations' level solves: puts the assembled b into
    /// the level, hands the scratch buffers back, solves, and records the
    /// timing and the level's report.
    fn solve_assembled(&mut self, level: &mut LevelSolver, k: usize, b: Vec<f64>, cones: Vec<Cone>, t0: Instant) -> SolveStatus {
        level.problem.b_mut().copy_from_slice(&b);
        self.ws.b_scratch = b;
        self.ws.cones_scratch = cones;
        let t1 = Instant::now();
        self.output.timing.assembly += (t1 - t0).as_secs_f64();
        let status = level.solve(&self.settings, self.tick, dump::dense_failure);
        let solve_time = t1.elapsed().as_secs_f64();
        self.output.timing.solve += solve_time;
        let report = &mut self.output.levels[k];
        report.status = status;
        report.iterations = level.iterations;
        report.retried = level.retried;
        report.backend = level.backend;
        report.solve_time = solve_time;
        status
    }

    fn solve_conic_level(&mut self, s: usize, k: usize, nc: usize) -> bool {
        let t0 = Instant::now();
        let mut b = std::mem::take(&mut self.ws.b_scratch);
        let mut cones = std::mem::take(&mut self.ws.cones_scratch);
        let mut level = std::mem::replace(&mut self.structures[s].levels[k], LevelSolver::empty());
        // The squared objective's tie-break is ρ z*: its trade-off against the
        // task error is then the epigraph's to first order (∇½‖We‖² = z ∇‖We‖).
        let last = k + 1 == self.level_rows.len();
        let rho_scale = match self.settings.conic_objective {
            ConicObjective::Squared => self.structures[s].last_error.max(self.ws.eps[k]),
            ConicObjective::Epigraph => 1.0,
        };
        if self.settings.conic_objective == ConicObjective::Squared && self.settings.error_variables == ErrorVariables::Eliminated {
            // [W_k Λ_k  W_k b_k] for the objective's P and q (ConicContext::objective).
            let ws = &mut self.ws;
            let nx = self.nu + 3 * nc;
            for c in 0..=nx {
                for (i, r) in self.level_rows[k].clone().enumerate() {
                    let v = if c < nx { ws.lambda[(r, c)] } else { ws.b_t[r] };
                    ws.wa[(i, c)] = ws.weight[r] * v;
                }
            }
        }
        {
            let ctx = self.conic_context(nc, rho_scale);
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
            let (p, q) = level.problem.objective_mut();
            let mut filler = p.filler();
            ctx.objective(k, &mut filler, q);
            debug_assert!(filler.complete());
        }
        let ok = self.solve_assembled(&mut level, k, b, cones, t0).is_solved();
        if ok {
            let ws = &mut self.ws;
            let nx = self.nu + 3 * nc;
            ws.sol.as_mut_slice()[..nx].copy_from_slice(&level.x[..nx]);
            self.record_level_errors(k, nc);
            if last {
                self.structures[s].last_error = self.output.levels[k].error_norm;
            }
        }
        self.structures[s].levels[k] = level;
        ok
    }

    fn qp_context(&self, nc: usize) -> QpContext<'_> {
        QpContext {
            nv: self.nv,
            nu: self.nu,
            nc,
            level_rows: &self.level_rows,
            weight: &self.ws.weight,
            a_t: &self.ws.a_t,
            bias: &self.ws.bias,
            rate: &self.ws.rate,
            e_star: &self.ws.e_star,
            eps: &self.ws.eps,
            hold_scale: &self.ws.hold_scale,
            lower: &self.actuation.lower,
            upper: &self.actuation.upper,
            mass_matrix: &self.data.mass_matrix,
            nonlinear: &self.data.nonlinear_effects,
            h_pattern: &self.h_pattern,
            actuation: &self.actuation.columns,
            jsp: &self.ws.jsp,
            point_foot: &self.ws.point_foot,
            support_feet: &self.ws.support_feet,
            foot_jac: &self.ws.foot_jac,
            foot_bias: &self.ws.foot_bias,
            foot_dofs: &self.foot_dofs,
            implied: &self.ws.implied,
            row_dofs: &self.row_dofs,
            mu: self.settings.friction_coefficient,
            sides: self.settings.pyramid_sides,
            hold: self.settings.priority_hold,
        }
    }

    fn solve_qp_level(&mut self, s: usize, k: usize, nc: usize) -> bool {
        let t0 = Instant::now();
        let mut b = std::mem::take(&mut self.ws.b_scratch);
        let mut cones = std::mem::take(&mut self.ws.cones_scratch);
        let mut level = std::mem::replace(&mut self.structures[s].levels[k], LevelSolver::empty());
        let (nv, nu) = (self.nv, self.nu);
        let rows = self.level_rows[k].clone();
        let conic = self.settings.formulation == Formulation::Conic;
        if conic {
            let ctx = self.qp_context(nc);
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble_conic(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
        } else {
            // P = (W A_k)ᵀ(W A_k) on its pattern, q = (W A_k)ᵀ W (Ȧq̇ − ṙ_c) (eq. 10).
            let ws = &mut self.ws;
            for (i, r) in rows.clone().enumerate() {
                let w = ws.weight[r];
                for c in 0..nv {
                    ws.wa[(i, c)] = w * ws.a_t[(r, c)];
                }
            }
            // (W A)ᵀ(W A) over each row's structural dofs (upper triangle).
            let (p, q) = level.problem.objective_mut();
            let np = p.n();
            let (colptr, rowval, nzval) = p.parts_mut();
            for j in 0..nv {
                for idx in colptr[j]..colptr[j + 1] {
                    ws.p_dense[(rowval[idx], j)] = 0.0;
                }
            }
            for (i, r) in rows.clone().enumerate() {
                let dofs = &self.row_dofs[r];
                for (a, &dj) in dofs.iter().enumerate() {
                    let x = ws.wa[(i, dj)];
                    for &di in &dofs[..=a] {
                        ws.p_dense[(di, dj)] += ws.wa[(i, di)] * x;
                    }
                }
            }
            for j in 0..nv {
                for idx in colptr[j]..colptr[j + 1] {
                    nzval[idx] = ws.p_dense[(rowval[idx], j)];
                }
            }
            let reg = self.settings.qp_regularization;
            for j in nv..np {
                for idx in colptr[j]..colptr[j + 1] {
                    nzval[idx] = reg;
                }
            }
            q.iter_mut().for_each(|x| *x = 0.0);
            for (i, r) in rows.clone().enumerate() {
                let res = ws.weight[r] * (ws.bias[r] - ws.rate[r]);
                for c in 0..nv {
                    q[c] += ws.wa[(i, c)] * res;
                }
            }
            let ctx = self.qp_context(nc);
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
        }
        let ok = self.solve_assembled(&mut level, k, b, cones, t0).is_solved();
        if ok {
            let ws = &mut self.ws;
            ws.qdd.as_mut_slice().copy_from_slice(&level.x[..nv]);
            ws.sol.as_mut_slice()[..nu + 3 * nc].copy_from_slice(&level.x[nv..nv + nu + 3 * nc]);
            self.record_level_errors(k, nc);
        }
        self.structures[s].levels[k] = level;
        ok
    }

    /// τ, forces, q̈ and errors from the last solved level (or the fallback).
    fn finish(&mut self, model: &Model, q: &[f64], v: &[f64], nc: usize, solved: usize, operational_ok: bool) {
        let _ = v;
        let nlevels = self.level_rows.len();
        let nu = self.nu;
        let out = &mut self.output;
        out.forces.iter_mut().for_each(|f| *f = Vector3::zeros());
        if solved > 0 {
            out.status = if solved == nlevels { ControlStatus::Ok } else { ControlStatus::Degraded { failed_level: solved + 1 } };
            for i in 0..nu {
                out.tau[i] = self.ws.sol[i];
            }
            for (c, &p) in self.ws.active_points.iter().enumerate() {
                out.forces[p] = Vector3::new(self.ws.sol[nu + 3 * c], self.ws.sol[nu + 3 * c + 1], self.ws.sol[nu + 3 * c + 2]);
            }
            self.last_good_tau.copy_from_slice(&out.tau);
            self.has_last_good_tau = true;
        } else {
            let hold = self.settings.fallback == Fallback::HoldLastTorques && self.has_last_good_tau;
            out.status = ControlStatus::Fallback { used_last_torques: hold };
            if hold {
                out.tau.copy_from_slice(&self.last_good_tau);
            } else {
                gravity_forces(model, &mut self.data, q);
                for (a, entries) in self.actuation.columns.iter().enumerate() {
                    let (num, den) = entries.iter().fold((0.0, 0.0), |(n, d), &(dof, g)| (n + g * self.data.gravity_forces[dof], d + g * g));
                    out.tau[a] = if den > 0.0 { num / den } else { 0.0 };
                }
            }
            for a in 0..nu {
                out.tau[a] = out.tau[a].clamp(self.actuation.lower[a], self.actuation.upper[a]);
                if !out.tau[a].is_finite() {
                    out.tau[a] = 0.0;
                }
            }
            self.ws.sol.fill(0.0);
            self.ws.sol.rows_mut(0, nu).copy_from_slice(&out.tau);
        }
        // q̈ from eq. (2), errors e = ṙ_c − (A q̈ + Ȧq̇) (eq. 14).
        let accelerations = self.uses_accelerations();
        let ws = &mut self.ws;
        let nv = self.nv;
        let have_x = operational_ok && !accelerations;
        let nc_used = if solved > 0 { nc } else { 0 };
        if have_x {
            let ncols = nu + 3 * nc;
            for i in 0..nv {
                let mut s = -ws.x[(i, ncols)];
                for c in 0..nu + 3 * nc_used {
                    s += ws.x[(i, c)] * ws.sol[c];
                }
                ws.qdd[i] = s;
            }
        } else if accelerations && solved > 0 {
            // The QP's own q̈ (set by solve_qp_level).
        } else {
            // H⁻¹(S_aᵀτ − (Cq̇+G)) if H factors, else zero.
            if ws.chol.factor(&self.data.mass_matrix) {
                for i in 0..nv {
                    ws.qdd[i] = -self.data.nonlinear_effects[i];
                }
                for (a, entries) in self.actuation.columns.iter().enumerate() {
                    for &(d, g) in entries {
                        ws.qdd[d] += g * ws.sol[a];
                    }
                }
                ws.chol.solve_in_place(ws.qdd.as_mut_slice());
            } else {
                ws.qdd.fill(0.0);
            }
        }
        let out = &mut self.output;
        out.qacc.copy_from_slice(ws.qdd.as_slice());
        for r in 0..ws.a_t.nrows() {
            let mut acc = ws.bias[r];
            for c in 0..nv {
                acc += ws.a_t[(r, c)] * ws.qdd[c];
            }
            out.task_errors[r] = ws.rate[r] - acc;
        }
        let _ = nlevels;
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

/// [`PriorityStack::validate`] on borrowed levels, without allocating (unless it fails).
fn validate_levels<L: AsRef<[TaskId]>>(levels: &[L], ntasks: usize) -> Result<(), ControlError> {
    if levels.is_empty() {
        return Err(ControlError::Stack("needs at least one level".into()));
    }
    for (k, level) in levels.iter().enumerate() {
        let level = level.as_ref();
        if level.is_empty() {
            return Err(ControlError::Stack(format!("level {} has no task", k + 1)));
        }
        for (i, &t) in level.iter().enumerate() {
            if t >= ntasks {
                return Err(ControlError::Stack(format!("level {} names task {t}, but there are {ntasks} tasks", k + 1)));
            }
            // Stacks are a handful of tasks: look back rather than keep a set.
            let earlier = levels[..k].iter().any(|l| l.as_ref().contains(&t)) || level[..i].contains(&t);
            if earlier {
                return Err(ControlError::Stack(format!("task {t} appears twice")));
            }
        }
    }
    Ok(())
}

/// True if the stack `a` has exactly the levels `b`.
fn same_levels<L: AsRef<[TaskId]>>(a: &[Vec<TaskId>], b: &[L]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.as_slice() == y.as_ref())
}

//! One control step taken apart, for the page's "Inspect this step" drawer
//! (`demo.inspect()`, serialized with camelCase names as `StepInspection`):
//! every priority level's problem — its variables, its rows block by block
//! (which rows hold the levels above, eq. 22; the torque limits; the friction
//! cones, eq. 23, or the QP's pyramids, eq. 11), its optimum z* and errors e*
//! — the torques at their limits and each contact's cone margin
//! μ f_z − ‖f_t‖. The level problems themselves are [`dump::standard_forms`],
//! the JSON `ptsc control --dump` writes ([`World::level_problems_json`]).
//!
//! Built on request (it allocates): the page calls it when paused, never in
//! the control loop.

use super::brain::Brain;
use super::World;
use crate::control::dump::{self, ConeJson, StandardForm};
use crate::control::{ConicObjective, Controller, ErrorVariables, Formulation, PriorityHold, SolverBackend};
use crate::error::Error;
use serde::Serialize;

/// A block of consecutive rows of a level problem (`Ax + s = b`, rows `start..end` of A).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RowBlock {
    pub start: usize,
    pub end: usize,
    /// "zero", "nonneg" or "soc": the cone these rows are in.
    pub cone: &'static str,
    /// What the rows say: "dynamics", "support", "own", "hold", "torque", "joint", "friction", "pyramid", "errors".
    pub role: &'static str,
    /// The level held (1-based; relaxed conic "hold" rows), or the support point (1-based; friction/pyramid rows, one block per point).
    pub index: Option<usize>,
    /// A sentence with the paper's equation number.
    pub meaning: String,
}

/// One task of a level: its rows and errors.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TaskInspection {
    pub name: String,
    /// Task rows (its dimension) and their diagonal weights W.
    pub rows: usize,
    pub weights: Vec<f64>,
    /// Its PD gains per row as this step used them (1/s², 1/s; live edits included).
    pub kp: Vec<f64>,
    pub kd: Vec<f64>,
    /// e*: the rows' errors at this level's own optimum (what eq. 22 holds the lower levels to), task-rate units.
    pub e_star: Vec<f64>,
    /// e: the rows' errors after the whole stack was solved (within ε of e*).
    pub error: Vec<f64>,
}

/// One priority level of the step.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LevelInspection {
    pub priority: usize,
    pub tasks: Vec<TaskInspection>,
    /// Task rows this level optimizes (m_k).
    pub task_rows: usize,
    /// Variables and constraint rows of its problem (the dump's `A.n`, `A.m`).
    pub variables: usize,
    pub constraints: usize,
    /// What each variable block is: (name, count), in order.
    pub variable_blocks: Vec<(String, usize)>,
    pub row_blocks: Vec<RowBlock>,
    /// z* = ‖W_k e*_k‖, its objective at the optimum (weighted task-rate units).
    pub z_star: f64,
    /// ε_k of eq. (22): how far lower levels may move this level's weighted errors.
    pub hold_epsilon: f64,
    pub status: String,
    pub iterations: u32,
    pub solver: SolverBackend,
    pub solve_ms: f64,
    /// Exact at the previous step: not solved this step, held at zero error by the next level
    /// (its problem in the dump is the last one solved).
    pub skipped: bool,
}

/// One actuator's command against its limits.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TorqueInspection {
    pub name: String,
    pub tau: f64,
    /// None: unbounded on that side.
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    /// At a limit: within 0.1 % of the limit's size (interior-point solutions touch limits only to their tolerance).
    pub at_limit: bool,
}

/// One of the controller's contact points (the support feet's corners) and its planned force.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ContactInspection {
    pub name: String,
    pub in_support: bool,
    /// The planned force (N, world axes); zero off support.
    pub force: [f64; 3],
    /// μ f_z − ‖f_t‖ (N) with the controller's μ: ≥ 0 inside the cone of eq. (23).
    pub cone_margin: f64,
    /// QP only: μ cos(π/N) f_z − max over the pyramid's faces of n_s·f_t (N), ≥ 0 inside the pyramid of eq. (11).
    pub pyramid_margin: Option<f64>,
}

/// The last control step taken apart (see the module notes).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StepInspection {
    pub time: f64,
    pub state: &'static str,
    pub formulation: Formulation,
    pub status: String,
    /// The μ the controller assumes, and the sides of the QP's pyramids.
    pub mu: f64,
    pub pyramid_sides: usize,
    pub levels: Vec<LevelInspection>,
    pub torques: Vec<TorqueInspection>,
    pub contacts: Vec<ContactInspection>,
}

impl World {
    /// The last control step taken apart; None without a controller or before the first step.
    pub fn inspect(&self) -> Option<StepInspection> {
        let Brain::Ptsc(b) = &self.brain else { return None };
        let c = &b.controller;
        let forms = dump::standard_forms(c);
        if forms.is_empty() || c.output().levels.len() != forms.len() {
            return None;
        }
        let out = c.output();
        let s = c.settings();
        let nc = c.task_space().active_points.len();
        let model = &*self.model;
        let errors = &out.task_errors;
        let held = c.held_errors();
        let task_of = |id| c.task_rows().iter().find(|(t, _)| *t == id).map(|(_, r)| r.clone());
        let levels = c
            .stack()
            .levels
            .iter()
            .enumerate()
            .map(|(k, ids)| {
                let rep = &out.levels[k];
                let form = &forms[k];
                let tasks = ids
                    .iter()
                    .map(|&id| {
                        let t = c.task(id);
                        let rows = task_of(id).unwrap_or(0..0);
                        let pick = |v: &[f64]| v.get(rows.clone()).map_or_else(Vec::new, <[f64]>::to_vec);
                        TaskInspection {
                            name: t.map_or_else(|| format!("task {id}"), |t| t.name.clone()),
                            rows: rows.len(),
                            weights: t.map_or_else(Vec::new, |t| t.weights.clone()),
                            kp: t.map_or_else(Vec::new, |t| t.kp.clone()),
                            kd: t.map_or_else(Vec::new, |t| t.kd.clone()),
                            e_star: pick(held),
                            error: pick(errors),
                        }
                    })
                    .collect();
                LevelInspection {
                    priority: k + 1,
                    tasks,
                    task_rows: c.level_rows()[k].len(),
                    variables: form.a.n,
                    constraints: form.a.m,
                    variable_blocks: variable_blocks(s.formulation, s.error_variables, s.conic_objective, model.nv, model.nu(), nc, c.level_rows()[k].end),
                    row_blocks: row_blocks(form, c, k, nc, model.nv),
                    z_star: rep.error_norm,
                    hold_epsilon: rep.hold_epsilon,
                    status: format!("{:?}", rep.status),
                    iterations: rep.iterations,
                    solver: rep.backend,
                    solve_ms: rep.solve_time * 1e3,
                    skipped: rep.skipped,
                }
            })
            .collect();
        let (lo, hi) = c.torque_limits();
        let torques = model
            .actuators
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let tau = out.tau[i];
                let near = |bound: f64| bound.is_finite() && (tau - bound).abs() <= 1e-3 * bound.abs().max(1.0);
                TorqueInspection {
                    name: a.name.clone(),
                    tau,
                    lower: lo[i].is_finite().then_some(lo[i]),
                    upper: hi[i].is_finite().then_some(hi[i]),
                    at_limit: near(lo[i]) || near(hi[i]),
                }
            })
            .collect();
        let mu = s.friction_coefficient;
        let sides = s.pyramid_sides;
        let active = c.task_space().active_points;
        let contacts = c
            .point_names()
            .into_iter()
            .zip(&out.forces)
            .enumerate()
            .map(|(p, (name, f))| {
                let ft = (f.x * f.x + f.y * f.y).sqrt();
                let pyramid_margin = (s.formulation == Formulation::Qp).then(|| {
                    let face = (0..sides)
                        .map(|j| {
                            let th = std::f64::consts::TAU * j as f64 / sides as f64;
                            crate::math::cos(th) * f.x + crate::math::sin(th) * f.y
                        })
                        .fold(f64::NEG_INFINITY, f64::max);
                    mu * crate::math::cos(std::f64::consts::PI / sides as f64) * f.z - face
                });
                ContactInspection { name, in_support: active.contains(&p), force: [f.x, f.y, f.z], cone_margin: mu * f.z - ft, pyramid_margin }
            })
            .collect();
        Some(StepInspection {
            time: self.sim.time(),
            state: self.state_name(),
            formulation: s.formulation,
            status: format!("{:?}", out.status),
            mu,
            pyramid_sides: sides,
            levels,
            torques,
            contacts,
        })
    }

    /// The last control step's level problems as `ptsc control --dump` writes
    /// them: one JSON text per level (`level_k.json`, a [`StandardForm`] with
    /// its solution and status). Empty without a controller or before the first step.
    pub fn level_problems_json(&self) -> Result<Vec<String>, Error> {
        let Brain::Ptsc(b) = &self.brain else { return Ok(Vec::new()) };
        dump::standard_forms(&b.controller)
            .iter()
            .map(|f| serde_json::to_string(f).map_err(|e| super::invalid(format!("level problem as JSON: {e}"))))
            .collect()
    }
}

/// The variable blocks of a level problem, in order (conic.rs / qp.rs document the layouts).
fn variable_blocks(
    formulation: Formulation,
    errors: ErrorVariables,
    objective: ConicObjective,
    nv: usize,
    nu: usize,
    nc: usize,
    rows_through_k: usize,
) -> Vec<(String, usize)> {
    let mut v = Vec::new();
    let qdd = formulation == Formulation::Qp || errors == ErrorVariables::Accelerations;
    if qdd {
        v.push(("q̈".to_string(), nv));
    }
    v.push(("τ".to_string(), nu));
    v.push((if formulation == Formulation::Qp { "f" } else { "F_sp" }.to_string(), 3 * nc));
    if formulation == Formulation::Conic {
        if errors == ErrorVariables::Explicit {
            v.push(("e".to_string(), rows_through_k));
        }
        if objective == ConicObjective::Epigraph || errors == ErrorVariables::Accelerations {
            v.push(("z".to_string(), 1));
        }
    }
    v.retain(|(_, n)| *n > 0);
    v
}

/// The finite torque-limit rows (one per finite bound).
fn torque_rows(c: &Controller) -> usize {
    let (lo, hi) = c.torque_limits();
    lo.iter().chain(hi).filter(|x| x.is_finite()).count()
}

/// Rows handed out block by block from the top.
struct Rows {
    out: Vec<RowBlock>,
    row: usize,
}

impl Rows {
    fn add(&mut self, n: usize, cone: &'static str, role: &'static str, index: Option<usize>, meaning: String) {
        if n > 0 {
            self.out.push(RowBlock { start: self.row, end: self.row + n, cone, role, index, meaning });
            self.row += n;
        }
    }
}

/// The feet in support in the last step (from its active contact points).
fn support_feet(c: &Controller) -> usize {
    let mut first = 0;
    let active = c.task_space().active_points;
    c.feet()
        .iter()
        .filter(|f| {
            let range = first..first + f.points.len();
            first = range.end;
            active.iter().any(|p| range.contains(p))
        })
        .count()
}

/// Level k's rows labelled block by block, from its cones in the order conic.rs
/// and qp.rs write them; the row offsets are the dump's.
fn row_blocks(form: &StandardForm, c: &Controller, k: usize, nc: usize, nv: usize) -> Vec<RowBlock> {
    let s = c.settings();
    let exact = matches!(s.priority_hold, PriorityHold::Exact);
    let level_rows = c.level_rows();
    let held_rows = level_rows[k].start;
    let ntorque = torque_rows(c);
    let njoint = c.joint_limit_rows().len();
    let joint_meaning = || "joint ranges: s·q̈ ≤ u, each limited hinge's braking bound on its nearer limit (control/joint_limits.rs)".to_string();
    let mut r = Rows { out: Vec::new(), row: 0 };
    let cones: Vec<(&'static str, usize)> = form
        .cones
        .iter()
        .map(|c| match *c {
            ConeJson::Zero(n) => ("zero", n),
            ConeJson::Nonneg(n) => ("nonneg", n),
            ConeJson::Soc(n) => ("soc", n),
        })
        .collect();
    let qdd = s.formulation == Formulation::Qp || s.error_variables == ErrorVariables::Accelerations;
    let mut it = cones.iter().copied().peekable();
    // Zero rows first.
    if let Some(&("zero", n)) = it.peek() {
        it.next();
        let mut left = n;
        if qdd {
            let dynamics = nv.min(left);
            r.add(dynamics, "zero", "dynamics", None, "eq. (2): H q̈ − S_aᵀτ − J_spᵀf = −(C q̇ + G)".into());
            left -= dynamics;
            if s.formulation == Formulation::Qp {
                let support = (6 * support_feet(c)).min(left);
                r.add(support, "zero", "support", None, "eq. (12): the support feet do not accelerate, J_s q̈ = −J̇_s q̇".into());
                left -= support;
            }
        } else if s.error_variables == ErrorVariables::Explicit {
            let n21 = level_rows[k].end.min(left);
            r.add(n21, "zero", "errors", None, "eq. (21): Λ_tτ⁻¹τ + Λ_ts⁻¹F + e = b_t for every row up to this level".into());
            left -= n21;
        }
        r.add(left, "zero", "hold", None, "eq. (22), exact: the weighted errors of the levels above equal e*".into());
    }
    if s.formulation == Formulation::Qp {
        // One nonneg cone: holds (relaxed), torque limits, then N rows per contact point.
        if let Some((_, n)) = it.next() {
            let pyramids = s.pyramid_sides * nc;
            let holds = n.saturating_sub(ntorque + njoint + pyramids);
            r.add(holds, "nonneg", "hold", None, format!("eq. (22) as boxes: |W(ṙ − ṙ*)| ≤ ε for the {held_rows} rows of the levels above (less those eq. (12) fixes), both signs"));
            r.add(ntorque.min(n - holds), "nonneg", "torque", None, "torque limits τ̲ ≤ τ ≤ τ̄".into());
            r.add(njoint.min(n - holds - ntorque.min(n - holds)), "nonneg", "joint", None, joint_meaning());
            for p in 0..nc {
                r.add(s.pyramid_sides, "nonneg", "pyramid", Some(p + 1), format!("eq. (11): the {}-sided pyramid inscribed in the friction cone, point {}", s.pyramid_sides, p + 1));
            }
        }
        return r.out;
    }
    if let Some(&("nonneg", n)) = it.peek() {
        it.next();
        r.add(ntorque.min(n), "nonneg", "torque", None, "torque limits τ̲ ≤ τ ≤ τ̄".into());
        r.add(n - ntorque.min(n), "nonneg", "joint", None, joint_meaning());
    }
    if s.conic_objective == ConicObjective::Epigraph || qdd {
        if let Some(&("soc", n)) = it.peek() {
            it.next();
            r.add(n, "soc", "own", None, "eqs. (20)–(21): ‖W_k e_k‖ ≤ z, the level's own objective".into());
        }
    }
    if !exact {
        for j in 0..k {
            if let Some((_, n)) = it.next() {
                r.add(n, "soc", "hold", Some(j + 1), format!("eq. (22): level {} held within ε of its own optimum, ‖W(e − e*)‖ ≤ ε", j + 1));
            }
        }
    }
    for (p, (_, n)) in it.enumerate() {
        r.add(n, "soc", "friction", Some(p + 1), format!("eq. (23): (μ f_z, f_x, f_y) in the friction cone, point {}", p + 1));
    }
    r.out
}

#[cfg(test)]
mod tests {
    use super::super::{World, WorldSettings};
    use crate::control::{ConicObjective, ControllerSettings, ErrorVariables, Formulation, JointLimitRows, PriorityHold};
    use crate::control::dump::ConeJson;

    /// Every layout conic.rs and qp.rs write: the row blocks cover the rows of
    /// the dumped problem, each inside one cone of its kind; the holds name
    /// the levels above; one friction (or pyramid) block per support point.
    #[test]
    fn row_blocks_follow_the_dumped_cones_in_every_layout() {
        let base = ControllerSettings::default();
        let variants = [
            ("conic", base.clone()),
            ("conic squared", ControllerSettings { conic_objective: ConicObjective::Squared, ..base.clone() }),
            ("conic explicit", ControllerSettings { error_variables: ErrorVariables::Explicit, ..base.clone() }),
            ("conic accelerations", ControllerSettings { error_variables: ErrorVariables::Accelerations, ..base.clone() }),
            ("conic exact", ControllerSettings { priority_hold: PriorityHold::Exact, ..base.clone() }),
            ("qp", ControllerSettings { formulation: Formulation::Qp, ..base.clone() }),
            ("qp exact", ControllerSettings { formulation: Formulation::Qp, priority_hold: PriorityHold::Exact, ..base.clone() }),
            ("conic joint rows", ControllerSettings { joint_limits: JointLimitRows::On, ..base.clone() }),
            ("conic accelerations joint rows", ControllerSettings { error_variables: ErrorVariables::Accelerations, joint_limits: JointLimitRows::On, ..base.clone() }),
            ("qp joint rows", ControllerSettings { formulation: Formulation::Qp, joint_limits: JointLimitRows::On, ..base.clone() }),
        ];
        for (name, controller) in variants {
            let mut w = World::humanoid(WorldSettings { controller, control_hz: 200.0, ..WorldSettings::default() }).unwrap();
            w.step(200).unwrap();
            let ins = w.inspect().unwrap_or_else(|| panic!("{name}: nothing to inspect"));
            let json = w.level_problems_json().unwrap();
            assert_eq!(json.len(), ins.levels.len(), "{name}");
            let nc = ins.contacts.iter().filter(|c| c.in_support).count();
            assert!(nc > 0, "{name}: standing");
            for (k, lvl) in ins.levels.iter().enumerate() {
                let form: crate::control::dump::StandardForm = serde_json::from_str(&json[k]).unwrap();
                assert_eq!((lvl.variables, lvl.constraints), (form.a.n, form.a.m), "{name} level {}", k + 1);
                assert_eq!(lvl.variable_blocks.iter().map(|(_, n)| n).sum::<usize>(), form.a.n, "{name} level {}: {:?}", k + 1, lvl.variable_blocks);
                // The cones as row ranges.
                let mut cones = Vec::new();
                let mut row = 0;
                for c in &form.cones {
                    let (kind, n) = match *c {
                        ConeJson::Zero(n) => ("zero", n),
                        ConeJson::Nonneg(n) => ("nonneg", n),
                        ConeJson::Soc(n) => ("soc", n),
                    };
                    cones.push((kind, row, row + n));
                    row += n;
                }
                let mut next = 0;
                for b in &lvl.row_blocks {
                    assert_eq!(b.start, next, "{name} level {}: blocks contiguous {:?}", k + 1, lvl.row_blocks);
                    next = b.end;
                    assert!(cones.iter().any(|&(kind, s, e)| kind == b.cone && s <= b.start && b.end <= e), "{name} level {}: {b:?} in a {} cone", k + 1, b.cone);
                }
                assert_eq!(next, form.a.m, "{name} level {}: the blocks cover every row", k + 1);
                let count = |role: &str| lvl.row_blocks.iter().filter(|b| b.role == role).count();
                let qp = name.starts_with("qp");
                assert_eq!(count(if qp { "pyramid" } else { "friction" }), nc, "{name} level {}", k + 1);
                if name == "conic" || name == "conic squared" || name == "conic explicit" || name == "conic accelerations" {
                    let held: Vec<_> = lvl.row_blocks.iter().filter(|b| b.role == "hold").map(|b| b.index).collect();
                    assert_eq!(held, (1..=k).map(Some).collect::<Vec<_>>(), "{name} level {}", k + 1);
                } else if k > usize::from(qp) {
                    // (The QP leaves out the rows eq. (12) fixes: level 1's feet, held by level 2.)
                    assert!(count("hold") >= 1, "{name} level {}: the levels above are held", k + 1);
                } else if k == 0 {
                    assert_eq!(count("hold"), 0, "{name}: nothing above level 1");
                }
                if qp {
                    assert_eq!(count("dynamics"), 1, "{name}: eq. (2)");
                    assert_eq!(count("support"), 1, "{name}: eq. (12)");
                }
            }
            for c in ins.contacts.iter().filter(|c| c.in_support) {
                assert!(c.cone_margin >= -1e-6 * c.force[2].abs().max(1.0), "{name}: {c:?} outside the cone");
                if let Some(p) = c.pyramid_margin {
                    assert!(p >= -1e-6 * c.force[2].abs().max(1.0), "{name}: {c:?} outside the pyramid");
                }
            }
        }
    }
}

#[cfg(test)]
mod plan_tests {
    use super::super::{World, WorldSettings, PLAN_HEAD_FIELDS, PLAN_STRIDE};

    /// The plan view (the page's "planned" overlay): standing, the planned
    /// forces at the support points carry the weight, the points are on the
    /// ground, the desired CoM is over the feet; a passive world has none.
    #[test]
    fn the_plan_view_is_the_controllers_last_step() {
        let mut w = World::humanoid(WorldSettings { control_hz: 200.0, ..WorldSettings::default() }).unwrap();
        w.step(2000).unwrap();
        let weight = w.model().total_mass * 9.81;
        let com = w.status().com;
        let plan = w.plan_view().to_vec();
        let points: Vec<&[f64]> = plan[PLAN_HEAD_FIELDS.len()..].chunks_exact(PLAN_STRIDE).collect();
        let support: Vec<_> = points.iter().filter(|p| p[6] == 1.0).collect();
        assert_eq!(support.len(), 8, "both feet's corners");
        let fz: f64 = support.iter().map(|p| p[5]).sum();
        assert!((fz - weight).abs() < 0.05 * weight, "Σ f_z {fz} against m g {weight}");
        assert!(support.iter().all(|p| p[2].abs() < 0.02), "on the ground");
        assert!(((plan[0] - com[0]).powi(2) + (plan[1] - com[1]).powi(2)).sqrt() < 0.05, "desired CoM {:?} near the CoM {com:?}", &plan[..3]);
        assert!(plan[3..9].iter().all(|x| x.is_nan()), "no foot tracks a path in balance");
        let mut passive = World::humanoid(WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap();
        passive.step(10).unwrap();
        assert!(passive.plan_view().is_empty());
    }
}

//! `ptsc control`: one control step of the humanoid's balance stack at a given
//! state, with every level's conic (or QP) problem written in Clarabel's
//! standard form, so that any other solver can be held against it.

use clap::{Args, ValueEnum};
use ptsc::control::presets::{hold_current_pose, humanoid_controller, humanoid_controller_for, HumanoidGains, HumanoidStack};
use ptsc::control::{ControllerSettings, Formulation, Support};
use ptsc::error::check_vector;
use ptsc::model::MujocoConversion;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SupportArg {
    Both,
    Left,
    Right,
    None,
}

#[derive(Args)]
pub struct ControlArgs {
    #[arg(long, default_value = "models/humanoid26.xml")]
    model: PathBuf,
    /// JSON file {"qpos": [nq], "qvel": [nv]} in MuJoCo's conventions. The foot,
    /// CoM and pose targets are the state's own (the step holds the current pose).
    #[arg(long)]
    state: PathBuf,
    /// Which feet are on the ground.
    #[arg(long, value_enum, default_value = "both")]
    support: SupportArg,
    /// Conic (the paper's, default) or the QP baseline.
    #[arg(long, value_parser = crate::args::named::<Formulation>(), default_value = "conic")]
    formulation: Formulation,
    /// Directory for `level_1.json`, `level_2.json`, ... (created if missing).
    #[arg(long)]
    dump: PathBuf,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct State {
    qpos: Vec<f64>,
    qvel: Vec<f64>,
}

#[derive(Serialize)]
struct LevelSummary {
    file: String,
    status: String,
    iterations: u32,
    error_norm: f64,
    variables: usize,
    constraints: usize,
}

#[derive(Serialize)]
struct Summary {
    status: String,
    formulation: String,
    support: String,
    tau: Vec<f64>,
    contact_points: Vec<String>,
    forces: Vec<[f64; 3]>,
    levels: Vec<LevelSummary>,
    timing_us: [f64; 5],
}

pub fn run(args: &ControlArgs) -> Result<(), Box<dyn std::error::Error>> {
    let model = ptsc::mjcf::load_file(&args.model)?;
    let text = std::fs::read_to_string(&args.state).map_err(|e| format!("{}: {e}", args.state.display()))?;
    let state: State = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", args.state.display()))?;
    model.check_configuration(&state.qpos)?;
    check_vector("qvel", &state.qvel, model.nv)?;
    let q = state.qpos;
    let mut v = vec![0.0; model.nv];
    MujocoConversion::from_mujoco(&model, &q, &state.qvel, &mut v);
    let formulation = args.formulation;
    let settings = ControllerSettings { formulation, ..ControllerSettings::default() };
    let (mut ctrl, ids) = humanoid_controller(&model, settings, &q, &HumanoidGains::default(), HumanoidStack::Balance)?;
    hold_current_pose(&model, &mut ctrl, &ids, &q, None)?;
    let support = match args.support {
        SupportArg::Both => Support::all(2),
        SupportArg::Left => Support::only(0),
        SupportArg::Right => Support::only(1),
        SupportArg::None => Support::NONE,
    };
    let out = ctrl.step(&model, &q, &v, support)?.clone();
    write_dump(&args.dump, &ctrl, &out, &format!("{formulation:?}"), &format!("{:?}", args.support).to_lowercase())
}

fn write_dump(
    dir: &Path,
    ctrl: &ptsc::control::Controller,
    out: &ptsc::control::ControlOutput,
    formulation: &str,
    support: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut levels = Vec::new();
    for (k, form) in ptsc::control::dump::standard_forms(ctrl).iter().enumerate() {
        let name = format!("level_{}.json", k + 1);
        let path = dir.join(&name);
        std::fs::write(&path, serde_json::to_string(form)?).map_err(|e| format!("{}: {e}", path.display()))?;
        let report = &out.levels[k];
        levels.push(LevelSummary {
            file: name,
            status: format!("{:?}", report.status),
            iterations: report.iterations,
            error_norm: report.error_norm,
            variables: form.a.n,
            constraints: form.a.m,
        });
    }
    let t = &out.timing;
    let summary = Summary {
        status: format!("{:?}", out.status),
        formulation: formulation.to_string(),
        support: support.to_string(),
        tau: out.tau.clone(),
        contact_points: ctrl.point_names(),
        forces: out.forces.iter().map(|f| [f.x, f.y, f.z]).collect(),
        levels,
        timing_us: [t.dynamics, t.operational, t.assembly, t.solve, t.total].map(|x| x * 1e6),
    };
    println!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}

/// One configuration's controller stepped over a recorded sequence, pass by pass,
/// collecting per-step times (µs) of the timed passes. Passes of several timers are
/// interleaved by `ptsc bench control`, so that a slow stretch of a shared machine
/// falls on every configuration alike and their ratio stays meaningful.
pub struct SequenceTimer {
    formulation: Formulation,
    ctrl: ptsc::control::Controller,
    ids: ptsc::control::presets::HumanoidTasks,
    data: ptsc::model::Data,
    samples: Vec<f64>,
    not_ok: usize,
    parts: [Vec<f64>; 4],
    iterations: Vec<f64>,
    factors: Vec<(ptsc::control::ClarabelFactor, usize)>,
}

impl SequenceTimer {
    pub fn new(
        model: &ptsc::model::Model,
        description: &ptsc::robot::RobotDescription,
        formulation: Formulation,
        seq: &[ptsc::control::presets::SequenceStep],
        base: &ControllerSettings,
    ) -> Result<SequenceTimer, Box<dyn std::error::Error>> {
        use ptsc::control::presets::HumanoidStack;
        let settings = ControllerSettings { formulation, ..base.clone() };
        let (ctrl, ids) = humanoid_controller_for(model, description, settings, &seq[0].q, &HumanoidGains::default(), HumanoidStack::Kick)?;
        Ok(SequenceTimer {
            formulation,
            ctrl,
            ids,
            data: ptsc::model::Data::new(model),
            samples: Vec::new(),
            not_ok: 0,
            parts: Default::default(),
            iterations: Vec::new(),
            factors: Vec::new(),
        })
    }

    /// One pass over the sequence; `timed` records it (the first pass, which builds
    /// the solvers, should not be).
    pub fn pass(&mut self, model: &ptsc::model::Model, seq: &[ptsc::control::presets::SequenceStep], timed: bool) -> Result<(), Box<dyn std::error::Error>> {
        use ptsc::control::presets::apply_sequence_targets;
        let gains = HumanoidGains::default();
        let first_timed = timed && self.samples.is_empty();
        for step in seq {
            apply_sequence_targets(model, &mut self.ctrl, &self.ids, &gains, step, &mut self.data)?;
            let out = self.ctrl.step(model, &step.q, &step.v, step.support)?;
            if !timed {
                continue;
            }
            self.samples.push(out.timing.total * 1e6);
            let t = &out.timing;
            for (part, x) in self.parts.iter_mut().zip([t.dynamics, t.operational, t.assembly, t.solve]) {
                part.push(x * 1e6);
            }
            self.iterations.resize(out.levels.len(), 0.0);
            for (it, level) in self.iterations.iter_mut().zip(&out.levels) {
                *it += level.iterations as f64;
            }
            if out.status != ptsc::control::ControlStatus::Ok {
                self.not_ok += 1;
                if std::env::var("PTSC_BENCH_VERBOSE").is_ok() && first_timed {
                    eprintln!("{:?} t={:.3} {:?}: {:?}", self.formulation, step.t, out.status, out.levels.iter().map(|l| (l.status, l.iterations, l.retried)).collect::<Vec<_>>());
                }
            }
            let last_level_on_clarabel = out.levels.last().is_some_and(|l| l.backend == ptsc::control::SolverBackend::Clarabel && !l.skipped);
            if let Some(Some(f)) = self.ctrl.clarabel_factors().last().filter(|_| last_level_on_clarabel) {
                match self.factors.iter_mut().find(|(g, _)| g == f) {
                    Some((_, count)) => *count += 1,
                    None => self.factors.push((*f, 1)),
                }
            }
        }
        Ok(())
    }

    /// The timed steps' times (µs), how many did not solve every level, and the profile.
    pub fn finish(self) -> (Vec<f64>, usize, Profile) {
        let n = self.samples.len().max(1) as f64;
        let profile = Profile {
            parts_us: self.parts.map(|mut p| median_p95(&mut p).0),
            mean_iterations: self.iterations.iter().map(|i| i / n).collect(),
            last_level_factor: self.factors.iter().max_by_key(|(_, count)| *count).map(|(f, _)| *f),
        };
        (self.samples, self.not_ok, profile)
    }
}

/// Where a control step's time goes: medians of each part and mean iterations per level.
pub struct Profile {
    /// Medians (µs) of dynamics quantities, operational-space quantities (H⁻¹ solves, Λ, b_t), assembly, solves.
    pub parts_us: [f64; 4],
    pub mean_iterations: Vec<f64>,
    /// Clarabel's KKT system of the last level on the most common structure of the
    /// sequence (None if Clarabel did not solve it).
    pub last_level_factor: Option<ptsc::control::ClarabelFactor>,
}

impl std::fmt::Display for Profile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [d, o, a, s] = self.parts_us;
        let its: Vec<String> = self.mean_iterations.iter().map(|i| format!("{i:.1}")).collect();
        write!(f, "dynamics {d:.1} operational {o:.1} assembly {a:.1} solves {s:.1} µs; iterations per level {}", its.join(" / "))?;
        if let Some(k) = self.last_level_factor {
            write!(f, "; last level's KKT (Clarabel): dimension {}, nnz {}, nnz(L) {}", k.dimension, k.nnz_kkt, k.nnz_l)?;
        }
        Ok(())
    }
}

/// Median and 95th percentile (NaN of no samples).
pub fn median_p95(samples: &mut [f64]) -> (f64, f64) {
    if samples.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    samples.sort_by(|a, b| a.total_cmp(b));
    let n = samples.len().max(1);
    (samples[n / 2], samples[((n * 95) / 100).min(n - 1)])
}

/// `ptsc bench control`: both sequences; conic and QP with Clarabel (and their
/// ratio, Clarabel on both sides), the conic with its objective squared on Clarabel
/// (`ConicObjective::Squared`, and its ratio to the QP), then conic and QP with the
/// dense interior-point solver (the QP's equality rows removed by its null-space
/// reduction) and their ratio. Same settings otherwise. The configurations' timed passes take turns
/// (see [`SequenceTimer`]). `PTSC_BENCH_ONLY=conic,qp` (any of conic, qp, conic_squared, conic_dense, qp_dense, conic_dense_cone / conic_dense_equality: conic_dense with each `SkippedHold`, and conic_dense_joint_rows / qp_joint_rows: with `JointLimitRows::On`, run only when named) runs only those.
/// Returns each configuration's median per sequence: ("control_CONFIG_SEQUENCE", µs).
pub fn bench(robot: &ptsc::robot::Robot, passes: usize, settings: &ControllerSettings) -> Result<Vec<(String, f64)>, Box<dyn std::error::Error>> {
    use ptsc::control::presets::{reference_sequence_for, SequenceKind};
    use ptsc::control::SolverBackend;
    let (model, description) = (&robot.model, &robot.description);
    let mut all = Vec::new();
    for (name, kind) in [("kick", SequenceKind::Kick), ("balance", SequenceKind::Balance)] {
        let seq = reference_sequence_for(model, description, kind, 0.005)?;
        let configs = [
            ("conic", Formulation::Conic, SolverBackend::Clarabel),
            ("qp", Formulation::Qp, SolverBackend::Clarabel),
            // Table I's levels with the objective squared (ConicObjective::Squared).
            ("conic_squared", Formulation::Conic, SolverBackend::Clarabel),
            ("conic_dense", Formulation::Conic, SolverBackend::Dense),
            ("qp_dense", Formulation::Qp, SolverBackend::Dense), // with dense_equality_rows
            // conic_dense with each SkippedHold, whatever the default (not run unless named).
            ("conic_dense_cone", Formulation::Conic, SolverBackend::Dense),
            ("conic_dense_equality", Formulation::Conic, SolverBackend::Dense),
            // conic_dense and qp (Clarabel) with the joint-range rows on (not run unless named).
            ("conic_dense_joint_rows", Formulation::Conic, SolverBackend::Dense),
            ("qp_joint_rows", Formulation::Qp, SolverBackend::Clarabel),
        ];
        let mut runs = Vec::new();
        for (fname, form, backend) in configs {
            let only = std::env::var("PTSC_BENCH_ONLY");
            if only.as_ref().map_or(fname.starts_with("conic_dense_") || fname.ends_with("_joint_rows"), |o| !o.split(',').any(|x| x == fname)) {
                continue;
            }
            let mut base = ControllerSettings { solver: backend, dense_equality_rows: fname == "qp_dense", ..settings.clone() };
            if fname == "conic_squared" {
                base.conic_objective = ptsc::control::ConicObjective::Squared;
            }
            match fname {
                "conic_dense_cone" => base.skipped_holds = ptsc::control::SkippedHold::Cone,
                "conic_dense_equality" => base.skipped_holds = ptsc::control::SkippedHold::Equality,
                "conic_dense_joint_rows" | "qp_joint_rows" => base.joint_limits = ptsc::control::JointLimitRows::On,
                _ => {}
            }
            // Experiments: PTSC_FORCE_REG=ρ overrides ControllerSettings::force_regularization.
            if let Some(r) = std::env::var("PTSC_FORCE_REG").ok().and_then(|v| v.parse().ok()) {
                base.force_regularization = r;
            }
            // PTSC_WARM=κ overrides ControllerSettings::dense_warm_start.
            if let Some(w) = std::env::var("PTSC_WARM").ok().and_then(|v| v.parse().ok()) {
                base.dense_warm_start = w;
            }
            let mut timer = SequenceTimer::new(model, description, form, &seq, &base)?;
            timer.pass(model, &seq, false)?;
            runs.push((fname, form, backend, base, timer));
        }
        // Timed passes, the configurations taking turns.
        for _ in 1..passes.max(2) {
            for run in &mut runs {
                run.4.pass(model, &seq, true)?;
            }
        }
        let mut medians = Vec::new();
        for (fname, form, backend, base, timer) in runs {
            let (mut samples, not_ok, profile) = timer.finish();
            let (median, p95) = median_p95(&mut samples);
            println!("control_{fname}_{name} {median:.3} {p95:.3}  ({} steps, {not_ok} not all levels solved; {backend:?})", samples.len());
            println!("  profile: {profile}");
            medians.push((fname, median, p95));
            all.push((format!("control_{fname}_{name}"), median));
            if backend == SolverBackend::Dense {
                println!("  dense solver, per iteration: {}", dense_profile(model, description, form, &seq, &base)?);
            }
            if medians.len() == 2 && medians[0].0 == "conic" && medians[1].0 == "qp" {
                println!(
                    "control_ratio_{name} {:.3} {:.3}  (conic/QP, both Clarabel, median and p95)",
                    medians[0].1 / medians[1].1,
                    medians[0].2 / medians[1].2
                );
            }
        }
        let find = |f: &str| medians.iter().find(|m| m.0 == f);
        if let (Some(c), Some(q)) = (find("conic_squared"), find("qp")) {
            println!("control_ratio_squared_{name} {:.3} {:.3}  (conic with the squared objective / QP, both Clarabel, median and p95)", c.1 / q.1, c.2 / q.2);
        }
        if let (Some(c), Some(d)) = (find("conic"), find("conic_dense")) {
            println!("control_speedup_{name} {:.2} {:.2}  (conic Clarabel / conic dense, median and p95)", c.1 / d.1, c.2 / d.2);
        }
        if let (Some(c), Some(q)) = (find("conic_dense"), find("qp_dense")) {
            println!("control_ratio_dense_{name} {:.3} {:.3}  (conic/QP, both on the dense solver, median and p95)", c.1 / q.1, c.2 / q.2);
        }
        for hold in ["cone", "equality"] {
            if let (Some(c), Some(q)) = (find(&format!("conic_dense_{hold}")), find("qp_dense")) {
                println!("control_ratio_dense_{hold}_{name} {:.3} {:.3}  (conic with skipped holds as {hold}s / QP, both dense, median and p95)", c.1 / q.1, c.2 / q.2);
            }
        }
    }
    Ok(all)
}

/// One untimed-for-medians pass of a dense controller with the solver's timers on
/// (a second controller, so the clock reads do not touch the medians above).
fn dense_profile(
    model: &ptsc::model::Model,
    description: &ptsc::robot::RobotDescription,
    formulation: Formulation,
    seq: &[ptsc::control::presets::SequenceStep],
    base: &ControllerSettings,
) -> Result<String, Box<dyn std::error::Error>> {
    use ptsc::control::presets::{apply_sequence_targets, HumanoidStack};
    let gains = HumanoidGains::default();
    let settings = ControllerSettings { formulation, solver_profile: true, ..base.clone() };
    let (mut ctrl, ids) = humanoid_controller_for(model, description, settings, &seq[0].q, &gains, HumanoidStack::Kick)?;
    let mut data = ptsc::model::Data::new(model);
    for pass in 0..2 {
        for step in seq {
            apply_sequence_targets(model, &mut ctrl, &ids, &gains, step, &mut data)?;
            ctrl.step(model, &step.q, &step.v, step.support)?;
        }
        if pass == 0 {
            ctrl.solver_profile(true);
        }
    }
    let p = ctrl.solver_profile(false);
    let it = (p.iterations.max(1)) as f64;
    let us = |t: f64| t * 1e6 / it;
    let total = p.load + p.start + p.residuals + p.scaling + p.form_n + p.cholesky + p.solves_time + p.refinement + p.step;
    Ok(format!(
        "{:.2} µs = load+Gram {:.2}, start {:.2}, residuals {:.2}, scaling {:.2}, form N {:.2}, Cholesky {:.2}, solves {:.2}, refinement {:.2}, step {:.2}; \
         {:.2} iterations/solve, {:.2} factor solves and {:.2} refinements per iteration",
        us(total),
        us(p.load),
        us(p.start),
        us(p.residuals),
        us(p.scaling),
        us(p.form_n),
        us(p.cholesky),
        us(p.solves_time),
        us(p.refinement),
        us(p.step),
        p.iterations as f64 / p.solves.max(1) as f64,
        p.factor_solves as f64 / it,
        p.refinements as f64 / it,
    ))
}

//! `ptsc robustness`: the kick and the jump under random perturbations
//! (issue 5's robustness sweep), seeded: initial joint angles ±2° (hinges;
//! ball joints a rotation of up to 2° about each axis), every gain of the
//! behaviors ±10% (independently), the simulator's ground friction ±0.1, and
//! the uneven course's seed. Success is the scenario's, judged from the
//! simulator. Prints one line per failure and the success rate per behavior.
//!
//! The runs are independent and run on every core (`--threads N`,
//! `crate::parallel`), the output bit-identical to a one-thread run. A sweep
//! too big for one machine is cut with `--shard K/N` (each shard writes its
//! runs' result records as JSONL) and put back together with `ptsc robustness
//! merge FILE...`, which prints the table the whole run prints (docs/sweeps.md).

use clap::{Args, Subcommand, ValueEnum};
use serde::{Deserialize, Serialize};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use ptsc::behavior::{Behavior, BehaviorSettings};
use ptsc::dynamics::forward_kinematics_pose;
use ptsc::model::{Data, JointKind, Model};
use ptsc::scenario::{run as run_scenario, ScenarioSettings};
use ptsc::world::WorldSettings;
use rand::{rngs::SmallRng, Rng, SeedableRng};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Which {
    Kick,
    Jump,
    Both,
}

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct RobustnessArgs {
    #[command(subcommand)]
    pub action: Option<RobustnessAction>,
    #[arg(long, value_enum, default_value = "both")]
    pub behavior: Which,
    /// Runs per behavior.
    #[arg(long, default_value_t = 100)]
    pub runs: usize,
    /// Seed of the perturbations.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long, default_value_t = 200.0)]
    pub control_hz: f64,
    /// The controller's joint-range rows (on, off; `ControllerSettings::joint_limits`).
    #[arg(long, value_parser = crate::args::named::<ptsc::control::JointLimitRows>(), default_value = "off")]
    pub joint_limits: ptsc::control::JointLimitRows,
    /// Terrain: uneven (a random course seed per run, as the issue asks) or flat / slippery.
    #[arg(long, value_parser = crate::args::named::<ptsc::sim::TerrainKind>(), default_value = "uneven")]
    pub terrain: ptsc::sim::TerrainKind,
    /// Largest initial joint-angle offset (deg), relative gain change, ground-friction change.
    #[arg(long, default_value_t = 2.0)]
    pub joint_deg: f64,
    #[arg(long, default_value_t = 0.1)]
    pub gain_fraction: f64,
    #[arg(long, default_value_t = 0.1)]
    pub friction_delta: f64,
    /// Run only this run index (the perturbations of the earlier runs are still
    /// drawn, so run k is the same as in the full sweep) and print its summary.
    #[arg(long)]
    pub only: Option<usize>,
    /// With `--only`: write that run's telemetry as CSV (the `ptsc run --out` columns).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Write every run's summary (the `ptsc run --summary-json` fields plus
    /// `run`, `mu_sim`, `course_seed`) to this file, one JSON object per line,
    /// for sorting the failures into categories.
    #[arg(long)]
    pub summaries: Option<std::path::PathBuf>,
    /// The robot (MJCF; its side file `<model>.robot.toml` too). Default: the embedded models/humanoid26.xml.
    #[arg(long)]
    pub model: Option<std::path::PathBuf>,
    /// Write every run's telemetry as CSV to `DIR/<behavior>_<run>.csv` (the `--out` columns).
    #[arg(long)]
    pub csv_dir: Option<std::path::PathBuf>,
    /// Override a behavior setting before the perturbations, e.g.
    /// `--set jump.land_kp=20 --set angular_momentum_weight=30` (repeatable;
    /// the names are the `BehaviorSettings` fields, `jump.`/`kick.` for the nested ones).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Pin the arms to their nominal pose (Fig. 9's comparison) in every run.
    #[arg(long)]
    pub arms_locked: bool,
    /// Jump only: run every perturbed jump a second time with the arms locked
    /// (the same perturbations and course) and report in how many the locked
    /// torso's pitch excursion in Thrust exceeds the free one's (Fig. 9), with
    /// both medians. The success counts are the free runs'.
    #[arg(long, conflicts_with = "arms_locked")]
    pub compare_arms: bool,
    /// Threads the runs are spread over (default: every core; `RAYON_NUM_THREADS`
    /// also sets it). The results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only slice K of N (K = 0..N−1: the runs whose index mod N is K) and
    /// write their result records as JSONL (to `--results`, else stdout) instead
    /// of the table; `ptsc robustness merge` prints the table from all N slices.
    #[arg(long, value_name = "K/N", value_parser = parse_shard, conflicts_with = "only")]
    pub shard: Option<Shard>,
    /// Write every run's result record (the table's inputs, one JSON object per
    /// line, floats exact) to this file; `ptsc robustness merge` reads them.
    #[arg(long, value_name = "FILE")]
    pub results: Option<std::path::PathBuf>,
}

#[derive(Subcommand, Debug)]
pub enum RobustnessAction {
    /// Print a sharded sweep's table from its shards' result records (the JSONL
    /// of `--shard K/N` or `--results`): the same table as the whole run, the
    /// seconds being the runs' summed wall times.
    Merge {
        #[arg(required = true, value_name = "FILE")]
        files: Vec<std::path::PathBuf>,
    },
}

/// `--shard K/N`: slice `index` (0-based) of `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

fn parse_shard(s: &str) -> Result<Shard, String> {
    let bad = || format!("expected K/N with 0 ≤ K < N ≤ 100000 (slice K of N, e.g. 0/4), got '{s}'");
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (index, count): (usize, usize) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if count == 0 || count > 100_000 || index >= count {
        return Err(bad());
    }
    Ok(Shard { index, count })
}

/// The sweep a result record belongs to: every setting the table's lines
/// show or the runs depend on. A merge accepts only records of one sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Sweep {
    /// kick, jump or both (the runs the merge expects).
    behavior: String,
    runs: usize,
    seed: u64,
    #[serde(with = "exact")]
    control_hz: f64,
    /// As the table prints it (`Uneven`).
    terrain: String,
    #[serde(with = "exact")]
    joint_deg: f64,
    #[serde(with = "exact")]
    gain_fraction: f64,
    #[serde(with = "exact")]
    friction_delta: f64,
    arms_locked: bool,
    compare_arms: bool,
    set: Vec<String>,
}

impl Sweep {
    fn of(args: &RobustnessArgs) -> Sweep {
        Sweep {
            behavior: format!("{:?}", args.behavior).to_lowercase(),
            runs: args.runs,
            seed: args.seed,
            control_hz: args.control_hz,
            terrain: format!("{:?}", args.terrain),
            joint_deg: args.joint_deg,
            gain_fraction: args.gain_fraction,
            friction_delta: args.friction_delta,
            arms_locked: args.arms_locked,
            compare_arms: args.compare_arms,
            set: args.set.clone(),
        }
    }
}

/// One run's result: what the table needs of it (a line of `--results` /
/// `--shard` JSONL). Floats are written exactly (serde_json's shortest
/// round-trip form, parsed back with `float_roundtrip`); NaN and ±∞ as the
/// strings "NaN", "inf", "-inf".
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct RunRecord {
    sweep: Sweep,
    behavior: String,
    run: usize,
    #[serde(with = "exact")]
    mu_sim: f64,
    course_seed: u64,
    success: bool,
    fell: bool,
    fall_point: String,
    #[serde(with = "exact")]
    fall_time_s: f64,
    fall_state: String,
    final_state: String,
    #[serde(with = "exact")]
    final_margin_m: f64,
    #[serde(with = "exact")]
    final_com_speed: f64,
    #[serde(with = "exact")]
    final_max_joint_speed: f64,
    #[serde(with = "exact")]
    balanced_time_s: f64,
    #[serde(with = "exact")]
    touchdown_time_s: f64,
    slip_steps: u64,
    /// `--compare-arms`: the Thrust torso pitch excursions (deg) free and
    /// locked, when both runs had a Thrust (both finite).
    fig9_pair: Option<(f64, f64)>,
    /// Set when the simulation blew up (a failure that fell, as in a push
    /// sweep): the simulator's error. The run's other results are then NaN.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    blew_up: Option<String>,
    /// The run's wall time (s; informative, not compared).
    wall_s: f64,
}

/// An f64 that survives JSON exactly: finite values as numbers, NaN and ±∞
/// (which serde_json would write as null) as strings.
mod exact {
    use serde::{de, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        match *x {
            x if x.is_finite() => s.serialize_f64(x),
            x if x.is_nan() => s.serialize_str("NaN"),
            x if x > 0.0 => s.serialize_str("inf"),
            _ => s.serialize_str("-inf"),
        }
    }

    struct V;
    impl de::Visitor<'_> for V {
        type Value = f64;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a number or \"NaN\", \"inf\", \"-inf\"")
        }
        fn visit_f64<E: de::Error>(self, x: f64) -> Result<f64, E> {
            Ok(x)
        }
        fn visit_u64<E: de::Error>(self, x: u64) -> Result<f64, E> {
            Ok(x as f64)
        }
        fn visit_i64<E: de::Error>(self, x: i64) -> Result<f64, E> {
            Ok(x as f64)
        }
        fn visit_str<E: de::Error>(self, s: &str) -> Result<f64, E> {
            match s {
                "NaN" => Ok(f64::NAN),
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                _ => Err(E::invalid_value(de::Unexpected::Str(s), &self)),
            }
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        d.deserialize_any(V)
    }
}

/// The default behavior settings with the `--set` overrides, validated.
/// The robot's behavior defaults (its side file's `[behavior]`) with `--set` over them.
pub fn base_settings(robot: &ptsc::robot::Robot, sets: &[String]) -> Result<BehaviorSettings, Box<dyn std::error::Error>> {
    let mut b = robot.behavior_defaults()?;
    for kv in sets {
        let (name, value) = kv.split_once('=').ok_or_else(|| format!("--set {kv}: expected NAME=VALUE"))?;
        let value: f64 = value.trim().parse().map_err(|_| format!("--set {kv}: '{}' is not a number", value.trim()))?;
        b.set(name.trim(), value).map_err(|e| format!("--set {kv}: {e}"))?;
    }
    b.validate()?;
    Ok(b)
}

fn write_csv(path: &std::path::Path, rows: &[f64]) -> Result<(), Box<dyn std::error::Error>> {
    Ok(ptsc::world::write_csv(&mut std::io::BufWriter::new(std::fs::File::create(path)?), rows)?)
}

/// Every gain of the behaviors, each scaled by its own factor in [1 − f, 1 + f].
fn perturb_gains(b: &mut BehaviorSettings, f: f64, rng: &mut SmallRng) {
    let mut s = |x: &mut f64| *x *= 1.0 + rng.random_range(-f..=f);
    s(&mut b.com_kp);
    s(&mut b.com_kd);
    s(&mut b.angular_momentum_kd);
    s(&mut b.pose_kp);
    s(&mut b.pose_kd);
    s(&mut b.swing_kp);
    s(&mut b.swing_kd);
    s(&mut b.jump.thrust_kp);
    s(&mut b.jump.thrust_kd);
    s(&mut b.jump.flight_kp);
    s(&mut b.jump.flight_kd);
    s(&mut b.jump.land_kp);
    s(&mut b.jump.land_kd);
}

/// The neutral stance with every joint angle offset by up to `deg`, lowered
/// or raised so the lowest sole point is on z = 0.
fn perturbed_q(
    model: &Model,
    description: &ptsc::robot::RobotDescription,
    deg: f64,
    rng: &mut SmallRng,
) -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let mut q = model.neutral();
    let a = deg.to_radians();
    for body in &model.bodies {
        let j = &body.joint;
        match j.kind {
            JointKind::Hinge { .. } => {
                let mut x = q[j.idx_q] + rng.random_range(-a..=a);
                if let Some((lo, hi)) = j.range {
                    x = x.clamp(lo, hi);
                }
                q[j.idx_q] = x;
            }
            JointKind::Ball => {
                let i = j.idx_q;
                let r0 = UnitQuaternion::from_quaternion(Quaternion::new(q[i], q[i + 1], q[i + 2], q[i + 3]));
                let d = Vector3::new(rng.random_range(-a..=a), rng.random_range(-a..=a), rng.random_range(-a..=a));
                let c = (r0 * ptsc::math::quat_from_scaled_axis(&d)).quaternion().coords;
                q[i..i + 4].copy_from_slice(&[c[3], c[0], c[1], c[2]]);
            }
            JointKind::Free => {}
        }
    }
    let mut data = Data::new(model);
    forward_kinematics_pose(model, &mut data, &q);
    let lowest = ptsc::control::presets::feet_of(description)
        .iter()
        .flat_map(|f| f.points.iter().map(|p| data.world_from_body[f.body].transform_point(p).z).collect::<Vec<_>>())
        .fold(f64::INFINITY, f64::min);
    if model.has_floating_base() && lowest.is_finite() {
        q[2] -= lowest;
    }
    Ok(q)
}

/// One run's perturbed inputs, drawn in run order from the behavior's seeded
/// stream (see [`draw`]).
struct Perturbation {
    behavior: Behavior,
    run: usize,
    settings: BehaviorSettings,
    mu: f64,
    course: u64,
    q: Vec<f64>,
}

/// The perturbations of the runs `keep` selects, out of runs 0..`args.runs`.
/// Every run's draws are made, kept or not, in run order from one stream
/// seeded by (seed, behavior) — the stream the sweep has always used, so run
/// i's perturbation depends only on the seed, the ranges and i, never on the
/// shard, `--only` or the thread that runs it. Drawing is cheap (a forward
/// kinematics per run) next to a run.
fn draw(
    args: &RobustnessArgs,
    base: &BehaviorSettings,
    robot: &ptsc::robot::Robot,
    behavior: Behavior,
    keep: &dyn Fn(usize) -> bool,
) -> Result<Vec<Perturbation>, Box<dyn std::error::Error>> {
    let mut rng = SmallRng::seed_from_u64(args.seed ^ (behavior as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut out = Vec::new();
    for run in 0..args.runs {
        let mut settings = base.clone();
        perturb_gains(&mut settings, args.gain_fraction, &mut rng);
        let mu = ptsc::sim::NOMINAL_FRICTION + rng.random_range(-args.friction_delta..=args.friction_delta);
        let course = rng.random_range(1..=1_000_000u64);
        let q = perturbed_q(&robot.model, &robot.description, args.joint_deg, &mut rng)?;
        if keep(run) {
            settings.arms_locked = args.arms_locked;
            out.push(Perturbation { behavior, run, settings, mu, course, q });
        }
    }
    Ok(out)
}

/// What one run gives back to the driver: its record, its `--summaries`
/// line, and with `--only` its pretty summary and telemetry rows.
struct Outcome {
    record: RunRecord,
    summary_line: Option<String>,
    only: Option<(String, Vec<f64>)>,
}

/// One perturbed run (and with `--compare-arms` its arms-locked twin). Runs
/// on any thread: it reads only `args` and its own perturbation.
fn run_one(
    args: &RobustnessArgs,
    sweep: &Sweep,
    robot: &std::sync::Arc<ptsc::robot::Robot>,
    p: Perturbation,
) -> Result<Outcome, String> {
    let started = std::time::Instant::now();
    let Perturbation { behavior, run: k, settings, mu, course, q } = p;
    let world = WorldSettings {
        control_hz: args.control_hz,
        terrain: args.terrain,
        terrain_seed: course,
        ground_friction: mu,
        behavior: settings,
        controller: ptsc::control::ControllerSettings { joint_limits: args.joint_limits, ..Default::default() },
        ..WorldSettings::default()
    };
    let record = (args.only.is_some() && args.out.is_some()) || args.csv_dir.is_some();
    let mut s =
        ScenarioSettings { world, behavior, initial_q: Some(q), record, robot: Some(robot.clone()), ..ScenarioSettings::default() };
    let (sum, rows, _) = match run_scenario(&s) {
        Ok(r) => r,
        Err(ptsc::error::Error::Sim(e @ ptsc::error::SimError::BlewUp { .. })) => {
            return Ok(blown_up(args, sweep, (behavior, k, mu, course), &e, started));
        }
        Err(e) => return Err(e.to_string()),
    };
    let mut fig9_pair = None;
    if args.compare_arms {
        s.world.behavior.arms_locked = true;
        s.record = false;
        // A locked twin that blows up has no excursion: the pair is left out.
        let locked = match run_scenario(&s) {
            Ok(r) => Some(r.0),
            Err(ptsc::error::Error::Sim(ptsc::error::SimError::BlewUp { .. })) => None,
            Err(e) => return Err(e.to_string()),
        };
        if let Some(locked) = locked {
            let (free, locked) = (sum.torso_pitch_excursion_deg, locked.torso_pitch_excursion_deg);
            if free.is_finite() && locked.is_finite() {
                fig9_pair = Some((free, locked));
            }
        }
    }
    if let Some(dir) = &args.csv_dir {
        let path = dir.join(format!("{}_{k}.csv", behavior.name()));
        write_csv(&path, &rows).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let summary_line = match &args.summaries {
        Some(_) => {
            let mut j = serde_json::to_value(&sum).map_err(|e| e.to_string())?;
            if let Some(o) = j.as_object_mut() {
                o.insert("run".into(), k.into());
                o.insert("mu_sim".into(), mu.into());
                o.insert("course_seed".into(), course.into());
            }
            Some(j.to_string())
        }
        None => None,
    };
    let only = match args.only {
        Some(_) => {
            let pretty = crate::run_cmd::pretty_with_model(&sum, args.model.as_deref(), &robot.model).map_err(|e| e.to_string())?;
            Some((pretty, rows))
        }
        None => None,
    };
    let record = RunRecord {
        sweep: sweep.clone(),
        behavior: behavior.name().to_string(),
        run: k,
        mu_sim: mu,
        course_seed: course,
        success: sum.success,
        fell: sum.fell,
        fall_point: sum.fall_point,
        fall_time_s: sum.fall_time_s,
        fall_state: sum.fall_state,
        final_state: sum.final_state,
        final_margin_m: sum.final_margin_m,
        final_com_speed: sum.final_com_speed,
        final_max_joint_speed: sum.final_max_joint_speed,
        balanced_time_s: sum.balanced_time_s,
        touchdown_time_s: sum.touchdown_time_s,
        slip_steps: sum.slip_steps,
        fig9_pair,
        blew_up: None,
        wall_s: started.elapsed().as_secs_f64(),
    };
    Ok(Outcome { record, summary_line, only })
}

/// Which run of the sweep: behavior, index, μ_sim, course seed.
type RunId = (Behavior, usize, f64, u64);

/// The outcome of a run whose simulation blew up: a failure that fell, so
/// that the sweep goes on and counts it (as `push_sweep` does).
fn blown_up(args: &RobustnessArgs, sweep: &Sweep, id: RunId, e: &ptsc::error::SimError, started: std::time::Instant) -> Outcome {
    let (behavior, run, mu_sim, course_seed) = id;
    let time = match e {
        ptsc::error::SimError::BlewUp { time, .. } => *time,
        _ => f64::NAN,
    };
    let why = e.to_string();
    let record = RunRecord {
        sweep: sweep.clone(),
        behavior: behavior.name().to_string(),
        run,
        mu_sim,
        course_seed,
        success: false,
        fell: true,
        fall_point: String::new(),
        fall_time_s: time,
        fall_state: String::new(),
        final_state: String::new(),
        final_margin_m: f64::NAN,
        final_com_speed: f64::NAN,
        final_max_joint_speed: f64::NAN,
        balanced_time_s: 0.0,
        touchdown_time_s: f64::NAN,
        slip_steps: 0,
        fig9_pair: None,
        blew_up: Some(why.clone()),
        wall_s: started.elapsed().as_secs_f64(),
    };
    let summary_line = args.summaries.as_ref().map(|_| {
        serde_json::json!({ "run": run, "mu_sim": mu_sim, "course_seed": course_seed, "success": false, "fell": true, "blew_up": why })
            .to_string()
    });
    let only = args.only.as_ref().map(|_| (format!("the simulation blew up: {why}"), Vec::new()));
    Outcome { record, summary_line, only }
}

pub fn run(args: &RobustnessArgs) -> Result<(), Box<dyn std::error::Error>> {
    if let Some(RobustnessAction::Merge { files }) = &args.action {
        return merge(files);
    }
    if args.runs == 0 || args.runs > 100_000 {
        return Err("--runs must be 1..100000".into());
    }
    if let Some(o) = args.only {
        if o >= args.runs {
            return Err(format!("--only {o}: the runs are numbered 0..{} (--runs {})", args.runs - 1, args.runs).into());
        }
    }
    crate::parallel::check_threads(args.threads)?;
    // The perturbation ranges: sampled uniformly, so each must be a finite, non-empty range.
    if !(args.joint_deg.is_finite() && (0.0..=45.0).contains(&args.joint_deg)) {
        return Err(format!("--joint-deg must be in [0, 45] degrees, got {:?}", args.joint_deg).into());
    }
    if !(args.gain_fraction.is_finite() && (0.0..1.0).contains(&args.gain_fraction)) {
        return Err(format!("--gain-fraction must be in [0, 1) (a relative change), got {:?}", args.gain_fraction).into());
    }
    if !(args.friction_delta.is_finite() && args.friction_delta >= 0.0 && args.friction_delta < ptsc::sim::NOMINAL_FRICTION) {
        return Err(format!(
            "--friction-delta must be in [0, {}) (μ_sim stays positive), got {:?}",
            ptsc::sim::NOMINAL_FRICTION,
            args.friction_delta
        )
        .into());
    }
    let behaviors: &[Behavior] = match args.behavior {
        Which::Kick => &[Behavior::Kick],
        Which::Jump => &[Behavior::Jump],
        Which::Both => &[Behavior::Kick, Behavior::Jump],
    };
    let robot = crate::run_cmd::load_robot(args.model.as_deref())?;
    let base = base_settings(&robot, &args.set)?;
    if args.compare_arms && behaviors != [Behavior::Jump] {
        return Err("--compare-arms needs --behavior jump".into());
    }
    if let Some(dir) = &args.csv_dir {
        std::fs::create_dir_all(dir).map_err(|e| format!("--csv-dir {}: {e}", dir.display()))?;
    }
    let create = |path: &std::path::Path, flag: &str| {
        std::fs::File::create(path).map(std::io::BufWriter::new).map_err(|e| format!("{flag} {}: {e}", path.display()))
    };
    let mut summaries = match &args.summaries {
        Some(path) => Some(create(path, "--summaries")?),
        None => None,
    };
    // The result records: to --results, or with --shard to stdout by default.
    let mut results: Option<Box<dyn std::io::Write>> = match (&args.results, args.shard) {
        (Some(path), _) => Some(Box::new(create(path, "--results")?)),
        (None, Some(_)) => Some(Box::new(std::io::BufWriter::new(std::io::stdout().lock()))),
        (None, None) => None,
    };
    let sweep = Sweep::of(args);
    let keep = |k: usize| match (args.only, args.shard) {
        (Some(o), _) => k == o,
        (None, Some(shard)) => k % shard.count == shard.index,
        (None, None) => true,
    };
    for &behavior in behaviors {
        let started = std::time::Instant::now();
        let jobs = draw(args, &base, &robot, behavior, &keep)?;
        let outcomes = crate::parallel::map(args.threads, jobs, |p| run_one(args, &sweep, &robot, p))?;
        // The first failure in run order, as a sequential sweep would stop at.
        let outcomes = outcomes.into_iter().collect::<Result<Vec<_>, String>>()?;
        use std::io::Write;
        let mut records = Vec::with_capacity(outcomes.len());
        for o in outcomes {
            if let Some((pretty, rows)) = &o.only {
                println!("{pretty}");
                if let Some(path) = &args.out {
                    write_csv(path, rows).map_err(|e| format!("--out {}: {e}", path.display()))?;
                }
            }
            if let (Some(f), Some(line)) = (summaries.as_mut(), &o.summary_line) {
                writeln!(f, "{line}")?;
            }
            if let Some(f) = results.as_mut() {
                writeln!(f, "{}", serde_json::to_string(&o.record)?)?;
            }
            records.push(o.record);
        }
        // A shard's slice is not the sweep: its table is the merge's to print.
        if args.shard.is_none() {
            let runs = if args.only.is_some() { 1 } else { args.runs };
            print_table(&sweep, behavior.name(), runs, &records, started.elapsed().as_secs_f64());
        }
    }
    if let Some(f) = summaries.as_mut() {
        std::io::Write::flush(f)?;
    }
    if let Some(f) = results.as_mut() {
        f.flush()?;
    }
    Ok(())
}

/// The sweep's table: one line per failed run (in run order), the success
/// rate, and with `--compare-arms` Fig. 9's line. The whole run and the merge
/// of its shards both print through here, from the same records.
fn print_table(sweep: &Sweep, behavior: &str, runs: usize, records: &[RunRecord], seconds: f64) {
    let mut ok = 0;
    let mut fell = 0;
    let mut excursions = Vec::new();
    for r in records {
        excursions.extend(r.fig9_pair);
        if r.success {
            ok += 1;
            continue;
        }
        fell += usize::from(r.fell);
        if let Some(why) = &r.blew_up {
            println!("{behavior} run {}: FAILED ({why}; mu {:.3}, course seed {})", r.run, r.mu_sim, r.course_seed);
            continue;
        }
        let how = if r.fell {
            format!("fell: {} touched at {:.3} s in {}", r.fall_point, r.fall_time_s, r.fall_state)
        } else {
            format!(
                "not balanced: margin {:.3} m, CoM speed {:.3} m/s, joint speed {:.3} rad/s",
                r.final_margin_m, r.final_com_speed, r.final_max_joint_speed
            )
        };
        println!(
            "{behavior} run {}: FAILED ({how}; final state {}, balanced {:.2} s, touchdown {:.3} s, slip steps {}; mu {:.3}, course seed {})",
            r.run, r.final_state, r.balanced_time_s, r.touchdown_time_s, r.slip_steps, r.mu_sim, r.course_seed,
        );
    }
    println!(
        "robustness {behavior}{}: {ok}/{runs} succeeded ({:.1}%), {fell} falls; {} Hz, terrain {}, joints ±{}°, gains ±{:.0}%, μ_sim ±{}, seed {} ({seconds:.0} s)",
        if sweep.arms_locked { " (arms locked)" } else { "" },
        100.0 * ok as f64 / runs as f64,
        sweep.control_hz,
        sweep.terrain,
        sweep.joint_deg,
        100.0 * sweep.gain_fraction,
        sweep.friction_delta,
        sweep.seed,
    );
    if sweep.compare_arms {
        print_fig9(&excursions);
    }
}

/// `ptsc robustness merge FILE...`: the table of a sweep from its shards'
/// records, checked to be one sweep with every run exactly once. The seconds
/// printed are the runs' summed wall times (compute time), not a wall time.
fn merge(files: &[std::path::PathBuf]) -> Result<(), Box<dyn std::error::Error>> {
    // (record, where it came from) for the error messages.
    let mut all: Vec<(RunRecord, String)> = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let at = format!("{}:{}", path.display(), i + 1);
            let r: RunRecord = serde_json::from_str(line)
                .map_err(|e| format!("{at}: not a `ptsc robustness --shard` result record ({e})"))?;
            all.push((r, at));
        }
    }
    let Some((first, first_at)) = all.first() else {
        return Err(format!("no result records in {}", files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")).into());
    };
    let sweep = first.sweep.clone();
    let first_at = first_at.clone();
    if let Some((_, at)) = all.iter().find(|(r, _)| r.sweep != sweep) {
        return Err(format!("{at} is from another sweep than {first_at} (their --runs, --seed or other settings differ)").into());
    }
    let behaviors: &[&str] = match sweep.behavior.as_str() {
        "kick" => &["kick"],
        "jump" => &["jump"],
        "both" => &["kick", "jump"],
        other => return Err(format!("{first_at}: unknown behavior selection '{other}'").into()),
    };
    if let Some((r, at)) = all.iter().find(|(r, _)| !behaviors.contains(&r.behavior.as_str()) || r.run >= sweep.runs) {
        return Err(format!("{at}: {} run {} is not in this sweep ({} runs of {})", r.behavior, r.run, sweep.runs, sweep.behavior).into());
    }
    for &behavior in behaviors {
        let mut slots: Vec<Option<(RunRecord, String)>> = (0..sweep.runs).map(|_| None).collect();
        for (r, at) in all.iter().filter(|(r, _)| r.behavior == behavior) {
            if let Some((_, before)) = &slots[r.run] {
                return Err(format!("{behavior} run {} is in {before} and again in {at}", r.run).into());
            }
            slots[r.run] = Some((r.clone(), at.clone()));
        }
        let missing: Vec<usize> = (0..sweep.runs).filter(|&k| slots[k].is_none()).collect();
        if !missing.is_empty() {
            let shown: Vec<String> = missing.iter().take(10).map(|k| k.to_string()).collect();
            let more = if missing.len() > 10 { format!(" and {} more", missing.len() - 10) } else { String::new() };
            return Err(format!("{behavior}: runs {}{more} of 0..{} are missing from the merged files", shown.join(", "), sweep.runs - 1).into());
        }
        let records: Vec<RunRecord> = slots.into_iter().flatten().map(|(r, _)| r).collect();
        let seconds = records.iter().map(|r| r.wall_s).sum();
        print_table(&sweep, behavior, sweep.runs, &records, seconds);
    }
    Ok(())
}

/// Fig. 9 over the sweep: how often locked arms pitch the torso more in Thrust.
fn print_fig9(pairs: &[(f64, f64)]) {
    let median = |mut v: Vec<f64>| if v.is_empty() { f64::NAN } else { crate::control_cmd::median_p95(&mut v).0 };
    let more = pairs.iter().filter(|(free, locked)| locked > free).count();
    println!(
        "fig9: locked arms pitch the torso more in Thrust in {more}/{} runs; median excursion free {:.1} deg, locked {:.1} deg",
        pairs.len(),
        median(pairs.iter().map(|p| p.0).collect()),
        median(pairs.iter().map(|p| p.1).collect()),
    );
}

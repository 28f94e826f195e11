//! `ptsc run --behavior passive|balance|kick|jump ...`: a headless run through
//! `ptsc::scenario` (the same code as the tests and the page), a printed
//! summary, `--summary-json FILE` and `--out run.csv` (the telemetry of the
//! paper's figures: shoulder and torso angles, solve times, states, CoM,
//! contact forces). `passive` is the simulator's drop test (`sim_cmd`).

use crate::sim_cmd;
use crate::args::named;
use clap::Args;
use ptsc::control::{Formulation, JointLimitRows, SolverBackend};
use ptsc::names::Named;
use ptsc::sim::TerrainKind;
use ptsc::behavior::Behavior;
use ptsc::scenario::{push_sweep as sweep_direction, run as run_scenario, PushSweepSettings, ScenarioSettings};
use ptsc::world::{InitialStance, WorldSettings};
use std::path::PathBuf;

/// What `ptsc run` runs: the passive drop test, or one of the behaviors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunBehavior {
    /// No torques: the robot is dropped and collapses (the simulator alone).
    Passive,
    Behavior(Behavior),
}

fn parse_run_behavior(s: &str) -> Result<RunBehavior, String> {
    if s == "passive" {
        return Ok(RunBehavior::Passive);
    }
    s.parse().map(RunBehavior::Behavior).map_err(|_| format!("expected passive or one of {}", Behavior::NAMES.join(", ")))
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// passive (no torques: the robot is dropped), balance (stand 10 s), kick (Fig. 5) or jump (Fig. 8).
    #[arg(long, value_parser = parse_run_behavior, default_value = "passive")]
    pub behavior: RunBehavior,
    #[arg(long, value_parser = named::<TerrainKind>(), default_value = "flat")]
    pub terrain: TerrainKind,
    /// Seed of the uneven course's random parts.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Pin the arms to their nominal pose (Fig. 9's comparison).
    #[arg(long)]
    pub arms_locked: bool,
    #[arg(long, value_parser = named::<Formulation>(), default_value = "conic")]
    pub formulation: Formulation,
    /// Solver of the conic levels (the QP's levels always use Clarabel).
    #[arg(long, value_parser = named::<SolverBackend>(), default_value = "dense")]
    pub solver: SolverBackend,
    /// The controller's joint-range rows (on, off; `ControllerSettings::joint_limits`).
    #[arg(long, value_parser = named::<JointLimitRows>(), default_value = "off")]
    pub joint_limits: JointLimitRows,
    /// Control rate (Hz); must divide the simulation rate (2 kHz).
    #[arg(long, default_value_t = 1000.0)]
    pub control_hz: f64,
    /// Balancing before the behavior is triggered (s).
    #[arg(long, default_value_t = 0.5)]
    pub warmup: f64,
    /// The simulator's ground friction outside patches (default: the preset's, 1.0).
    #[arg(long)]
    pub ground_friction: Option<f64>,
    /// Start standing still in the behaviors' nominal pose (contacts preloaded)
    /// instead of the model's neutral pose.
    #[arg(long)]
    pub start_nominal: bool,
    /// Balance only: instead of one run, find by bisection the largest 0.1 s push
    /// on the trunk (N·s) recovered forward, backward and sideways (left); prints them.
    #[arg(long)]
    pub push_sweep: bool,
    /// With `--push-sweep`: threads the three directions' bisections run on
    /// (default: every core). The results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Override a behavior setting, as `ptsc robustness --set` does, e.g.
    /// `--set locked_upright_momentum_gain=0` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Write the summary as JSON here.
    #[arg(long)]
    pub summary_json: Option<PathBuf>,
    /// Write the telemetry time series as CSV here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Passive: simulated time (s, default 3). Balance: how long it balances
    /// after the warm-up (s, default 10).
    #[arg(long, default_value_t = 3.0)]
    pub duration: f64,
    /// Passive only: forward position (m) when dropped.
    #[arg(long, default_value_t = 0.55)]
    pub x: f64,
    /// Passive only: sole height above z = 0 when dropped (m).
    #[arg(long, default_value_t = 0.2)]
    pub drop_height: f64,
    /// The robot (MJCF). Default: the embedded models/humanoid26.xml.
    #[arg(long)]
    pub model: Option<PathBuf>,
}

/// Options that only the passive drop test takes, and options only the behaviors take.
const PASSIVE_ONLY: [&str; 2] = ["x", "drop_height"];
const BEHAVIORS_ONLY: [&str; 13] = [
    "arms_locked",
    "formulation",
    "solver",
    "joint_limits",
    "control_hz",
    "warmup",
    "ground_friction",
    "start_nominal",
    "push_sweep",
    "threads",
    "set",
    "summary_json",
    "out",
];

/// `given(name)`: whether the option (its field name) was on the command line.
pub fn run(args: &RunArgs, given: &dyn Fn(&str) -> bool) -> Result<(), Box<dyn std::error::Error>> {
    let (not_here, what) = match args.behavior {
        RunBehavior::Passive => (&BEHAVIORS_ONLY[..], "--behavior passive"),
        RunBehavior::Behavior(b) => (&PASSIVE_ONLY[..], if b == Behavior::Balance { "--behavior balance" } else { "a behavior" }),
    };
    if given("duration") && matches!(args.behavior, RunBehavior::Behavior(b) if b != Behavior::Balance) {
        return Err("--duration applies to --behavior passive and balance; the kick and the jump run until they are done".into());
    }
    if let Some(name) = not_here.iter().find(|n| given(n)) {
        let flag = format!("--{}", name.replace('_', "-"));
        return Err(match args.behavior {
            RunBehavior::Passive => format!("{flag} does not apply to --behavior passive (the unpowered drop test); it is for balance, kick and jump"),
            RunBehavior::Behavior(_) => format!("{flag} does not apply to {what}; it is for --behavior passive (the drop test)"),
        }
        .into());
    }
    let behavior = match args.behavior {
        RunBehavior::Passive => {
            let model = match &args.model {
                Some(path) => ptsc::mjcf::load_file(path)?,
                None => ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "models/humanoid26.xml")?,
            };
            return sim_cmd::run(&sim_cmd::RunArgs {
                terrain: args.terrain,
                seed: args.seed,
                duration: args.duration,
                x: args.x,
                drop_height: args.drop_height,
                model,
            });
        }
        RunBehavior::Behavior(b) => b,
    };
    let robot = load_robot(args.model.as_deref())?;
    let mut world = WorldSettings {
        terrain: args.terrain,
        terrain_seed: args.seed,
        control_hz: args.control_hz,
        ground_friction: args.ground_friction.unwrap_or(ptsc::sim::NOMINAL_FRICTION),
        initial_stance: if args.start_nominal { InitialStance::Nominal } else { InitialStance::Neutral },
        behavior: crate::robustness_cmd::base_settings(&robot, &args.set)?,
        ..WorldSettings::default()
    };
    world.behavior.arms_locked = args.arms_locked;
    world.controller.formulation = args.formulation;
    world.controller.solver = args.solver;
    world.controller.joint_limits = args.joint_limits;
    if args.push_sweep {
        if behavior != Behavior::Balance {
            return Err("--push-sweep needs --behavior balance".into());
        }
        return push_sweep(world, robot, args);
    }
    if given("threads") {
        return Err("--threads applies to --push-sweep only (a single run is one thread)".into());
    }
    if !(args.warmup.is_finite() && (0.0..=60.0).contains(&args.warmup)) {
        return Err(format!("--warmup must be in [0, 60] s, got {}", args.warmup).into());
    }
    let settings =
        ScenarioSettings { world, behavior, warmup: args.warmup, record: args.out.is_some(), robot: Some(robot.clone()), ..ScenarioSettings::default() };
    let mut settings = settings;
    if given("duration") {
        if !(args.duration.is_finite() && (0.1..=600.0).contains(&args.duration)) {
            return Err(format!("--duration must be in [0.1, 600] s, got {}", args.duration).into());
        }
        settings.balance_time = args.duration;
    }
    let (summary, rows, _) = run_scenario(&settings)?;
    let json = pretty_with_model(&summary, args.model.as_deref(), &robot.model)?;
    println!("{json}");
    if let Some(path) = &args.summary_json {
        std::fs::write(path, &json)?;
    }
    if let Some(path) = &args.out {
        ptsc::world::write_csv(&mut std::io::BufWriter::new(std::fs::File::create(path)?), &rows)?;
    }
    if summary.success {
        Ok(())
    } else {
        Err(format!("the run did not succeed (fell: {}, final state {})", summary.fell, summary.final_state).into())
    }
}

/// The robot of `--model` (its side file `<model>.robot.toml` too, if there is
/// one), or the embedded humanoid26.
pub fn load_robot(path: Option<&std::path::Path>) -> Result<std::sync::Arc<ptsc::robot::Robot>, Box<dyn std::error::Error>> {
    Ok(std::sync::Arc::new(match path {
        Some(path) => ptsc::robot::Robot::load(path)?,
        None => ptsc::robot::Robot::humanoid26()?,
    }))
}

/// A summary with the robot it ran: `model` (the file as given, or the
/// embedded humanoid26's name), `nq`, `nv`, `nu`, appended at the end.
pub fn with_model(mut json: serde_json::Value, path: Option<&std::path::Path>, model: &ptsc::model::Model) -> serde_json::Value {
    if let Some(o) = json.as_object_mut() {
        let name = path.map_or_else(|| "models/humanoid26.xml (embedded)".to_string(), |p| p.display().to_string());
        o.insert("model".into(), name.into());
        o.insert("nq".into(), model.nq.into());
        o.insert("nv".into(), model.nv.into());
        o.insert("nu".into(), model.nu().into());
    }
    json
}

/// [`with_model`] for a summary struct, pretty-printed with its fields in
/// their declared order (a `serde_json::Value` would sort them) and the
/// robot's fields last.
pub fn pretty_with_model(
    summary: &impl serde::Serialize,
    path: Option<&std::path::Path>,
    model: &ptsc::model::Model,
) -> Result<String, Box<dyn std::error::Error>> {
    let text = serde_json::to_string_pretty(summary)?;
    let extra = with_model(serde_json::json!({}), path, model);
    let body = text.trim_end().strip_suffix('}').ok_or("a summary is a JSON object")?.trim_end();
    let mut out = body.to_string();
    for key in ["model", "nq", "nv", "nu"] {
        out.push_str(&format!(",\n  \"{key}\": {}", extra[key]));
    }
    out.push_str("\n}");
    Ok(out)
}

/// `--push-sweep`: three bisections (forward +x, backward −x, sideways +y).
fn push_sweep(world: WorldSettings, robot: std::sync::Arc<ptsc::robot::Robot>, args: &RunArgs) -> Result<(), Box<dyn std::error::Error>> {
    let trunk = robot.model.bodies[robot.description.trunk].name.clone();
    let model = robot.model.clone();
    let sweep = PushSweepSettings {
        scenario: ScenarioSettings { world, robot: Some(robot), ..PushSweepSettings::default().scenario },
        body: trunk,
        ..PushSweepSettings::default()
    };
    // The three bisections are independent: one per thread, printed in order.
    let directions = vec![("forward", [1.0, 0.0, 0.0]), ("backward", [-1.0, 0.0, 0.0]), ("sideways", [0.0, 1.0, 0.0])];
    let swept = crate::parallel::map(args.threads, directions, |(name, dir)| (name, sweep_direction(&sweep, dir)))?;
    let mut results = Vec::new();
    for (name, r) in swept {
        let r = r?;
        println!(
            "push {name:8} recovered {:6.2} N·s, fails at {:6.2} N·s ({} runs, {:.1} N for {} s on {})",
            r.recovered_ns,
            r.failed_ns,
            r.runs,
            r.recovered_ns / sweep.duration,
            sweep.duration,
            sweep.body
        );
        results.push(serde_json::json!({
            "direction": name, "recovered_ns": r.recovered_ns, "failed_ns": r.failed_ns, "runs": r.runs,
            "failures_fell": r.failures_fell,
        }));
    }
    let json = serde_json::json!({
        "body": sweep.body, "duration_s": sweep.duration, "control_hz": args.control_hz, "pushes": results,
    });
    let json = with_model(json, args.model.as_deref(), &model);
    if let Some(path) = &args.summary_json {
        std::fs::write(path, serde_json::to_string_pretty(&json)?)?;
    }
    Ok(())
}

//! `ptsc`: the command-line tool (model info, dynamics dumps, benchmarks).

mod args;
mod bench;
mod bench_frozen;
mod closed_loop;
mod control_cmd;
mod dynamics_dump;
mod info;
mod parallel;
mod robustness_cmd;
mod run_cmd;
mod sim_cmd;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "ptsc", version, about = "Prioritized task-space control of humanoids (Wensing & Orin 2013)")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the kinematic tree, degrees of freedom, masses and actuators of a model.
    Info {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
    },
    /// Evaluate the dynamics at a state given in MuJoCo's conventions; print one JSON object.
    Dynamics {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
        /// JSON file {"qpos": [nq], "qvel": [nv], "qacc": [nv]?, "ctrl": [nu]?}
        #[arg(long)]
        state: PathBuf,
    },
    /// Run a headless simulation (`--behavior passive`: drop the unpowered robot; balance, kick, jump: the behaviors) and print a summary.
    Run(run_cmd::RunArgs),
    /// One control step of the balance stack at a state (MuJoCo conventions); writes every
    /// level's problem in Clarabel's standard form with its solution to DIR/level_K.json.
    Control(control_cmd::ControlArgs),
    /// The kick and the jump under random perturbations (joint angles, gains, μ_sim,
    /// the uneven course's seed), seeded: prints the success rate of each.
    Robustness(robustness_cmd::RobustnessArgs),
    /// Benchmarks that print `NAME MEDIAN_US P95_US` lines.
    Bench {
        #[command(subcommand)]
        what: bench::BenchTarget,
    },
}

fn main() -> ExitCode {
    let matches = Cli::command().get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    // Which options were given on the command line (not defaults), per subcommand.
    let given = |name: &str| {
        matches.subcommand().is_some_and(|(_, m)| m.value_source(name) == Some(clap::parser::ValueSource::CommandLine))
    };
    let result = match cli.command {
        Command::Info { model } => info::run(&model),
        Command::Dynamics { model, state } => dynamics_dump::run(&model, &state),
        Command::Run(args) => run_cmd::run(&args, &given),
        Command::Control(args) => control_cmd::run(&args),
        Command::Robustness(args) => robustness_cmd::run(&args),
        Command::Bench { what } => bench::run(what),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

//! `ptsc bench ...`: median and 95th-percentile time per call, in microseconds.

use clap::Subcommand;
use nalgebra::DMatrix;
use ptsc::dynamics;
use ptsc::model::{Data, Model};
use rand::{rngs::SmallRng, Rng, SeedableRng};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Subcommand)]
pub enum BenchTarget {
    /// Forward kinematics, RNEA, CRBA, ABA, foot-corner Jacobians, centroidal momentum matrix.
    Dynamics {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
    },
    /// The full control step (dynamics quantities and every level's solve) over the
    /// recorded kick-like and double-support balance sequences, conic and QP side by
    /// side (on Clarabel, on the dense solver, and the conic with its objective squared
    /// on Clarabel): median and 95th percentile per step (µs) and the conic/QP ratios.
    ///
    /// `--model` may be given more than once: each robot (with its side file)
    /// is run on sequences generated for it, in turn, and every later robot's
    /// medians are printed as ratios to the first's (`control_ratio_model_…`).
    Control {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: Vec<PathBuf>,
        /// Passes over each sequence (the first one, which builds the solvers, is not timed).
        #[arg(long, default_value_t = 6)]
        passes: usize,
        /// How the conic formulation carries the task errors: eliminated (default),
        /// explicit (Table I literally) or accelerations (q̈ kept, sparse rows).
        #[arg(long, value_parser = crate::args::named::<ptsc::control::ErrorVariables>(), default_value = "eliminated")]
        conic_errors: ptsc::control::ErrorVariables,
        /// Build a new Clarabel solver for every level of every step (no in-place updates).
        #[arg(long)]
        rebuild_solvers: bool,
    },
    /// The dense solver over frozen level problems (tests/fixtures/frozen/: a stretch
    /// of both recorded sequences, conic and QP, as the controller wrote them): median
    /// and p95 of each step's solves (µs) and the conic/QP ratios.
    Frozen {
        /// Directory of the fixtures (kick_conic.json, kick_qp.json, balance_conic.json, balance_qp.json).
        #[arg(long, default_value = "tests/fixtures/frozen")]
        fixtures: PathBuf,
        /// Passes over each file (the first one, which builds the solvers, is not timed).
        #[arg(long, default_value_t = 20)]
        passes: usize,
        /// Instead of timing: step the controller over the sequences and write the fixtures to this directory.
        #[arg(long)]
        record: Option<PathBuf>,
        /// The model (only for --record).
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
    },
    /// The control step inside closed-loop kick, jump and balance runs: conic
    /// drives, QP solves the same commands on the same states in the shadow.
    ClosedLoop {
        /// Control rate (Hz).
        #[arg(long, default_value_t = 200.0)]
        control_hz: f64,
        /// Solver of both formulations' levels: clarabel or dense (the QP's equality rows by the null-space reduction).
        #[arg(long, value_parser = crate::args::named::<ptsc::control::SolverBackend>(), default_value = "clarabel")]
        solver: ptsc::control::SolverBackend,
    },
    /// Loading an MJCF file (reading it and its includes, building the model):
    /// `load MEDIAN P95` (µs). tools/bench_load.py runs it beside MuJoCo's compile.
    Load {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
    },
    /// One simulator step of the humanoid standing on both feet (all sole corners in contact).
    Sim {
        #[arg(long, default_value = "models/humanoid26.xml")]
        model: PathBuf,
    },
}

pub fn run(target: BenchTarget) -> Result<(), Box<dyn std::error::Error>> {
    match target {
        BenchTarget::Dynamics { model } => {
            let model = ptsc::mjcf::load_file(&model)?;
            bench_dynamics(&model);
        }
        BenchTarget::Control { model, passes, conic_errors, rebuild_solvers } => {
            let settings = ptsc::control::ControllerSettings {
                error_variables: conic_errors,
                persistent_solvers: !rebuild_solvers,
                ..ptsc::control::ControllerSettings::default()
            };
            let robots = model.iter().map(|p| ptsc::robot::Robot::load(p).map_err(|e| format!("{}: {e}", p.display()))).collect::<Result<Vec<_>, _>>()?;
            let mut medians = Vec::new();
            for (path, robot) in model.iter().zip(&robots) {
                if model.len() > 1 {
                    println!("model {} (nv = {}, nu = {})", path.display(), robot.model.nv, robot.model.nu());
                }
                medians.push(crate::control_cmd::bench(robot, passes, &settings)?);
            }
            for (path, m) in model.iter().zip(&medians).skip(1) {
                for (name, median) in m {
                    if let Some((_, first)) = medians[0].iter().find(|(n, _)| n == name) {
                        println!("control_ratio_model_{} {:.3}  ({} / {}, medians of this run)", name.trim_start_matches("control_"), median / first, path.display(), model[0].display());
                    }
                }
            }
        }
        BenchTarget::Frozen { fixtures, passes, record, model } => match record {
            Some(dir) => crate::bench_frozen::record(&ptsc::mjcf::load_file(&model)?, &dir)?,
            None => crate::bench_frozen::bench(&fixtures, passes)?,
        },
        BenchTarget::ClosedLoop { control_hz, solver } => {
            crate::closed_loop::bench(control_hz, solver)?
        }
        BenchTarget::Load { model } => {
            // One load first, so that an error is reported rather than timed.
            ptsc::mjcf::load_file(&model)?;
            report("load", || {
                black_box(ptsc::mjcf::load_file(black_box(&model)).ok());
            });
        }
        BenchTarget::Sim { model } => {
            let model = ptsc::mjcf::load_file(&model)?;
            crate::sim_cmd::bench(&model, |name, f| report(name, f))?;
        }
    }
    Ok(())
}

/// Times `f` in samples of `batch` calls each and prints `name median p95` per call (µs).
pub fn report(name: &str, mut f: impl FnMut()) {
    // Pick a batch that takes about 200 µs, then take 200 samples.
    let start = Instant::now();
    let mut calls = 0u32;
    while start.elapsed().as_micros() < 2000 {
        f();
        calls += 1;
    }
    let batch = (calls / 10).max(1);
    let mut samples: Vec<f64> = (0..200)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / batch as f64
        })
        .collect();
    samples.sort_by(|a, b| a.total_cmp(b));
    let median = samples[samples.len() / 2];
    let p95 = samples[(samples.len() * 95) / 100];
    println!("{name} {median:.3} {p95:.3}");
}

fn bench_dynamics(model: &Model) {
    let mut rng = SmallRng::seed_from_u64(7);
    let q = model.random_configuration(&mut rng);
    let v: Vec<f64> = (0..model.nv).map(|_| rng.random_range(-1.0..1.0)).collect();
    let a: Vec<f64> = (0..model.nv).map(|_| rng.random_range(-1.0..1.0)).collect();
    let mut data = Data::new(model);
    let corners: Vec<usize> = (0..model.sites.len()).filter(|&k| is_sole_corner(&model.sites[k].name)).collect();
    let mut jac = DMatrix::zeros(6, model.nv);

    report("forward_kinematics", || {
        black_box(dynamics::forward_kinematics(model, &mut data, black_box(&q), black_box(&v)));
    });
    report("rnea", || {
        black_box(dynamics::rnea(model, &mut data, black_box(&q), black_box(&v), black_box(&a)));
    });
    report("crba", || {
        black_box(dynamics::crba(model, &mut data, black_box(&q)));
    });
    report("aba", || {
        black_box(dynamics::aba(model, &mut data, black_box(&q), black_box(&v), black_box(&a)));
    });
    dynamics::forward_kinematics(model, &mut data, &q, &v);
    let name = format!("foot_jacobians_{}", corners.len());
    report(&name, || {
        for &k in &corners {
            let site = &model.sites[k];
            dynamics::frame_jacobian(model, &data, site.body, &site.body_from_frame, &mut jac);
            black_box(&jac);
            black_box(dynamics::frame_acceleration_bias(&data, site.body, &site.body_from_frame));
        }
    });
    report("centroidal_momentum_matrix", || {
        black_box(dynamics::ccrba(model, &mut data, black_box(&q), black_box(&v)));
    });
}

/// The humanoid's foot-corner contact sites (`*_foot_heel_*`, `*_foot_toe_*`).
fn is_sole_corner(name: &str) -> bool {
    name.contains("_foot_heel") || name.contains("_foot_toe")
}

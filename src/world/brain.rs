//! The brain: what runs once per control period — the behavior layer and the
//! PTSC controller (and, in compare mode, the other formulation in the
//! shadow) — or nothing for a passive robot.

use super::edits::ResolvedEdits;
use super::{invalid, LevelSummary, TaskReport, WorldSettings};
use crate::behavior::{BehaviorLayer, Sensors, STATE_NAMES};
use crate::control::presets::{HumanoidStack, HumanoidTasks};
use crate::control::{ControlStatus, Controller, ControllerSettings, Formulation};
use crate::error::Error;
use crate::model::Model;
use crate::robot::RobotDescription;
use crate::world::Behavior;

/// What runs once per control period: the behavior state machine and the
/// controller, which together turn the state into actuator commands.
///
/// * [`Brain::Passive`]: zero torques (the robot falls; it exercises the simulator).
/// * [`Brain::Ptsc`]: the behavior layer ([`BehaviorLayer`]: balance, the
///   kick, the jump) driving the PTSC controller built with the presets of
///   section IV ([`crate::behavior::humanoid_controller`]). The layer owns the
///   task targets, the priority stack and the support set, from the state and
///   the foot switches alone; the controller turns them into joint torques
///   (and, in compare mode, the other formulation solves the same commands in
///   the shadow).
pub(super) enum Brain {
    /// No controller: every actuator command is zero.
    Passive,
    Ptsc(Box<PtscBrain>),
}

impl std::fmt::Debug for Brain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Brain::Passive => write!(f, "Passive"),
            Brain::Ptsc(_) => write!(f, "Ptsc"),
        }
    }
}

/// The behavior layer, the controller (and, in compare mode, the other
/// formulation in the shadow, driven by the same commands).
pub(super) struct PtscBrain {
    pub(super) controller: Controller,
    pub(super) tasks: HumanoidTasks,
    /// The other formulation, stepped on the same state, not applied (Fig. 7).
    pub(super) shadow: Option<(Controller, HumanoidTasks)>,
    pub(super) formulation: Formulation,
    /// The state machine: it owns the task targets, the stack and the support set.
    pub(super) layer: BehaviorLayer,
    /// The last step's status, for the page.
    pub(super) status: ControlStatus,
    /// Every task's weights as built (live edits scale these), for the controller and the shadow.
    base_weights: Vec<Vec<f64>>,
    shadow_base_weights: Vec<Vec<f64>>,
    /// The live edits applied every control step (None: none), for the controller and the shadow.
    edits: Option<(ResolvedEdits, Option<ResolvedEdits>)>,
    /// The behaviors' stack of the last control step.
    last_stack: HumanoidStack,
    /// What the last step's commands asked for: the desired CoM, each foot's desired position while tracking.
    plan_com: [f64; 3],
    plan_feet: [Option<[f64; 3]>; 2],
}

/// Live edits resolved for a brain, ready to install ([`Brain::install_edits`]); None: no edits.
pub(super) type BrainEdits = Option<(ResolvedEdits, Option<ResolvedEdits>)>;

fn task_weights(c: &Controller) -> Vec<Vec<f64>> {
    c.tasks().iter().map(|t| t.weights.clone()).collect()
}

/// Per-control-step outputs of the brain that the world records.
#[derive(Clone, Copy, Debug)]
pub(super) struct BrainReport {
    /// Solve times (ms) of the driving formulation, and of each formulation (NaN if not run).
    pub(super) solve_ms: f64,
    pub(super) conic_ms: f64,
    pub(super) qp_ms: f64,
    pub(super) iterations: f64,
}

impl BrainReport {
    pub(super) const NONE: BrainReport = BrainReport { solve_ms: f64::NAN, conic_ms: f64::NAN, qp_ms: f64::NAN, iterations: f64::NAN };
}

/// A controller of `formulation` for the humanoid, with the world's controller
/// settings otherwise and the behaviors' gains, weights and arms option.
fn build_controller(
    model: &Model,
    description: &RobotDescription,
    formulation: Formulation,
    settings: &WorldSettings,
) -> Result<(Controller, HumanoidTasks), Error> {
    let cs = ControllerSettings { formulation, ..settings.controller.clone() };
    Ok(crate::behavior::humanoid_controller_for(model, description, cs, &settings.behavior)?)
}

impl PtscBrain {
    pub(super) fn new(model: &Model, description: &RobotDescription, settings: &WorldSettings) -> Result<PtscBrain, Error> {
        let (controller, tasks) = build_controller(model, description, settings.controller.formulation, settings)?;
        let shadow = if settings.compare {
            let other = match settings.controller.formulation {
                Formulation::Conic => Formulation::Qp,
                Formulation::Qp => Formulation::Conic,
            };
            Some(build_controller(model, description, other, settings)?)
        } else {
            None
        };
        let mut b = PtscBrain {
            base_weights: task_weights(&controller),
            shadow_base_weights: shadow.as_ref().map_or_else(Vec::new, |(c, _)| task_weights(c)),
            controller,
            tasks,
            shadow,
            formulation: settings.controller.formulation,
            layer: BehaviorLayer::for_robot(model, description, settings.behavior.clone())?,
            status: ControlStatus::NotRun,
            edits: None,
            last_stack: HumanoidStack::Balance,
            plan_com: [f64::NAN; 3],
            plan_feet: [None; 2],
        };
        let edits = b.resolve_edits(model, description, settings)?;
        b.install_edits(edits);
        Ok(b)
    }

    /// `settings.edits` for this brain's controllers (checked; nothing changes yet).
    fn resolve_edits(&self, model: &Model, description: &RobotDescription, settings: &WorldSettings) -> Result<BrainEdits, Error> {
        let e = &settings.edits;
        if e.is_default() {
            return Ok(None);
        }
        let gamma = settings.behavior.kick.gamma;
        let main = e.resolve(model, description, &self.controller, &self.tasks, &self.base_weights, gamma)?;
        let shadow = match &self.shadow {
            Some((c, ids)) => Some(e.resolve(model, description, c, ids, &self.shadow_base_weights, gamma)?),
            None => None,
        };
        Ok(Some((main, shadow)))
    }

    /// Installs resolved edits: the weights now, the gains and task orders at every step from the next.
    fn install_edits(&mut self, edits: BrainEdits) {
        // Back to the weights as built, then the edit's.
        let restore = |c: &mut Controller, base: &[Vec<f64>]| {
            for (id, w) in base.iter().enumerate() {
                if let Some(t) = c.task_mut(id) {
                    t.weights.copy_from_slice(w);
                }
            }
        };
        restore(&mut self.controller, &self.base_weights);
        if let Some((c, _)) = &mut self.shadow {
            restore(c, &self.shadow_base_weights);
        }
        if let Some((main, shadow)) = &edits {
            main.write_weights(&mut self.controller);
            if let (Some(s), Some((c, _))) = (shadow, &mut self.shadow) {
                s.write_weights(c);
            }
        }
        self.edits = edits;
    }

    /// Starts `behavior` from the state (q, q̇ = v, t); the foot switches are
    /// taken as closed (the world starts standing).
    pub(super) fn start(&mut self, model: &Model, behavior: Behavior, q: &[f64], v: &[f64], t: f64) -> Result<(), Error> {
        let sensors = Sensors { t, q, v, foot_contact: [true, true] };
        self.layer.start(model, behavior, &sensors)?;
        Ok(())
    }
}

impl Brain {
    pub(super) fn state_names(&self) -> &'static [&'static str] {
        match self {
            Brain::Passive => &["Passive"],
            Brain::Ptsc(_) => &STATE_NAMES,
        }
    }

    pub(super) fn state(&self) -> usize {
        match self {
            Brain::Passive => 0,
            Brain::Ptsc(b) => b.layer.state() as usize,
        }
    }

    pub(super) fn state_time(&self, now: f64) -> f64 {
        match self {
            Brain::Passive => now,
            Brain::Ptsc(b) => now - b.layer.state_start(),
        }
    }

    pub(super) fn available_behaviors(&self) -> &'static [Behavior] {
        match self {
            Brain::Passive => &[],
            Brain::Ptsc(_) => &Behavior::ALL,
        }
    }

    pub(super) fn trigger(&mut self, behavior: Behavior, model: &Model, q: &[f64], v: &[f64], t: f64) -> Result<(), Error> {
        match self {
            Brain::Ptsc(b) => b.start(model, behavior, q, v, t),
            Brain::Passive => Err(invalid(format!(
                "behavior '{}' not available yet: this build has no controller (the robot is passive, \
                 every joint torque is zero)",
                behavior.name()
            ))),
        }
    }

    /// Writes the actuator commands for the state (q, v, t) into `ctrl`.
    pub(super) fn control(
        &mut self,
        model: &Model,
        t: f64,
        q: &[f64],
        v: &[f64],
        foot_contact: Option<[bool; 2]>,
        ctrl: &mut [f64],
    ) -> Result<BrainReport, Error> {
        match self {
            Brain::Passive => {
                ctrl.iter_mut().for_each(|u| *u = 0.0);
                Ok(BrainReport::NONE)
            }
            Brain::Ptsc(b) => {
                // The switches (both closed before the first step, when no
                // contact has been computed yet). The behavior layer chooses
                // the support set from them and its state.
                let sensors = Sensors { t, q, v, foot_contact: foot_contact.unwrap_or([true, true]) };
                let mut commands = *b.layer.update(model, &sensors)?;
                if let Some((e, _)) = &b.edits {
                    e.edit_commands(b.layer.state(), &mut commands);
                }
                crate::behavior::apply_commands(model, &mut b.controller, &b.tasks, &commands)?;
                if let Some((e, _)) = &b.edits {
                    e.apply(model, &mut b.controller, commands.stack)?;
                }
                let support = commands.support;
                b.last_stack = commands.stack;
                b.plan_com = [commands.com.x, commands.com.y, commands.com.z];
                b.plan_feet = commands.feet.map(|f| match f {
                    crate::behavior::FootCommand::Track { target, .. } => Some([target.position.x, target.position.y, target.position.z]),
                    _ => None,
                });
                let out = b.controller.step(model, q, v, support)?;
                ctrl.copy_from_slice(&out.tau);
                b.status = out.status;
                let ms = out.timing.total * 1e3;
                let iterations: u32 = out.levels.iter().map(|l| l.iterations).sum();
                let mut report = BrainReport { solve_ms: ms, conic_ms: f64::NAN, qp_ms: f64::NAN, iterations: iterations as f64 };
                let shadow_ms = match &mut b.shadow {
                    Some((c, ids)) => {
                        crate::behavior::apply_commands(model, c, ids, &commands)?;
                        if let Some((_, Some(e))) = &b.edits {
                            e.apply(model, c, commands.stack)?;
                        }
                        c.step(model, q, v, support)?.timing.total * 1e3
                    }
                    None => f64::NAN,
                };
                match b.formulation {
                    Formulation::Conic => (report.conic_ms, report.qp_ms) = (ms, shadow_ms),
                    Formulation::Qp => (report.qp_ms, report.conic_ms) = (ms, shadow_ms),
                }
                Ok(report)
            }
        }
    }

    /// Live edits for this brain from `settings.edits` (checked against its tasks; nothing changes yet).
    pub(super) fn resolve_edits(&self, model: &Model, description: &RobotDescription, settings: &WorldSettings) -> Result<BrainEdits, Error> {
        match self {
            Brain::Passive => Ok(None),
            Brain::Ptsc(b) => b.resolve_edits(model, description, settings),
        }
    }

    /// Installs edits from [`Brain::resolve_edits`].
    pub(super) fn install_edits(&mut self, edits: BrainEdits) {
        if let Brain::Ptsc(b) = self {
            b.install_edits(edits);
        }
    }

    /// The controller, the desired CoM and the feet's desired positions of the last step; None without a controller.
    pub(super) fn plan(&self) -> Option<(&Controller, [f64; 3], [Option<[f64; 3]>; 2])> {
        let Brain::Ptsc(b) = self else { return None };
        Some((&b.controller, b.plan_com, b.plan_feet))
    }

    /// Values of [`super::World::plan_view`] for this brain (0 without a controller).
    pub(super) fn plan_len(&self) -> usize {
        match self {
            Brain::Passive => 0,
            Brain::Ptsc(b) => super::views::PLAN_HEAD_FIELDS.len() + super::views::PLAN_STRIDE * b.controller.output().forces.len(),
        }
    }

    /// The behaviors' stacks as run (live edits applied) and as defined, None without a controller.
    pub(super) fn stack_orders(&self) -> Option<super::edits::StackOrders> {
        let Brain::Ptsc(b) = self else { return None };
        Some(super::edits::stack_orders(&b.controller, &b.tasks, b.edits.as_ref().map(|(e, _)| e), b.last_stack))
    }

    /// The priority levels with their tasks and the last step's error norms.
    pub(super) fn levels(&self) -> Vec<LevelSummary> {
        let Brain::Ptsc(b) = self else { return Vec::new() };
        let c = &b.controller;
        let errors = &c.output().task_errors;
        let tasks = c.tasks();
        c.stack()
            .levels
            .iter()
            .enumerate()
            .map(|(k, level)| LevelSummary {
                priority: k + 1,
                iterations: c.output().levels.get(k).map_or(0, |l| l.iterations),
                skipped: c.output().levels.get(k).is_some_and(|l| l.skipped),
                solver: c.output().levels.get(k).map_or(c.settings().solver, |l| l.backend),
                tasks: level
                    .iter()
                    .map(|&id| {
                        let error = c
                            .task_rows()
                            .iter()
                            .find(|(t, _)| *t == id)
                            .and_then(|(_, rows)| errors.get(rows.clone()))
                            .map_or(f64::NAN, |e| e.iter().map(|x| x * x).sum::<f64>().sqrt());
                        TaskReport { name: tasks.get(id).map_or_else(|| format!("task {id}"), |t| t.name.clone()), error }
                    })
                    .collect(),
            })
            .collect()
    }

    /// A sentence about the controller's health, if it is not fine.
    pub(super) fn message(&self) -> Option<String> {
        match self {
            Brain::Passive => Some(
                "The controller is off, so the robot is passive (zero joint torques) and falls: this shows the simulator alone."
                    .to_string(),
            ),
            Brain::Ptsc(b) => match b.status {
                ControlStatus::Degraded { failed_level } => Some(format!(
                    "Level {failed_level} could not be solved this step; the solution of the levels above it is applied."
                )),
                ControlStatus::Fallback { .. } => {
                    Some("The first level could not be solved: the controller holds its last good torques.".to_string())
                }
                _ => None,
            },
        }
    }
}

pub(super) fn make_brain(model: &Model, description: &RobotDescription, settings: &WorldSettings, q: &[f64], t: f64) -> Result<Brain, Error> {
    if !settings.run_controller {
        return Ok(Brain::Passive);
    }
    if !model.has_floating_base() || model.nu() == 0 {
        return Err(invalid(format!(
            "the controller drives a floating-base robot with actuators; model '{}' has {} and {} actuators \
             (run it with the controller off to simulate it passive)",
            model.name,
            if model.has_floating_base() { "a free joint" } else { "no free joint" },
            model.nu()
        )));
    }
    if let Some(a) = model.actuators.iter().find(|a| a.kind != crate::model::ActuatorKind::Motor) {
        return Err(invalid(format!(
            "the controller commands joint torques, but actuator '{}' of model '{}' is a position servo \
             (its command is a target angle); use a model with <motor> actuators, or run with the controller off",
            a.name, model.name
        )));
    }
    let mut b = PtscBrain::new(model, description, settings)?;
    let v = vec![0.0; model.nv];
    b.start(model, Behavior::Balance, q, &v, t)?;
    Ok(Brain::Ptsc(Box::new(b)))
}

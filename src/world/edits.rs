//! Live edits of the running controller (the page's "Edit live" panel):
//! scales of the CoM and angular-momentum gains (eqs. 26–27), of the pose
//! task's weights (W of eq. 16; its arm rows apart), per-task weights, the
//! kick's γ, and task orders of the priority stacks. They are applied from the
//! next control step on, over what the behaviors command, without rebuilding
//! the controller or restarting the behavior; [`WorldSettings::edits`] holds
//! them, the options table names them (`comGain`, `stackLevels`, …).
//!
//! Applying an edit ([`LiveEdits::resolve`]) looks the task names up once and
//! allocates; stepping with it applied allocates nothing (a new task order
//! builds its layout and solvers at the first step that uses it, then
//! switching to it is a swap, as for the behaviors' own stacks).
//!
//! [`WorldSettings::edits`]: super::WorldSettings::edits

use crate::behavior::{Commands, State};
use crate::control::presets::{with_humanoid_stack_levels, HumanoidStack, HumanoidTasks};
use crate::control::{Controller, TaskId, TaskKind};
use crate::error::Error;
use crate::model::{JointKind, Model};
use crate::names::Named;
use crate::robot::RobotDescription;
use serde::Serialize;
use std::collections::BTreeMap;

/// The largest scale a live edit takes (gains and weights ×0..×[`MAX_EDIT_SCALE`]).
pub const MAX_EDIT_SCALE: f64 = 10.0;

/// The live edits (see the module notes). Default: none (every scale 1).
#[derive(Clone, Debug, PartialEq)]
pub struct LiveEdits {
    /// Scale of the CoM PD of eq. (26): k_p × s, k_d × √s (the same damping ratio, a natural frequency × √s), in every state.
    pub com_gain: f64,
    /// Scale of the angular-momentum damping k_d of eq. (27), in every state.
    pub angular_momentum_gain: f64,
    /// Scale of the pose task's weights W (eq. 16): its non-arm rows, and its arm rows.
    pub pose_weight: f64,
    pub arm_weight: f64,
    /// The kick's γ of k_G,des = [0, γ I_yy θ̇_d, 0] (Fig. 6), None: the behavior's own.
    pub gamma: Option<f64>,
    /// Scale of a task's weights by task name (within its level: how it trades against the level's other tasks).
    pub task_weights: BTreeMap<String, f64>,
    /// A task order for a stack of the behaviors ("balance", "kick", "flight"):
    /// levels of task names, highest priority first, the same tasks as the stack's.
    pub stack_levels: BTreeMap<String, Vec<Vec<String>>>,
}

impl Default for LiveEdits {
    fn default() -> Self {
        LiveEdits { com_gain: 1.0, angular_momentum_gain: 1.0, pose_weight: 1.0, arm_weight: 1.0, gamma: None, task_weights: BTreeMap::new(), stack_levels: BTreeMap::new() }
    }
}

fn bad(msg: String) -> Error {
    super::settings::invalid(msg)
}

impl LiveEdits {
    /// Checks the numbers (the task names are checked against a controller by [`LiveEdits::resolve`]).
    pub fn validate(&self) -> Result<(), Error> {
        let scale = |name: &str, x: f64| {
            if x.is_finite() && (0.0..=MAX_EDIT_SCALE).contains(&x) {
                Ok(())
            } else {
                Err(bad(format!("{name} must be a scale in 0..{MAX_EDIT_SCALE}, got {x}")))
            }
        };
        scale("comGain", self.com_gain)?;
        scale("angularMomentumGain", self.angular_momentum_gain)?;
        scale("poseWeight", self.pose_weight)?;
        scale("armWeight", self.arm_weight)?;
        for (name, &w) in &self.task_weights {
            scale(&format!("taskWeights.{name}"), w)?;
        }
        if let Some(g) = self.gamma {
            if !(g.is_finite() && (0.0..=2.0).contains(&g)) {
                return Err(bad(format!("gamma must be in 0..2, got {g}")));
            }
        }
        for name in self.stack_levels.keys() {
            name.parse::<HumanoidStack>().map_err(|e| bad(format!("stackLevels: {e}")))?;
        }
        Ok(())
    }

    pub fn is_default(&self) -> bool {
        *self == LiveEdits::default()
    }

    /// The edits for one controller: task names looked up, weights computed
    /// (base weights as the controller was built), task orders checked.
    pub(super) fn resolve(
        &self,
        model: &Model,
        description: &RobotDescription,
        c: &Controller,
        ids: &HumanoidTasks,
        base_weights: &[Vec<f64>],
        kick_gamma: f64,
    ) -> Result<ResolvedEdits, Error> {
        self.validate()?;
        let id_of = |name: &str, what: &str| {
            c.task_id(name).ok_or_else(|| {
                let names: Vec<&str> = c.tasks().iter().map(|t| t.name.as_str()).collect();
                bad(format!("{what}: no task '{}' in this controller (tasks: {})", crate::error::clip(name), names.join(", ")))
            })
        };
        // Weights: the base weights, the pose task's rows by arm or not, then per task.
        let mut weights: Vec<Vec<f64>> = base_weights.to_vec();
        let arm_set: &[usize] = description.arms.as_ref().map_or(&[], |a| a.dofs.as_slice());
        if let Some(TaskKind::Pose { dofs, .. }) = c.task(ids.pose).map(|t| &t.kind) {
            for (r, &d) in dofs.iter().enumerate() {
                let arm = model.bodies[model.dof_body[d]].joint.kind != JointKind::Free && arm_set.binary_search(&d).is_ok();
                weights[ids.pose][r] *= if arm { self.arm_weight } else { self.pose_weight };
            }
        }
        for (name, &w) in &self.task_weights {
            let id = id_of(name, "taskWeights")?;
            weights[id].iter_mut().for_each(|x| *x *= w);
        }
        let mut stacks: [Option<Vec<Vec<TaskId>>>; 3] = [None, None, None];
        for (name, levels) in &self.stack_levels {
            let stack: HumanoidStack = name.parse().map_err(|e| bad(format!("stackLevels: {e}")))?;
            let mut want: Vec<Vec<TaskId>> = Vec::new();
            for level in levels {
                let ids: Result<Vec<TaskId>, Error> = level.iter().map(|n| id_of(n, &format!("stackLevels.{name}"))).collect();
                let ids = ids?;
                if ids.is_empty() {
                    return Err(bad(format!("stackLevels.{name}: a level with no task")));
                }
                want.push(ids);
            }
            // The same tasks as the behaviors' stack, each once: edits move tasks, they do not add or drop them.
            let mut have: Vec<TaskId> = want.iter().flatten().copied().collect();
            let mut preset: Vec<TaskId> = with_humanoid_stack_levels(ids, stack, |l| l.iter().flat_map(|x| x.iter().copied()).collect());
            have.sort_unstable();
            preset.sort_unstable();
            if have != preset {
                let names = |v: &[TaskId]| v.iter().filter_map(|&t| c.task(t)).map(|t| t.name.as_str()).collect::<Vec<_>>().join(", ");
                return Err(bad(format!("stackLevels.{name}: needs each of the {name} stack's tasks once ({}), got {}", names(&preset), names(&have))));
            }
            let same = with_humanoid_stack_levels(ids, stack, |l| l.len() == want.len() && l.iter().zip(&want).all(|(a, b)| *a == b.as_slice()));
            if !same {
                stacks[stack_index(stack)] = Some(want);
            }
        }
        let gamma_scale = match self.gamma {
            None => 1.0,
            Some(g) if kick_gamma != 0.0 => g / kick_gamma,
            Some(g) if g == 0.0 => 1.0,
            Some(_) => return Err(bad("gamma: the kick's own γ is 0, so it cannot be scaled live; set behavior.kick.gamma instead".into())),
        };
        Ok(ResolvedEdits {
            com_kp: self.com_gain,
            com_kd: self.com_gain.sqrt(),
            angular_momentum_kd: self.angular_momentum_gain,
            gamma_scale,
            weights,
            stacks,
            ids: *ids,
        })
    }
}

fn stack_index(s: HumanoidStack) -> usize {
    HumanoidStack::ALL.iter().position(|&x| x == s).unwrap_or(0)
}

/// [`LiveEdits`] for one controller, ready to apply every control step without allocating.
#[derive(Clone, Debug)]
pub(super) struct ResolvedEdits {
    com_kp: f64,
    com_kd: f64,
    angular_momentum_kd: f64,
    gamma_scale: f64,
    /// Every task's weights, as they are to be.
    weights: Vec<Vec<f64>>,
    /// Per stack (in `HumanoidStack::ALL` order), the edited task order if it differs.
    stacks: [Option<Vec<Vec<TaskId>>>; 3],
    ids: HumanoidTasks,
}

impl ResolvedEdits {
    /// Writes the weights into the controller's tasks (once, when the edit is applied).
    pub(super) fn write_weights(&self, c: &mut Controller) {
        for (id, w) in self.weights.iter().enumerate() {
            if let Some(t) = c.task_mut(id) {
                if t.weights.len() == w.len() {
                    t.weights.copy_from_slice(w);
                }
            }
        }
    }

    /// The behaviors' commands edited: γ in the kick's swing (k_G is linear in γ).
    pub(super) fn edit_commands(&self, state: State, commands: &mut Commands) {
        if state == State::Kick && self.gamma_scale != 1.0 {
            commands.angular_momentum *= self.gamma_scale;
            commands.angular_momentum_rate *= self.gamma_scale;
        }
    }

    /// After the commands were written into the controller: the gains scaled, the edited task order.
    pub(super) fn apply(&self, model: &Model, c: &mut Controller, stack: HumanoidStack) -> Result<(), Error> {
        if self.com_kp != 1.0 {
            if let Some(t) = c.task_mut(self.ids.linear_momentum) {
                t.kp.iter_mut().for_each(|x| *x *= self.com_kp);
                t.kd.iter_mut().for_each(|x| *x *= self.com_kd);
            }
        }
        if self.angular_momentum_kd != 1.0 {
            if let Some(t) = c.task_mut(self.ids.angular_momentum) {
                t.kd.iter_mut().for_each(|x| *x *= self.angular_momentum_kd);
            }
        }
        if let Some(levels) = &self.stacks[stack_index(stack)] {
            c.set_stack_levels(model, levels)?;
        }
        Ok(())
    }
}

/// The behaviors' priority stacks by name, as the controller runs them (edits
/// applied) and as the behaviors define them, and the one the last step used
/// (`demo.stacks()`, the page's stack editor).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StackOrders {
    pub active: HumanoidStack,
    pub stacks: BTreeMap<&'static str, Vec<Vec<String>>>,
    pub presets: BTreeMap<&'static str, Vec<Vec<String>>>,
}

/// Task names of each level.
fn level_names<L: AsRef<[TaskId]>>(c: &Controller, levels: &[L]) -> Vec<Vec<String>> {
    levels.iter().map(|l| l.as_ref().iter().map(|&t| c.task(t).map_or_else(|| format!("task {t}"), |t| t.name.clone())).collect()).collect()
}

impl ResolvedEdits {
    /// The edited order of `stack`, if any.
    fn stack(&self, stack: HumanoidStack) -> Option<&Vec<Vec<TaskId>>> {
        self.stacks[stack_index(stack)].as_ref()
    }
}

/// [`StackOrders`] of a controller with its (resolved) edits.
pub(super) fn stack_orders(c: &Controller, ids: &HumanoidTasks, edits: Option<&ResolvedEdits>, active: HumanoidStack) -> StackOrders {
    let mut stacks = BTreeMap::new();
    let mut presets = BTreeMap::new();
    for &stack in HumanoidStack::ALL.iter() {
        let preset = with_humanoid_stack_levels(ids, stack, |l| level_names(c, l));
        let run = edits.and_then(|e| e.stack(stack)).map_or_else(|| preset.clone(), |l| level_names(c, l));
        stacks.insert(stack.name(), run);
        presets.insert(stack.name(), preset);
    }
    StackOrders { active, stacks, presets }
}

#[cfg(test)]
mod tests {
    use super::super::{options, World, WorldSettings};
    use serde_json::json;

    fn world() -> World {
        let mut w = World::humanoid(WorldSettings { control_hz: 200.0, ..WorldSettings::default() }).unwrap();
        w.step(400).unwrap();
        w
    }

    fn task_kp(w: &World, name: &str) -> f64 {
        let i = w.inspect().unwrap();
        i.levels.iter().flat_map(|l| &l.tasks).find(|t| t.name == name).map(|t| t.kp[0]).unwrap()
    }

    /// Through the options table, as the page sets them: the next control step uses
    /// the edit, the time goes on, and the behavior is not restarted.
    #[test]
    fn live_edits_apply_at_the_next_control_step_without_a_reset() {
        let mut w = world();
        let kp0 = task_kp(&w, "linear_momentum");
        w.trigger_name("kick").unwrap();
        w.step(100).unwrap();
        let state = w.state_name();
        let mut s = w.settings().clone();
        options::set(&mut s, "comGain", json!(2.0)).unwrap();
        options::set(&mut s, "taskWeights", json!({"pose": 0.5})).unwrap();
        let t = w.time();
        assert!(!w.set_settings(s).unwrap());
        assert_eq!((w.time(), w.state_name()), (t, state), "no reset, the kick goes on");
        w.step(10).unwrap(); // one control period at 200 Hz
        assert!((task_kp(&w, "linear_momentum") - 2.0 * kp0).abs() < 1e-9 * kp0, "CoM k_p doubled");
        let weights = |w: &World| w.inspect().unwrap().levels.iter().flat_map(|l| l.tasks.clone()).find(|t| t.name == "pose").unwrap().weights;
        let half = weights(&w);
        let mut s = w.settings().clone();
        options::set(&mut s, "taskWeights", json!({})).unwrap();
        w.set_settings(s).unwrap();
        w.step(10).unwrap();
        let full = weights(&w);
        assert!(half.iter().zip(&full).all(|(a, b)| (a - 0.5 * b).abs() < 1e-12), "{half:?} vs {full:?}");
    }

    #[test]
    fn bad_live_edits_are_errors_that_change_nothing() {
        let mut w = world();
        let before = w.settings().clone();
        for (name, value, words) in [
            ("taskWeights", json!({"elbow_task": 2.0}), &["no task 'elbow_task'", "linear_momentum"][..]),
            ("stackLevels", json!({"balance": [["left_foot", "right_foot"], ["pose"]]}), &["needs each of the balance stack's tasks once"][..]),
            ("stackLevels", json!({"walk": [["pose"]]}), &["unknown priority stack 'walk'"][..]),
            ("comGain", json!(-1.0), &["comGain must be a scale in 0..10"][..]),
            ("gamma", json!(5.0), &["gamma must be in 0..2"][..]),
        ] {
            let mut s = w.settings().clone();
            options::set(&mut s, name, value).unwrap();
            let err = w.set_settings(s).unwrap_err().to_string();
            assert!(words.iter().all(|x| err.contains(x)), "{name}: {err}");
            assert_eq!(w.settings(), &before);
        }
        w.step(10).unwrap();
    }
}

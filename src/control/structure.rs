//! The solver cache: per (stack layout, support set, settings generation) one
//! [`Structure`], the level problems with their fixed patterns and their solvers,
//! made at the first step that needs it (their patterns recorded by the same
//! assembly functions that later fill the values) and kept for the next steps.

use super::settings::{ErrorVariables, Formulation, PriorityHold, SkippedHold};
use super::solver::{Csc, LevelSolver, PatternRecorder, Problem, Sink};
use super::contacts::Support;
use super::Controller;
use crate::error::ControlError;
use crate::model::Model;

/// Solvers and patterns for one (stack layout, support, settings) structure.
pub(super) struct Structure {
    /// [`LayoutKey::id`] of the stack layout it was built for.
    pub(super) layout: u64,
    pub(super) support: Support,
    pub(super) generation: u64,
    /// Tick of its last use (least recently used is evicted first).
    pub(super) last_used: u64,
    /// Per level, the solver of the last step that solved it (see `equality_active`).
    pub(super) levels: Vec<LevelSolver>,
    /// Per level k ≥ 1 with [`SkippedHold::Equality`]: the other form of level k,
    /// swapped with `levels[k]` when the step needs it (no allocation): with
    /// every earlier level held by equality rows, or by cones. Empty otherwise.
    pub(super) alternates: Vec<LevelSolver>,
    /// Per level: `levels[k]` is the form with equality rows.
    pub(super) equality_active: Vec<bool>,
    /// Per level: its last solve found it exact (z* ≤ ε/10), so the next step may skip it.
    pub(super) exact: Vec<bool>,
    /// The last level's error norm z* at its last solve (1 before the first):
    /// the scale of the squared objective's tie-break (see [`ConicObjective::Squared`]).
    pub(super) last_error: f64,
}

/// How many structures (support sets × stacks) keep their solvers.
pub(super) const MAX_STRUCTURES: usize = 16;

impl Controller {
    /// Finds or makes the solvers for this support set; returns its index.
    pub(super) fn structure_for(&mut self, model: &Model, support: Support, nc: usize) -> Result<usize, ControlError> {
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
        let mut alternates = Vec::with_capacity(nlevels);
        let alternate = self.settings.formulation == Formulation::Conic
            && self.settings.skipped_holds == SkippedHold::Equality
            && self.settings.skip_achieved_levels
            && matches!(self.settings.priority_hold, PriorityHold::Relaxed { .. });
        for k in 0..nlevels {
            levels.push(self.level_problem(k, nc, 0).map(LevelSolver::new)?);
            // Level k with every earlier level held by equality rows, for the steps
            // that skip them all (SkippedHold::Equality); none for level 0.
            alternates.push(if alternate && k > 0 { self.level_problem(k, nc, k).map(|p| LevelSolver::new(p).with_null_space())? } else { LevelSolver::empty() });
        }
        // The assembly's scratch (b, cones) grows to the largest level once, here.
        let (rows, ncones) = levels.iter().chain(&alternates).fold((0, 0), |(r, c), l| (r.max(l.problem.m()), c.max(l.problem.cones().len())));
        let ws = &mut self.ws;
        ws.b_scratch.reserve(rows.saturating_sub(ws.b_scratch.len()));
        ws.cones_scratch.reserve(ncones.saturating_sub(ws.cones_scratch.len()));
        self.structures.push(Structure { layout, support, generation, last_used: tick, exact: vec![false; nlevels], last_error: 1.0, levels, alternates, equality_active: vec![false; nlevels] });
        Ok(self.structures.len() - 1)
    }

    /// Level k's problem, its pattern recorded by the assembly that later fills
    /// its values; the first `equality_levels` levels held by equality rows.
    fn level_problem(&self, k: usize, nc: usize, equality_levels: usize) -> Result<Problem, ControlError> {
        let mut rec = PatternRecorder::default();
        let mut b = Vec::new();
        let mut cones = Vec::new();
        let (p, q, n);
        match self.settings.formulation {
            Formulation::Conic if self.settings.error_variables == ErrorVariables::Accelerations => {
                let mut ctx = self.qp_context(nc);
                ctx.common.equality_levels = equality_levels;
                ctx.assemble_conic(k, &mut rec, &mut b, &mut cones);
                n = ctx.nvars() + 1;
                p = Csc::from_recorder(n, n, &PatternRecorder::default());
                let mut qv = vec![0.0; n];
                qv[n - 1] = 1.0;
                q = qv;
            }
            Formulation::Conic => {
                let mut ctx = self.conic_context(nc, 1.0);
                ctx.common.equality_levels = equality_levels;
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
                    Sink::entry(&mut prec, i, j, 0.0);
                }
                p = Csc::from_recorder(n, n, &prec);
                q = vec![0.0; n];
            }
        }
        let a = Csc::from_recorder(b.len(), n, &rec);
        Ok(Problem::new(p, q, a, b, cones)?)
    }
}

//! The layout cache: each priority stack's row layout (which rows are whose,
//! each row's structural dofs) and every buffer sized by its rows or levels,
//! kept for the stacks seen before, so that a behavior switching between its
//! stacks allocates nothing and rebuilds no solver ([`Controller::set_stack`]).
//! The active layout lives in the controller's own fields; a parked one is
//! swapped in field by field.

use super::output::LevelReport;
use super::stack::PriorityStack;
use super::tasks::{self, Task, TaskId, TaskKind};
use super::Controller;
use crate::error::ControlError;
use crate::model::Model;
use crate::spatial::Transform;
use nalgebra::{DMatrix, DVector};
use std::ops::Range;

/// What a stack layout was derived from besides the stack itself: per task (stack
/// order) its shape and per row what the row depends on. A cached layout is reused
/// only if the tasks still have these (a `task_mut` may have moved a frame task).
#[derive(Default)]
pub(super) struct LayoutKey {
    /// Names the layout in [`Structure::layout`]; unique per controller.
    pub(super) id: u64,
    pub(super) shapes: Vec<TaskShape>,
    pub(super) row_support: Vec<tasks::RowSupport>,
}

/// The parts of a task that fix a layout's rows and its solvers' patterns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct TaskShape {
    pub(super) dim: usize,
    /// A frame task at its body's origin: that body (the QP leaves out the rows eq. (12) implies).
    pub(super) origin_of: Option<usize>,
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
pub(super) struct StackLayout {
    pub(super) key: LayoutKey,
    /// Tick of its last use (least recently used is evicted first).
    pub(super) last_used: u64,
    pub(super) stack: PriorityStack,
    pub(super) level_rows: Vec<Range<usize>>,
    pub(super) task_rows: Vec<(TaskId, Range<usize>)>,
    pub(super) row_dofs: Vec<Vec<usize>>,
    pub(super) a_t: DMatrix<f64>,
    pub(super) bias: DVector<f64>,
    pub(super) rate: DVector<f64>,
    pub(super) weight: DVector<f64>,
    pub(super) lambda: DMatrix<f64>,
    pub(super) b_t: DVector<f64>,
    pub(super) e_star: DVector<f64>,
    pub(super) eps: Vec<f64>,
    pub(super) hold_scale: Vec<f64>,
    pub(super) implied: Vec<bool>,
    pub(super) wa: DMatrix<f64>,
    pub(super) task_errors: Vec<f64>,
    pub(super) levels: Vec<LevelReport>,
}

/// How many stack layouts besides the active one are kept (the kick and the jump
/// switch between three stacks).
pub(super) const MAX_LAYOUTS: usize = 8;

impl Controller {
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
    pub(super) fn switch_to_cached<L: AsRef<[TaskId]>>(&mut self, levels: &[L]) -> Result<bool, ControlError> {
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
    pub(super) fn install_layout(&mut self, model: &Model, stack: PriorityStack) {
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
    pub(super) fn layout_fits(&self, key: &LayoutKey, task_rows: &[(TaskId, Range<usize>)]) -> bool {
        key.shapes.len() == task_rows.len()
            && task_rows.iter().zip(&key.shapes).all(|((t, rows), shape)| {
                let task = &self.tasks[*t];
                TaskShape::of(task) == *shape && rows.clone().enumerate().all(|(r, row)| task.row_support(r) == key.row_support[row])
            })
    }

    /// Removes parked layout `i` and its structures.
    pub(super) fn drop_layout(&mut self, i: usize) {
        let id = self.layouts[i].key.id;
        self.structures.retain(|s| s.layout != id);
        self.layouts.swap_remove(i);
    }

    /// The row layout and buffers of `stack` (validated) for the current tasks.
    pub(super) fn build_layout(&mut self, model: &Model, stack: PriorityStack) -> StackLayout {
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
                        tasks::RowSupport::Path(body) => model.path_dofs(body),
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
    pub(super) fn swap_layout(&mut self, i: usize) {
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
}

/// [`PriorityStack::validate`] on borrowed levels, without allocating (unless it fails).
pub(super) fn validate_levels<L: AsRef<[TaskId]>>(levels: &[L], ntasks: usize) -> Result<(), ControlError> {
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
pub(super) fn same_levels<L: AsRef<[TaskId]>>(a: &[Vec<TaskId>], b: &[L]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.as_slice() == y.as_ref())
}

//! The priority holds of eq. (22) over a step's levels: each earlier level's ε_j
//! and scaling c_j ([`PriorityHold::Relaxed`]), the levels solved in order with
//! those found exact at the last step skipped
//! ([`super::ControllerSettings::skip_achieved_levels`]) and solved after all when
//! the guess fails, and each level's errors e*_k recorded for the levels below.

use super::output::LevelReport;
use super::settings::{Formulation, PriorityHold};
use super::Controller;

impl Controller {
    /// The ε_j of eq. (22) and the hold scalings c_j from the data scale
    /// ([`PriorityHold::Relaxed`]; exact holds leave them as they are).
    pub(super) fn hold_epsilons(&mut self) {
        // The ε of eq. (22), from the data scale (see PriorityHold::Relaxed).
        if let PriorityHold::Relaxed { tolerance_multiple } = self.settings.priority_hold {
            let tol = tolerance_multiple * self.settings.tol_feas;
            match if self.uses_accelerations() { Formulation::Qp } else { Formulation::Conic } {
                Formulation::Conic => {
                    // Each hold is thin in its own level's units (ε_j ∝ S_j) but is
                    // scaled by c_j = S / S_j, so that to the solver, whose tolerance is
                    // relative to the whole problem's scale S, it is 100× its tolerance.
                    let mut global = self.actuation.lower.iter().chain(&self.actuation.upper).filter(|x| x.is_finite()).fold(1.0f64, |m, x| m.max(x.abs()));
                    for (k, rows) in self.level_rows.iter().enumerate() {
                        let sj = rows.clone().fold(1.0f64, |m, r| m.max((self.ws.weight[r] * self.ws.b_t[r]).abs()));
                        let sj = if sj.is_finite() { sj } else { 1.0 };
                        global = global.max(sj);
                        self.ws.eps[k] = tol * sj;
                        self.ws.hold_scale[k] = sj;
                    }
                    for k in 0..self.level_rows.len() {
                        self.ws.hold_scale[k] = global / self.ws.hold_scale[k];
                    }
                }
                Formulation::Qp => {
                    // As for the conic holds, with the QP's rows: level j's scale is
                    // S_j = max(1, w_r·max(|ṙ*_r − Ȧ_r q̇|, ‖a_r‖∞)) and the whole
                    // problem's S also covers eq. (2) (|Cq̇ + G|) and the torque limits.
                    let ws = &mut self.ws;
                    let mut global = self.data.nonlinear_effects.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                    global = self.actuation.lower.iter().chain(&self.actuation.upper).filter(|x| x.is_finite()).fold(global, |m, x| m.max(x.abs()));
                    for (k, rows) in self.level_rows.iter().enumerate() {
                        let mut sj = 1.0f64;
                        for r in rows.clone() {
                            let amax = (0..self.nv).fold(0.0f64, |m, c| m.max(ws.a_t[(r, c)].abs()));
                            sj = sj.max(ws.weight[r] * (ws.rate[r] - ws.bias[r]).abs().max(amax));
                        }
                        let sj = if sj.is_finite() { sj } else { 1.0 };
                        global = global.max(sj);
                        ws.eps[k] = tol * sj;
                        ws.hold_scale[k] = sj;
                    }
                    for k in 0..self.level_rows.len() {
                        ws.hold_scale[k] = global / ws.hold_scale[k];
                    }
                }
            }
        }
    }

    /// Solves the levels in order, skipping those found exact at the last step
    /// (see [`ControllerSettings::skip_achieved_levels`]); returns how many levels
    /// hold (solved, or skipped and proven by a later solve).
    pub(super) fn solve_levels(&mut self, s: usize, nc: usize) -> usize {
        let nlevels = self.level_rows.len();
        let skip = self.settings.skip_achieved_levels && matches!(self.settings.priority_hold, PriorityHold::Relaxed { .. });
        // First skipped level not yet proven by a solve.
        let mut pending: Option<usize> = None;
        let mut k = 0;
        while k < nlevels {
            if skip && k + 1 < nlevels && self.structures[s].exact[k] {
                for r in self.level_rows[k].clone() {
                    self.ws.e_star[r] = 0.0;
                }
                pending.get_or_insert(k);
                k += 1;
                continue;
            }
            // Every earlier level skipped as exact (e*_j = 0): their holds may be
            // equality rows (SkippedHold::Equality; a no-op where the structure has no such form).
            let equality = k > 0 && pending == Some(0);
            let ok = if self.uses_accelerations() { self.solve_qp_level(s, k, nc, equality) } else { self.solve_conic_level(s, k, nc, equality) };
            if !ok {
                match pending.take() {
                    // The guess was wrong: solve the skipped levels after all.
                    Some(first) => {
                        self.structures[s].exact[first..k].iter_mut().for_each(|e| *e = false);
                        k = first;
                        continue;
                    }
                    None => return k,
                }
            }
            self.structures[s].exact[k] = self.output.levels[k].error_norm <= 0.1 * self.ws.eps[k];
            if let Some(first) = pending.take() {
                for j in first..k {
                    let error_norm = self.level_error_norm(j, nc);
                    let LevelReport { status, backend, .. } = self.output.levels[k];
                    self.output.levels[j] = LevelReport { status, backend, error_norm, skipped: true, ..LevelReport::default() };
                }
            }
            k += 1;
        }
        nlevels
    }

    /// e_r at the current solution: conic b_t − Λ[τ; F] (eq. 21, from ws.sol), QP
    /// ṙ_c − (A q̈ + Ȧq̇) (from ws.qdd).
    pub(super) fn row_error(&self, r: usize, nc: usize) -> f64 {
        let ws = &self.ws;
        if self.uses_accelerations() {
            let mut acc = ws.bias[r];
            for c in 0..self.nv {
                acc += ws.a_t[(r, c)] * ws.qdd[c];
            }
            ws.rate[r] - acc
        } else {
            let mut e = ws.b_t[r];
            for c in 0..self.nu + 3 * nc {
                e -= ws.lambda[(r, c)] * ws.sol[c];
            }
            e
        }
    }

    /// ‖W_j e_j‖ of level j at the current solution.
    pub(super) fn level_error_norm(&self, j: usize, nc: usize) -> f64 {
        self.level_rows[j].clone().map(|r| (self.ws.weight[r] * self.row_error(r, nc)).powi(2)).sum::<f64>().sqrt()
    }

    /// e*_k of level k from the solution just copied into ws.sol (and ws.qdd), and its norm in the report.
    pub(super) fn record_level_errors(&mut self, k: usize, nc: usize) {
        let mut z = 0.0;
        for r in self.level_rows[k].clone() {
            let e = self.row_error(r, nc);
            self.ws.e_star[r] = e;
            z += (self.ws.weight[r] * e).powi(2);
        }
        self.output.levels[k].error_norm = z.sqrt();
    }
}

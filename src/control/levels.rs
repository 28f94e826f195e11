//! One level's solve: the assembly contexts of both formulations over the step's
//! quantities, the level's values written into its fixed patterns (conic:
//! [`super::conic`], QP and the conic with accelerations: [`super::qp`]), the solve
//! through the level's fallback chain, and its report.

use super::assembly::LevelData;
use super::conic::ConicContext;
use super::dump;
use super::qp::QpContext;
use super::settings::{ConicObjective, ErrorVariables, Formulation};
use super::solver::{Cone, LevelSolver, SolveStatus};
use super::Controller;
use web_time::Instant;

impl Controller {
    /// The step's data both formulations' levels are written from.
    fn level_data(&self, nc: usize) -> LevelData<'_> {
        LevelData {
            nu: self.nu,
            nc,
            level_rows: &self.level_rows,
            weight: &self.ws.weight,
            e_star: &self.ws.e_star,
            eps: &self.ws.eps,
            hold_scale: &self.ws.hold_scale,
            lower: &self.actuation.lower,
            upper: &self.actuation.upper,
            mu: self.settings.friction_coefficient,
            hold: self.settings.priority_hold,
            equality_levels: 0,
            joint_rows: &self.ws.joint_rows,
        }
    }

    /// The conic level's context; `rho_scale` multiplies the tie-break ρ (see [`ConicObjective::Squared`]).
    pub(super) fn conic_context(&self, nc: usize, rho_scale: f64) -> ConicContext<'_> {
        ConicContext {
            common: self.level_data(nc),
            weighted: &self.ws.wa,
            lambda: &self.ws.lambda,
            x: &self.ws.x,
            joint_slots: &self.ws.joint_slots,
            b_t: &self.ws.b_t,
            errors: self.settings.error_variables,
            force_regularization: self.settings.force_regularization * rho_scale,
            objective: self.settings.conic_objective,
        }
    }

    /// The QP level's context (and the conic one's with accelerations as variables).
    pub(super) fn qp_context(&self, nc: usize) -> QpContext<'_> {
        QpContext {
            common: self.level_data(nc),
            nv: self.nv,
            a_t: &self.ws.a_t,
            bias: &self.ws.bias,
            rate: &self.ws.rate,
            mass_matrix: &self.data.mass_matrix,
            nonlinear: &self.data.nonlinear_effects,
            h_pattern: &self.h_pattern,
            actuation: &self.actuation.columns,
            jsp: &self.ws.jsp,
            point_foot: &self.ws.point_foot,
            support_feet: &self.ws.support_feet,
            foot_jac: &self.ws.foot_jac,
            foot_bias: &self.ws.foot_bias,
            foot_dofs: &self.foot_dofs,
            implied: &self.ws.implied,
            row_dofs: &self.row_dofs,
            sides: self.settings.pyramid_sides,
        }
    }

    /// Shared tail of both formulations' level solves: puts the assembled b into
    /// the level, hands the scratch buffers back, solves, and records the
    /// timing and the level's report.
    pub(super) fn solve_assembled(&mut self, level: &mut LevelSolver, k: usize, b: Vec<f64>, cones: Vec<Cone>, t0: Instant) -> SolveStatus {
        level.problem.b_mut().copy_from_slice(&b);
        self.ws.b_scratch = b;
        self.ws.cones_scratch = cones;
        let t1 = Instant::now();
        self.output.timing.assembly += (t1 - t0).as_secs_f64();
        let status = level.solve(&self.settings, self.tick, dump::dense_failure);
        let solve_time = t1.elapsed().as_secs_f64();
        self.output.timing.solve += solve_time;
        let report = &mut self.output.levels[k];
        report.status = status;
        report.iterations = level.iterations;
        report.retried = level.retried;
        report.backend = level.backend;
        report.solve_time = solve_time;
        status
    }

    /// Puts into `levels[k]` the form of level k that holds every earlier level by
    /// equality rows (`equality`, all of them skipped as exact) or by cones, where
    /// the structure has both ([`super::SkippedHold::Equality`]); returns how many
    /// earlier levels its rows hold by equalities (k or 0).
    fn select_hold_form(&mut self, s: usize, k: usize, equality: bool) -> usize {
        let st = &mut self.structures[s];
        if equality != st.equality_active[k] && st.alternates[k].problem.n() > 0 {
            std::mem::swap(&mut st.levels[k], &mut st.alternates[k]);
            st.equality_active[k] = equality;
        }
        if st.equality_active[k] { k } else { 0 }
    }

    /// Level k of the conic formulation; `equality`: every earlier level was
    /// skipped as exact, so that [`super::SkippedHold::Equality`] may hold them by
    /// equality rows.
    pub(super) fn solve_conic_level(&mut self, s: usize, k: usize, nc: usize, equality: bool) -> bool {
        let t0 = Instant::now();
        let equality_levels = self.select_hold_form(s, k, equality);
        let mut b = std::mem::take(&mut self.ws.b_scratch);
        let mut cones = std::mem::take(&mut self.ws.cones_scratch);
        let mut level = std::mem::replace(&mut self.structures[s].levels[k], LevelSolver::empty());
        // The squared objective's tie-break is ρ z*: its trade-off against the
        // task error is then the epigraph's to first order (∇½‖We‖² = z ∇‖We‖).
        let last = k + 1 == self.level_rows.len();
        let rho_scale = match self.settings.conic_objective {
            ConicObjective::Squared => self.structures[s].last_error.max(self.ws.eps[k]),
            ConicObjective::Epigraph => 1.0,
        };
        if self.settings.conic_objective == ConicObjective::Squared && self.settings.error_variables == ErrorVariables::Eliminated {
            // [W_k Λ_k  W_k b_k] for the objective's P and q (ConicContext::objective).
            let ws = &mut self.ws;
            let nx = self.nu + 3 * nc;
            for c in 0..=nx {
                for (i, r) in self.level_rows[k].clone().enumerate() {
                    let v = if c < nx { ws.lambda[(r, c)] } else { ws.b_t[r] };
                    ws.wa[(i, c)] = ws.weight[r] * v;
                }
            }
        }
        {
            let mut ctx = self.conic_context(nc, rho_scale);
            ctx.common.equality_levels = equality_levels;
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
            let (p, q) = level.problem.objective_mut();
            let mut filler = p.filler();
            ctx.objective(k, &mut filler, q);
            debug_assert!(filler.complete());
        }
        let ok = self.solve_assembled(&mut level, k, b, cones, t0).is_solved();
        if ok {
            let ws = &mut self.ws;
            let nx = self.nu + 3 * nc;
            ws.sol.as_mut_slice()[..nx].copy_from_slice(&level.x[..nx]);
            self.record_level_errors(k, nc);
            if last {
                self.structures[s].last_error = self.output.levels[k].error_norm;
            }
        }
        self.structures[s].levels[k] = level;
        ok
    }

    /// Level k of the QP, or of the conic formulation with accelerations as variables
    /// (`equality` as in [`Self::solve_conic_level`]).
    pub(super) fn solve_qp_level(&mut self, s: usize, k: usize, nc: usize, equality: bool) -> bool {
        let t0 = Instant::now();
        let equality_levels = self.select_hold_form(s, k, equality);
        let mut b = std::mem::take(&mut self.ws.b_scratch);
        let mut cones = std::mem::take(&mut self.ws.cones_scratch);
        let mut level = std::mem::replace(&mut self.structures[s].levels[k], LevelSolver::empty());
        let (nv, nu) = (self.nv, self.nu);
        let rows = self.level_rows[k].clone();
        let conic = self.settings.formulation == Formulation::Conic;
        if conic {
            let mut ctx = self.qp_context(nc);
            ctx.common.equality_levels = equality_levels;
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble_conic(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
        } else {
            // P = (W A_k)ᵀ(W A_k) on its pattern, q = (W A_k)ᵀ W (Ȧq̇ − ṙ_c) (eq. 10).
            let ws = &mut self.ws;
            for (i, r) in rows.clone().enumerate() {
                let w = ws.weight[r];
                for c in 0..nv {
                    ws.wa[(i, c)] = w * ws.a_t[(r, c)];
                }
            }
            // (W A)ᵀ(W A) over each row's structural dofs (upper triangle).
            let (p, q) = level.problem.objective_mut();
            let np = p.n();
            let (colptr, rowval, nzval) = p.parts_mut();
            for j in 0..nv {
                for idx in colptr[j]..colptr[j + 1] {
                    ws.p_dense[(rowval[idx], j)] = 0.0;
                }
            }
            for (i, r) in rows.clone().enumerate() {
                let dofs = &self.row_dofs[r];
                for (a, &dj) in dofs.iter().enumerate() {
                    let x = ws.wa[(i, dj)];
                    for &di in &dofs[..=a] {
                        ws.p_dense[(di, dj)] += ws.wa[(i, di)] * x;
                    }
                }
            }
            for j in 0..nv {
                for idx in colptr[j]..colptr[j + 1] {
                    nzval[idx] = ws.p_dense[(rowval[idx], j)];
                }
            }
            let reg = self.settings.qp_regularization;
            for j in nv..np {
                for idx in colptr[j]..colptr[j + 1] {
                    nzval[idx] = reg;
                }
            }
            q.iter_mut().for_each(|x| *x = 0.0);
            for (i, r) in rows.clone().enumerate() {
                let res = ws.weight[r] * (ws.bias[r] - ws.rate[r]);
                for c in 0..nv {
                    q[c] += ws.wa[(i, c)] * res;
                }
            }
            let ctx = self.qp_context(nc);
            let mut filler = level.problem.a_mut().filler();
            ctx.assemble(k, &mut filler, &mut b, &mut cones);
            debug_assert!(filler.complete());
        }
        let ok = self.solve_assembled(&mut level, k, b, cones, t0).is_solved();
        if ok {
            let ws = &mut self.ws;
            ws.qdd.as_mut_slice().copy_from_slice(&level.x[..nv]);
            ws.sol.as_mut_slice()[..nu + 3 * nc].copy_from_slice(&level.x[nv..nv + nu + 3 * nc]);
            self.record_level_errors(k, nc);
        }
        self.structures[s].levels[k] = level;
        ok
    }
}

//! A dense primal-dual interior-point method for small conic problems in
//! Clarabel's standard form
//!
//! ```text
//!     min ½xᵀPx + qᵀx   s.t.   Ax + s = b,   s ∈ K = K_1 × … × K_p,
//! ```
//!
//! with K_i nonnegative orthants and second-order cones (in an SOC the first
//! entry bounds the norm of the rest), as one priority level of the conic
//! formulation is (n ≈ 45 variables, m ≈ 60-110 rows). Zero cones are not
//! supported here: [`DenseIpm::new`] returns [`UnsupportedProblem`], and
//! [`super::null_space::NullSpaceIpm`] removes equality rows before calling it.
//! The pieces are in the sibling files: A by cone blocks (`pattern`), the cone
//! algebra (`cones`), the dense linear algebra (`linalg`), settings and profile
//! (`settings`); this file is the method itself.
//!
//! # Method
//!
//! Mehrotra predictor-corrector with Nesterov-Todd scaling, started from the
//! least-squares point of CVXOPT's `coneqp` (no homogeneous embedding; primal
//! and dual infeasibility are detected from the iterates with Clarabel's
//! certificate tests, and anything else that does not converge ends as
//! [`SolveStatus::IterationLimit`] or [`SolveStatus::InsufficientProgress`]).
//! Each Newton step is solved through the normal equations
//!
//! ```text
//!     N Δx = r,   N = P + Aᵀ W⁻² A   (n × n, Cholesky),
//! ```
//!
//! not the (n + m) KKT system. Structure is what makes it cheap:
//!
//! * nonnegative rows contribute (z_i/s_i) a_i a_iᵀ over their nonzeros only
//!   (a torque-limit row is one diagonal entry);
//! * an SOC block A_b (d × c, c = the columns its rows touch) with the NT scaling
//!   W² = η²(2w̄w̄ᵀ − J), w̄ᵀJw̄ = 1, J = diag(1, −1, …, −1), has
//!   W⁻² = η⁻²(2uuᵀ − J) with u = Jw̄, so
//!   `A_bᵀW⁻²A_b = η⁻²(2aaᵀ − G_b)` with a = A_bᵀu and the J-Gram
//!   G_b = A_bᵀJA_b computed once per solve: per iteration O(d·c + c²) per cone.
//!
//! The rank-one form cancels where w̄ is large (an iterate near the cone's
//! boundary), so every normal-equation solve is refined against the exact
//! operator v ↦ Pv + Aᵀ(W⁻²(Av)) applied in factored form.
//!
//! Everything is sized in [`DenseIpm::new`] for one sparsity pattern and cone
//! layout; [`DenseIpm::solve`] allocates nothing.
//!
//! # Convergence (as Clarabel 0.11 tests it, without equilibration)
//!
//! Solved when `(gap_abs < tol_gap_abs or gap_rel < tol_gap_rel)`,
//! `‖Ax + s − b‖ / max(1, ‖b‖∞ + ‖x‖ + ‖s‖) < tol_feas` and
//! `‖Px + q + Aᵀz‖ / max(1, ‖q‖∞ + ‖x‖ + ‖z‖) < tol_feas`, with
//! gap_abs = |pcost − dcost|, gap_rel = gap_abs / max(1, min(|pcost|, |dcost|)),
//! pcost = ½xᵀPx + qᵀx and dcost = −½xᵀPx − bᵀz.

use super::cones::{apply_w2, apply_winv2, jordan_div, jordan_product, jordan_square, max_step, push_into_cone, scale, scale_inv, shift_into_cone, soc_jnorm, soc_scale};
use super::linalg::{chol_solve, cholesky_upper, dot, norm2, sym_upper_mul, with_avx2};
use super::pattern::{Block, Kind, Pattern};
use super::settings::{Clock, DenseIpmProfile, DenseIpmSettings};
use crate::control::solver::problem::Cone;
use crate::control::solver::status::SolveStatus;
use crate::error::UnsupportedProblem;

/// A dense interior-point solver for one fixed sparsity pattern and cone layout.
#[derive(Clone, Debug)]
pub(in crate::control::solver) struct DenseIpm {
    n: usize,
    m: usize,
    /// The pattern, cone layout and A's values (fixed during a solve but for the η's).
    pat: Pattern,
    /// Scratch of the largest SOC block's column count.
    loc: Vec<f64>,
    /// Degree of K: rows of nonnegative cones plus the number of SOCs.
    degree: f64,
    /// Entries of A.
    a_nnz: usize,
    p_colptr: Vec<usize>,
    p_rowval: Vec<usize>,
    /// A by rows: CSC slot of each entry.
    row_slot: Vec<usize>,
    /// For every CSC slot of A: its index in `soc_a`, or `usize::MAX` (a nonnegative row).
    slot_local: Vec<usize>,
    soc_g: Vec<f64>,
    /// Per SOC, A_bᵀu (length ncols, at `cols_start`).
    soc_au: Vec<f64>,
    // Iterates and work vectors.
    x: Vec<f64>,
    s: Vec<f64>,
    z: Vec<f64>,
    /// NT scaling point: w̄ per SOC, sqrt(s/z) per nonnegative row.
    w: Vec<f64>,
    lambda: Vec<f64>,
    /// The last iterate that met the reduced tolerances (restored when a later one fails).
    x_prev: Vec<f64>,
    s_prev: Vec<f64>,
    z_prev: Vec<f64>,
    rx: Vec<f64>,
    rz: Vec<f64>,
    dx: Vec<f64>,
    ds: Vec<f64>,
    dz: Vec<f64>,
    dx_aff: Vec<f64>,
    ds_aff: Vec<f64>,
    dz_aff: Vec<f64>,
    rhs_s: Vec<f64>,
    tm: Vec<f64>,
    tm2: Vec<f64>,
    tm3: Vec<f64>,
    adx: Vec<f64>,
    tn: Vec<f64>,
    tn2: Vec<f64>,
    tn3: Vec<f64>,
    px: Vec<f64>,
    /// Upper triangle of N (n × n, row-major) and its Cholesky factor U (N = UᵀU).
    nmat: Vec<f64>,
    chol: Vec<f64>,
    iterations: u32,
    /// Cholesky factorizations of the last solve (more than iterations + 1 when N needed more regularization).
    factorizations: u32,
    status: SolveStatus,
    objective: f64,
    profile: DenseIpmProfile,
    /// The last solve succeeded: x, z hold its solution (a warm start may use them).
    warm: bool,
    /// The start point was set (false: N did not factor at the cold start).
    started: bool,
}

impl DenseIpm {
    /// A solver for the pattern of `A` (m × n, CSC `a_colptr`, `a_rowval`), of `P`
    /// (n × n upper triangle, CSC; pass `colptr = [0; n+1]` for P = 0) and the cones
    /// in row order, all consistent (a validated [`crate::control::solver::Problem`]'s,
    /// or the null-space reduction's). Fails on zero cones.
    pub(super) fn new(
        n: usize,
        m: usize,
        p_colptr: &[usize],
        p_rowval: &[usize],
        a_colptr: &[usize],
        a_rowval: &[usize],
        cones: &[Cone],
    ) -> Result<DenseIpm, UnsupportedProblem> {
        debug_assert!(a_colptr.len() == n + 1 && p_colptr.len() == n + 1);
        let mut blocks = Vec::with_capacity(cones.len());
        let mut row = 0;
        let mut degree = 0.0;
        for c in cones {
            let (kind, dim) = match *c {
                Cone::Zero(k) if k > 0 => {
                    return Err(UnsupportedProblem { backend: "dense IPM", reason: format!("zero cone of {k} rows (equality rows are not supported)") })
                }
                Cone::Zero(_) => continue,
                Cone::Nonneg(k) => (Kind::Nonneg, k),
                Cone::Soc(k) => (Kind::Soc, k),
            };
            if dim == 0 {
                continue;
            }
            degree += if kind == Kind::Nonneg { dim as f64 } else { 1.0 };
            blocks.push(Block { kind, start: row, dim, cols_start: 0, ncols: 0, a_off: 0, g_off: 0, eta: 1.0 });
            row += dim;
        }
        debug_assert_eq!(row, m, "the cones cover A's rows");
        // Rows of A.
        let nnz = a_rowval.len();
        let mut row_count = vec![0usize; m + 1];
        for &r in a_rowval {
            row_count[r + 1] += 1;
        }
        for r in 0..m {
            row_count[r + 1] += row_count[r];
        }
        let row_ptr = row_count.clone();
        let mut next = row_count;
        let mut row_col = vec![0usize; nnz];
        let mut row_slot = vec![0usize; nnz];
        for c in 0..n {
            for k in a_colptr[c]..a_colptr[c + 1] {
                let r = a_rowval[k];
                row_col[next[r]] = c;
                row_slot[next[r]] = k;
                next[r] += 1;
            }
        }
        // SOC blocks: their columns and local dense storage.
        let mut soc_cols = Vec::new();
        let mut slot_local = vec![usize::MAX; nnz];
        let (mut a_len, mut g_len) = (0, 0);
        let mut mark = vec![usize::MAX; n];
        for (bi, b) in blocks.iter_mut().enumerate() {
            if b.kind != Kind::Soc {
                continue;
            }
            b.cols_start = soc_cols.len();
            for r in b.start..b.start + b.dim {
                for &c in &row_col[row_ptr[r]..row_ptr[r + 1]] {
                    if mark[c] != bi {
                        mark[c] = bi;
                        soc_cols.push(c);
                    }
                }
            }
            soc_cols[b.cols_start..].sort_unstable();
            b.ncols = soc_cols.len() - b.cols_start;
            b.a_off = a_len;
            b.g_off = g_len;
            a_len += b.dim * b.ncols;
            g_len += b.ncols * b.ncols;
            let cols = &soc_cols[b.cols_start..];
            for r in b.start..b.start + b.dim {
                for e in row_ptr[r]..row_ptr[r + 1] {
                    let j = cols.binary_search(&row_col[e]).unwrap_or(0);
                    slot_local[row_slot[e]] = b.a_off + (r - b.start) * b.ncols + j;
                }
            }
        }
        let ncols_total = soc_cols.len();
        let row_contiguous: Vec<bool> = (0..m)
            .map(|r| {
                let cols = &row_col[row_ptr[r]..row_ptr[r + 1]];
                !cols.is_empty() && cols.windows(2).all(|w| w[1] == w[0] + 1)
            })
            .collect();
        let max_cols = blocks.iter().map(|b| b.ncols).max().unwrap_or(0);
        Ok(DenseIpm {
            n,
            m,
            pat: Pattern { blocks, row_contiguous, row_ptr, row_col, row_val: vec![0.0; nnz], soc_cols, soc_a: vec![0.0; a_len] },
            loc: vec![0.0; max_cols],
            degree,
            a_nnz: a_rowval.len(),
            p_colptr: p_colptr.to_vec(),
            p_rowval: p_rowval.to_vec(),
            row_slot,
            slot_local,
            soc_g: vec![0.0; g_len],
            soc_au: vec![0.0; ncols_total],
            x: vec![0.0; n],
            s: vec![0.0; m],
            z: vec![0.0; m],
            w: vec![0.0; m],
            lambda: vec![0.0; m],
            x_prev: vec![0.0; n],
            s_prev: vec![0.0; m],
            z_prev: vec![0.0; m],
            rx: vec![0.0; n],
            rz: vec![0.0; m],
            dx: vec![0.0; n],
            ds: vec![0.0; m],
            dz: vec![0.0; m],
            dx_aff: vec![0.0; n],
            ds_aff: vec![0.0; m],
            dz_aff: vec![0.0; m],
            rhs_s: vec![0.0; m],
            tm: vec![0.0; m],
            tm2: vec![0.0; m],
            tm3: vec![0.0; m],
            adx: vec![0.0; m],
            tn: vec![0.0; n],
            tn2: vec![0.0; n],
            tn3: vec![0.0; n],
            px: vec![0.0; n],
            nmat: vec![0.0; n * n],
            chol: vec![0.0; n * n],
            iterations: 0,
            factorizations: 0,
            status: SolveStatus::NotRun,
            objective: f64::NAN,
            profile: DenseIpmProfile::default(),
            warm: false,
            started: false,
        })
    }

    /// Primal solution x of the last solve (n); meaningful when the status is solved.
    pub(super) fn x(&self) -> &[f64] {
        &self.x
    }
    /// Newton steps of the last solve.
    pub(super) fn iterations(&self) -> u32 {
        self.iterations
    }
    /// Cholesky factorizations of the last solve (iterations + 1 unless N needed more regularization).
    pub(super) fn factorizations(&self) -> u32 {
        self.factorizations
    }
    /// Counters and (with [`DenseIpmSettings::profile`]) times since the last [`DenseIpm::reset_profile`].
    pub(super) fn profile(&self) -> &DenseIpmProfile {
        &self.profile
    }
    pub(super) fn reset_profile(&mut self) {
        self.profile = DenseIpmProfile::default();
    }
    /// The x a warm start begins from (the last solution); [`super::null_space`] maps it
    /// into the next step's basis. Only used when the last solve succeeded.
    pub(super) fn warm_x_mut(&mut self) -> &mut [f64] {
        &mut self.x
    }
    /// Adds time spent preparing this solver's data (e.g. a null-space reduction) to `load`.
    pub(super) fn add_load_time(&mut self, seconds: f64) {
        self.profile.load += seconds;
    }

    /// Solves with the given values of P (upper triangle, in the pattern's slot
    /// order), q, A (slot order) and b, which must be finite and of the pattern's
    /// lengths (checked once by the caller: a validated problem's [`Finite`](crate::control::solver::Finite),
    /// or the null-space reduction's check of its reduced data). Never panics on
    /// the values, and no non-finite x is ever reported as solved.
    pub(super) fn solve(&mut self, p_nzval: &[f64], q: &[f64], a_nzval: &[f64], b: &[f64], settings: &DenseIpmSettings) -> SolveStatus {
        debug_assert!(p_nzval.len() == self.p_rowval.len() && q.len() == self.n && a_nzval.len() == self.a_nnz && b.len() == self.m);
        self.begin_solve();
        self.status = solve_inner(self, p_nzval, q, a_nzval, b, settings);
        self.end_solve()
    }

    /// What a solve of non-finite data ends in (a solve that stops at the data
    /// check): [`SolveStatus::NonFiniteData`], and no warm start from it.
    pub(super) fn reject_non_finite(&mut self) -> SolveStatus {
        self.begin_solve();
        self.status = SolveStatus::NonFiniteData;
        self.end_solve()
    }

    fn begin_solve(&mut self) {
        self.iterations = 0;
        self.factorizations = 0;
        self.objective = f64::NAN;
        self.profile.solves += 1;
    }

    fn end_solve(&mut self) -> SolveStatus {
        self.profile.iterations += self.iterations as u64;
        if self.status.is_solved() && !self.x.iter().all(|v| v.is_finite()) {
            self.status = SolveStatus::NonFiniteSolution;
        }
        self.warm = self.status.is_solved();
        self.status
    }

    #[inline(always)]
    fn solve_inner(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus {
        let (n, m) = (self.n, self.m);
        let mut clk = Clock::new(st.profile);
        self.load(a);
        self.profile.load += clk.lap();
        let norm_b = b.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        let norm_q = q.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));

        if st.warm_start > 0.0 && self.warm {
            // The last solution, its s made consistent with the new data, s and z
            // pushed off the cones' boundaries.
            self.pat.a_mul(&self.x, &mut self.tm, &mut self.loc);
            for i in 0..m {
                self.s[i] = b[i] - self.tm[i];
            }
            // z a tenth as far as s: the new data moves the slacks (s = b − Ax changes
            // with b and A), while the multipliers change little from step to step
            // (fewer iterations than pushing both by κ: docs/performance.md).
            push_into_cone(&self.pat.blocks, &mut self.s, st.warm_start, &mut self.tm2);
            push_into_cone(&self.pat.blocks, &mut self.z, DUAL_PUSH * st.warm_start, &mut self.tm2);
            self.started = true;
            self.profile.start += clk.lap();
        } else {
            self.cold_start(p, q, b, st, &mut clk);
        }
        if !self.started {
            return SolveStatus::NumericalError;
        }

        let mut stalls = 0;
        // Whether x_prev, s_prev, z_prev hold an iterate that met the reduced tolerances.
        let mut have_almost = false;
        // A failure after an almost-solved iterate ends there (as Clarabel, which restores
        // its previous iterate on a numerical failure or insufficient progress).
        macro_rules! fail {
            ($almost:expr, $status:expr) => {{
                if $almost {
                    return SolveStatus::AlmostSolved;
                }
                if have_almost {
                    self.x.copy_from_slice(&self.x_prev);
                    self.s.copy_from_slice(&self.s_prev);
                    self.z.copy_from_slice(&self.z_prev);
                    return SolveStatus::AlmostSolved;
                }
                return $status;
            }};
        }
        loop {
            // Residuals rx = Px + q + Aᵀz, rz = Ax + s − b.
            sym_upper_mul(&self.p_colptr, &self.p_rowval, p, &self.x, &mut self.px);
            for i in 0..n {
                self.rx[i] = self.px[i] + q[i];
            }
            self.pat.a_t_mul_add(&self.z, 1.0, &mut self.rx, &mut self.loc);
            self.pat.a_mul(&self.x, &mut self.tm, &mut self.loc);
            for i in 0..m {
                self.rz[i] = self.tm[i] + self.s[i] - b[i];
            }
            let xpx = dot(&self.x, &self.px);
            let qx = dot(q, &self.x);
            let bz = dot(b, &self.z);
            let pcost = 0.5 * xpx + qx;
            let dcost = -0.5 * xpx - bz;
            self.objective = pcost;
            let (nx, ns, nz) = (norm2(&self.x), norm2(&self.s), norm2(&self.z));
            let res_p = norm2(&self.rz) / (norm_b + nx + ns).max(1.0);
            let res_d = norm2(&self.rx) / (norm_q + nx + nz).max(1.0);
            let gap_abs = (pcost - dcost).abs();
            let gap_rel = gap_abs / pcost.abs().min(dcost.abs()).max(1.0);
            if !(res_p.is_finite() && res_d.is_finite() && gap_abs.is_finite()) {
                fail!(false, SolveStatus::NumericalError);
            }
            if st.trace {
                let (ri, rv) = self.rx.iter().enumerate().fold((0, 0.0f64), |a, (i, v)| if v.abs() > a.1 { (i, v.abs()) } else { a });
                eprintln!("      max |rx| = {rv:.2e} at {ri} (x {:.3e}); |rz|max {:.2e}; ‖z‖ {nz:.2e} ‖x‖ {nx:.2e}", self.x[ri], self.rz.iter().fold(0.0f64, |a, v| a.max(v.abs())));
                eprintln!("it {:2} pcost {pcost:+.9e} dcost {dcost:+.9e} gap {gap_abs:.2e} rel {gap_rel:.2e} res_p {res_p:.2e} res_d {res_d:.2e}", self.iterations);
            }
            let gap_ok = |tol_abs: f64, tol_rel: f64| gap_abs < tol_abs || gap_rel < tol_rel;
            if gap_ok(st.tol_gap_abs, st.tol_gap_rel) && res_p < st.tol_feas && res_d < st.tol_feas {
                return SolveStatus::Solved;
            }
            // Infeasibility certificates, as Clarabel tests them.
            if bz < -st.tol_infeas_abs {
                // ‖Aᵀz‖ = ‖rx − Px − q‖
                let mut r = 0.0;
                for i in 0..n {
                    r += (self.rx[i] - self.px[i] - q[i]).powi(2);
                }
                if r.sqrt() / nz.max(1.0) < -st.tol_infeas_rel * bz {
                    return SolveStatus::Infeasible;
                }
            }
            if qx < -st.tol_infeas_abs {
                // ‖Px‖ and ‖Ax + s‖ = ‖rz + b‖
                let mut r = 0.0;
                for i in 0..m {
                    r += (self.rz[i] + b[i]).powi(2);
                }
                let px = norm2(&self.px) / nx.max(1.0);
                let axs = r.sqrt() / (nx + ns).max(1.0);
                if px.max(axs) < -st.tol_infeas_rel * qx {
                    return SolveStatus::Unbounded;
                }
            }
            let almost = gap_ok(st.reduced_tol_gap, st.reduced_tol_gap) && res_p < st.reduced_tol_feas && res_d < st.reduced_tol_feas;
            if almost {
                self.x_prev.copy_from_slice(&self.x);
                self.s_prev.copy_from_slice(&self.s);
                self.z_prev.copy_from_slice(&self.z);
                have_almost = true;
                // The gap is pcost − dcost = sᵀz + xᵀrx − zᵀrz: once sᵀz is a hundredth of it,
                // what is left is the residual part, which the Newton directions no longer
                // reduce here (N's condition grows like 1/μ and the iterates then degrade);
                // seen on closed-loop kick and jump problems (tests/fixtures/dense_closed_loop).
                if dot(&self.s, &self.z) < 1e-2 * gap_abs {
                    return SolveStatus::AlmostSolved;
                }
            }
            if stalls >= 3 {
                fail!(almost, SolveStatus::InsufficientProgress);
            }
            if self.iterations >= st.max_iter {
                fail!(almost, SolveStatus::IterationLimit);
            }
            self.iterations += 1;
            let res_max = self.rx.iter().chain(&self.rz).fold(0.0f64, |acc, v| acc.max(v.abs()));
            self.profile.residuals += clk.lap();

            // NT scaling, λ = W z, N = P + AᵀW⁻²A.
            if !self.compute_scaling() {
                if st.trace {
                    eprintln!("scaling failed");
                }
                fail!(almost, SolveStatus::NumericalError);
            }
            let mu = dot(&self.s, &self.z) / self.degree.max(1.0);
            self.profile.scaling += clk.lap();
            // Newton directions are refined until their residuals are far below what
            // the convergence tests resolve, or (adaptive) a small fraction of what the
            // step is to remove.
            let floor = 1e-5 * st.tol_feas.min(st.tol_gap_rel) * (norm_b + norm_q + nx + ns + nz).max(1.0);
            let ref_tol = if st.adaptive_refinement { floor.max(1e-3 * (res_max + mu)) } else { floor };
            if !self.factor(p, st, &mut clk) {
                if st.trace {
                    eprintln!("factorization failed");
                }
                fail!(almost, SolveStatus::NumericalError);
            }
            // Predictor: d_s = −λ∘λ, full residuals.
            jordan_square(&self.pat.blocks, &self.lambda, &mut self.rhs_s);
            self.rhs_s.iter_mut().for_each(|v| *v = -*v);
            // The predictor only sets the step length, σ and the second-order term: it
            // is not refined, nor are its residuals computed (the corrector, which takes
            // the step, is); this saves time without changing the iteration counts on
            // the recorded sequences and in every dense test (docs/performance.md).
            self.newton(p, 1.0, None, st, &mut clk);
            std::mem::swap(&mut self.dx, &mut self.dx_aff);
            std::mem::swap(&mut self.ds, &mut self.ds_aff);
            std::mem::swap(&mut self.dz, &mut self.dz_aff);
            let alpha_aff = max_step(&self.pat.blocks, &self.s, &self.ds_aff).min(max_step(&self.pat.blocks, &self.z, &self.dz_aff)).min(1.0);
            let sigma = (1.0 - alpha_aff).clamp(0.0, 1.0).powi(3);
            // Corrector: d_s = −λ∘λ − (W⁻¹Δs_a)∘(WΔz_a) + σμe, residuals scaled by 1 − σ.
            self.tm.copy_from_slice(&self.ds_aff);
            scale_inv(&self.pat.blocks, &self.w, &mut self.tm);
            self.tm2.copy_from_slice(&self.dz_aff);
            scale(&self.pat.blocks, &self.w, &mut self.tm2);
            jordan_product(&self.pat.blocks, &self.tm, &self.tm2, &mut self.rhs_s);
            jordan_square(&self.pat.blocks, &self.lambda, &mut self.tm);
            for i in 0..m {
                self.rhs_s[i] = -self.tm[i] - self.rhs_s[i];
            }
            for blk in &self.pat.blocks {
                match blk.kind {
                    Kind::Nonneg => self.rhs_s[blk.start..blk.start + blk.dim].iter_mut().for_each(|v| *v += sigma * mu),
                    Kind::Soc => self.rhs_s[blk.start] += sigma * mu,
                }
            }
            self.profile.step += clk.lap();
            self.newton(p, 1.0 - sigma, Some(ref_tol), st, &mut clk);
            let alpha_max = max_step(&self.pat.blocks, &self.s, &self.ds).min(max_step(&self.pat.blocks, &self.z, &self.dz));
            let frac = st.step_fraction;
            let alpha = (frac * alpha_max).min(1.0);
            if !(alpha.is_finite() && alpha >= 0.0) {
                fail!(almost, SolveStatus::NumericalError);
            }
            if st.trace {
                eprintln!("      mu {mu:.2e} alpha_aff {alpha_aff:.3e} sigma {sigma:.2e} alpha {alpha:.3e} ref_tol {ref_tol:.1e}");
            }
            stalls = if alpha < 1e-8 { stalls + 1 } else { 0 };
            for i in 0..n {
                self.x[i] += alpha * self.dx[i];
            }
            for i in 0..m {
                self.s[i] += alpha * self.ds[i];
                self.z[i] += alpha * self.dz[i];
            }
            self.profile.step += clk.lap();
        }
    }

    /// The cold start: [P Aᵀ; A −I][x; z] = [−q; b], s = b − Ax, z = Ax − b (CVXOPT's
    /// coneqp), each shifted into the interior of K. Sets `started` (false: N did not factor).
    #[inline(always)]
    fn cold_start(&mut self, p: &[f64], q: &[f64], b: &[f64], st: &DenseIpmSettings, clk: &mut Clock) {
        let (n, m) = (self.n, self.m);
        self.set_identity_scaling();
        self.started = self.factor(p, st, clk);
        if !self.started {
            return;
        }
        for i in 0..n {
            self.tn[i] = -q[i];
        }
        self.pat.a_t_mul_add(b, 1.0, &mut self.tn, &mut self.loc);
        self.solve_normal(p, st);
        self.x.copy_from_slice(&self.dx);
        self.pat.a_mul(&self.x, &mut self.tm, &mut self.loc);
        for i in 0..m {
            self.s[i] = b[i] - self.tm[i];
            self.z[i] = -self.s[i];
        }
        shift_into_cone(&self.pat.blocks, &mut self.s);
        shift_into_cone(&self.pat.blocks, &mut self.z);
        self.profile.start += clk.lap();
    }

    /// Copies A's values into the row-ordered and the dense SOC storage, and forms
    /// each SOC's J-Gram G_b = A_bᵀJA_b (upper triangle).
    #[inline(always)]
    fn load(&mut self, a: &[f64]) {
        for (v, &k) in self.pat.row_val.iter_mut().zip(&self.row_slot) {
            *v = a[k];
        }
        for (k, &l) in self.slot_local.iter().enumerate() {
            if l != usize::MAX {
                self.pat.soc_a[l] = a[k];
            }
        }
        for blk in &self.pat.blocks {
            if blk.kind != Kind::Soc {
                continue;
            }
            let c = blk.ncols;
            let g = &mut self.soc_g[blk.g_off..blk.g_off + c * c];
            g.fill(0.0);
            // Four rows per pass over G's upper triangle (G stays in cache, but its
            // loads and stores are then a quarter of the rank-one updates').
            let quads = blk.dim / 4;
            for q in 0..quads {
                let row = |r: usize| &self.pat.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c];
                let r = 4 * q;
                let (a0, a1, a2, a3) = (row(r), row(r + 1), row(r + 2), row(r + 3));
                let s0 = if r == 0 { 1.0 } else { -1.0 };
                for i in 0..c {
                    let (v0, v1, v2, v3) = (s0 * a0[i], -a1[i], -a2[i], -a3[i]);
                    if v0 == 0.0 && v1 == 0.0 && v2 == 0.0 && v3 == 0.0 {
                        continue;
                    }
                    let gi = &mut g[i * c + i..(i + 1) * c];
                    for (j, gij) in gi.iter_mut().enumerate() {
                        let j = i + j;
                        *gij += v0 * a0[j] + v1 * a1[j] + v2 * a2[j] + v3 * a3[j];
                    }
                }
            }
            for r in 4 * quads..blk.dim {
                let ar = &self.pat.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c];
                let sign = if r == 0 { 1.0 } else { -1.0 };
                for i in 0..c {
                    let v = sign * ar[i];
                    if v == 0.0 {
                        continue;
                    }
                    for (gij, &aj) in g[i * c + i..(i + 1) * c].iter_mut().zip(&ar[i..]) {
                        *gij += v * aj;
                    }
                }
            }
        }
    }

    /// W = I (w̄ = e, η = 1), so that N = P + AᵀA.
    #[inline(always)]
    fn set_identity_scaling(&mut self) {
        for blk in &mut self.pat.blocks {
            blk.eta = 1.0;
            let w = &mut self.w[blk.start..blk.start + blk.dim];
            match blk.kind {
                Kind::Nonneg => w.fill(1.0),
                Kind::Soc => {
                    w.fill(0.0);
                    w[0] = 1.0;
                }
            }
        }
    }

    /// NT scaling of (s, z) per cone and λ = W z. False if an iterate is not interior.
    #[inline(always)]
    fn compute_scaling(&mut self) -> bool {
        for blk in &mut self.pat.blocks {
            let r = blk.start..blk.start + blk.dim;
            let (s, z) = (&self.s[r.clone()], &self.z[r.clone()]);
            let (w, l) = (&mut self.w[r.clone()], &mut self.lambda[r]);
            match blk.kind {
                Kind::Nonneg => {
                    for i in 0..blk.dim {
                        if !(s[i] > 0.0 && z[i] > 0.0) {
                            return false;
                        }
                        w[i] = (s[i] / z[i]).sqrt();
                        l[i] = (s[i] * z[i]).sqrt();
                    }
                }
                Kind::Soc => {
                    let sn = soc_jnorm(s);
                    let zn = soc_jnorm(z);
                    if !(sn > 0.0 && zn > 0.0 && s[0] > 0.0 && z[0] > 0.0) {
                        return false;
                    }
                    // s̄ = s/‖s‖_J, z̄ = z/‖z‖_J, γ = sqrt((1 + s̄ᵀz̄)/2), w̄ = (s̄ + Jz̄)/(2γ):
                    // then W²z = s with W² = η²(2w̄w̄ᵀ − J), η = sqrt(‖s‖_J/‖z‖_J).
                    let szbar = dot(s, z) / (sn * zn);
                    let gamma = ((1.0 + szbar) * 0.5).sqrt();
                    w[0] = (s[0] / sn + z[0] / zn) / (2.0 * gamma);
                    for i in 1..blk.dim {
                        w[i] = (s[i] / sn - z[i] / zn) / (2.0 * gamma);
                    }
                    blk.eta = (sn / zn).sqrt();
                    if !(blk.eta.is_finite() && blk.eta > 0.0 && w.iter().all(|v| v.is_finite())) {
                        return false;
                    }
                    l.copy_from_slice(z);
                    soc_scale(blk.eta, w, l);
                }
            }
        }
        true
    }

    /// Assembles N = P + AᵀW⁻²A (upper triangle) with the current scaling and factors it.
    #[inline(always)]
    fn factor(&mut self, p: &[f64], st: &DenseIpmSettings, clk: &mut Clock) -> bool {
        let n = self.n;
        let nm = &mut self.nmat;
        nm.fill(0.0);
        for c in 0..n {
            for k in self.p_colptr[c]..self.p_colptr[c + 1] {
                nm[self.p_rowval[k] * n + c] += p[k];
            }
        }
        for blk in &self.pat.blocks {
            match blk.kind {
                Kind::Nonneg => {
                    let end = blk.start + blk.dim;
                    let mut r = blk.start;
                    while r < end {
                        let d = 1.0 / (self.w[r] * self.w[r]);
                        let (lo, hi) = (self.pat.row_ptr[r], self.pat.row_ptr[r + 1]);
                        r += 1;
                        if let Some(c0) = self.pat.dense_quad(r - 1, end) {
                            // Four dense rows over the same columns (the null-space reduction's
                            // A_I Z): each entry of N takes their four terms in row order in one
                            // pass, the roundings of four passes of one row each.
                            let (len, rows) = (hi - lo, [r - 1, r, r + 1, r + 2]);
                            let dq = rows.map(|k| 1.0 / (self.w[k] * self.w[k]));
                            let [v0, v1, v2, v3] = rows.map(|k| &self.pat.row_val[self.pat.row_ptr[k]..self.pat.row_ptr[k] + len]);
                            for i in 0..len {
                                let f = [dq[0] * v0[i], dq[1] * v1[i], dq[2] * v2[i], dq[3] * v3[i]];
                                let c1 = c0 + i;
                                let o = &mut nm[c1 * n + c1..c1 * n + c0 + len];
                                let (w0, w1, w2, w3) = (&v0[i..], &v1[i..len], &v2[i..len], &v3[i..len]);
                                for j in 0..o.len() {
                                    let mut t = o[j];
                                    t += f[0] * w0[j];
                                    t += f[1] * w1[j];
                                    t += f[2] * w2[j];
                                    t += f[3] * w3[j];
                                    o[j] = t;
                                }
                            }
                            r += 3;
                            continue;
                        }
                        if self.pat.row_contiguous[r - 1] {
                            // A dense row: each of its entries adds a contiguous stretch of N's row.
                            let (c0, vals) = (self.pat.row_col[lo], &self.pat.row_val[lo..hi]);
                            for (i, &a1) in vals.iter().enumerate() {
                                let (c1, v1) = (c0 + i, d * a1);
                                for (o, &v2) in nm[c1 * n + c1..c1 * n + c0 + vals.len()].iter_mut().zip(&vals[i..]) {
                                    *o += v1 * v2;
                                }
                            }
                            continue;
                        }
                        // A row's columns are in increasing order: the pairs (e1, e2 ≥ e1) are the upper triangle.
                        for e1 in lo..hi {
                            let (c1, v1) = (self.pat.row_col[e1], d * self.pat.row_val[e1]);
                            let nrow = &mut nm[c1 * n..(c1 + 1) * n];
                            for (&c2, &v2) in self.pat.row_col[e1..hi].iter().zip(&self.pat.row_val[e1..hi]) {
                                nrow[c2] += v1 * v2;
                            }
                        }
                    }
                }
                Kind::Soc => {
                    // A_bᵀW⁻²A_b = η⁻²(2aaᵀ − G_b), a = A_bᵀJw̄.
                    let c = blk.ncols;
                    let wb = &self.w[blk.start..blk.start + blk.dim];
                    let au = &mut self.soc_au[blk.cols_start..blk.cols_start + c];
                    au.fill(0.0);
                    for r in 0..blk.dim {
                        let ur = if r == 0 { wb[0] } else { -wb[r] };
                        let ar = &self.pat.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c];
                        for (x, &aj) in au.iter_mut().zip(ar) {
                            *x += ur * aj;
                        }
                    }
                    let inv = 1.0 / (blk.eta * blk.eta);
                    let g = &self.soc_g[blk.g_off..blk.g_off + c * c];
                    let cols = &self.pat.soc_cols[blk.cols_start..blk.cols_start + c];
                    if c > 0 && cols[c - 1] - cols[0] == c - 1 {
                        // Columns c0..c0 + c (the error cone's, over every variable): slices.
                        let c0 = cols[0];
                        for i in 0..c {
                            let ai = 2.0 * au[i];
                            let row = &mut nm[(c0 + i) * n + c0 + i..(c0 + i) * n + c0 + c];
                            for ((o, &aj), &gij) in row.iter_mut().zip(&au[i..]).zip(&g[i * c + i..(i + 1) * c]) {
                                *o += inv * (ai * aj - gij);
                            }
                        }
                        continue;
                    }
                    for i in 0..c {
                        let row = cols[i] * n;
                        let ai = 2.0 * au[i];
                        for j in i..c {
                            nm[row + cols[j]] += inv * (ai * au[j] - g[i * c + j]);
                        }
                    }
                }
            }
        }
        let dmax = (0..n).fold(0.0f64, |acc, i| acc.max(nm[i * n + i].abs()));
        self.profile.form_n += clk.lap();
        if !dmax.is_finite() {
            return false;
        }
        // Regularization relative to each diagonal entry (scale-invariant; a multiple of the
        // largest one would swamp the small pivots of nearly free variables), with a tiny floor.
        let mut reg = st.regularization;
        for _ in 0..6 {
            self.factorizations += 1;
            if cholesky_upper(nm, &mut self.chol, n, reg, reg * reg * dmax) {
                self.profile.cholesky += clk.lap();
                return true;
            }
            reg = (reg * 1e3).max(1e-12);
        }
        self.profile.cholesky += clk.lap();
        false
    }

    /// dx = N⁻¹ tn, refined against the exact operator v ↦ Pv + Aᵀ(W⁻²(Av)).
    /// Uses tm, tn2, tn3 as scratch.
    #[inline(always)]
    fn solve_normal(&mut self, p: &[f64], st: &DenseIpmSettings) {
        let n = self.n;
        self.dx.copy_from_slice(&self.tn);
        chol_solve(&self.chol, n, &mut self.dx);
        self.profile.factor_solves += 1;
        let norm_rhs = self.tn.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        for _ in 0..st.refinement_steps {
            sym_upper_mul(&self.p_colptr, &self.p_rowval, p, &self.dx, &mut self.tn2);
            self.pat.a_mul(&self.dx, &mut self.tm, &mut self.loc);
            apply_winv2(&self.pat.blocks, &self.w, &mut self.tm);
            self.pat.a_t_mul_add(&self.tm, 1.0, &mut self.tn2, &mut self.loc);
            let mut rmax = 0.0f64;
            for i in 0..n {
                self.tn3[i] = self.tn[i] - self.tn2[i];
                rmax = rmax.max(self.tn3[i].abs());
            }
            if !(rmax > 1e-15 * norm_rhs) {
                break;
            }
            chol_solve(&self.chol, n, &mut self.tn3);
            self.profile.factor_solves += 1;
            self.profile.refinements += 1;
            for i in 0..n {
                self.dx[i] += self.tn3[i];
            }
        }
    }

    /// One Newton direction (dx, ds, dz) for
    /// PΔx + AᵀΔz = d_x = −f·rx, AΔx + Δs = −f·rz, λ∘(WΔz + W⁻¹Δs) = rhs_s.
    /// With t = −f·rz − W(λ⋄\rhs_s) this is the reduced KKT system
    /// [P Aᵀ; A −W²][Δx; Δz] = [d_x; t], solved through N Δx = d_x + AᵀW⁻²t,
    /// Δz = W⁻²(AΔx − t), then refined on the reduced KKT residuals: Δz's
    /// rounding error is amplified by W⁻² (huge along an active cone's boundary),
    /// and only a residual that contains W²Δz sees it. Finally Δs = −f·rz − AΔx.
    /// `tol`: refine until the residuals are below it (None: no refinement).
    #[inline(always)]
    fn newton(&mut self, p: &[f64], f: f64, tol: Option<f64>, st: &DenseIpmSettings, clk: &mut Clock) {
        let (n, m) = (self.n, self.m);
        self.tm.copy_from_slice(&self.rhs_s);
        jordan_div(&self.pat.blocks, &self.lambda, &mut self.tm);
        scale(&self.pat.blocks, &self.w, &mut self.tm);
        for i in 0..m {
            self.tm2[i] = -f * self.rz[i] - self.tm[i];
        }
        // Δx, Δz from (d_x, t); later from the residuals (r1, r2).
        for i in 0..n {
            self.tn3[i] = -f * self.rx[i];
        }
        self.tm3.copy_from_slice(&self.tm2);
        self.dx.fill(0.0);
        self.dz.fill(0.0);
        // A·Δx, accumulated with the corrections.
        self.adx.fill(0.0);
        for k in 0..=st.refinement_steps {
            // δx = N⁻¹(r1 + AᵀW⁻²r2), δz = W⁻²(Aδx − r2).
            self.tm.copy_from_slice(&self.tm3);
            apply_winv2(&self.pat.blocks, &self.w, &mut self.tm);
            self.tn.copy_from_slice(&self.tn3);
            self.pat.a_t_mul_add(&self.tm, 1.0, &mut self.tn, &mut self.loc);
            chol_solve(&self.chol, n, &mut self.tn);
            self.profile.factor_solves += 1;
            if k > 0 {
                self.profile.refinements += 1;
            }
            self.pat.a_mul(&self.tn, &mut self.tm, &mut self.loc);
            for i in 0..m {
                self.adx[i] += self.tm[i];
                self.tm[i] -= self.tm3[i];
            }
            apply_winv2(&self.pat.blocks, &self.w, &mut self.tm);
            for i in 0..n {
                self.dx[i] += self.tn[i];
            }
            for i in 0..m {
                self.dz[i] += self.tm[i];
            }
            if k == 0 {
                self.profile.solves_time += clk.lap();
            }
            let Some(tol) = tol.filter(|_| k < st.refinement_steps) else {
                break;
            };
            // r1 = d_x − PΔx − AᵀΔz, r2 = t − AΔx + W²Δz.
            sym_upper_mul(&self.p_colptr, &self.p_rowval, p, &self.dx, &mut self.tn3);
            for i in 0..n {
                self.tn3[i] = -f * self.rx[i] - self.tn3[i];
            }
            self.pat.a_t_mul_add(&self.dz, -1.0, &mut self.tn3, &mut self.loc);
            self.tm.copy_from_slice(&self.dz);
            apply_w2(&self.pat.blocks, &self.w, &mut self.tm);
            for i in 0..m {
                self.tm3[i] = self.tm2[i] - self.adx[i] + self.tm[i];
            }
            let r = self.tn3.iter().chain(&self.tm3).fold(0.0f64, |acc, v| acc.max(v.abs()));
            if !(r > tol) {
                break;
            }
        }
        for i in 0..m {
            self.ds[i] = -f * self.rz[i] - self.adx[i];
        }
        self.profile.refinement += clk.lap();
    }
}

with_avx2! {
    /// [`DenseIpm::solve_inner`], with everything it calls inlined: on x86-64 with AVX2
    /// the whole method runs 4 wide, with the same results (see [`with_avx2`]).
    fn solve_inner(ipm: &mut DenseIpm, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus => DenseIpm::solve_inner
}

/// The warm start pushes z off the cones' boundaries by this fraction of s's push.
const DUAL_PUSH: f64 = 0.1;

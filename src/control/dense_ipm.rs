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
//! supported here: [`DenseIpm::new`] returns [`Unsupported`], and
//! [`super::null_space::NullSpaceIpm`] removes equality rows before calling it.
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

use super::output::SolveStatus;
use super::solver::ConeJson;
use web_time::Instant;

/// Settings of [`DenseIpm`]; the defaults are Clarabel's (with the controller's tolerances).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseIpmSettings {
    /// Absolute duality-gap tolerance (objective units). Default 1e-7.
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance (dimensionless). Default 1e-7.
    pub tol_gap_rel: f64,
    /// Relative primal and dual residual tolerance (dimensionless). Default 1e-7.
    pub tol_feas: f64,
    /// Infeasibility certificate tolerances (absolute, relative), as Clarabel's. Default 1e-8, 1e-8.
    pub tol_infeas_abs: f64,
    pub tol_infeas_rel: f64,
    /// Reduced tolerances for [`SolveStatus::AlmostSolved`] at the iteration limit or a stall
    /// (gap absolute and relative, feasibility). Default 5e-5, 5e-5, 1e-4 (Clarabel's).
    pub reduced_tol_gap: f64,
    pub reduced_tol_feas: f64,
    /// Newton steps per solve. Default 100.
    pub max_iter: u32,
    /// Diagonal regularization of N relative to its largest diagonal entry (dimensionless);
    /// the refinement removes its effect. Default 1e-13.
    pub regularization: f64,
    /// Iterative-refinement steps per normal-equation solve (at most). Default 3.
    pub refinement_steps: u32,
    /// Fraction of the distance to the cone boundary a step may go. Default 0.99.
    pub step_fraction: f64,
    /// Refine a Newton direction only until its reduced-KKT residual is below
    /// `1e-3 · (‖r‖∞ + μ)` (an inexact Newton step: a small fraction of what the step
    /// is to remove, r the current primal and dual residuals, μ the complementarity),
    /// with the fixed floor of `refinement_steps`' tolerance below it. False refines
    /// every direction to that floor. Default true.
    pub adaptive_refinement: bool,
    /// Start from the previous solve's solution (x, z; s = b − Ax), each cone's s and z
    /// pushed into the interior by `warm_start` × its size (an SOC's at least the mean
    /// of the SOCs of its dimension, see `push_into_cone`), when the previous solve
    /// succeeded; 0 starts cold (the least-squares point) every time. Default 0.
    pub warm_start: f64,
    /// Accumulate [`DenseIpmProfile`] timers (a clock read per part and iteration). Default false.
    pub profile: bool,
    /// Debug aid: print each iteration's residuals, gap, μ and step to stderr. Default false.
    pub trace: bool,
}

/// Where a [`DenseIpm`]'s time goes, summed over solves since the last reset (seconds;
/// only with [`DenseIpmSettings::profile`], counters always).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DenseIpmProfile {
    pub solves: u64,
    pub iterations: u64,
    /// Normal-equation solves with N's factor (initial point, Newton directions, refinement).
    pub factor_solves: u64,
    /// Refinement corrections applied (each one factor solve plus products with A, Aᵀ).
    pub refinements: u64,
    /// Copying A into the solver's storage and the J-Grams A_bᵀJA_b.
    pub load: f64,
    /// Residuals and convergence tests.
    pub residuals: f64,
    /// NT scaling and λ.
    pub scaling: f64,
    /// Assembling N = P + AᵀW⁻²A.
    pub form_n: f64,
    /// Cholesky factorization of N.
    pub cholesky: f64,
    /// Newton directions: the first solve of each (right-hand side, factor solve, Δz).
    pub solves_time: f64,
    /// Iterative refinement of the directions.
    pub refinement: f64,
    /// Step lengths, the corrector's right-hand side and the update of the iterates.
    pub step: f64,
    /// The initial point (one factorization and solve).
    pub start: f64,
}

impl DenseIpmProfile {
    /// Adds another profile's counts and times.
    pub fn add(&mut self, o: &DenseIpmProfile) {
        self.solves += o.solves;
        self.iterations += o.iterations;
        self.factor_solves += o.factor_solves;
        self.refinements += o.refinements;
        self.load += o.load;
        self.residuals += o.residuals;
        self.scaling += o.scaling;
        self.form_n += o.form_n;
        self.cholesky += o.cholesky;
        self.solves_time += o.solves_time;
        self.refinement += o.refinement;
        self.step += o.step;
        self.start += o.start;
    }
}

/// A clock that is read only when profiling.
struct Clock {
    on: bool,
    last: Option<Instant>,
}

impl Clock {
    fn new(on: bool) -> Clock {
        Clock { on, last: if on { Some(Instant::now()) } else { None } }
    }
    /// Seconds since the last lap (0 when off).
    #[inline]
    fn lap(&mut self) -> f64 {
        if !self.on {
            return 0.0;
        }
        let now = Instant::now();
        let dt = self.last.map_or(0.0, |t| (now - t).as_secs_f64());
        self.last = Some(now);
        dt
    }
}

impl Default for DenseIpmSettings {
    fn default() -> Self {
        DenseIpmSettings {
            tol_gap_abs: 1e-7,
            tol_gap_rel: 1e-7,
            tol_feas: 1e-7,
            tol_infeas_abs: 1e-8,
            tol_infeas_rel: 1e-8,
            reduced_tol_gap: 5e-5,
            reduced_tol_feas: 1e-4,
            max_iter: 100,
            regularization: 1e-13,
            refinement_steps: 3,
            step_fraction: 0.99,
            adaptive_refinement: true,
            warm_start: 0.0,
            profile: false,
            trace: false,
        }
    }
}

/// The problem uses a cone [`DenseIpm`] does not handle (a zero cone), or its data are inconsistent.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unsupported(pub String);

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "dense IPM: {}", self.0)
    }
}

impl std::error::Error for Unsupported {}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Nonneg,
    Soc,
}

/// One cone of K: rows `start..start + dim`.
#[derive(Clone, Debug)]
struct Block {
    kind: Kind,
    start: usize,
    dim: usize,
    /// SOC: its columns are `soc_cols[cols]`, its dense rows `soc_a[a_off..a_off + dim·ncols]`
    /// (row-major), its J-Gram `soc_g[g_off..g_off + ncols²]` (upper triangle used).
    cols_start: usize,
    ncols: usize,
    a_off: usize,
    g_off: usize,
    /// NT scaling factor η of this SOC (1 for nonneg blocks).
    eta: f64,
}

/// A by cone block: nonnegative rows by rows (CSR), SOC blocks as dense d × c local matrices.
#[derive(Clone, Debug)]
struct Pattern {
    blocks: Vec<Block>,
    row_ptr: Vec<usize>,
    row_col: Vec<usize>,
    /// A's values in row order (refilled per solve; used for nonnegative rows).
    row_val: Vec<f64>,
    /// Per row: its columns are one contiguous range (a dense row; slices, not indices).
    row_contiguous: Vec<bool>,
    soc_cols: Vec<usize>,
    soc_a: Vec<f64>,
}

impl Pattern {
    /// y = A x, block by block (dense rows for the SOCs: contiguous dot products).
    fn a_mul(&self, x: &[f64], y: &mut [f64], loc: &mut [f64]) {
        for blk in &self.blocks {
            match blk.kind {
                Kind::Nonneg => {
                    for r in blk.start..blk.start + blk.dim {
                        let (lo, hi) = (self.row_ptr[r], self.row_ptr[r + 1]);
                        if self.row_contiguous[r] {
                            let c0 = self.row_col[lo];
                            y[r] = dot4(&self.row_val[lo..hi], &x[c0..c0 + hi - lo]);
                            continue;
                        }
                        let mut acc = 0.0;
                        for e in lo..hi {
                            acc += self.row_val[e] * x[self.row_col[e]];
                        }
                        y[r] = acc;
                    }
                }
                Kind::Soc => {
                    let c = blk.ncols;
                    let cols = &self.soc_cols[blk.cols_start..blk.cols_start + c];
                    let xl = &mut loc[..c];
                    for (v, &j) in xl.iter_mut().zip(cols) {
                        *v = x[j];
                    }
                    for r in 0..blk.dim {
                        y[blk.start + r] = dot4(&self.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c], xl);
                    }
                }
            }
        }
    }

    /// y += α Aᵀ v, block by block.
    fn a_t_mul_add(&self, v: &[f64], alpha: f64, y: &mut [f64], loc: &mut [f64]) {
        for blk in &self.blocks {
            match blk.kind {
                Kind::Nonneg => {
                    for r in blk.start..blk.start + blk.dim {
                        let vr = alpha * v[r];
                        if vr == 0.0 {
                            continue;
                        }
                        let (lo, hi) = (self.row_ptr[r], self.row_ptr[r + 1]);
                        if self.row_contiguous[r] {
                            let c0 = self.row_col[lo];
                            for (o, &a) in y[c0..c0 + hi - lo].iter_mut().zip(&self.row_val[lo..hi]) {
                                *o += a * vr;
                            }
                            continue;
                        }
                        for e in lo..hi {
                            y[self.row_col[e]] += self.row_val[e] * vr;
                        }
                    }
                }
                Kind::Soc => {
                    let c = blk.ncols;
                    let yl = &mut loc[..c];
                    yl.fill(0.0);
                    for r in 0..blk.dim {
                        let vr = v[blk.start + r];
                        if vr == 0.0 {
                            continue;
                        }
                        for (t, &aj) in yl.iter_mut().zip(&self.soc_a[blk.a_off + r * c..blk.a_off + (r + 1) * c]) {
                            *t += vr * aj;
                        }
                    }
                    for (&j, &t) in self.soc_cols[blk.cols_start..blk.cols_start + c].iter().zip(yl.iter()) {
                        y[j] += alpha * t;
                    }
                }
            }
        }
    }
}

/// Dot product with four accumulators (lets the compiler use SIMD without reassociating).
#[inline]
pub(crate) fn dot4(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let chunks = n / 4;
    for k in 0..chunks {
        let i = 4 * k;
        acc[0] += a[i] * b[i];
        acc[1] += a[i + 1] * b[i + 1];
        acc[2] += a[i + 2] * b[i + 2];
        acc[3] += a[i + 3] * b[i + 3];
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for i in 4 * chunks..n {
        s += a[i] * b[i];
    }
    s
}

/// A dense interior-point solver for one fixed sparsity pattern and cone layout.
#[derive(Clone, Debug)]
pub struct DenseIpm {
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
    /// in row order. Fails on zero cones, on dimensions that do not add up, and on
    /// entries of P below the diagonal.
    pub fn new(
        n: usize,
        m: usize,
        p_colptr: &[usize],
        p_rowval: &[usize],
        a_colptr: &[usize],
        a_rowval: &[usize],
        cones: &[ConeJson],
    ) -> Result<DenseIpm, Unsupported> {
        let bad = |msg: String| Err(Unsupported(msg));
        if a_colptr.len() != n + 1 || p_colptr.len() != n + 1 {
            return bad(format!("column pointers must have n + 1 = {} entries", n + 1));
        }
        let check_csc = |colptr: &[usize], rowval: &[usize], rows: usize, upper: bool| -> bool {
            colptr[0] == 0
                && colptr.windows(2).all(|w| w[0] <= w[1])
                && colptr[n] == rowval.len()
                && (0..n).all(|c| rowval[colptr[c]..colptr[c + 1]].iter().all(|&r| r < rows && (!upper || r <= c)))
        };
        if !check_csc(a_colptr, a_rowval, m, false) {
            return bad("A: inconsistent CSC pattern".into());
        }
        if !check_csc(p_colptr, p_rowval, n, true) {
            return bad("P: inconsistent CSC pattern or entries below the diagonal".into());
        }
        let mut blocks = Vec::with_capacity(cones.len());
        let mut row = 0;
        let mut degree = 0.0;
        for c in cones {
            let (kind, dim) = match *c {
                ConeJson::Zero(k) if k > 0 => return bad(format!("zero cone of {k} rows (equality rows are not supported)")),
                ConeJson::Zero(_) => continue,
                ConeJson::Nonneg(k) => (Kind::Nonneg, k),
                ConeJson::Soc(k) => (Kind::Soc, k),
            };
            if dim == 0 {
                continue;
            }
            degree += if kind == Kind::Nonneg { dim as f64 } else { 1.0 };
            blocks.push(Block { kind, start: row, dim, cols_start: 0, ncols: 0, a_off: 0, g_off: 0, eta: 1.0 });
            row += dim;
        }
        if row != m {
            return bad(format!("cones cover {row} rows, A has {m}"));
        }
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

    /// Number of variables n.
    pub fn nvars(&self) -> usize {
        self.n
    }
    /// Number of rows m.
    pub fn nrows(&self) -> usize {
        self.m
    }
    /// Primal solution x of the last solve (n); meaningful when the status is solved.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Slacks s of the last solve (m).
    pub fn s(&self) -> &[f64] {
        &self.s
    }
    /// Dual variables z of the last solve (m).
    pub fn z(&self) -> &[f64] {
        &self.z
    }
    /// Newton steps of the last solve.
    pub fn iterations(&self) -> u32 {
        self.iterations
    }
    /// Cholesky factorizations of the last solve (iterations + 1 unless N needed more regularization).
    pub fn factorizations(&self) -> u32 {
        self.factorizations
    }
    /// Counters and (with [`DenseIpmSettings::profile`]) times since the last [`DenseIpm::reset_profile`].
    pub fn profile(&self) -> &DenseIpmProfile {
        &self.profile
    }
    pub fn reset_profile(&mut self) {
        self.profile = DenseIpmProfile::default();
    }
    /// Status of the last solve.
    pub fn status(&self) -> SolveStatus {
        self.status
    }
    /// Primal objective ½xᵀPx + qᵀx at the last iterate.
    pub fn objective(&self) -> f64 {
        self.objective
    }

    /// The x a warm start begins from (the last solution); [`super::null_space`] maps it
    /// into the next step's basis. Only used when the last solve succeeded.
    pub(crate) fn warm_x_mut(&mut self) -> &mut [f64] {
        &mut self.x
    }
    /// Adds time spent preparing this solver's data (e.g. a null-space reduction) to `load`.
    pub(crate) fn add_load_time(&mut self, seconds: f64) {
        self.profile.load += seconds;
    }

    /// Solves with the given values of P (upper triangle, in the pattern's slot
    /// order), q, A (slot order) and b. Never panics on the values; non-finite
    /// data give [`SolveStatus::NonFiniteData`], and no non-finite x is ever
    /// reported as solved.
    pub fn solve(&mut self, p_nzval: &[f64], q: &[f64], a_nzval: &[f64], b: &[f64], settings: &DenseIpmSettings) -> SolveStatus {
        self.iterations = 0;
        self.factorizations = 0;
        self.objective = f64::NAN;
        self.profile.solves += 1;
        self.status = self.solve_inner(p_nzval, q, a_nzval, b, settings);
        self.profile.iterations += self.iterations as u64;
        if self.status.is_solved() && !self.x.iter().all(|v| v.is_finite()) {
            self.status = SolveStatus::NonFiniteSolution;
        }
        self.warm = self.status.is_solved();
        self.status
    }

    fn solve_inner(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus {
        let (n, m) = (self.n, self.m);
        if p.len() != self.p_rowval.len() || q.len() != n || a.len() != self.a_nnz || b.len() != m {
            return SolveStatus::NumericalError;
        }
        if !p.iter().chain(q).chain(a).chain(b).all(|v| v.is_finite()) {
            return SolveStatus::NonFiniteData;
        }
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
            // with b and A), while the multipliers change little from step to step.
            // Measured (`ptsc bench control`): last level's iterations 4.6 → 3.9 on the
            // kick, 7.2 → 6.7 in balance, against pushing both by κ.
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
            // the step, is): 5 % of the solve time, the iteration counts unchanged on the
            // recorded sequences and every dense test.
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
                    for r in blk.start..blk.start + blk.dim {
                        let d = 1.0 / (self.w[r] * self.w[r]);
                        let (lo, hi) = (self.pat.row_ptr[r], self.pat.row_ptr[r + 1]);
                        if self.pat.row_contiguous[r] {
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

/// v ← W² v: nonneg w²v, SOC η²(2w̄(w̄ᵀv) − Jv).
fn apply_w2(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x *= wi * wi),
            Kind::Soc => {
                let (w, v) = (&w[r.clone()], &mut v[r]);
                let e2 = blk.eta * blk.eta;
                let wv = dot(w, v);
                v[0] = e2 * (2.0 * w[0] * wv - v[0]);
                for i in 1..v.len() {
                    v[i] = e2 * (2.0 * w[i] * wv + v[i]);
                }
            }
        }
    }
}

#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[inline]
fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// ‖v‖_J = sqrt(v₀² − ‖v₁‖²), computed as sqrt((v₀ − ‖v₁‖)(v₀ + ‖v₁‖)); NaN outside the cone.
#[inline]
fn soc_jnorm(v: &[f64]) -> f64 {
    let t = norm2(&v[1..]);
    let d = (v[0] - t) * (v[0] + t);
    if v[0] - t > 0.0 {
        d.sqrt()
    } else {
        f64::NAN
    }
}

/// The warm start pushes z off the cones' boundaries by this fraction of s's push.
const DUAL_PUSH: f64 = 0.1;

/// y = P x for P given by its upper triangle (CSC).
fn sym_upper_mul(colptr: &[usize], rowval: &[usize], nz: &[f64], x: &[f64], y: &mut [f64]) {
    y.fill(0.0);
    for c in 0..x.len() {
        for k in colptr[c]..colptr[c + 1] {
            let r = rowval[k];
            y[r] += nz[k] * x[c];
            if r != c {
                y[c] += nz[k] * x[r];
            }
        }
    }
}

/// W v for an SOC, W = η [a bᵀ; b I + bbᵀ/(1+a)] with w̄ = (a, b) (so W² = η²(2w̄w̄ᵀ − J)).
#[inline]
fn soc_scale(eta: f64, w: &[f64], v: &mut [f64]) {
    let a = w[0];
    let bv = dot(&w[1..], &v[1..]);
    let v0 = v[0];
    let c = v0 + bv / (1.0 + a);
    v[0] = eta * (a * v0 + bv);
    for i in 1..v.len() {
        v[i] = eta * (v[i] + c * w[i]);
    }
}

/// W⁻¹ v for an SOC: W⁻¹ = η⁻¹ [a −bᵀ; −b I + bbᵀ/(1+a)].
#[inline]
fn soc_scale_inv(eta: f64, w: &[f64], v: &mut [f64]) {
    let a = w[0];
    let bv = dot(&w[1..], &v[1..]);
    let v0 = v[0];
    let c = -v0 + bv / (1.0 + a);
    v[0] = (a * v0 - bv) / eta;
    for i in 1..v.len() {
        v[i] = (v[i] + c * w[i]) / eta;
    }
}

fn scale(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x *= wi),
            Kind::Soc => soc_scale(blk.eta, &w[r.clone()], &mut v[r]),
        }
    }
}

fn scale_inv(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x /= wi),
            Kind::Soc => soc_scale_inv(blk.eta, &w[r.clone()], &mut v[r]),
        }
    }
}

/// v ← W⁻² v: nonneg v/w², SOC η⁻²(2u(uᵀv) − Jv) with u = Jw̄.
fn apply_winv2(blocks: &[Block], w: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        match blk.kind {
            Kind::Nonneg => v[r.clone()].iter_mut().zip(&w[r]).for_each(|(x, wi)| *x /= wi * wi),
            Kind::Soc => {
                let (w, v) = (&w[r.clone()], &mut v[r]);
                let inv = 1.0 / (blk.eta * blk.eta);
                let uv = w[0] * v[0] - dot(&w[1..], &v[1..]);
                v[0] = inv * (2.0 * w[0] * uv - v[0]);
                for i in 1..v.len() {
                    v[i] = inv * (v[i] - 2.0 * w[i] * uv);
                }
            }
        }
    }
}

/// out = u ∘ v (Jordan product per cone).
fn jordan_product(blocks: &[Block], u: &[f64], v: &[f64], out: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (u, v, o) = (&u[r.clone()], &v[r.clone()], &mut out[r]);
        match blk.kind {
            Kind::Nonneg => {
                for i in 0..o.len() {
                    o[i] = u[i] * v[i];
                }
            }
            Kind::Soc => {
                o[0] = dot(u, v);
                for i in 1..o.len() {
                    o[i] = u[0] * v[i] + v[0] * u[i];
                }
            }
        }
    }
}

fn jordan_square(blocks: &[Block], u: &[f64], out: &mut [f64]) {
    jordan_product(blocks, u, u, out);
}

/// v ← λ ⋄\ v, the x with λ∘x = v.
fn jordan_div(blocks: &[Block], l: &[f64], v: &mut [f64]) {
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (l, v) = (&l[r.clone()], &mut v[r]);
        match blk.kind {
            Kind::Nonneg => v.iter_mut().zip(l).for_each(|(x, li)| *x /= li),
            Kind::Soc => {
                let t = norm2(&l[1..]);
                let det = (l[0] - t) * (l[0] + t);
                let x0 = (l[0] * v[0] - dot(&l[1..], &v[1..])) / det;
                v[0] = x0;
                for i in 1..v.len() {
                    v[i] = (v[i] - x0 * l[i]) / l[0];
                }
            }
        }
    }
}

/// Largest α ≥ 0 (possibly ∞) with v + αd ∈ K, for v in the interior of K.
fn max_step(blocks: &[Block], v: &[f64], d: &[f64]) -> f64 {
    let mut alpha = f64::INFINITY;
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let (v, d) = (&v[r.clone()], &d[r]);
        match blk.kind {
            Kind::Nonneg => {
                for i in 0..v.len() {
                    if d[i] < 0.0 {
                        alpha = alpha.min(-v[i] / d[i]);
                    }
                }
            }
            Kind::Soc => {
                // Smallest positive root of f(α) = qa α² + 2 qb α + qc, f = ‖v + αd‖_J².
                let t = norm2(&v[1..]);
                let qc = (v[0] - t) * (v[0] + t);
                let qa = d[0] * d[0] - dot(&d[1..], &d[1..]);
                let qb = v[0] * d[0] - dot(&v[1..], &d[1..]);
                let root = if qc <= 0.0 {
                    0.0
                } else if qa == 0.0 {
                    if qb < 0.0 {
                        -qc / (2.0 * qb)
                    } else {
                        f64::INFINITY
                    }
                } else {
                    let disc = qb * qb - qa * qc;
                    if disc < 0.0 {
                        f64::INFINITY
                    } else {
                        let sq = disc.sqrt();
                        let h = -(qb + if qb >= 0.0 { sq } else { -sq });
                        let (r1, r2) = (h / qa, if h != 0.0 { qc / h } else { f64::INFINITY });
                        let mut best = f64::INFINITY;
                        for rt in [r1, r2] {
                            if rt > 0.0 && rt < best {
                                best = rt;
                            }
                        }
                        best
                    }
                };
                // Also the first entry must stay positive (the path cannot jump to −K without a root,
                // but guard against rounding).
                let lin = if d[0] < 0.0 { -v[0] / d[0] } else { f64::INFINITY };
                alpha = alpha.min(root).min(lin);
            }
        }
    }
    if alpha.is_nan() {
        0.0
    } else {
        alpha
    }
}

/// Per cone, v moved off the boundary to at least κ × the cone's size: a nonnegative
/// block's rows to κ·max|v|, an SOC's first entry to ‖v₁‖ + κ·max(‖v‖, mean ‖v‖ of the
/// SOCs of its dimension) (sizes floored at 1e-6). The mean is for the contact points'
/// friction cones, alike in scale: an unloaded point's cone sits at its apex (zero
/// force), where its own size would leave it, and every step that loads it is blocked.
/// `sizes` is scratch of one number per block.
fn push_into_cone(blocks: &[Block], v: &mut [f64], kappa: f64, sizes: &mut [f64]) {
    // Each SOC's size first (sizes[i] for block i), then the moves.
    for (size, blk) in sizes.iter_mut().zip(blocks) {
        *size = norm2(&v[blk.start..blk.start + blk.dim]);
    }
    for (i, blk) in blocks.iter().enumerate() {
        let v = &mut v[blk.start..blk.start + blk.dim];
        match blk.kind {
            Kind::Nonneg => {
                let t = kappa * v.iter().fold(1e-6f64, |m, x| m.max(x.abs()));
                v.iter_mut().for_each(|x| *x = x.max(t));
            }
            Kind::Soc => {
                let (mut sum, mut count) = (0.0, 0usize);
                for (other, &size) in blocks.iter().zip(sizes.iter()) {
                    if other.kind == Kind::Soc && other.dim == blk.dim {
                        sum += size;
                        count += 1;
                    }
                }
                let t = kappa * sizes[i].max(sum / count as f64).max(1e-6);
                let r = norm2(&v[1..]);
                if v[0] < r + t {
                    v[0] = r + t;
                }
            }
        }
    }
}

/// v ← v + (1 + t)e if v is not safely interior, t = −(smallest "eigenvalue" of v over all cones).
fn shift_into_cone(blocks: &[Block], v: &mut [f64]) {
    let mut t = f64::NEG_INFINITY;
    for blk in blocks {
        let r = blk.start..blk.start + blk.dim;
        let v = &v[r];
        match blk.kind {
            Kind::Nonneg => v.iter().for_each(|&x| t = t.max(-x)),
            Kind::Soc => t = t.max(norm2(&v[1..]) - v[0]),
        }
    }
    let nrm = norm2(v);
    if t >= -1e-8 * nrm.max(1.0) {
        let shift = 1.0 + t;
        for blk in blocks {
            match blk.kind {
                Kind::Nonneg => v[blk.start..blk.start + blk.dim].iter_mut().for_each(|x| *x += shift),
                Kind::Soc => v[blk.start] += shift,
            }
        }
    }
}

/// U with UᵀU = upper(N) + diag(rel·N_ii + abs), N's upper triangle row-major (n × n).
/// False if not positive definite.
fn cholesky_upper(nm: &[f64], u: &mut [f64], n: usize, rel: f64, abs: f64) -> bool {
    for i in 0..n {
        u[i * n..i * n + i].fill(0.0);
        u[i * n + i..(i + 1) * n].copy_from_slice(&nm[i * n + i..(i + 1) * n]);
        u[i * n + i] += rel * u[i * n + i].abs() + abs;
    }
    for k in 0..n {
        let d = u[k * n + k];
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let r = d.sqrt();
        let inv = 1.0 / r;
        u[k * n + k] = r;
        for x in &mut u[k * n + k + 1..(k + 1) * n] {
            *x *= inv;
        }
        // Right-looking update of the trailing upper triangle, one contiguous row at a time.
        let (head, tail) = u.split_at_mut((k + 1) * n);
        let rowk = &head[k * n..(k + 1) * n];
        for i in k + 1..n {
            let f = rowk[i];
            if f == 0.0 {
                continue;
            }
            let rowi = &mut tail[(i - k - 1) * n + i..(i - k) * n];
            for (x, &y) in rowi.iter_mut().zip(&rowk[i..]) {
                *x -= f * y;
            }
        }
    }
    true
}

/// v ← (UᵀU)⁻¹ v.
fn chol_solve(u: &[f64], n: usize, v: &mut [f64]) {
    // Uᵀ y = v (forward, column-oriented over U's rows).
    for k in 0..n {
        let yk = v[k] / u[k * n + k];
        v[k] = yk;
        if yk != 0.0 {
            for (x, &ukj) in v[k + 1..n].iter_mut().zip(&u[k * n + k + 1..(k + 1) * n]) {
                *x -= ukj * yk;
            }
        }
    }
    // U x = y (backward).
    for k in (0..n).rev() {
        let s = dot4(&u[k * n + k + 1..(k + 1) * n], &v[k + 1..n]);
        v[k] = (v[k] - s) / u[k * n + k];
    }
}


#[cfg(test)]
mod tests {
    use super::{chol_solve, cholesky_upper};

    /// The factorization against nalgebra's Cholesky, on seeded SPD matrices of several
    /// sizes (with zero entries, which take the skip path).
    #[test]
    fn cholesky_upper_matches_nalgebra() {
        let mut seed = 12345u64;
        let mut uniform = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for n in [1usize, 2, 3, 4, 5, 7, 8, 9, 33, 45, 46] {
            let b = nalgebra::DMatrix::from_fn(n, n + 3, |i, j| if (i + j) % 5 == 0 { 0.0 } else { uniform() });
            let a = &b * b.transpose() + nalgebra::DMatrix::identity(n, n) * 1e-3;
            // Upper triangle, row-major.
            let mut nm = vec![0.0; n * n];
            for i in 0..n {
                for j in i..n {
                    nm[i * n + j] = a[(i, j)];
                }
            }
            let mut u = vec![0.0; n * n];
            assert!(cholesky_upper(&nm, &mut u, n, 0.0, 0.0), "n = {n}");
            let l = a.clone().cholesky().expect("SPD").l();
            for i in 0..n {
                for j in i..n {
                    let d = (u[i * n + j] - l[(j, i)]).abs();
                    assert!(d < 1e-12 * (1.0 + l[(j, i)].abs()), "n = {n}: U[{i},{j}] = {} vs {}", u[i * n + j], l[(j, i)]);
                }
            }
            let rhs: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
            let mut x = rhs.clone();
            chol_solve(&u, n, &mut x);
            let r = &a * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(rhs);
            assert!(r.amax() < 1e-9, "n = {n}: residual {}", r.amax());
        }
    }
}

//! Equality rows for the dense solver: the problem
//!
//! ```text
//!     min ½xᵀPx + qᵀx   s.t.   E x = d,   A_I x + s = b_I,   s ∈ K_I
//! ```
//!
//! (Clarabel's standard form with zero cones, the rows E x = d; the QP levels
//! have eq. (2) and eq. (12) as such rows) is reduced to one without them and
//! solved by [`DenseIpm`]: with the Householder QR Eᵀ = Q R = [Q₁ Q₂] R, every
//! x with E x = d is x = x_p + Z y, x_p = Q₁R⁻ᵀd (the least-norm solution),
//! Z = Q₂ an orthonormal basis of E's null space, and the reduced problem is
//!
//! ```text
//!     min ½yᵀ(ZᵀPZ)y + (Zᵀ(q + P x_p))ᵀy   s.t.   (A_I Z) y + s = b_I − A_I x_p,   s ∈ K_I,
//! ```
//!
//! dense in y. Before the QR, an equality row with a *column singleton* (a
//! variable no other equality row has, as τ_i in its actuated row of eq. (2))
//! is solved for that variable and the variable substituted: the QR is then
//! only of the remaining rows over the remaining variables (for the QP's levels
//! 18 rows over 50 variables instead of 38 over 70), and that variable's row of
//! Z is a combination of the others'. The reduction is computed once per solve
//! (E changes every control step); a warm start carries the previous solution
//! over in the new basis (the duals of the inequality rows are the same rows).
//! The remaining rows must have full row rank (|R_jj| > 1e-10 · max |R_ii|) and
//! every singleton pivot must be nonzero (> 1e-12 of its row), else the solve
//! ends in [`SolveStatus::NumericalError`] and the caller falls back to
//! Clarabel. Sized at construction; [`NullSpaceIpm::solve`] allocates nothing.

use super::ipm::DenseIpm;
use super::linalg::{apply_q, dot4, householder_qr, with_avx2};
use super::settings::{DenseIpmProfile, DenseIpmSettings};
use crate::control::solver::problem::Cone;
use crate::control::solver::status::SolveStatus;
use crate::error::UnsupportedProblem;
use web_time::Instant;

/// Relative size of R's smallest diagonal entry below which E counts as rank deficient.
const RANK_TOLERANCE: f64 = 1e-10;
/// Relative size of a singleton pivot below which it is not used.
const PIVOT_TOLERANCE: f64 = 1e-12;

/// An equality row solved for its column singleton: x_col = (d − Σ E_rj x_j) / E_r,col.
#[derive(Clone, Debug)]
struct Singleton {
    /// Index of the row among the equality rows.
    eq: usize,
    col: usize,
    /// Slot of E_r,col in A's values.
    pivot_slot: usize,
    /// The row's other entries: `single_entries[start..end]`, (slot, col).
    start: usize,
    end: usize,
}

/// [`DenseIpm`] for problems with equality rows, by null-space reduction.
#[derive(Clone, Debug)]
pub(in crate::control::solver) struct NullSpaceIpm {
    n: usize,
    /// Free directions ny = n − (equality rows).
    ny: usize,
    /// A's row of each equality row.
    eq_rows: Vec<usize>,
    singles: Vec<Singleton>,
    single_entries: Vec<(usize, usize)>,
    /// The variables not eliminated by a singleton, in order (nr of them).
    rest: Vec<usize>,
    /// Equality rows left for the QR (their indices among the equality rows), and
    /// their entries (slot, index among them, position in `rest`).
    qr_rows: Vec<usize>,
    qr_entries: Vec<(usize, usize, usize)>,
    /// Inequality rows (the rows of the remaining cones, in order) and A_I by rows:
    /// per inequality row the (slot, col) of its entries.
    in_rows: Vec<usize>,
    in_ptr: Vec<usize>,
    in_entries: Vec<(usize, usize)>,
    /// Number of slots of A.
    a_nnz: usize,
    /// The variables P touches (ns of them) and P's entries as (position, position) among them.
    p_support: Vec<usize>,
    p_entries: Vec<(usize, usize)>,
    /// Eᵀ of the QR rows (nr × me_r, column-major), overwritten by the Householder
    /// vectors; their β; R's diagonal.
    qr: Vec<f64>,
    beta: Vec<f64>,
    r_diag: Vec<f64>,
    /// Z restricted to `rest` (nr × ny, column-major; orthonormal columns).
    zr_cols: Vec<f64>,
    /// The whole Z (n × ny, row-major) and x_p (n).
    z_rows: Vec<f64>,
    xp: Vec<f64>,
    /// Singleton pivots of this solve.
    pivots: Vec<f64>,
    /// P on its support (ns × ns, full, row-major), P Z on it (ns × ny, row-major), ZᵀPZ (ny × ny, upper, row-major).
    p_dense: Vec<f64>,
    pz: Vec<f64>,
    ztpz: Vec<f64>,
    d: Vec<f64>,
    tn: Vec<f64>,
    tr: Vec<f64>,
    p_red: Vec<f64>,
    q_red: Vec<f64>,
    a_red: Vec<f64>,
    b_red: Vec<f64>,
    inner: DenseIpm,
    x: Vec<f64>,
    /// The last solve succeeded (x holds its solution).
    solved: bool,
    status: SolveStatus,
}

impl NullSpaceIpm {
    /// A solver for the pattern of A (m × n, CSC), of P (upper triangle, CSC) and the
    /// cones in row order (a validated [`crate::control::solver::Problem`]'s), at least
    /// one of them a zero cone. Fails without equality rows and on as many equality
    /// rows as variables or more.
    pub(super) fn new(
        n: usize,
        m: usize,
        p_colptr: &[usize],
        p_rowval: &[usize],
        a_colptr: &[usize],
        a_rowval: &[usize],
        cones: &[Cone],
    ) -> Result<NullSpaceIpm, UnsupportedProblem> {
        let bad = |reason: String| Err(UnsupportedProblem { backend: "null-space reduction", reason });
        // Which rows are equalities, and the remaining cones.
        let mut is_eq = vec![false; m];
        let mut in_cones = Vec::with_capacity(cones.len());
        let mut row = 0;
        for c in cones {
            let (k, eq) = match *c {
                Cone::Zero(k) => (k, true),
                Cone::Nonneg(k) | Cone::Soc(k) => (k, false),
            };
            is_eq[row..row + k].iter_mut().for_each(|e| *e = eq);
            if !eq && k > 0 {
                in_cones.push(*c);
            }
            row += k;
        }
        debug_assert_eq!(row, m, "the cones cover A's rows");
        let eq_rows: Vec<usize> = (0..m).filter(|&r| is_eq[r]).collect();
        let me = eq_rows.len();
        if me == 0 {
            return bad("no equality rows (use the dense IPM itself)".into());
        }
        if me >= n {
            return bad(format!("{me} equality rows leave nothing to optimize over {n} variables"));
        }
        let ny = n - me;
        let mut eq_index = vec![usize::MAX; m];
        for (j, &r) in eq_rows.iter().enumerate() {
            eq_index[r] = j;
        }
        // Equality rows by rows, and each column's count of equality entries.
        let mut eq_entries: Vec<Vec<(usize, usize)>> = vec![Vec::new(); me];
        let mut count = vec![0usize; n];
        for c in 0..n {
            for k in a_colptr[c]..a_colptr[c + 1] {
                let j = eq_index[a_rowval[k]];
                if j != usize::MAX {
                    eq_entries[j].push((k, c));
                    count[c] += 1;
                }
            }
        }
        // Column singletons: at most one per row, each column used once.
        let mut eliminated = vec![false; n];
        let (mut singles, mut single_entries, mut qr_rows) = (Vec::new(), Vec::new(), Vec::new());
        for (j, entries) in eq_entries.iter().enumerate() {
            match entries.iter().find(|&&(_, c)| count[c] == 1 && !eliminated[c]) {
                Some(&(pivot_slot, col)) => {
                    eliminated[col] = true;
                    let start = single_entries.len();
                    single_entries.extend(entries.iter().filter(|&&(_, c)| c != col));
                    singles.push(Singleton { eq: j, col, pivot_slot, start, end: single_entries.len() });
                }
                None => qr_rows.push(j),
            }
        }
        let rest: Vec<usize> = (0..n).filter(|&c| !eliminated[c]).collect();
        let mut rest_pos = vec![usize::MAX; n];
        for (p, &c) in rest.iter().enumerate() {
            rest_pos[c] = p;
        }
        let mut qr_entries = Vec::new();
        for (jr, &j) in qr_rows.iter().enumerate() {
            for &(k, c) in &eq_entries[j] {
                // A column of a QR row is never eliminated (a singleton has no other equality row).
                qr_entries.push((k, jr, rest_pos[c]));
            }
        }
        let (nr, me_r) = (rest.len(), qr_rows.len());
        debug_assert_eq!(nr - me_r, ny);
        // Inequality rows, by rows.
        let in_rows: Vec<usize> = (0..m).filter(|&r| !is_eq[r]).collect();
        let mut in_index = vec![usize::MAX; m];
        for (i, &r) in in_rows.iter().enumerate() {
            in_index[r] = i;
        }
        let mut in_ptr = vec![0usize; in_rows.len() + 1];
        for &r in a_rowval {
            if !is_eq[r] {
                in_ptr[in_index[r] + 1] += 1;
            }
        }
        for i in 0..in_rows.len() {
            in_ptr[i + 1] += in_ptr[i];
        }
        let mut next = in_ptr.clone();
        let mut in_entries = vec![(0, 0); in_ptr[in_rows.len()]];
        for c in 0..n {
            for k in a_colptr[c]..a_colptr[c + 1] {
                let r = a_rowval[k];
                if !is_eq[r] {
                    let i = in_index[r];
                    in_entries[next[i]] = (k, c);
                    next[i] += 1;
                }
            }
        }
        // P's support and entries.
        let mut touched = vec![false; n];
        for c in 0..n {
            for &r in &p_rowval[p_colptr[c]..p_colptr[c + 1]] {
                touched[r] = true;
                touched[c] = true;
            }
        }
        let p_support: Vec<usize> = (0..n).filter(|&c| touched[c]).collect();
        let mut p_pos = vec![usize::MAX; n];
        for (s, &c) in p_support.iter().enumerate() {
            p_pos[c] = s;
        }
        let mut p_entries = Vec::with_capacity(p_rowval.len());
        for c in 0..n {
            for &r in &p_rowval[p_colptr[c]..p_colptr[c + 1]] {
                p_entries.push((p_pos[r], p_pos[c]));
            }
        }
        let ns = p_support.len();
        // The reduced problem is dense: A_I Z column-major, ZᵀPZ's upper triangle.
        let mi = in_rows.len();
        let red_a_colptr: Vec<usize> = (0..=ny).map(|c| c * mi).collect();
        let red_a_rowval: Vec<usize> = (0..ny).flat_map(|_| 0..mi).collect();
        let red_p_colptr: Vec<usize> = (0..=ny).map(|c| c * (c + 1) / 2).collect();
        let red_p_rowval: Vec<usize> = (0..ny).flat_map(|c| 0..=c).collect();
        let inner = DenseIpm::new(ny, mi, &red_p_colptr, &red_p_rowval, &red_a_colptr, &red_a_rowval, &in_cones)?;
        Ok(NullSpaceIpm {
            n,
            ny,
            eq_rows,
            pivots: vec![0.0; singles.len()],
            singles,
            single_entries,
            rest,
            qr_rows,
            qr_entries,
            in_rows,
            in_ptr,
            in_entries,
            a_nnz: a_rowval.len(),
            p_support,
            p_entries,
            qr: vec![0.0; nr * me_r],
            beta: vec![0.0; me_r],
            r_diag: vec![0.0; me_r],
            zr_cols: vec![0.0; nr * ny],
            z_rows: vec![0.0; n * ny],
            xp: vec![0.0; n],
            p_dense: vec![0.0; ns * ns],
            pz: vec![0.0; ns * ny],
            ztpz: vec![0.0; ny * ny],
            d: vec![0.0; me],
            tn: vec![0.0; n],
            tr: vec![0.0; nr],
            p_red: vec![0.0; red_p_rowval.len()],
            q_red: vec![0.0; ny],
            a_red: vec![0.0; mi * ny],
            b_red: vec![0.0; mi],
            inner,
            x: vec![0.0; n],
            solved: false,
            status: SolveStatus::NotRun,
        })
    }

    /// Primal solution x of the last solve (n); meaningful when the status is solved.
    pub(super) fn x(&self) -> &[f64] {
        &self.x
    }
    /// Newton steps of the last solve.
    pub(super) fn iterations(&self) -> u32 {
        self.inner.iterations()
    }
    /// The reduced problem's solver profile (the reduction itself counts as `load`).
    pub(super) fn profile(&self) -> &DenseIpmProfile {
        self.inner.profile()
    }
    pub(super) fn reset_profile(&mut self) {
        self.inner.reset_profile();
    }
    /// Cholesky factorizations of the reduced problem's last solve.
    pub(super) fn factorizations(&self) -> u32 {
        self.inner.factorizations()
    }

    /// A solve of non-finite data: it ends at the data check, before the reduction.
    pub(super) fn reject_non_finite(&mut self) -> SolveStatus {
        self.status = SolveStatus::NonFiniteData;
        self.solved = false;
        self.status
    }

    /// Solves with the given values of P (upper triangle, slot order), q, A (slot
    /// order) and b; as [`DenseIpm::solve`], never panics on the values.
    pub(super) fn solve(&mut self, p_nzval: &[f64], q: &[f64], a_nzval: &[f64], b: &[f64], settings: &DenseIpmSettings) -> SolveStatus {
        self.status = solve_inner(self, p_nzval, q, a_nzval, b, settings);
        self.solved = self.status.is_solved();
        self.status
    }

    #[inline(always)]
    fn solve_inner(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus {
        let (n, ny) = (self.n, self.ny);
        let (nr, me_r) = (self.rest.len(), self.qr_rows.len());
        debug_assert!(p.len() == self.p_entries.len() && q.len() == n && a.len() == self.a_nnz && b.len() == self.in_rows.len() + self.eq_rows.len());
        let t0 = Instant::now();
        for (dj, &r) in self.d.iter_mut().zip(&self.eq_rows) {
            *dj = b[r];
        }
        // Singleton pivots.
        for (piv, sg) in self.pivots.iter_mut().zip(&self.singles) {
            let v = a[sg.pivot_slot];
            let row = self.single_entries[sg.start..sg.end].iter().fold(v.abs(), |m, &(k, _)| m.max(a[k].abs()));
            if !(v.abs() > PIVOT_TOLERANCE * row) {
                return SolveStatus::NumericalError;
            }
            *piv = v;
        }
        // The QR rows' Eᵀ (column jr = QR row jr over `rest`).
        self.qr.iter_mut().for_each(|v| *v = 0.0);
        for &(k, jr, pos) in &self.qr_entries {
            self.qr[jr * nr + pos] = a[k];
        }
        if !householder_qr(&mut self.qr, &mut self.beta, &mut self.r_diag, nr, me_r, RANK_TOLERANCE) {
            return SolveStatus::NumericalError;
        }
        // x_p on `rest`: Q₁R⁻ᵀd (forward substitution with Rᵀ, then Q [w; 0]).
        for jr in 0..me_r {
            let mut v = self.d[self.qr_rows[jr]];
            for i in 0..jr {
                v -= self.qr[jr * nr + i] * self.tr[i];
            }
            self.tr[jr] = v / self.r_diag[jr];
        }
        self.tr[me_r..].iter_mut().for_each(|v| *v = 0.0);
        apply_q(&self.qr, &self.beta, nr, me_r, &mut self.tr);
        // Z on `rest` = Q [0; I].
        self.zr_cols.iter_mut().for_each(|v| *v = 0.0);
        for k in 0..ny {
            let col = &mut self.zr_cols[k * nr..(k + 1) * nr];
            col[me_r + k] = 1.0;
            apply_q(&self.qr, &self.beta, nr, me_r, col);
        }
        // The whole x_p and Z: `rest` as is, each singleton's variable from its row.
        for (pos, &c) in self.rest.iter().enumerate() {
            self.xp[c] = self.tr[pos];
            for k in 0..ny {
                self.z_rows[c * ny + k] = self.zr_cols[k * nr + pos];
            }
        }
        for (sg, &piv) in self.singles.iter().zip(&self.pivots) {
            let mut xc = self.d[sg.eq];
            let dst = sg.col * ny;
            self.z_rows[dst..dst + ny].iter_mut().for_each(|v| *v = 0.0);
            for &(k, c) in &self.single_entries[sg.start..sg.end] {
                let f = a[k] / piv;
                xc -= a[k] * self.xp[c];
                for i in 0..ny {
                    let v = self.z_rows[c * ny + i];
                    self.z_rows[dst + i] -= f * v;
                }
            }
            self.xp[sg.col] = xc / piv;
        }
        // P on its support, P Z and P x_p there, ZᵀPZ (upper triangle).
        let ns = self.p_support.len();
        self.p_dense.iter_mut().for_each(|v| *v = 0.0);
        for (k, &(r, c)) in self.p_entries.iter().enumerate() {
            self.p_dense[r * ns + c] += p[k];
            if r != c {
                self.p_dense[c * ns + r] += p[k];
            }
        }
        self.pz.iter_mut().for_each(|v| *v = 0.0);
        self.tn.iter_mut().for_each(|v| *v = 0.0);
        for (s, &cs) in self.p_support.iter().enumerate() {
            let prow = &self.p_dense[s * ns..(s + 1) * ns];
            let pzs = &mut self.pz[s * ny..(s + 1) * ny];
            let mut px = 0.0;
            for (&v, &ct) in prow.iter().zip(&self.p_support) {
                if v != 0.0 {
                    px += v * self.xp[ct];
                    for (o, &z) in pzs.iter_mut().zip(&self.z_rows[ct * ny..(ct + 1) * ny]) {
                        *o += v * z;
                    }
                }
            }
            self.tn[cs] = px;
        }
        self.ztpz.iter_mut().for_each(|v| *v = 0.0);
        for (s, &cs) in self.p_support.iter().enumerate() {
            let (zs, pzs) = (&self.z_rows[cs * ny..(cs + 1) * ny], &self.pz[s * ny..(s + 1) * ny]);
            for i in 0..ny {
                let zi = zs[i];
                if zi != 0.0 {
                    for (o, &v) in self.ztpz[i * ny + i..(i + 1) * ny].iter_mut().zip(&pzs[i..]) {
                        *o += zi * v;
                    }
                }
            }
        }
        let mut slot = 0;
        for j in 0..ny {
            for i in 0..=j {
                self.p_red[slot] = self.ztpz[i * ny + j];
                slot += 1;
            }
        }
        // q_red = Zᵀ(q + P x_p).
        self.q_red.iter_mut().for_each(|v| *v = 0.0);
        for c in 0..n {
            let t = q[c] + self.tn[c];
            if t != 0.0 {
                for (o, &z) in self.q_red.iter_mut().zip(&self.z_rows[c * ny..(c + 1) * ny]) {
                    *o += t * z;
                }
            }
        }
        // A_I Z (column-major) and b_I − A_I x_p, row by row over A_I's entries.
        let mi = self.in_rows.len();
        for (i, &r) in self.in_rows.iter().enumerate() {
            let mut ax = 0.0;
            for k in 0..ny {
                self.a_red[k * mi + i] = 0.0;
            }
            for &(s, c) in &self.in_entries[self.in_ptr[i]..self.in_ptr[i + 1]] {
                let v = a[s];
                ax += v * self.xp[c];
                let zr = &self.z_rows[c * ny..(c + 1) * ny];
                for k in 0..ny {
                    self.a_red[k * mi + i] += v * zr[k];
                }
            }
            self.b_red[i] = b[r] - ax;
        }
        // A warm start from the last solution, in this step's basis: y = Z_restᵀ(x − x_p)
        // (Z on `rest` has orthonormal columns, and x on `rest` fixes the rest).
        if self.solved && st.warm_start > 0.0 {
            for (pos, &c) in self.rest.iter().enumerate() {
                self.tr[pos] = self.x[c] - self.xp[c];
            }
            let y = self.inner.warm_x_mut();
            for (k, yk) in y.iter_mut().enumerate() {
                *yk = dot4(&self.zr_cols[k * nr..(k + 1) * nr], &self.tr);
            }
        }
        if st.profile {
            self.inner.add_load_time(t0.elapsed().as_secs_f64());
        }
        let reduced_finite = self.p_red.iter().chain(&self.q_red).chain(&self.a_red).chain(&self.b_red).all(|v| v.is_finite());
        let status = if reduced_finite {
            self.inner.solve(&self.p_red, &self.q_red, &self.a_red, &self.b_red, st)
        } else {
            self.inner.reject_non_finite()
        };
        if status.is_solved() {
            // x = x_p + Z y.
            let y = self.inner.x();
            for c in 0..n {
                self.x[c] = self.xp[c] + dot4(&self.z_rows[c * ny..(c + 1) * ny], y);
            }
            if !self.x.iter().all(|v| v.is_finite()) {
                return SolveStatus::NonFiniteSolution;
            }
        }
        status
    }
}

with_avx2! {
    /// [`NullSpaceIpm::solve_inner`] (the reduction), 4 wide with AVX2 where the CPU has it.
    fn solve_inner(ns: &mut NullSpaceIpm, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus => NullSpaceIpm::solve_inner
}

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
//! dense in y. The QR is computed once per solve (E changes every control step);
//! a warm start carries the previous solution over as Zᵀ(x_prev − x_p) in the new
//! basis (the duals of the inequality rows are the same rows). E must have full row
//! rank (|R_jj| > 1e-10 · max |R_ii|), else the solve ends in
//! [`SolveStatus::NumericalError`] and the caller falls back to Clarabel. Sized at
//! construction; [`NullSpaceIpm::solve`] allocates nothing.

use super::dense_ipm::{dot4 as dot, DenseIpm, DenseIpmProfile, DenseIpmSettings, Unsupported};
use super::output::SolveStatus;
use super::solver::ConeJson;
use web_time::Instant;

/// Relative size of R's smallest diagonal entry below which E counts as rank deficient.
const RANK_TOLERANCE: f64 = 1e-10;

/// [`DenseIpm`] for problems with equality rows, by null-space reduction.
#[derive(Clone, Debug)]
pub struct NullSpaceIpm {
    n: usize,
    /// Equality rows me and free directions ny = n − me.
    me: usize,
    ny: usize,
    /// Inequality rows (the rows of the remaining cones, in order).
    in_rows: Vec<usize>,
    /// For every slot of A: (eq index, col) of an equality entry, or `usize::MAX` in the first.
    eq_slot: Vec<(usize, usize)>,
    /// A_I by rows: per inequality row the (slot, col) of its entries.
    in_ptr: Vec<usize>,
    in_entries: Vec<(usize, usize)>,
    /// (row, col) of every slot of P's upper triangle.
    p_entries: Vec<(usize, usize)>,
    /// Eᵀ (n × me, column-major), overwritten by the Householder vectors; their β; R's diagonal.
    qr: Vec<f64>,
    beta: Vec<f64>,
    r_diag: Vec<f64>,
    /// Z (n × ny) column-major and row-major.
    z_cols: Vec<f64>,
    z_rows: Vec<f64>,
    xp: Vec<f64>,
    /// P Z (n × ny, column-major).
    pz: Vec<f64>,
    d: Vec<f64>,
    tn: Vec<f64>,
    tn2: Vec<f64>,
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
    /// cones in row order, at least one of them a zero cone. Fails on dimensions that do
    /// not add up and on more equality rows than variables.
    pub fn new(
        n: usize,
        m: usize,
        p_colptr: &[usize],
        p_rowval: &[usize],
        a_colptr: &[usize],
        a_rowval: &[usize],
        cones: &[ConeJson],
    ) -> Result<NullSpaceIpm, Unsupported> {
        let bad = |msg: String| Err(Unsupported(msg));
        if a_colptr.len() != n + 1 || p_colptr.len() != n + 1 || a_colptr[n] != a_rowval.len() || p_colptr[n] != p_rowval.len() {
            return bad("inconsistent CSC pattern".into());
        }
        // Which rows are equalities, and the remaining cones.
        let mut is_eq = vec![false; m];
        let mut in_cones = Vec::with_capacity(cones.len());
        let mut row = 0;
        for c in cones {
            let (k, eq) = match *c {
                ConeJson::Zero(k) => (k, true),
                ConeJson::Nonneg(k) | ConeJson::Soc(k) => (k, false),
            };
            if row + k > m {
                return bad(format!("cones cover more than A's {m} rows"));
            }
            is_eq[row..row + k].iter_mut().for_each(|e| *e = eq);
            if !eq && k > 0 {
                in_cones.push(*c);
            }
            row += k;
        }
        if row != m {
            return bad(format!("cones cover {row} rows, A has {m}"));
        }
        let eq_index: Vec<usize> = {
            let mut next = 0;
            is_eq.iter().map(|&e| if e { next += 1; next - 1 } else { usize::MAX }).collect()
        };
        let me = is_eq.iter().filter(|&&e| e).count();
        if me == 0 {
            return bad("no equality rows (use DenseIpm)".into());
        }
        if me >= n {
            return bad(format!("{me} equality rows leave nothing to optimize over {n} variables"));
        }
        let ny = n - me;
        let in_rows: Vec<usize> = (0..m).filter(|&r| !is_eq[r]).collect();
        let mut in_index = vec![usize::MAX; m];
        for (i, &r) in in_rows.iter().enumerate() {
            in_index[r] = i;
        }
        // Slots of A: equality entries, and A_I by rows.
        let mut eq_slot = vec![(usize::MAX, 0); a_rowval.len()];
        let mut in_ptr = vec![0usize; in_rows.len() + 1];
        for c in 0..n {
            for k in a_colptr[c]..a_colptr[c + 1] {
                let r = a_rowval[k];
                if r >= m {
                    return bad("A: row index out of range".into());
                }
                if is_eq[r] {
                    eq_slot[k] = (eq_index[r], c);
                } else {
                    in_ptr[in_index[r] + 1] += 1;
                }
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
        let mut p_entries = Vec::with_capacity(p_rowval.len());
        for c in 0..n {
            for &r in &p_rowval[p_colptr[c]..p_colptr[c + 1]] {
                if r > c {
                    return bad("P: entries below the diagonal".into());
                }
                p_entries.push((r, c));
            }
        }
        // The reduced problem is dense: A_I Z column-major, ZᵀPZ's upper triangle.
        let mi = in_rows.len();
        let red_a_colptr: Vec<usize> = (0..=ny).map(|c| c * mi).collect();
        let red_a_rowval: Vec<usize> = (0..ny).flat_map(|_| 0..mi).collect();
        let red_p_colptr: Vec<usize> = (0..=ny).map(|c| c * (c + 1) / 2).collect();
        let red_p_rowval: Vec<usize> = (0..ny).flat_map(|c| 0..=c).collect();
        let inner = DenseIpm::new(ny, mi, &red_p_colptr, &red_p_rowval, &red_a_colptr, &red_a_rowval, &in_cones)?;
        Ok(NullSpaceIpm {
            n,
            me,
            ny,
            in_rows,
            eq_slot,
            in_ptr,
            in_entries,
            p_entries,
            qr: vec![0.0; n * me],
            beta: vec![0.0; me],
            r_diag: vec![0.0; me],
            z_cols: vec![0.0; n * ny],
            z_rows: vec![0.0; n * ny],
            xp: vec![0.0; n],
            pz: vec![0.0; n * ny],
            d: vec![0.0; me],
            tn: vec![0.0; n],
            tn2: vec![0.0; n],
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
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Newton steps of the last solve.
    pub fn iterations(&self) -> u32 {
        self.inner.iterations()
    }
    /// Status of the last solve.
    pub fn status(&self) -> SolveStatus {
        self.status
    }
    /// The reduced problem's solver profile (the reduction itself counts as `load`).
    pub fn profile(&self) -> &DenseIpmProfile {
        self.inner.profile()
    }
    pub fn reset_profile(&mut self) {
        self.inner.reset_profile();
    }

    /// Solves with the given values of P (upper triangle, slot order), q, A (slot
    /// order) and b; as [`DenseIpm::solve`], never panics on the values.
    pub fn solve(&mut self, p_nzval: &[f64], q: &[f64], a_nzval: &[f64], b: &[f64], settings: &DenseIpmSettings) -> SolveStatus {
        self.status = self.solve_inner(p_nzval, q, a_nzval, b, settings);
        self.solved = self.status.is_solved();
        self.status
    }

    fn solve_inner(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus {
        let (n, me, ny) = (self.n, self.me, self.ny);
        if p.len() != self.p_entries.len() || q.len() != n || a.len() != self.eq_slot.len() || b.len() != self.in_rows.len() + me {
            return SolveStatus::NumericalError;
        }
        if !p.iter().chain(q).chain(a).chain(b).all(|v| v.is_finite()) {
            return SolveStatus::NonFiniteData;
        }
        let t0 = Instant::now();
        // Eᵀ into qr (column j = equality row j), d.
        self.qr.iter_mut().for_each(|v| *v = 0.0);
        for (k, &(j, c)) in self.eq_slot.iter().enumerate() {
            if j != usize::MAX {
                self.qr[j * n + c] = a[k];
            }
        }
        {
            let mut j = 0;
            let mut in_i = 0;
            for r in 0..self.in_rows.len() + me {
                if in_i < self.in_rows.len() && self.in_rows[in_i] == r {
                    in_i += 1;
                } else {
                    self.d[j] = b[r];
                    j += 1;
                }
            }
        }
        if !self.householder_qr() {
            return SolveStatus::NumericalError;
        }
        // x_p = Q₁ R⁻ᵀ d: forward substitution with Rᵀ, then Q [w; 0].
        for j in 0..me {
            let mut v = self.d[j];
            for i in 0..j {
                v -= self.qr[j * n + i] * self.tn[i];
            }
            self.tn[j] = v / self.r_diag[j];
        }
        self.xp[..me].copy_from_slice(&self.tn[..me]);
        self.xp[me..].iter_mut().for_each(|v| *v = 0.0);
        apply_q(&self.qr, &self.beta, n, me, &mut self.xp);
        // Z = Q [0; I].
        self.z_cols.iter_mut().for_each(|v| *v = 0.0);
        for k in 0..ny {
            let col = &mut self.z_cols[k * n..(k + 1) * n];
            col[me + k] = 1.0;
            apply_q(&self.qr, &self.beta, n, me, col);
        }
        for k in 0..ny {
            for c in 0..n {
                self.z_rows[c * ny + k] = self.z_cols[k * n + c];
            }
        }
        // P Z (column-major) and P x_p, over P's entries (upper triangle, symmetric).
        self.pz.iter_mut().for_each(|v| *v = 0.0);
        self.tn.iter_mut().for_each(|v| *v = 0.0);
        for (k, &(r, c)) in self.p_entries.iter().enumerate() {
            let v = p[k];
            if v == 0.0 {
                continue;
            }
            self.tn[r] += v * self.xp[c];
            if r != c {
                self.tn[c] += v * self.xp[r];
            }
        }
        for j in 0..ny {
            let (zj, pzj) = (&self.z_cols[j * n..(j + 1) * n], &mut self.pz[j * n..(j + 1) * n]);
            for (k, &(r, c)) in self.p_entries.iter().enumerate() {
                let v = p[k];
                pzj[r] += v * zj[c];
                if r != c {
                    pzj[c] += v * zj[r];
                }
            }
        }
        // ZᵀPZ (upper triangle, column by column), q_red = Zᵀ(q + P x_p).
        let mut slot = 0;
        for j in 0..ny {
            let pzj = &self.pz[j * n..(j + 1) * n];
            for i in 0..=j {
                self.p_red[slot] = dot(&self.z_cols[i * n..(i + 1) * n], pzj);
                slot += 1;
            }
        }
        for c in 0..n {
            self.tn2[c] = q[c] + self.tn[c];
        }
        for k in 0..ny {
            self.q_red[k] = dot(&self.z_cols[k * n..(k + 1) * n], &self.tn2);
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
        // A warm start from the last solution, in this step's basis.
        if self.solved && st.warm_start > 0.0 {
            for c in 0..n {
                self.tn[c] = self.x[c] - self.xp[c];
            }
            let y = self.inner.warm_x_mut();
            for (k, yk) in y.iter_mut().enumerate() {
                *yk = dot(&self.z_cols[k * n..(k + 1) * n], &self.tn);
            }
        }
        if st.profile {
            self.inner.add_load_time(t0.elapsed().as_secs_f64());
        }
        let status = self.inner.solve(&self.p_red, &self.q_red, &self.a_red, &self.b_red, st);
        if status.is_solved() {
            // x = x_p + Z y.
            let y = self.inner.x();
            for c in 0..n {
                self.x[c] = self.xp[c] + dot(&self.z_rows[c * ny..(c + 1) * ny], y);
            }
            if !self.x.iter().all(|v| v.is_finite()) {
                return SolveStatus::NonFiniteSolution;
            }
        }
        status
    }

    /// Householder QR of qr (n × me, column-major) in place; false if E is rank deficient.
    fn householder_qr(&mut self) -> bool {
        let (n, me) = (self.n, self.me);
        for j in 0..me {
            let (done, rest) = self.qr.split_at_mut((j + 1) * n);
            let col = &mut done[j * n..];
            let norm = col[j..].iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(norm > 0.0 && norm.is_finite()) {
                return false;
            }
            let alpha = if col[j] > 0.0 { -norm } else { norm };
            // v = x − αe₁ (stored in place), β = 2/(vᵀv) = 1/(norm (norm + |x₀|)).
            col[j] -= alpha;
            let beta = 1.0 / (norm * (norm + (col[j] + alpha).abs()));
            self.beta[j] = beta;
            self.r_diag[j] = alpha;
            for k in 0..me - j - 1 {
                let other = &mut rest[k * n..(k + 1) * n];
                let w = beta * dot(&col[j..], &other[j..]);
                for i in j..n {
                    other[i] -= w * col[i];
                }
            }
        }
        let largest = self.r_diag.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        self.r_diag.iter().all(|v| v.abs() > RANK_TOLERANCE * largest)
    }
}

/// v ← Q v = H₀ H₁ … H_{me−1} v (each H_j = I − β_j v_j v_jᵀ acts on entries j..n).
fn apply_q(qr: &[f64], beta: &[f64], n: usize, me: usize, v: &mut [f64]) {
    for j in (0..me).rev() {
        let h = &qr[j * n..(j + 1) * n];
        let w = beta[j] * dot(&h[j..], &v[j..]);
        for i in j..n {
            v[i] -= w * h[i];
        }
    }
}


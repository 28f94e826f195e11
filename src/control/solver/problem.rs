//! The solver layer's input: one conic problem in Clarabel's standard form
//!
//! ```text
//!     min ½xᵀPx + qᵀx   s.t.   Ax + s = b,   s ∈ K = K_1 × … × K_p,
//! ```
//!
//! P (n × n) given by its upper triangle, A (m × n), both sparse with a fixed
//! pattern, K a list of [`Cone`]s in row order. A [`Problem`] is validated once,
//! when it is made ([`Problem::new`]): the patterns, the lengths of the values
//! and the cone layout cannot change afterwards, only the values can. Whether
//! the values are finite is checked once per solve, by [`Problem::finite`],
//! whose [`Finite`] is what the backends take.
//!
//! The controller writes each level's matrices through a [`Sink`]: once into a
//! [`PatternRecorder`] (which fixes the pattern and the cone layout), then every
//! step into a [`PatternFiller`] that puts the values straight into the recorded
//! slots. Because the same function writes both, the order of entries is the
//! same by construction; explicit zeros are kept, so that Clarabel's
//! `update_A`/`update_P` can overwrite the values in place (which needs
//! `presolve_enable = false` and `input_sparse_dropzeros = false`).

use crate::error::ProblemError;
use std::sync::atomic::{AtomicU64, Ordering};

/// Receives matrix entries in a fixed order.
pub(crate) trait Sink {
    fn entry(&mut self, row: usize, col: usize, value: f64);
}

/// Records the (row, col) of every entry, in order.
#[derive(Default)]
pub(crate) struct PatternRecorder {
    pub rows: Vec<usize>,
    pub cols: Vec<usize>,
    pub values: Vec<f64>,
}

impl Sink for PatternRecorder {
    fn entry(&mut self, row: usize, col: usize, value: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.values.push(value);
    }
}

/// A sparse matrix in compressed sparse column form with a fixed pattern
/// (explicit zeros kept), and the slot of each entry in the order it was written.
#[derive(Clone, Debug)]
pub struct Csc {
    m: usize,
    n: usize,
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    nzval: Vec<f64>,
    /// Entry k of the assembly order lives at `nzval[slot[k]]`.
    slot: Vec<usize>,
    #[cfg(debug_assertions)]
    entry_rc: Vec<(usize, usize)>,
}

impl Csc {
    /// An m × n matrix from its CSC arrays (`colptr` n + 1 entries from 0, nondecreasing,
    /// ending at the number of entries; row indices below m; one value per entry).
    pub fn new(m: usize, n: usize, colptr: Vec<usize>, rowval: Vec<usize>, nzval: Vec<f64>) -> Result<Csc, ProblemError> {
        let consistent = colptr.len() == n + 1
            && colptr[0] == 0
            && colptr.windows(2).all(|w| w[0] <= w[1])
            && colptr[n] == rowval.len()
            && rowval.iter().all(|&r| r < m);
        if !consistent {
            return Err(ProblemError::Pattern { matrix: "matrix", message: format!("inconsistent CSC pattern for {m} × {n}") });
        }
        if nzval.len() != rowval.len() {
            return Err(ProblemError::Length { what: "matrix values", expected: rowval.len(), got: nzval.len() });
        }
        let nnz = rowval.len();
        #[cfg(debug_assertions)]
        let entry_rc = (0..n).flat_map(|c| rowval[colptr[c]..colptr[c + 1]].iter().map(move |&r| (r, c))).collect();
        Ok(Csc {
            m,
            n,
            colptr,
            rowval,
            nzval,
            slot: (0..nnz).collect(),
            #[cfg(debug_assertions)]
            entry_rc,
        })
    }

    /// From recorded entries; entries must not repeat a (row, col).
    pub(crate) fn from_recorder(m: usize, n: usize, rec: &PatternRecorder) -> Csc {
        let nnz = rec.rows.len();
        let mut order: Vec<usize> = (0..nnz).collect();
        order.sort_by_key(|&k| (rec.cols[k], rec.rows[k]));
        let mut colptr = vec![0usize; n + 1];
        let mut rowval = Vec::with_capacity(nnz);
        let mut nzval = Vec::with_capacity(nnz);
        let mut slot = vec![0usize; nnz];
        for (pos, &k) in order.iter().enumerate() {
            debug_assert!(rec.rows[k] < m && rec.cols[k] < n);
            if pos > 0 {
                let prev = order[pos - 1];
                debug_assert!(
                    (rec.cols[prev], rec.rows[prev]) != (rec.cols[k], rec.rows[k]),
                    "duplicate entry ({}, {})",
                    rec.rows[k],
                    rec.cols[k]
                );
            }
            colptr[rec.cols[k] + 1] += 1;
            rowval.push(rec.rows[k]);
            nzval.push(rec.values[k]);
            slot[k] = pos;
        }
        for c in 0..n {
            colptr[c + 1] += colptr[c];
        }
        Csc {
            m,
            n,
            colptr,
            rowval,
            nzval,
            slot,
            #[cfg(debug_assertions)]
            entry_rc: rec.rows.iter().copied().zip(rec.cols.iter().copied()).collect(),
        }
    }

    /// An empty 0 × 0 matrix (no allocation).
    pub(crate) fn empty() -> Csc {
        Csc { m: 0, n: 0, colptr: Vec::new(), rowval: Vec::new(), nzval: Vec::new(), slot: Vec::new(), #[cfg(debug_assertions)] entry_rc: Vec::new() }
    }

    /// Rows.
    pub fn m(&self) -> usize {
        self.m
    }
    /// Columns.
    pub fn n(&self) -> usize {
        self.n
    }
    /// Column pointers (n + 1).
    pub fn colptr(&self) -> &[usize] {
        &self.colptr
    }
    /// Row index of each entry, column after column.
    pub fn rowval(&self) -> &[usize] {
        &self.rowval
    }
    /// Value of each entry, in the order of [`Csc::rowval`].
    pub fn nzval(&self) -> &[f64] {
        &self.nzval
    }
    /// The values as stored (Clarabel's update functions take a sized container).
    pub(crate) fn nzval_vec(&self) -> &Vec<f64> {
        &self.nzval
    }
    /// The pattern and the values to overwrite (the pattern stays).
    pub(crate) fn parts_mut(&mut self) -> (&[usize], &[usize], &mut [f64]) {
        (&self.colptr, &self.rowval, &mut self.nzval)
    }

    /// Writes values into the slots, in the recorded order.
    pub(crate) fn filler(&mut self) -> PatternFiller<'_> {
        PatternFiller { csc: self, next: 0 }
    }
}

/// Writes values into the slots of a [`Csc`], in the recorded order.
pub(crate) struct PatternFiller<'a> {
    csc: &'a mut Csc,
    next: usize,
}

impl PatternFiller<'_> {
    /// True if exactly the recorded number of entries was written.
    pub fn complete(&self) -> bool {
        self.next == self.csc.slot.len()
    }
}

impl Sink for PatternFiller<'_> {
    #[inline]
    fn entry(&mut self, row: usize, col: usize, value: f64) {
        let k = self.next;
        #[cfg(debug_assertions)]
        debug_assert_eq!(self.csc.entry_rc.get(k), Some(&(row, col)), "assembly order changed");
        let _ = (row, col);
        if let Some(&s) = self.csc.slot.get(k) {
            self.csc.nzval[s] = value;
        }
        self.next += 1;
    }
}

/// One cone of K, by its number of rows, in row order (Clarabel's convention: in an
/// SOC the first entry bounds the norm of the rest).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cone {
    /// Equality rows: s = 0.
    Zero(usize),
    /// s ≥ 0.
    Nonneg(usize),
    /// ‖(s₁, …, s_{k−1})‖ ≤ s₀.
    Soc(usize),
}

impl Cone {
    /// Its number of rows.
    pub fn dim(&self) -> usize {
        match *self {
            Cone::Zero(k) | Cone::Nonneg(k) | Cone::Soc(k) => k,
        }
    }
}

/// Names a problem's pattern and cone layout: a solver sized for one takes only
/// problems of the same id (the same problem, or a clone, with other values).
static NEXT_PATTERN: AtomicU64 = AtomicU64::new(1);

/// One conic problem with a fixed structure.
#[derive(Clone, Debug)]
pub struct Problem {
    p: Csc,
    q: Vec<f64>,
    a: Csc,
    b: Vec<f64>,
    cones: Vec<Cone>,
    pattern: u64,
}

impl Problem {
    /// The problem with P (n × n, upper triangle), q (n), A (m × n), b (m) and the
    /// cones in row order. Fails if the dimensions do not fit together, P has
    /// entries below its diagonal, or the cones do not cover A's m rows.
    pub fn new(p: Csc, q: Vec<f64>, a: Csc, b: Vec<f64>, cones: Vec<Cone>) -> Result<Problem, ProblemError> {
        let (n, m) = (q.len(), b.len());
        if a.n != n || a.m != m {
            return Err(ProblemError::Pattern { matrix: "A", message: format!("is {} × {}, expected {m} × {n} (b × q)", a.m, a.n) });
        }
        if p.n != n || p.m != n {
            return Err(ProblemError::Pattern { matrix: "P", message: format!("is {} × {}, expected {n} × {n}", p.m, p.n) });
        }
        if (0..n).any(|c| p.rowval[p.colptr[c]..p.colptr[c + 1]].iter().any(|&r| r > c)) {
            return Err(ProblemError::Pattern { matrix: "P", message: "entries below the diagonal (give its upper triangle)".into() });
        }
        let covered: usize = cones.iter().map(|c| c.dim()).sum();
        if covered != m {
            return Err(ProblemError::Cones { covered, rows: m });
        }
        Ok(Problem { p, q, a, b, cones, pattern: NEXT_PATTERN.fetch_add(1, Ordering::Relaxed) })
    }

    /// A placeholder (no allocation) while a level's problem is taken out of its structure.
    pub(crate) fn empty() -> Problem {
        Problem { p: Csc::empty(), q: Vec::new(), a: Csc::empty(), b: Vec::new(), cones: Vec::new(), pattern: 0 }
    }

    /// Replaces the values (same lengths as the pattern's).
    pub fn set_values(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64]) -> Result<(), ProblemError> {
        for (what, expected, got) in [("P values", self.p.nzval.len(), p.len()), ("q", self.q.len(), q.len()), ("A values", self.a.nzval.len(), a.len()), ("b", self.b.len(), b.len())] {
            if expected != got {
                return Err(ProblemError::Length { what, expected, got });
            }
        }
        self.p.nzval.copy_from_slice(p);
        self.q.copy_from_slice(q);
        self.a.nzval.copy_from_slice(a);
        self.b.copy_from_slice(b);
        Ok(())
    }

    /// Variables.
    pub fn n(&self) -> usize {
        self.q.len()
    }
    /// Rows of A.
    pub fn m(&self) -> usize {
        self.b.len()
    }
    pub fn p(&self) -> &Csc {
        &self.p
    }
    pub fn q(&self) -> &[f64] {
        &self.q
    }
    pub fn a(&self) -> &Csc {
        &self.a
    }
    pub fn b(&self) -> &[f64] {
        &self.b
    }
    pub fn cones(&self) -> &[Cone] {
        &self.cones
    }
    /// True if the problem has equality rows (a zero cone with rows).
    pub fn has_equality_rows(&self) -> bool {
        self.cones.iter().any(|c| matches!(c, Cone::Zero(k) if *k > 0))
    }
    /// q and b as stored (Clarabel's update functions take a sized container).
    pub(crate) fn q_vec(&self) -> &Vec<f64> {
        &self.q
    }
    pub(crate) fn b_vec(&self) -> &Vec<f64> {
        &self.b
    }
    pub(crate) fn pattern_id(&self) -> u64 {
        self.pattern
    }

    /// A's values, to write through a [`PatternFiller`].
    pub(crate) fn a_mut(&mut self) -> &mut Csc {
        &mut self.a
    }
    /// P's values and q, to write together.
    pub(crate) fn objective_mut(&mut self) -> (&mut Csc, &mut [f64]) {
        (&mut self.p, &mut self.q)
    }
    pub(crate) fn b_mut(&mut self) -> &mut [f64] {
        &mut self.b
    }

    /// The problem if every value is finite: the one finiteness check of a solve.
    pub fn finite(&self) -> Option<Finite<'_>> {
        let finite = self.a.nzval.iter().chain(&self.b).chain(&self.p.nzval).chain(&self.q).all(|x| x.is_finite());
        finite.then_some(Finite(self))
    }
}

/// A [`Problem`] whose values were found finite ([`Problem::finite`]): what a
/// backend solves, so that none checks the data again.
#[derive(Clone, Copy, Debug)]
pub struct Finite<'a>(&'a Problem);

impl<'a> Finite<'a> {
    pub fn problem(&self) -> &'a Problem {
        self.0
    }
}

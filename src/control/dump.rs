//! JSON at the edge: each level's problem and solution as written by `ptsc
//! control --dump`, by the `PTSC_DENSE_DUMP` debug aid, and read back by the
//! tests and `examples/dense_replay`. These are data-transfer types only; the
//! solver layer takes a validated [`Problem`], never these.
//!
//! Format (one level): `{"P": csc, "q": [..], "A": csc, "b": [..], "cones":
//! [{"zero": k} | {"nonneg": k} | {"soc": k}, ..], "x": [..], "status": ".."}`
//! with csc = `{"m", "n", "colptr", "rowval", "nzval"}` (P upper triangular).

use super::solver::{Cone, Csc, Problem, SolveStatus};
use super::Controller;
use crate::error::ProblemError;
use serde::{Deserialize, Serialize};

/// A sparse matrix as written to JSON dumps.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CscJson {
    pub m: usize,
    pub n: usize,
    pub colptr: Vec<usize>,
    pub rowval: Vec<usize>,
    pub nzval: Vec<f64>,
}

/// A cone as written to JSON dumps: `{"zero": k}`, `{"nonneg": k}` or `{"soc": k}`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ConeJson {
    Zero(usize),
    Nonneg(usize),
    Soc(usize),
}

/// One level's problem in Clarabel's standard form, min ½xᵀPx + qᵀx s.t.
/// Ax + s = b, s ∈ K (P upper triangular), with the solution found for it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StandardForm {
    #[serde(rename = "P")]
    pub p: CscJson,
    pub q: Vec<f64>,
    #[serde(rename = "A")]
    pub a: CscJson,
    pub b: Vec<f64>,
    pub cones: Vec<ConeJson>,
    pub x: Vec<f64>,
    pub status: String,
}

impl From<&Csc> for CscJson {
    fn from(c: &Csc) -> CscJson {
        CscJson { m: c.m(), n: c.n(), colptr: c.colptr().to_vec(), rowval: c.rowval().to_vec(), nzval: c.nzval().to_vec() }
    }
}

impl From<Cone> for ConeJson {
    fn from(c: Cone) -> ConeJson {
        match c {
            Cone::Zero(k) => ConeJson::Zero(k),
            Cone::Nonneg(k) => ConeJson::Nonneg(k),
            Cone::Soc(k) => ConeJson::Soc(k),
        }
    }
}

impl From<ConeJson> for Cone {
    fn from(c: ConeJson) -> Cone {
        match c {
            ConeJson::Zero(k) => Cone::Zero(k),
            ConeJson::Nonneg(k) => Cone::Nonneg(k),
            ConeJson::Soc(k) => Cone::Soc(k),
        }
    }
}

impl StandardForm {
    /// A problem and a solution of it, with a status text.
    pub fn new(problem: &Problem, x: &[f64], status: String) -> StandardForm {
        StandardForm {
            p: problem.p().into(),
            q: problem.q().to_vec(),
            a: problem.a().into(),
            b: problem.b().to_vec(),
            cones: problem.cones().iter().map(|&c| c.into()).collect(),
            x: x.to_vec(),
            status,
        }
    }

    /// The problem read back (validated as any [`Problem`]).
    pub fn problem(&self) -> Result<Problem, ProblemError> {
        let csc = |c: &CscJson| Csc::new(c.m, c.n, c.colptr.clone(), c.rowval.clone(), c.nzval.clone());
        Problem::new(csc(&self.p)?, self.q.clone(), csc(&self.a)?, self.b.clone(), self.cones.iter().map(|&c| c.into()).collect())
    }
}

/// Every level's problem of the controller's last step, with its solution and status.
pub fn standard_forms(ctrl: &Controller) -> Vec<StandardForm> {
    ctrl.current_levels().iter().map(|l| StandardForm::new(&l.problem, &l.x, format!("{:?}", l.status))).collect()
}

/// Debug aid: with `PTSC_DENSE_DUMP=<dir>` (native only), a level problem the dense
/// solver did not solve is written to `<dir>/dense_fail_<k>.json` as a
/// [`StandardForm`] (`status` = the dense status, `x` = the last x before this
/// solve). Reads the environment only on a failure (which falls back to Clarabel).
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn dense_failure(problem: &Problem, x: &[f64], status: SolveStatus, iterations: u32) {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let Some(dir) = std::env::var_os("PTSC_DENSE_DUMP") else { return };
    let k = COUNT.fetch_add(1, Ordering::Relaxed);
    let f = StandardForm::new(problem, x, format!("{status:?} after {iterations} iterations"));
    if let Ok(text) = serde_json::to_string(&f) {
        let _ = std::fs::write(std::path::Path::new(&dir).join(format!("dense_fail_{k}.json")), text);
    }
}
#[cfg(target_arch = "wasm32")]
pub(crate) fn dense_failure(_problem: &Problem, _x: &[f64], _status: SolveStatus, _iterations: u32) {}

//! A level problem read back from a `StandardForm` JSON dump, and Clarabel on it
//! with the controller's settings. Shared by the dense solver's tests and the
//! `dense_replay` example (which includes this file by path).

use ptsc::control::dense_ipm::DenseIpm;
use ptsc::control::{ConeJson, ControllerSettings};

/// A level problem read back from a `StandardForm` JSON dump (`PTSC_DENSE_DUMP`, `ptsc control --dump`).
pub struct Dumped {
    pub n: usize,
    pub m: usize,
    pub p_colptr: Vec<usize>,
    pub p_rowval: Vec<usize>,
    pub p: Vec<f64>,
    pub q: Vec<f64>,
    pub a_colptr: Vec<usize>,
    pub a_rowval: Vec<usize>,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub cones: Vec<ConeJson>,
    /// The solution the controller's solver returned (the example compares with it).
    #[allow(dead_code)]
    pub x: Vec<f64>,
}

pub fn read_dump(path: &std::path::Path) -> Dumped {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let us = |x: &serde_json::Value| -> Vec<usize> { x.as_array().unwrap().iter().map(|y| y.as_u64().unwrap() as usize).collect() };
    let fs = |x: &serde_json::Value| -> Vec<f64> { x.as_array().unwrap().iter().map(|y| y.as_f64().unwrap()).collect() };
    let cones: Vec<ConeJson> = v["cones"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let (k, d) = c.as_object().unwrap().iter().next().unwrap();
            let d = d.as_u64().unwrap() as usize;
            match k.as_str() {
                "zero" => ConeJson::Zero(d),
                "nonneg" => ConeJson::Nonneg(d),
                _ => ConeJson::Soc(d),
            }
        })
        .collect();
    let (a, p) = (&v["A"], &v["P"]);
    Dumped {
        n: a["n"].as_u64().unwrap() as usize,
        m: a["m"].as_u64().unwrap() as usize,
        p_colptr: us(&p["colptr"]),
        p_rowval: us(&p["rowval"]),
        p: fs(&p["nzval"]),
        q: fs(&v["q"]),
        a_colptr: us(&a["colptr"]),
        a_rowval: us(&a["rowval"]),
        a: fs(&a["nzval"]),
        b: fs(&v["b"]),
        cones,
        x: fs(&v["x"]),
    }
}

impl Dumped {
    pub fn dense(&self) -> DenseIpm {
        DenseIpm::new(self.n, self.m, &self.p_colptr, &self.p_rowval, &self.a_colptr, &self.a_rowval, &self.cones).unwrap()
    }
    /// Clarabel with the controller's settings: (status, iterations, x).
    pub fn clarabel(&self) -> (clarabel::solver::SolverStatus, u32, Vec<f64>) {
        use clarabel::algebra::CscMatrix;
        use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SupportedConeT};
        let cs = ControllerSettings::default();
        let settings = DefaultSettings {
            verbose: false,
            max_iter: cs.max_iter,
            tol_gap_abs: cs.tol_gap,
            tol_gap_rel: cs.tol_gap,
            tol_feas: cs.tol_feas,
            equilibrate_enable: cs.equilibrate,
            iterative_refinement_enable: cs.iterative_refinement,
            static_regularization_constant: cs.static_regularization,
            presolve_enable: false,
            input_sparse_dropzeros: false,
            ..DefaultSettings::default()
        };
        let p = CscMatrix::new(self.n, self.n, self.p_colptr.clone(), self.p_rowval.clone(), self.p.clone());
        let a = CscMatrix::new(self.m, self.n, self.a_colptr.clone(), self.a_rowval.clone(), self.a.clone());
        let cones: Vec<SupportedConeT<f64>> = self
            .cones
            .iter()
            .map(|c| match *c {
                ConeJson::Zero(k) => SupportedConeT::ZeroConeT(k),
                ConeJson::Nonneg(k) => SupportedConeT::NonnegativeConeT(k),
                ConeJson::Soc(k) => SupportedConeT::SecondOrderConeT(k),
            })
            .collect();
        let mut s = DefaultSolver::new(&p, &self.q, &a, &self.b, &cones, settings).unwrap();
        s.solve();
        (s.solution.status, s.solution.iterations, s.solution.x.clone())
    }
}

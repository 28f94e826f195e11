//! A level problem read back from a `StandardForm` JSON dump, and Clarabel on it
//! with the controller's settings. Shared by the dense solver's tests and the
//! `dense_replay` example (which includes this file by path).

use ptsc::control::dump::{ConeJson, StandardForm};
use ptsc::control::solver::{DenseMethod, DenseSolver, Problem};
use ptsc::control::ControllerSettings;

/// A level problem read back from a `StandardForm` JSON dump (`PTSC_DENSE_DUMP`, `ptsc control --dump`).
pub struct Dumped {
    /// The dump as read.
    pub form: StandardForm,
    /// Its problem, validated.
    pub problem: Problem,
    /// Variables.
    pub n: usize,
    /// The solution the controller's solver returned (the example compares with it).
    #[allow(dead_code)]
    pub x: Vec<f64>,
}

pub fn read_dump(path: &std::path::Path) -> Dumped {
    let form: StandardForm = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let problem = form.problem().unwrap();
    Dumped { n: form.a.n, x: form.x.clone(), problem, form }
}

impl Dumped {
    /// The dense solver for it (no equality rows).
    pub fn dense(&self) -> DenseSolver {
        DenseSolver::new(&self.problem, DenseMethod::Direct).unwrap()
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
        let (f, n) = (&self.form, self.n);
        let p = CscMatrix::new(n, n, f.p.colptr.clone(), f.p.rowval.clone(), f.p.nzval.clone());
        let a = CscMatrix::new(f.a.m, n, f.a.colptr.clone(), f.a.rowval.clone(), f.a.nzval.clone());
        let cones: Vec<SupportedConeT<f64>> = f
            .cones
            .iter()
            .map(|c| match *c {
                ConeJson::Zero(k) => SupportedConeT::ZeroConeT(k),
                ConeJson::Nonneg(k) => SupportedConeT::NonnegativeConeT(k),
                ConeJson::Soc(k) => SupportedConeT::SecondOrderConeT(k),
            })
            .collect();
        let mut s = DefaultSolver::new(&p, &f.q, &a, &f.b, &cones, settings).unwrap();
        s.solve();
        (s.solution.status, s.solution.iterations, s.solution.x.clone())
    }
}

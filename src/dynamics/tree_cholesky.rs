//! H⁻¹ without forming it: the LᵀL factorization of the mass matrix that
//! exploits branch-induced sparsity (Featherstone, RBDA §6.5). The controller
//! solves with it for the inverse operational-space inertias of eqs. (18)-(19).

use crate::model::Model;
use nalgebra::DMatrix;

/// H = LᵀL with L lower triangular and `L[i][j] ≠ 0` only where dof j is on
/// the path from dof i to the root: no fill-in (RBDA Table 6.3).
#[derive(Clone, Debug)]
pub struct TreeCholesky {
    /// L in the lower triangle (the upper triangle is not used).
    l: DMatrix<f64>,
    /// Parent dof of each dof (`usize::MAX` at a root).
    parent: Vec<usize>,
}

const ROOT: usize = usize::MAX;

impl TreeCholesky {
    pub fn new(model: &Model) -> TreeCholesky {
        TreeCholesky { l: DMatrix::zeros(model.nv, model.nv), parent: model.dof_parent.clone() }
    }

    /// Factors `h` (only its lower triangle on the tree pattern is read).
    /// Returns false if H is not positive definite (or not finite).
    pub fn factor(&mut self, h: &DMatrix<f64>) -> bool {
        let n = self.parent.len();
        debug_assert_eq!(h.nrows(), n);
        let l = &mut self.l;
        for k in 0..n {
            let mut i = k;
            while i != ROOT {
                l[(k, i)] = h[(k, i)];
                i = self.parent[i];
            }
        }
        for k in (0..n).rev() {
            let d = l[(k, k)];
            if !(d > 0.0 && d.is_finite()) {
                return false;
            }
            let s = d.sqrt();
            l[(k, k)] = s;
            let mut i = self.parent[k];
            while i != ROOT {
                l[(k, i)] /= s;
                i = self.parent[i];
            }
            let mut i = self.parent[k];
            while i != ROOT {
                let lki = l[(k, i)];
                let mut j = i;
                while j != ROOT {
                    l[(i, j)] -= lki * l[(k, j)];
                    j = self.parent[j];
                }
                i = self.parent[i];
            }
        }
        true
    }

    /// x ← H⁻¹ x.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let n = self.parent.len();
        debug_assert_eq!(x.len(), n);
        let l = &self.l;
        // Lᵀ y = x, leaves first: y_k = x_k / L_kk, then remove it from the ancestors.
        // A zero stays zero (a column of S_aᵀ or J_spᵀ is zero off its dof's or foot's
        // path to the root, and only that path is touched).
        for k in (0..n).rev() {
            if x[k] == 0.0 {
                continue;
            }
            let yk = x[k] / l[(k, k)];
            x[k] = yk;
            let mut i = self.parent[k];
            while i != ROOT {
                x[i] -= l[(k, i)] * yk;
                i = self.parent[i];
            }
        }
        // L z = y, root first.
        for k in 0..n {
            let mut s = x[k];
            let mut i = self.parent[k];
            while i != ROOT {
                s -= l[(k, i)] * x[i];
                i = self.parent[i];
            }
            x[k] = s / l[(k, k)];
        }
    }

    /// Every column of `x` ← H⁻¹ column, for the first `ncols` columns.
    pub fn solve_columns(&self, x: &mut DMatrix<f64>, ncols: usize) {
        for c in 0..ncols {
            self.solve_in_place(x.column_mut(c).as_mut_slice());
        }
    }
}

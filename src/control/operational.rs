//! The operational-space quantities of the conic formulation (eqs. 17-19):
//! X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)] by the tree-structured LᵀL factorization of H
//! ([`crate::dynamics::TreeCholesky`], no fill-in; H⁻¹ is never formed), then
//! Λ = [Λ_tτ⁻¹ Λ_ts⁻¹] = A_t X over each task row's structural dofs and b_t.

use super::Controller;

impl Controller {
    /// X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)], Λ = A_t X[:, ..nu+3nc], b_t (eqs. 17-19). False if H is not positive definite.
    pub(super) fn operational_quantities(&mut self, nc: usize) -> bool {
        let ws = &mut self.ws;
        let (nv, nu) = (self.nv, self.nu);
        if !ws.chol.factor(&self.data.mass_matrix) {
            return false;
        }
        let ncols = nu + 3 * nc;
        ws.x.fill(0.0);
        for (a, entries) in self.actuation.columns.iter().enumerate() {
            for &(d, g) in entries {
                ws.x[(d, a)] = g;
            }
        }
        for r in 0..3 * nc {
            for c in 0..nv {
                ws.x[(c, nu + r)] = ws.jsp[(r, c)];
            }
        }
        for c in 0..nv {
            ws.x[(c, ncols)] = self.data.nonlinear_effects[c];
        }
        ws.chol.solve_columns(&mut ws.x, ncols + 1);
        // Λ = A_t X over each row's structural dofs (a pose row is one dof, a foot
        // row its leg's path, a momentum row every dof), and eq. (17):
        // b_t = ṙ_c + A_t H⁻¹(Cq̇ + G) − Ȧ_t q̇. Row d of X is copied out contiguous
        // (Xᵀ) first, so that each row of Λ is a sum of contiguous axpys (timings in
        // docs/performance.md).
        let stride = ws.xt.nrows();
        for d in 0..nv {
            let xt = &mut ws.xt.as_mut_slice()[d * stride..][..=ncols];
            for (c, v) in xt.iter_mut().enumerate() {
                *v = ws.x[(d, c)];
            }
        }
        for (r, dofs) in self.row_dofs.iter().enumerate() {
            let acc = &mut ws.row_acc[..=ncols];
            acc.fill(0.0);
            for &d in dofs {
                let a = ws.a_t[(r, d)];
                let xt = &ws.xt.as_slice()[d * stride..][..=ncols];
                acc.iter_mut().zip(xt).for_each(|(o, &x)| *o += a * x);
            }
            for c in 0..ncols {
                ws.lambda[(r, c)] = acc[c];
            }
            ws.b_t[r] = ws.rate[r] + acc[ncols] - ws.bias[r];
        }
        true
    }
}

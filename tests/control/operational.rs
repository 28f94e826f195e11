//! The task-space quantities of the conic formulation against dense references:
//! the tree LᵀL solve against a dense inverse, and Λ_tτ⁻¹, Λ_ts⁻¹, b_t
//! (eqs. 17-19) against A_t H⁻¹ S_aᵀ, A_t H⁻¹ J_spᵀ with an explicitly inverted H.


use nalgebra::{DMatrix, DVector};
use ptsc::control::presets::{hold_current_pose, humanoid_controller, HumanoidGains, HumanoidStack};
use ptsc::control::{ControllerSettings, Support};
use ptsc::dynamics::TreeCholesky;
use ptsc::dynamics::{crba, forward_kinematics, frame_jacobian, nonlinear_effects};
use ptsc::model::{Data, Model};
use rand::Rng;

use crate::support::humanoid;

fn max_abs(m: &[f64]) -> f64 {
    m.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

#[test]
fn tree_cholesky_solves_like_a_dense_inverse() {
    let mut models: Vec<Model> = (0..5).map(|s| crate::support::random::random_tree(40 + s, 5 + 3 * s as usize, s % 2 == 1)).collect();
    models.push(humanoid());
    for model in &models {
        let mut data = Data::new(model);
        let mut chol = TreeCholesky::new(model);
        for seed in 0..4 {
            let (q, _, _) = crate::support::random::random_state(model, seed);
            let h = crba(model, &mut data, &q).clone();
            assert!(chol.factor(&h), "{}: H not factored", model.name);
            let mut rng = crate::support::random::rng(seed + 9);
            let b: Vec<f64> = (0..model.nv).map(|_| rng.random_range(-3.0..3.0)).collect();
            let mut x = b.clone();
            chol.solve_in_place(&mut x);
            let reference = h.clone().lu().solve(&DVector::from_column_slice(&b)).expect("H invertible");
            let err = crate::support::random::rel_err(&x, reference.as_slice());
            assert!(err < 1e-10, "{}: LᵀL solve differs from the dense solve by {err}", model.name);
        }
    }
}

#[test]
fn tree_cholesky_rejects_an_indefinite_matrix() {
    let model = humanoid();
    let mut chol = TreeCholesky::new(&model);
    let mut h = DMatrix::identity(model.nv, model.nv);
    h[(3, 3)] = -1.0;
    assert!(!chol.factor(&h));
    h[(3, 3)] = f64::NAN;
    assert!(!chol.factor(&h));
}

#[test]
fn lambda_blocks_and_b_t_match_a_dense_inverse() {
    let model = humanoid();
    let nominal = model.neutral();
    let (mut ctrl, ids) =
        humanoid_controller(&model, ControllerSettings::default(), &nominal, &HumanoidGains::default(), HumanoidStack::Kick).unwrap();
    let mut data = Data::new(&model);
    let mut jac = DMatrix::zeros(6, model.nv);
    let point_sites: Vec<usize> = ctrl.point_names().iter().map(|n| model.site_id(n).unwrap()).collect();
    for seed in 0..6u64 {
        let (q, v, _) = crate::support::random::random_state(&model, 100 + seed);
        hold_current_pose(&model, &mut ctrl, &ids, &q, None).unwrap();
        let support = [Support::all(2), Support::only(0), Support::only(1)][seed as usize % 3];
        ctrl.step(&model, &q, &v, support).unwrap();
        let ts = ctrl.task_space();
        // Dense references.
        let h = crba(&model, &mut data, &q).clone();
        let n = nonlinear_effects(&model, &mut data, &q, &v).clone();
        forward_kinematics(&model, &mut data, &q, &v);
        let hinv = h.clone().try_inverse().expect("H invertible");
        let mut sa_t = DMatrix::zeros(model.nv, model.nu());
        let mut col = vec![0.0; model.nv];
        for a in 0..model.nu() {
            model.actuator_moment(a, &mut col);
            sa_t.column_mut(a).copy_from_slice(&col);
        }
        let np = ts.active_points.len();
        let mut jsp = DMatrix::zeros(3 * np, model.nv);
        for (c, &p) in ts.active_points.iter().enumerate() {
            let site = &model.sites[point_sites[p]];
            frame_jacobian(&model, &data, site.body, &site.body_from_frame, &mut jac);
            jsp.rows_mut(3 * c, 3).copy_from(&jac.rows(3, 3));
        }
        let jerr = max_abs((&jsp - ts.contact_jacobian).as_slice());
        assert!(jerr < 1e-12, "seed {seed}: J_sp differs from the site Jacobians by {jerr}");
        let lt = ts.a_t * &hinv * &sa_t;
        let ls = ts.a_t * &hinv * jsp.transpose();
        let bt = ts.rate + ts.a_t * &hinv * &n - ts.bias;
        let scale = max_abs(lt.as_slice()).max(1.0);
        let e1 = max_abs((&lt - ts.lambda_tau).as_slice()) / scale;
        let e2 = max_abs((&ls - ts.lambda_s).as_slice()) / max_abs(ls.as_slice()).max(1.0);
        let e3 = max_abs((&bt - ts.b_t).as_slice()) / max_abs(bt.as_slice()).max(1.0);
        assert!(e1 < 1e-10, "seed {seed}: Λ_tτ⁻¹ relative error {e1}");
        assert!(e2 < 1e-10, "seed {seed}: Λ_ts⁻¹ relative error {e2}");
        assert!(e3 < 1e-10, "seed {seed}: b_t relative error {e3}");
        assert_eq!(ts.lambda_s.ncols(), 3 * np);
        assert_eq!(np, if support == Support::all(2) { 8 } else { 4 });
    }
}

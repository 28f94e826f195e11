//! The per-step algorithms allocate nothing once `Data` is built (counting allocator).


use nalgebra::DMatrix;
use ptsc::dynamics::*;
use ptsc::model::Data;

#[test]
fn dynamics_algorithms_do_not_allocate() {
    let models = vec![
        crate::support::random::random_tree(3, 12, true),
        ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").expect("humanoid26 loads"),
    ];
    for model in &models {
        let (q, v, a) = crate::support::random::random_state(model, 1);
        let mut data = Data::new(model);
        let mut jac = DMatrix::zeros(6, model.nv);
        let mut q_next = q.clone();
        let before = crate::support::alloc::allocations();
        for _ in 0..3 {
            forward_kinematics(model, &mut data, &q, &v);
            update_sites(model, &mut data);
            center_of_mass(model, &mut data);
            rnea(model, &mut data, &q, &v, &a);
            nonlinear_effects(model, &mut data, &q, &v);
            gravity_forces(model, &mut data, &q);
            crba(model, &mut data, &q);
            aba(model, &mut data, &q, &v, &a);
            ccrba(model, &mut data, &q, &v);
            centroidal_momentum(model, &mut data, &q, &v);
            for s in &model.sites {
                frame_jacobian(model, &data, s.body, &s.body_from_frame, &mut jac);
                frame_acceleration_bias(&data, s.body, &s.body_from_frame);
            }
            kinetic_energy(model, &data, &v);
            potential_energy(model, &data);
            model.integrate(&q, &v, 1e-3, &mut q_next);
            model.normalize(&mut q_next);
        }
        let after = crate::support::alloc::allocations();
        assert_eq!(after - before, 0, "{}: {} allocations in the loop", model.name, after - before);
    }
}

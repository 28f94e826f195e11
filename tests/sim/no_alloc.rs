//! `Simulator::step` allocates nothing once the simulator is built (counting allocator):
//! with contacts on uneven terrain, pushes starting and ending, saturation and limits.

use nalgebra::Vector3;
use ptsc::sim::{ContactPoints, SimSettings, Simulator, Terrain};

#[test]
fn step_does_not_allocate() {
    let model = crate::support::humanoid();
    for (terrain, lattice) in [(Terrain::uneven(2), 2), (Terrain::slippery(), 3)] {
        let settings = SimSettings {
            contact_points: ContactPoints {
                sole_lattice: lattice,
                ..ContactPoints::default()
            },
            ..SimSettings::default()
        };
        let mut sim = Simulator::new(model.clone(), settings, terrain).expect("simulator");
        let mut q = model.qpos0.clone();
        q[0] = 0.5;
        q[2] += 0.1;
        sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
        // The knees driven into their limits with more than the motors give (saturation).
        let ctrl: Vec<f64> = model
            .actuators
            .iter()
            .map(|a| if a.name.ends_with("knee") { -400.0 } else { 0.0 })
            .collect();
        let before = crate::support::alloc::allocations();
        for k in 0..3000 {
            if k % 500 == 0 {
                sim.push("pelvis", Vector3::new(50.0, 0.0, 0.0), 0.05).expect("push");
                sim.push_wrench(
                    3,
                    Vector3::zeros(),
                    Vector3::new(0.0, 5.0, 0.0),
                    Vector3::new(0.0, 0.0, 1.0),
                    0.01,
                )
                .expect("push");
            }
            let out = sim.step(&ctrl).expect("step");
            std::hint::black_box(out.ground_wrench);
        }
        let after = crate::support::alloc::allocations();
        assert!(sim.has_fallen(), "the run exercised the body points");
        assert_eq!(after - before, 0, "{} allocations in 3000 steps", after - before);
    }
}

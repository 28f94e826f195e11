//! WebAssembly smoke test: the crate's maths, compiled to wasm32 and run in Node.
//!
//! Run with `wasm-pack test --node --release -- --test wasm_smoke` (part of
//! `make test`). Natively this file compiles to nothing (`cargo test` lists
//! it with 0 tests); the same identities are meant to hold on both targets.
//!
//! Each check is an identity on seeded random values, so it can fail: a wrong
//! sign or transpose in `ptsc::spatial` breaks it on wasm as it would natively.
//!
//! Beyond the spatial algebra, it runs a representative part of the native
//! suite as wasm: dynamics identities on the humanoid (rnea(aba(τ)) = τ,
//! ½ vᵀHv = kinetic energy, A_G v = h_G), a short closed-loop balance and a
//! whole kick at the paper's 200 Hz, judged from the simulator's state. Keep
//! additions cheap: this runs in Node, in release, within the CI time limit.
//! Anything that needs threads or OS randomness does not run here (see ARCHITECTURE.md).
#![cfg(target_arch = "wasm32")]

use ptsc::spatial::{axis_angle_rotation, Force, Inertia, Matrix3, Motion, Transform, Vector3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use wasm_bindgen_test::*;

#[path = "support/cross_target.rs"]
mod cross_target;

const SEED: u64 = 0x5eed_2013;
const CASES: usize = 32;

fn vec3(rng: &mut SmallRng) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    )
}

/// A rigid transform with a rotation of at least 0.5 rad, so no case is trivial.
fn transform(rng: &mut SmallRng) -> Transform {
    let axis = loop {
        let a = vec3(rng);
        if a.norm() > 0.1 {
            break a.normalize();
        }
    };
    let angle = rng.random_range(0.5..3.0);
    Transform::new(axis_angle_rotation(&axis, angle), vec3(rng) * 2.0)
}

fn motion(rng: &mut SmallRng) -> Motion {
    Motion::new(vec3(rng), vec3(rng))
}

fn force(rng: &mut SmallRng) -> Force {
    Force::new(vec3(rng), vec3(rng))
}

/// A physically valid body inertia: positive mass, positive-definite
/// rotational inertia about an offset centre of mass.
fn inertia(rng: &mut SmallRng) -> Inertia {
    let mass = rng.random_range(0.5..10.0);
    let l = Matrix3::from_fn(|_, _| rng.random_range(-0.3..0.3));
    let inertia_com = l * l.transpose() + Matrix3::identity() * 0.01;
    Inertia::from_com(mass, vec3(rng) * 0.5, inertia_com)
}

fn assert_close(what: &str, case: usize, got: f64, want: f64) {
    let tol = 1e-10 * (1.0 + want.abs());
    assert!(
        (got - want).abs() <= tol,
        "{what}, case {case}: got {got:e}, want {want:e} (seed {SEED:#x})"
    );
}

fn assert_vec_close(what: &str, case: usize, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(want) {
        assert_close(what, case, *g, *w);
    }
}

fn transform_parts(x: &Transform) -> Vec<f64> {
    x.rotation
        .iter()
        .chain(x.translation.iter())
        .copied()
        .collect()
}

fn inertia_parts(i: &Inertia) -> Vec<f64> {
    std::iter::once(i.mass)
        .chain(i.first_moment.iter().copied())
        .chain(i.inertia_origin.iter().copied())
        .collect()
}

#[wasm_bindgen_test]
fn transform_composed_with_inverse_is_identity() {
    let mut rng = SmallRng::seed_from_u64(SEED);
    let identity = transform_parts(&Transform::IDENTITY);
    for case in 0..CASES {
        let a_from_b = transform(&mut rng);
        let b_from_a = a_from_b.inverse();
        assert_vec_close(
            "X X⁻¹ = 1",
            case,
            &transform_parts(&(a_from_b * b_from_a)),
            &identity,
        );
        assert_vec_close(
            "X⁻¹ X = 1",
            case,
            &transform_parts(&(b_from_a * a_from_b)),
            &identity,
        );

        // act and inv_act undo each other, and agree with the inverse transform.
        let m = motion(&mut rng);
        let back = a_from_b.inv_act_motion(&a_from_b.act_motion(&m));
        assert_vec_close(
            "X⁻¹(X m) = m",
            case,
            back.to_vector().as_slice(),
            m.to_vector().as_slice(),
        );
        let via_inverse = b_from_a.act_motion(&m);
        let direct = a_from_b.inv_act_motion(&m);
        assert_vec_close(
            "inv_act = inverse().act",
            case,
            direct.to_vector().as_slice(),
            via_inverse.to_vector().as_slice(),
        );
    }
}

#[wasm_bindgen_test]
fn transform_composition_matches_acting_twice() {
    let mut rng = SmallRng::seed_from_u64(SEED + 1);
    for case in 0..CASES {
        let (a_from_b, b_from_c) = (transform(&mut rng), transform(&mut rng));
        let m = motion(&mut rng);
        let composed = (a_from_b * b_from_c).act_motion(&m);
        let twice = a_from_b.act_motion(&b_from_c.act_motion(&m));
        assert_vec_close(
            "(X1 X2) m = X1 (X2 m)",
            case,
            composed.to_vector().as_slice(),
            twice.to_vector().as_slice(),
        );
    }
}

#[wasm_bindgen_test]
fn inertia_transformed_and_back_is_unchanged() {
    let mut rng = SmallRng::seed_from_u64(SEED + 2);
    for case in 0..CASES {
        let body = inertia(&mut rng);
        let a_from_b = transform(&mut rng);
        let moved = body.transformed(&a_from_b);
        // Not a no-op: the first moment really changes frame.
        assert!(
            (moved.first_moment - body.first_moment).norm() > 1e-6,
            "case {case}: transform had no effect"
        );
        let back = moved.transformed(&a_from_b.inverse());
        assert_vec_close(
            "X⁻¹·(X·I) = I",
            case,
            &inertia_parts(&back),
            &inertia_parts(&body),
        );

        // Momentum is frame-covariant: (X I)(X v) = X* (I v), and so is kinetic energy.
        let v = motion(&mut rng);
        let lhs = moved.mul_motion(&a_from_b.act_motion(&v));
        let rhs = a_from_b.act_force(&body.mul_motion(&v));
        assert_vec_close(
            "(X I)(X v) = X*(I v)",
            case,
            lhs.to_vector().as_slice(),
            rhs.to_vector().as_slice(),
        );
        assert_close(
            "kinetic energy",
            case,
            moved.kinetic_energy(&a_from_b.act_motion(&v)),
            body.kinetic_energy(&v),
        );
        assert!(
            body.kinetic_energy(&v) > 0.0,
            "case {case}: kinetic energy must be positive"
        );
    }
}

#[wasm_bindgen_test]
fn power_is_invariant_under_transform() {
    let mut rng = SmallRng::seed_from_u64(SEED + 3);
    for case in 0..CASES {
        let a_from_b = transform(&mut rng);
        let (m, f) = (motion(&mut rng), force(&mut rng));
        let power = m.dot(&f);
        assert_close(
            "(X m)·(X* f) = m·f",
            case,
            a_from_b.act_motion(&m).dot(&a_from_b.act_force(&f)),
            power,
        );
        assert_close(
            "(X⁻¹ m)·(X⁻* f) = m·f",
            case,
            a_from_b.inv_act_motion(&m).dot(&a_from_b.inv_act_force(&f)),
            power,
        );
    }
}

// --- Dynamics identities on the humanoid, compiled to wasm -------------------

fn humanoid() -> ptsc::model::Model {
    ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").expect("humanoid26 loads")
}

fn random_state(model: &ptsc::model::Model, rng: &mut SmallRng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = model.random_configuration(rng);
    let v = (0..model.nv).map(|_| rng.random_range(-2.0..2.0)).collect();
    let tau = (0..model.nv).map(|_| rng.random_range(-20.0..20.0)).collect();
    (q, v, tau)
}

#[wasm_bindgen_test]
fn humanoid_dynamics_identities_hold_in_wasm() {
    use ptsc::dynamics::*;
    let model = humanoid();
    let mut data = ptsc::model::Data::new(&model);
    let mut rng = SmallRng::seed_from_u64(SEED);
    for _ in 0..8 {
        let (q, v, tau) = random_state(&model, &mut rng);
        // rnea(q, v, aba(q, v, τ)) = τ
        let qdd = aba(&model, &mut data, &q, &v, &tau).clone();
        let back = rnea(&model, &mut data, &q, &v, qdd.as_slice()).clone();
        let err = back.iter().zip(&tau).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(err < 1e-9, "rnea(aba(τ)) off by {err}");
        // ½ vᵀ H v = kinetic energy from the body twists
        let h = crba(&model, &mut data, &q).clone();
        let vv = nalgebra::DVector::from_column_slice(&v);
        let quad = 0.5 * vv.dot(&(&h * &vv));
        forward_kinematics(&model, &mut data, &q, &v);
        let ke = kinetic_energy(&model, &data, &v);
        assert!((quad - ke).abs() < 1e-10 * ke.max(1.0), "½vᵀHv {quad} vs KE {ke}");
        // A_G v = h_G from the summed body momenta
        let h_sum = centroidal_momentum(&model, &mut data, &q, &v).to_vector();
        ccrba(&model, &mut data, &q, &v);
        let ag_v = &data.centroidal_momentum_matrix * &vv;
        let err = (ag_v - h_sum).amax();
        assert!(err < 1e-10, "A_G v − h_G = {err}");
    }
}

// --- Closed loop: simulator + controller + behaviors, compiled to wasm ------

fn scenario(behavior: ptsc::behavior::Behavior, balance_time: f64) -> ptsc::scenario::RunSummary {
    let settings = ptsc::scenario::ScenarioSettings {
        world: ptsc::world::WorldSettings { control_hz: 200.0, ..ptsc::world::WorldSettings::default() },
        behavior,
        balance_time,
        ..ptsc::scenario::ScenarioSettings::default()
    };
    ptsc::scenario::run(&settings).expect("scenario runs").0
}

#[wasm_bindgen_test]
fn short_balance_stays_upright_in_wasm() {
    let sum = scenario(ptsc::behavior::Behavior::Balance, 3.0);
    assert!(sum.success && !sum.fell, "balance failed in wasm: {sum:?}");
}

#[wasm_bindgen_test]
fn kick_completes_and_returns_to_balance_in_wasm() {
    let sum = scenario(ptsc::behavior::Behavior::Kick, 10.0);
    assert!(!sum.fell && sum.completed && sum.success, "kick failed in wasm: {sum:?}");
}

/// The benchmark export `benchControl` (scripts/bench-wasm-node.mjs) runs the
/// recorded sequence and returns one positive, finite time per timed step; bad
/// arguments are JS errors, not panics.
#[wasm_bindgen_test]
fn bench_control_export_times_every_step() {
    use wasm_bindgen::JsCast;
    let r = ptsc::wasm::bench_control("kick".into(), "qp".into(), 2).unwrap_or_else(|_| panic!("benchControl(kick, qp, 2) threw"));
    let get = |k: &str| js_sys::Reflect::get(&r, &k.into()).expect(k);
    let steps = get("steps").as_f64().expect("steps");
    let total: js_sys::Float64Array = get("totalUs").dyn_into().expect("totalUs is a Float64Array");
    let times = total.to_vec();
    assert_eq!(times.len() as f64, steps, "one time per step of the one timed pass");
    assert!(steps >= 200.0, "the kick sequence is 1.2 s at 200 Hz, got {steps} steps");
    assert!(times.iter().all(|t| t.is_finite() && *t > 0.0), "every step time is positive and finite");
    assert_eq!(get("notOk").as_f64(), Some(0.0), "every level of every step solved");
    assert!(ptsc::wasm::bench_control("walk".into(), "qp".into(), 2).is_err());
    assert!(ptsc::wasm::bench_control("kick".into(), "lp".into(), 2).is_err());
    assert!(ptsc::wasm::bench_control("kick".into(), "qp".into(), 1).is_err());
    assert!(ptsc::wasm::wasm_memory_bytes() >= 65536.0);
}

/// Hostile input from JavaScript (issue "hostile input"): every wrong type or
/// out-of-range value is an error, never a trap, and the same `Demo` and the
/// same module keep working after each rejected call.
#[wasm_bindgen_test]
fn demo_refuses_wrong_types_and_keeps_working() {
    use ptsc::wasm::Demo;
    use wasm_bindgen::JsValue;
    let mut demo = Demo::new(JsValue::UNDEFINED).expect("default demo");
    let not_strings: [JsValue; 4] = [JsValue::from(5), JsValue::from(true), js_sys::Object::new().into(), JsValue::NULL];
    for bad in &not_strings {
        assert!(demo.trigger(bad.clone()).is_err(), "trigger({bad:?})");
        assert!(demo.set_option(bad.clone(), JsValue::from(200)).is_err(), "setOption({bad:?}, 200)");
        assert!(demo.push(bad.clone(), vec![1.0, 0.0, 0.0], 0.1, None).is_err(), "push({bad:?}, ...)");
        assert!(ptsc::wasm::bench_control(bad.clone(), "conic".into(), 2).is_err(), "benchControl({bad:?}, ...)");
    }
    let bad_counts: [JsValue; 6] =
        [f64::NAN.into(), "abc".into(), (2f64.powi(32) + 5.0).into(), 1.9.into(), (-1.0).into(), 20_001.0.into()];
    for bad in &bad_counts {
        assert!(demo.step(bad.clone()).is_err(), "step({bad:?})");
    }
    assert!(demo.advance(JsValue::from(1000.0)).is_err(), "advance(1000) would freeze the page");
    assert!(demo.advance(JsValue::from(f64::NAN)).is_err());
    assert!(demo.set_option("telemetryCapacity".into(), JsValue::from(1e6)).is_err());
    assert!(demo.set_option("simTimestep".into(), JsValue::from(0.004)).is_err());
    assert!(demo.set_option("controlHz".into(), JsValue::from(0.001)).is_err());
    // Options must be a plain object: a Map's entries would be ignored.
    let map = js_sys::Map::new();
    map.set(&"controlHz".into(), &JsValue::from(200));
    assert!(Demo::new(map.into()).is_err());
    assert!(Demo::new(JsValue::from("controlHz")).is_err());
    // Deeply nested default classes load in linear time and memory (or are refused), not in minutes.
    let mut xml = String::from("<mujoco><default>");
    for i in 0..3000 {
        xml += &format!(r#"<default class="c{i}"><joint damping="1"/>"#);
    }
    xml += &"</default>".repeat(3001);
    xml += r#"<worldbody><body><freejoint/><geom size="0.1"/></body></worldbody></mujoco>"#;
    let opts = js_sys::Object::new();
    js_sys::Reflect::set(&opts, &"mjcf".into(), &xml.into()).unwrap();
    let _ = Demo::new(opts.into());
    // `files`: an object of file texts, and only with `mjcf`; then an include is followed in memory.
    let with = |mjcf: Option<&str>, files: JsValue| {
        let opts = js_sys::Object::new();
        if let Some(m) = mjcf {
            js_sys::Reflect::set(&opts, &"mjcf".into(), &m.into()).unwrap();
        }
        js_sys::Reflect::set(&opts, &"files".into(), &files).unwrap();
        Demo::new(opts.into())
    };
    let include = r#"<mujoco><include file="robot/h26.xml"/></mujoco>"#;
    let files = js_sys::Object::new();
    js_sys::Reflect::set(&files, &"robot/h26.xml".into(), &ptsc::HUMANOID26_MJCF.into()).unwrap();
    assert!(with(Some(include), files.clone().into()).is_ok(), "an include given in 'files' loads");
    assert!(with(None, files.into()).is_err(), "'files' without 'mjcf'");
    assert!(with(Some(include), js_sys::Object::new().into()).is_err(), "an include missing from 'files'");
    assert!(with(Some(include), JsValue::from("h26.xml")).is_err(), "'files' must be an object");
    let numbers = js_sys::Object::new();
    js_sys::Reflect::set(&numbers, &"robot/h26.xml".into(), &JsValue::from(5)).unwrap();
    assert!(with(Some(include), numbers.into()).is_err(), "a file's text must be a string");
    assert!(demo.set_option("files".into(), js_sys::Object::new().into()).is_err(), "files are for the constructor");
    // After all of it, the same demo and the module still work.
    assert_eq!(demo.step(JsValue::from(200)).expect("step after rejected calls"), 200);
    assert!(Demo::new(JsValue::UNDEFINED).is_ok(), "a new Demo in the same module");
}

/// The same runs as natively, to the bit (src/math.rs; tests/support/cross_target.rs):
/// what the page computes is what the CLI computes.
#[wasm_bindgen_test]
fn runs_give_the_bits_of_the_native_build() {
    assert_eq!(cross_target::fingerprint(), cross_target::RECORDED, "wasm computes other bits than the native build recorded");
}

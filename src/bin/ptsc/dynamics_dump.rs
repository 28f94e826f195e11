//! `ptsc dynamics`: every dynamics quantity at one state, in MuJoCo's coordinates,
//! so that it can be held field by field against MuJoCo for the same file.

use nalgebra::DMatrix;
use ptsc::dynamics;
use ptsc::error::check_vector;
use ptsc::model::{Data, Model, MujocoConversion as Mj};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct State {
    qpos: Vec<f64>,
    qvel: Vec<f64>,
    #[serde(default)]
    qacc: Option<Vec<f64>>,
    #[serde(default)]
    ctrl: Option<Vec<f64>>,
}

#[derive(Serialize)]
struct Report {
    nq: usize,
    nv: usize,
    nu: usize,
    total_mass: f64,
    com: [f64; 3],
    mass_matrix: Vec<Vec<f64>>,
    bias: Vec<f64>,
    gravity: Vec<f64>,
    inverse_dynamics: Vec<f64>,
    forward_dynamics: Vec<f64>,
    centroidal_momentum: [f64; 6],
    centroidal_momentum_matrix: Vec<Vec<f64>>,
    centroidal_momentum_bias: [f64; 6],
    sites: BTreeMap<String, [f64; 3]>,
    site_jacobians: BTreeMap<String, Vec<Vec<f64>>>,
    kinetic_energy: f64,
    potential_energy: f64,
}

pub fn run(model_path: &Path, state_path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let model = ptsc::mjcf::load_file(model_path)?;
    let text = std::fs::read_to_string(state_path).map_err(|e| format!("{}: {e}", state_path.display()))?;
    let state: State = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", state_path.display()))?;
    let report = evaluate(&model, &state)?;
    // serde_json writes a non-finite number as null: refuse to print one as a result.
    let value = serde_json::to_value(&report)?;
    if let Some(field) = first_null(&value, "") {
        return Err(format!(
            "{}: the dynamics at this state are not finite ({field}); the state is outside the range the model can be evaluated in",
            state_path.display()
        )
        .into());
    }
    println!("{}", serde_json::to_string(&report)?);
    Ok(())
}

/// The path of the first null (a non-finite number) in `v`.
fn first_null(v: &serde_json::Value, path: &str) -> Option<String> {
    match v {
        serde_json::Value::Null => Some(path.to_string()),
        serde_json::Value::Array(a) => a.iter().enumerate().find_map(|(i, x)| first_null(x, &format!("{path}[{i}]"))),
        serde_json::Value::Object(o) => o.iter().find_map(|(k, x)| {
            let p = if path.is_empty() { k.clone() } else { format!("{path}.{k}") };
            first_null(x, &p)
        }),
        _ => None,
    }
}

/// Largest |entry| of a state's position (m, rad; the loader's length bound),
/// velocity (rad/s, m/s), acceleration and control: far beyond any robot, and
/// far from overflow in the quantities computed from them.
const STATE_LIMITS: [(&str, f64); 4] = [("qpos", 1e4), ("qvel", 1e4), ("qacc", 1e7), ("ctrl", 1e7)];

fn check_range(what: &str, values: &[f64]) -> Result<(), String> {
    let max = STATE_LIMITS.iter().find(|(n, _)| *n == what).map_or(f64::INFINITY, |l| l.1);
    match values.iter().position(|x| x.abs() > max) {
        Some(i) => Err(format!("{what}[{i}] = {:?} is outside ±{max:e} (docs/limits.md)", values[i])),
        None => Ok(()),
    }
}

/// Applies T(q) (ours to MuJoCo) to every column of `m` (nv rows).
fn columns_to_mujoco(model: &Model, q: &[f64], m: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = m.clone();
    let mut col = vec![0.0; model.nv];
    for c in 0..m.ncols() {
        Mj::to_mujoco(model, q, m.column(c).as_slice(), &mut col);
        out.column_mut(c).copy_from_slice(&col);
    }
    out
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|r| m.row(r).iter().copied().collect()).collect()
}

fn evaluate(model: &Model, state: &State) -> Result<Report, Box<dyn std::error::Error>> {
    let (nq, nv, nu) = (model.nq, model.nv, model.nu());
    model.check_configuration(&state.qpos)?;
    check_vector("qvel", &state.qvel, nv)?;
    let zeros = vec![0.0; nv];
    let qacc_mj = state.qacc.clone().unwrap_or_else(|| zeros.clone());
    check_vector("qacc", &qacc_mj, nv)?;
    let ctrl = state.ctrl.clone().unwrap_or_else(|| vec![0.0; nu]);
    check_vector("ctrl", &ctrl, nu)?;
    check_range("qpos", &state.qpos)?;
    check_range("qvel", &state.qvel)?;
    check_range("qacc", &qacc_mj)?;
    check_range("ctrl", &ctrl)?;
    let q = &state.qpos;
    let mut data = Data::new(model);

    let mut v = vec![0.0; nv];
    Mj::from_mujoco(model, q, &state.qvel, &mut v);
    let to_mj = |x: &[f64]| {
        let mut out = vec![0.0; nv];
        Mj::to_mujoco(model, q, x, &mut out);
        out
    };
    let ours_acc = |mj: &[f64]| {
        let mut out = vec![0.0; nv];
        Mj::acceleration_from_mujoco(model, q, &v, mj, &mut out);
        out
    };

    // H_mj = T H Tᵀ = T (T H)ᵀ for symmetric H.
    dynamics::crba(model, &mut data, q);
    let th = columns_to_mujoco(model, q, &data.mass_matrix);
    let mass_matrix = columns_to_mujoco(model, q, &th.transpose());

    let a0 = ours_acc(&zeros);
    let bias = to_mj(dynamics::rnea(model, &mut data, q, &v, &a0).as_slice());
    let gravity = to_mj(dynamics::gravity_forces(model, &mut data, q).as_slice());
    let inverse_dynamics = to_mj(dynamics::rnea(model, &mut data, q, &v, &ours_acc(&qacc_mj)).as_slice());

    let mut qfrc_mj = vec![0.0; nv];
    let mut moment = vec![0.0; nv];
    for (a, u) in ctrl.iter().enumerate() {
        model.actuator_moment(a, &mut moment);
        qfrc_mj.iter_mut().zip(&moment).for_each(|(f, m)| *f += m * u);
    }
    let mut tau = vec![0.0; nv];
    Mj::from_mujoco(model, q, &qfrc_mj, &mut tau);
    let qdd = dynamics::aba(model, &mut data, q, &v, &tau).clone();
    let mut forward_dynamics = vec![0.0; nv];
    let mut scratch = vec![0.0; nv];
    Mj::acceleration_to_mujoco(model, q, &v, qdd.as_slice(), &mut forward_dynamics, &mut scratch);

    // Centroidal quantities: A_mj = A_G Tᵀ (T applied to each row); the bias at MuJoCo's q̈ = 0.
    dynamics::ccrba(model, &mut data, q, &v);
    let ag = data.centroidal_momentum_matrix.clone();
    let ag_mj = columns_to_mujoco(model, q, &ag.transpose()).transpose();
    let h = data.centroidal_momentum.to_vector();
    let hdot = data.centroidal_momentum_bias.to_vector() + &ag * nalgebra::DVector::from_column_slice(&a0);
    let com = data.com;

    dynamics::forward_kinematics(model, &mut data, q, &v);
    dynamics::update_sites(model, &mut data);
    let mut sites = BTreeMap::new();
    let mut site_jacobians = BTreeMap::new();
    let mut jac = DMatrix::zeros(6, nv);
    for (k, site) in model.sites.iter().enumerate() {
        let p = data.world_from_site[k].translation;
        sites.insert(site.name.clone(), [p.x, p.y, p.z]);
        dynamics::frame_jacobian(model, &data, site.body, &site.body_from_frame, &mut jac);
        let lin = jac.rows(3, 3).into_owned();
        let lin_mj = columns_to_mujoco(model, q, &lin.transpose()).transpose();
        site_jacobians.insert(site.name.clone(), rows(&lin_mj));
    }
    let kinetic_energy = dynamics::kinetic_energy(model, &data, &v);
    let potential_energy = dynamics::potential_energy(model, &data);

    Ok(Report {
        nq,
        nv,
        nu,
        total_mass: model.total_mass,
        com: [com.x, com.y, com.z],
        mass_matrix: rows(&mass_matrix),
        bias,
        gravity,
        inverse_dynamics,
        forward_dynamics,
        centroidal_momentum: [h[0], h[1], h[2], h[3], h[4], h[5]],
        centroidal_momentum_matrix: rows(&ag_mj),
        centroidal_momentum_bias: [hdot[0], hdot[1], hdot[2], hdot[3], hdot[4], hdot[5]],
        sites,
        site_jacobians,
        kinetic_energy,
        potential_energy,
    })
}

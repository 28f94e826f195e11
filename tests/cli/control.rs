//! `ptsc control --dump DIR`: one JSON file per level in Clarabel's standard form,
//! whose solution x satisfies its own cones (checked here without any solver).

use ptsc::model::MujocoConversion;
use serde_json::Value;
use std::process::Command;

fn csc_mul(a: &Value, x: &[f64]) -> Vec<f64> {
    let m = a["m"].as_u64().unwrap() as usize;
    let n = a["n"].as_u64().unwrap() as usize;
    let colptr: Vec<usize> = a["colptr"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
    let rowval: Vec<usize> = a["rowval"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
    let nzval: Vec<f64> = a["nzval"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(colptr.len(), n + 1);
    let mut y = vec![0.0; m];
    for c in 0..n {
        for k in colptr[c]..colptr[c + 1] {
            y[rowval[k]] += nzval[k] * x[c];
        }
    }
    y
}

#[test]
fn control_dump_writes_standard_forms_that_its_solutions_satisfy() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let q = ptsc::control::presets::crouched_stance(&model, 0.6).unwrap();
    let mut v = vec![0.0; model.nv];
    v[7] = 0.2;
    let mut qvel = vec![0.0; model.nv];
    MujocoConversion::to_mujoco(&model, &q, &v, &mut qvel);
    let dir = std::env::temp_dir().join(format!("ptsc_control_cli_{}", std::process::id()));
    let state = dir.join("state.json");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&state, serde_json::json!({ "qpos": q, "qvel": qvel }).to_string()).unwrap();
    let model_path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/humanoid26.xml");
    for (support, formulation, levels) in [("both", "conic", 3), ("left", "conic", 3), ("none", "conic", 3), ("both", "qp", 3)] {
        let dump = dir.join(format!("{support}_{formulation}"));
        let out = Command::new(env!("CARGO_BIN_EXE_ptsc"))
            .args(["control", "--model", model_path, "--state"])
            .arg(&state)
            .args(["--support", support, "--formulation", formulation, "--dump"])
            .arg(&dump)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(summary["status"], "Ok", "{summary}");
        for k in 1..=levels {
            let text = std::fs::read_to_string(dump.join(format!("level_{k}.json"))).unwrap();
            let f: Value = serde_json::from_str(&text).unwrap();
            let n = f["A"]["n"].as_u64().unwrap() as usize;
            let m = f["A"]["m"].as_u64().unwrap() as usize;
            let x: Vec<f64> = f["x"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            let b: Vec<f64> = f["b"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            assert_eq!((x.len(), b.len(), f["q"].as_array().unwrap().len()), (n, m, n));
            assert_eq!(f["P"]["n"].as_u64().unwrap() as usize, n);
            assert!(f["status"].as_str().unwrap().contains("Solved"));
            // P upper triangular.
            let pc: Vec<usize> = f["P"]["colptr"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
            let pr: Vec<usize> = f["P"]["rowval"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
            for c in 0..n {
                assert!(pr[pc[c]..pc[c + 1]].iter().all(|&r| r <= c));
            }
            // s = b − A x must lie in the cones, in order.
            let ax = csc_mul(&f["A"], &x);
            let s: Vec<f64> = b.iter().zip(&ax).map(|(b, a)| b - a).collect();
            let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            let tol = 1e-5 * scale;
            let mut row = 0;
            for cone in f["cones"].as_array().unwrap() {
                let (kind, dim) = cone.as_object().unwrap().iter().next().map(|(k, v)| (k.clone(), v.as_u64().unwrap() as usize)).unwrap();
                let part = &s[row..row + dim];
                match kind.as_str() {
                    "zero" => assert!(part.iter().all(|v| v.abs() < tol), "level {k}: zero cone {part:?}"),
                    "nonneg" => assert!(part.iter().all(|v| *v > -tol), "level {k}: nonneg cone"),
                    "soc" => {
                        let rest = part[1..].iter().map(|v| v * v).sum::<f64>().sqrt();
                        assert!(rest <= part[0] + tol, "level {k}: soc {} < {rest}", part[0]);
                    }
                    other => panic!("unknown cone {other}"),
                }
                row += dim;
            }
            assert_eq!(row, m);
        }
        assert!(!dump.join(format!("level_{}.json", levels + 1)).exists());
    }
    // Bad input: an error message and a failure exit code, no panic.
    std::fs::write(&state, r#"{"qpos": [1, 2], "qvel": []}"#).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ptsc"))
        .args(["control", "--model", model_path, "--state"])
        .arg(&state)
        .args(["--dump"])
        .arg(dir.join("bad"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("error"));
    let _ = std::fs::remove_dir_all(&dir);
}

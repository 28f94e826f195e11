//! The behavior commands of the CLI: `ptsc run --set` and `ptsc robustness
//! --compare-arms` (Fig. 9 over perturbed jumps), with their input errors.

use std::process::Command;

fn ptsc(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ptsc")).current_dir(env!("CARGO_MANIFEST_DIR")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn run_set_rejects_unknown_and_invalid_settings() {
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--set", "no_such_gain=1"]);
    assert!(!ok && err.contains("unknown setting 'no_such_gain'"), "{err}");
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--set", "com_kp=-1"]);
    assert!(!ok && err.contains("com_kp"), "{err}");
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--set", "com_kp"]);
    assert!(!ok && err.contains("expected NAME=VALUE"), "{err}");
}

#[test]
fn compare_arms_pairs_free_and_locked_jumps() {
    let (ok, _, err) = ptsc(&["robustness", "--behavior", "kick", "--compare-arms", "--runs", "1"]);
    assert!(!ok && err.contains("--compare-arms needs --behavior jump"), "{err}");
    let (ok, _, err) = ptsc(&["robustness", "--behavior", "jump", "--compare-arms", "--arms-locked", "--runs", "1"]);
    assert!(!ok && err.contains("cannot be used with"), "{err}");
    let (ok, out, err) = ptsc(&["robustness", "--behavior", "jump", "--terrain", "flat", "--compare-arms", "--runs", "2"]);
    assert!(ok, "{err}");
    let line = out.lines().find(|l| l.starts_with("fig9:")).unwrap_or_else(|| panic!("no fig9 line in {out}"));
    // "fig9: locked arms pitch the torso more in Thrust in K/N runs; median excursion free F deg, locked L deg"
    let counts = line.split(" in ").nth(2).and_then(|s| s.split(' ').next()).unwrap_or_else(|| panic!("{line}"));
    let (k, n) = counts.split_once('/').unwrap_or_else(|| panic!("{line}"));
    let (k, n): (usize, usize) = (k.parse().unwrap(), n.parse().unwrap());
    assert!((1..=2).contains(&n) && k <= n, "{line}");
    let degs: Vec<f64> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    assert_eq!(degs.len(), 2, "{line}");
    assert!(degs.iter().all(|d| d.is_finite() && *d > 0.0), "{line}");
}

/// `--set` takes exactly the settings' serde names, and says which they are.
#[test]
fn set_lists_the_behavior_settings_names() {
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--set", "no_such_gain=1"]);
    assert!(!ok);
    let listed: std::collections::BTreeSet<&str> =
        err.split("settings are: ").nth(1).unwrap_or_else(|| panic!("{err}")).trim().split(", ").collect();
    let names = ptsc::behavior::BehaviorSettings::default().names();
    let names: std::collections::BTreeSet<&str> = names.iter().map(String::as_str).collect();
    assert_eq!(listed, names);
    assert!(names.contains("kick.gamma") && names.contains("locked_upright_momentum_gain"), "{names:?}");
}

/// `--model` runs another humanoid (with its side file), and the summary
/// names the robot: the file as given and its nq, nv, nu.
#[test]
fn run_model_records_the_robot_in_the_summary() {
    // G1 (with its side file): OP3's scaled gains leave a joint creeping
    // above the balance criterion for longer than 3 s (docs/robots.md).
    let path = "models/third_party/unitree_g1/g1.xml";
    let (ok, out, err) = ptsc(&["run", "--model", path, "--behavior", "balance", "--duration", "3", "--control-hz", "200"]);
    assert!(ok, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"));
    assert_eq!(json["model"], path);
    assert_eq!((json["nq"].as_u64(), json["nv"].as_u64(), json["nu"].as_u64()), (Some(36), Some(35), Some(29)));
    assert_eq!(json["success"], true, "{out}");
    assert!((json["duration_s"].as_f64().unwrap() - 3.5).abs() < 1e-6, "3 s after the 0.5 s warm-up: {out}");
}

//! `ptsc robustness` on every core and across machines: the default threads
//! give the bytes of a one-thread run, and the shards of a sweep (`--shard
//! K/N`, JSONL) merge into the table of the whole run (`ptsc robustness merge`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs ptsc; returns success, stdout, stderr.
fn ptsc(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ptsc")).current_dir(env!("CARGO_MANIFEST_DIR")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// A fresh scratch directory under the target directory.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("sweeps-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The table with the wall-clock seconds of each behavior's line blanked.
fn table(stdout: &str) -> String {
    stdout
        .lines()
        .map(|l| match (l.starts_with("robustness "), l.rfind(" (")) {
            (true, Some(i)) if l.ends_with(" s)") => format!("{} (- s)", &l[..i]),
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// JSONL lines with a wall-clock field (`wall_s`, `solve_ms`) removed from each object.
fn without(text: &str, field: &str) -> Vec<serde_json::Value> {
    text.lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}"));
            v.as_object_mut().unwrap().remove(field).unwrap_or_else(|| panic!("no {field} in {l}"));
            v
        })
        .collect()
}

/// Big perturbations, so that some runs fail and the table has failure lines
/// (with NaN touchdown times) as well as the success rate; 3 runs per behavior.
const SWEEP: [&str; 12] =
    ["robustness", "--behavior", "both", "--runs", "3", "--joint-deg", "8", "--gain-fraction", "0.6", "--friction-delta", "0.5", "--seed=3"];

#[test]
fn threads_and_shards_give_the_one_thread_sweep() {
    let dir = scratch("whole");
    let file = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let with = |extra: &[&str]| -> String {
        let args: Vec<&str> = SWEEP.iter().copied().chain(extra.iter().copied()).collect();
        let (ok, out, err) = ptsc(&args);
        assert!(ok, "{args:?}: {err}");
        out
    };

    let (r1, s1, rn, sn) = (file("one.jsonl"), file("one_summaries.jsonl"), file("all.jsonl"), file("all_summaries.jsonl"));
    let one = with(&["--threads", "1", "--results", &r1, "--summaries", &s1]);
    let all = with(&["--results", &rn, "--summaries", &sn]);
    assert!(one.contains("FAILED") && one.contains("robustness kick: ") && one.contains("robustness jump: "), "{one}");
    // The same bytes, but for the wall-clock parts.
    assert_eq!(table(&all), table(&one));
    assert_eq!(without(&read("all.jsonl"), "wall_s"), without(&read("one.jsonl"), "wall_s"));
    assert_eq!(without(&read("all_summaries.jsonl"), "solve_ms"), without(&read("one_summaries.jsonl"), "solve_ms"));

    // Three shards: 0/3 to stdout (its default), the others to --results.
    let shard0 = with(&["--shard", "0/3"]);
    std::fs::write(dir.join("shard0.jsonl"), &shard0).unwrap();
    let (f1, f2) = (file("shard1.jsonl"), file("shard2.jsonl"));
    for (k, f) in [("1/3", &f1), ("2/3", &f2)] {
        assert_eq!(with(&["--shard", k, "--results", f, "--threads", "1"]), "", "a shard prints no table");
    }
    // Shard 0 holds runs 0 of each behavior; all three together every run once.
    let runs: Vec<(String, u64)> = without(&shard0, "wall_s")
        .iter()
        .map(|v| (v["behavior"].as_str().unwrap().to_string(), v["run"].as_u64().unwrap()))
        .collect();
    assert_eq!(runs, [("kick".to_string(), 0), ("jump".to_string(), 0)]);
    // In any order of the files.
    let (ok, merged, err) = ptsc(&["robustness", "merge", &f2, &file("shard0.jsonl"), &f1]);
    assert!(ok, "{err}");
    assert_eq!(table(&merged), table(&one));
    let mut sharded: Vec<serde_json::Value> =
        [shard0, read("shard1.jsonl"), read("shard2.jsonl")].iter().flat_map(|t| without(t, "wall_s")).collect();
    let key = |v: &serde_json::Value| (v["behavior"].as_str().unwrap() == "jump", v["run"].as_u64().unwrap());
    sharded.sort_by_key(key);
    assert_eq!(sharded, without(&read("one.jsonl"), "wall_s"));
    // The whole run's own records merge into its table too.
    let (ok, merged, err) = ptsc(&["robustness", "merge", &r1]);
    assert!(ok, "{err}");
    assert_eq!(table(&merged), table(&one));
}

#[test]
fn merge_refuses_incomplete_duplicated_or_foreign_records() {
    let dir = scratch("merge-errors");
    let file = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let sweep = |extra: &[&str]| {
        let args: Vec<&str> = ["robustness", "--behavior", "kick", "--runs", "2", "--terrain", "flat"].iter().copied().chain(extra.iter().copied()).collect();
        let (ok, out, err) = ptsc(&args);
        assert!(ok, "{args:?}: {err}");
        out
    };
    sweep(&["--shard", "0/2", "--results", &file("a.jsonl")]);
    sweep(&["--shard", "0/2", "--results", &file("other_seed.jsonl"), "--seed", "2"]);
    std::fs::write(dir.join("garbage.jsonl"), "{\"run\": 1}\n").unwrap();
    std::fs::write(dir.join("empty.jsonl"), "").unwrap();
    let refused = |files: &[&str], says: &str| {
        let args: Vec<&str> = ["robustness", "merge"].iter().copied().chain(files.iter().copied()).collect();
        let (ok, _, err) = ptsc(&args);
        assert!(!ok && err.contains(says) && !err.contains("panicked"), "{args:?}: {err}");
    };
    refused(&[&file("a.jsonl")], "kick: runs 1 of 0..1 are missing");
    refused(&[&file("a.jsonl"), &file("a.jsonl")], "kick run 0 is in");
    refused(&[&file("a.jsonl"), &file("other_seed.jsonl")], "is from another sweep");
    refused(&[&file("garbage.jsonl")], "garbage.jsonl:1: not a `ptsc robustness --shard` result record");
    refused(&[&file("empty.jsonl")], "no result records in");
    refused(&[&file("no_such.jsonl")], "no_such.jsonl");
}

#[test]
fn shard_threads_and_only_are_checked() {
    for bad in ["3/3", "1/0", "x/2", "1", "-1/2"] {
        let (ok, _, err) = ptsc(&["robustness", "--runs", "1", &format!("--shard={bad}")]);
        assert!(!ok && err.contains("K/N") && !err.contains("panicked"), "--shard {bad}: {err}");
    }
    let (ok, _, err) = ptsc(&["robustness", "--runs", "1", "--threads", "0"]);
    assert!(!ok && err.contains("--threads must be at least 1"), "{err}");
    let (ok, _, err) = ptsc(&["robustness", "--runs", "2", "--only", "2"]);
    assert!(!ok && err.contains("--only 2: the runs are numbered 0..1"), "{err}");
    let (ok, _, err) = ptsc(&["robustness", "--runs", "2", "--only", "1", "--shard", "0/2"]);
    assert!(!ok && err.contains("cannot be used with"), "{err}");
    let (ok, _, err) = ptsc(&["robustness", "merge"]);
    assert!(!ok && err.contains("FILE"), "{err}");
    // `ptsc run` takes --threads for its one sweep only.
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--threads", "2"]);
    assert!(!ok && err.contains("--threads applies to --push-sweep only"), "{err}");
    let (ok, _, err) = ptsc(&["run", "--behavior", "passive", "--threads", "2"]);
    assert!(!ok && err.contains("--threads does not apply to --behavior passive"), "{err}");
    let (ok, _, err) = ptsc(&["run", "--behavior", "balance", "--push-sweep", "--threads", "0"]);
    assert!(!ok && err.contains("--threads must be at least 1"), "{err}");
}

/// A run whose simulation blows up is a failure that fell, and the sweep goes
/// on (as a push sweep does), on a robot whose every run blows up.
#[test]
fn a_robustness_run_that_blows_up_is_a_failure_not_the_end() {
    let dir = scratch("blowup");
    let xml = crate::support::stiff_finger_humanoid26();
    let model = dir.join("stiff_finger.xml");
    std::fs::write(&model, xml).unwrap();
    let results = dir.join("r.jsonl");
    let (ok, out, err) = ptsc(&[
        "robustness", "--model", model.to_str().unwrap(), "--behavior", "kick", "--runs", "2", "--results", results.to_str().unwrap(),
    ]);
    assert!(ok, "the sweep must finish: {err}");
    assert!(out.contains("robustness kick: 0/2 succeeded (0.0%), 2 falls"), "{out}");
    assert_eq!(out.matches("FAILED (the simulation blew up").count(), 2, "{out}");
    let records = std::fs::read_to_string(&results).unwrap();
    assert!(records.lines().all(|l| l.contains("\"blew_up\":\"the simulation blew up")), "{records}");
    let (ok, merged, err) = ptsc(&["robustness", "merge", results.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert_eq!(table(&merged), table(&out), "a merge of the records prints the same table");
}

//! The fuzzing harness's seeded part (in `make test`): the generators of
//! `tests/support/fuzz_gen.rs` — mutated humanoid26 documents, random small
//! MJCF trees, `ptsc dynamics` state JSON and world options — run a fixed
//! number of cases from fixed seeds, so that a failure is reproducible and
//! proptest shrinks it. The long run with fresh seeds is `make fuzz`
//! (`examples/fuzz.rs`); see `docs/limits.md`, "Fuzzing".
//!
//! Properties: no panic; the load's peak heap (this thread's, counted by the
//! test binary's allocator) within 32 bytes per input byte plus 1 MB; every
//! rejection an error naming where; every accepted model finite dynamics at
//! its neutral configuration; every accepted state finite dynamics; options
//! either set or refused with an error naming them, leaving the settings as
//! they were.

#[path = "../support/fuzz_gen.rs"]
mod fuzz_gen;

use crate::support::alloc;
use fuzz_gen::*;
use proptest::strategy::Strategy;
use proptest::test_runner::{TestCaseError, TestError};
use std::fmt::Debug;
use std::time::Instant;

/// Cases per generator in `make test` (the options a sixth): the fuzz tests
/// together take about 10 s on an idle 2-core machine in the opt-test
/// profile, about 30 s on a loaded one.
const CASES: u32 = 4000;

/// Runs `cases` cases of `strategy` from `seed`; on a failure (after
/// shrinking) writes the reproducer to `target/fuzz/test-<name>.<ext>` and panics.
fn fuzz<S: Strategy>(
    name: &str,
    ext: &str,
    strategy: S,
    cases: u32,
    seed: u64,
    render: impl Fn(&S::Value) -> String,
    check: impl Fn(&S::Value) -> Result<Verdict, String>,
) where
    S::Value: Debug,
{
    let started = Instant::now();
    let mut runner = seeded_runner(cases, seed);
    let verdicts = std::cell::RefCell::new([0usize; 3]);
    let result = runner.run(&strategy, |value| {
        let v = check(&value).map_err(TestCaseError::fail)?;
        verdicts.borrow_mut()[match v {
            Verdict::Accepted => 0,
            Verdict::Rejected => 1,
            Verdict::KnownBug(_) => 2,
        }] += 1;
        Ok(())
    });
    let seconds = started.elapsed().as_secs_f64();
    let [accepted, rejected, known] = *verdicts.borrow();
    println!(
        "fuzz {name}: {cases} cases in {seconds:.1} s ({:.0} cases/s): {accepted} accepted, {rejected} rejected, {known} known bug",
        cases as f64 / seconds
    );
    match result {
        Ok(()) => {}
        Err(TestError::Fail(reason, value)) => {
            let text = render(&value);
            let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz");
            let path = dir.join(format!("test-{name}.{ext}"));
            let _ = std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, &text));
            let shown: String = text.chars().take(3000).collect();
            panic!("fuzz {name}: {reason}\nreproducer ({} bytes) written to {}:\n{shown}", text.len(), path.display());
        }
        Err(e) => panic!("fuzz {name}: {e}"),
    }
}

#[test]
fn fuzz_humanoid_mutations() {
    fuzz("humanoid", "xml", humanoid_mutation(), CASES, 26, |x| x.clone(), |xml| check_mjcf(xml));
}

#[test]
fn fuzz_random_trees() {
    fuzz("tree", "xml", random_tree(), CASES, 1, |x| x.clone(), |xml| check_mjcf(xml));
}

#[test]
fn fuzz_state_json() {
    fuzz("state", "json", state_case(), CASES, 7, |c| c.render(), |c| check_state(state_model(c.model), &c.render()));
}

#[test]
fn fuzz_world_options() {
    fuzz("options", "json", options_case(), CASES / 6, 3, |c| c.render(), check_options);
}

/// The generators make what they claim: a good share of accepted models and
/// of each joint kind, of rejections with a line, of accepted states.
#[test]
fn fuzz_generators_reach_both_sides() {
    use proptest::strategy::ValueTree;
    let mut runner = seeded_runner(1, 99);
    let (mut accepted, mut ball, mut free, mut hinge, mut multi, mut located) = (0, 0, 0, 0, 0, 0);
    let n = 300;
    for _ in 0..n {
        let xml = random_tree().new_tree(&mut runner).unwrap().current();
        match ptsc::mjcf::load_str(&xml, FILE) {
            Ok(m) => {
                accepted += 1;
                let kinds: Vec<_> = m.bodies[1..].iter().map(|b| b.joint.kind).collect();
                ball += kinds.iter().any(|k| *k == ptsc::model::JointKind::Ball) as usize;
                free += kinds.iter().any(|k| *k == ptsc::model::JointKind::Free) as usize;
                hinge += kinds.iter().any(|k| matches!(k, ptsc::model::JointKind::Hinge { .. })) as usize;
                multi += (m.nbodies() > 1 + xml.matches("<body").count()) as usize;
            }
            Err(e) => {
                located += matches!(e, ptsc::error::ModelError::Mjcf { .. } | ptsc::error::ModelError::Several { .. }) as usize;
                if located < 40 {
                    println!("  {e}");
                }
            }
        }
    }
    println!("random trees: {accepted}/{n} accepted (ball {ball}, free {free}, hinge {hinge}, several joints in a body {multi}), {located} located rejections");
    assert!(accepted >= n / 10 && located >= n / 4, "accepted {accepted}, located {located} of {n}");
    assert!(ball > 0 && free > 0 && hinge > 0, "joint kinds: ball {ball}, free {free}, hinge {hinge}");
    let mut accepted = 0;
    for _ in 0..n {
        let xml = humanoid_mutation().new_tree(&mut runner).unwrap().current();
        accepted += ptsc::mjcf::load_str(&xml, FILE).is_ok() as usize;
    }
    println!("humanoid mutations: {accepted}/{n} accepted");
    assert!(accepted >= n / 20, "{accepted} of {n} mutated humanoids accepted");
    let _ = alloc::allocations();
}

// ---------------------------------------------------------------- found bugs and the corpus

fn fuzz_case(file: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/model/fuzz_cases").join(file);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The bug the harness found first: redundant joints (a hinge before a ball
/// joint at one point, two hinges about one axis) were accepted with a
/// singular mass matrix, and forward dynamics gave NaN. Now the loader refuses
/// them, naming the joints; with armature the mass matrix is regular and they load.
#[test]
fn redundant_joints_are_refused_naming_them() {
    for file in ["fixed-hinge-then-ball.xml", "fixed-two-hinges-one-axis.xml"] {
        let xml = fuzz_case(file);
        let err = ptsc::mjcf::load_str(&xml, FILE).expect_err(file).to_string();
        assert!(err.contains("mass matrix is singular") && err.contains('\''), "{file}: {err}");
        check_model_error(&ptsc::mjcf::load_str(&xml, FILE).unwrap_err()).unwrap();
    }
}

/// Every other file in tests/model/fuzz_cases/ (reproducers of fixed bugs,
/// interesting cases written by `make fuzz`) passes the checks.
#[test]
fn fuzz_case_corpus_passes() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/model/fuzz_cases");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if name.starts_with("bug-") || !name.ends_with(".xml") {
            continue;
        }
        let xml = std::fs::read_to_string(&path).unwrap();
        let verdict = run_caught(|| check_mjcf(&xml)).unwrap_or_else(|e| panic!("{name}: {e}"));
        println!("{name}: {verdict:?}");
    }
}

/// What the loads of the fuzzed documents need: peak heap per input byte
/// (printed; the bound of `check_mjcf` is 32 per byte plus 1 MB).
#[test]
fn fuzz_load_memory_per_input_byte() {
    use proptest::strategy::ValueTree;
    let mut runner = seeded_runner(1, 5);
    let mut ratios = Vec::new();
    for k in 0..600 {
        let xml = if k % 2 == 0 { humanoid_mutation() } else { random_tree() }.new_tree(&mut runner).unwrap().current();
        let (_, peak) = alloc::peak_bytes(|| ptsc::mjcf::load_str(&xml, FILE));
        ratios.push((peak as f64 / xml.len() as f64, peak, xml.len()));
    }
    ratios.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (median, max) = (ratios[ratios.len() / 2], ratios[ratios.len() - 1]);
    let largest = ratios.iter().map(|r| r.1).max().unwrap();
    println!(
        "peak heap per input byte: median {:.1}, max {:.1} ({} B for {} B); largest peak {:.1} MB",
        median.0,
        max.0,
        max.1,
        max.2,
        largest as f64 / 1e6
    );
    assert!(ratios.iter().all(|r| r.1 <= load_memory_bound(r.2)));
}

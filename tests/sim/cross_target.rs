//! The native half of the cross-target check (tests/support/cross_target.rs):
//! these runs give the recorded bits, which `wasm-pack test` checks too.

use crate::support::cross_target::{fingerprint, RECORDED};

#[test]
fn runs_give_the_bits_recorded_for_every_target() {
    let got = fingerprint();
    if std::env::var_os("PTSC_RECORD_CROSS_TARGET").is_some() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/cross_target.txt");
        std::fs::write(&path, &got).unwrap();
        return;
    }
    assert_eq!(
        got, RECORDED,
        "the runs' bits changed: if the change of behavior is intended, re-record with \
         PTSC_RECORD_CROSS_TARGET=1 cargo test --profile opt-test --test sim cross_target"
    );
}

#!/usr/bin/env bash
# Cross-check of this crate's dynamics against MuJoCo on the same MJCF file.
#
# tools/mujoco_reference.py (Python, MuJoCo from tools/requirements.txt, in .venv)
#   1. --selftest N                    the script's own quantities against MuJoCo's
#   2. --random N --seed S --out DIR   writes N random valid states
#   3. --compare DIR --ptsc BIN        runs `ptsc dynamics` on each state and
#                                      compares with MuJoCo (exit 1 on a mismatch,
#                                      2 if nothing could be compared)
# Until that script exists this step prints a notice and passes.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

MODEL="${MODEL:-models/humanoid26.xml}"
N="${MUJOCO_STATES:-20}"
SEED="${MUJOCO_SEED:-1}"
OUT="${MUJOCO_OUT:-target/mujoco-reference}"
PTSC="target/opt-test/ptsc"
SCRIPT=tools/mujoco_reference.py

if [ ! -f "$SCRIPT" ]; then
    say "MuJoCo cross-check: SKIPPED ($SCRIPT does not exist yet)"
    exit 0
fi
[ -x .venv/bin/python ] || die ".venv missing: run scripts/setup.sh python (needs tools/requirements.txt)"

say "MuJoCo cross-check: $N random states, seed $SEED, model $MODEL"
# target/opt-test/ptsc as `cargo test --profile opt-test` builds it (a no-op right
# after it). Not `cargo build --profile opt-test --bin ptsc`: that builds the crate with other
# features of serde (criterion's dev-dependency adds some), and cargo rebuilds
# this cdylib crate every time the two alternate (~2 min). (So this step, run
# alone, needs every test target to compile, as `make test` does anyway.)
timed cargo test --profile opt-test --no-run
timed .venv/bin/python "$SCRIPT" --selftest 5 --seed "$SEED" --model "$MODEL"
rm -rf "$OUT"
timed .venv/bin/python "$SCRIPT" --random "$N" --seed "$SEED" --out "$OUT" --model "$MODEL"
timed .venv/bin/python "$SCRIPT" --compare "$OUT" --ptsc "$PTSC" --model "$MODEL"

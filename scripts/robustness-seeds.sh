#!/usr/bin/env bash
# Robustness judged on many seeds (issue 18): one `ptsc robustness --runs 100`
# sweep per seed and behavior, then per behavior the pooled successes and the
# worst sweep.
#
#   scripts/robustness-seeds.sh [PTSC] -- [ptsc robustness options...]
#   SEEDS="101 102 103 104 105" BEHAVIORS="kick jump" scripts/robustness-seeds.sh
#   scripts/robustness-seeds.sh target/release/ptsc -- --model models/third_party/unitree_g1/g1.xml
#
# PTSC defaults to target/release/ptsc (built first with cargo build --release).
# Options after `--` go to every sweep (--model, --control-hz, --set ...);
# each sweep's own table is printed as it ends, then the summary lines:
#   pooled kick: 487/500 over seeds 101 102 103 104 105, worst 95 (seed 103)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

PTSC="target/release/ptsc"
if [ $# -gt 0 ] && [ "$1" != "--" ]; then PTSC="$1"; shift; fi
[ "${1:-}" = "--" ] && shift
if [ "$PTSC" = "target/release/ptsc" ]; then cargo build --release --bin ptsc >/dev/null; fi
[ -x "$PTSC" ] || die "$PTSC not found"

SEEDS="${SEEDS:-101 102 103 104 105}"
BEHAVIORS="${BEHAVIORS:-kick jump}"
RUNS="${RUNS:-100}"
summary=()
for b in $BEHAVIORS; do
    total=0 worst=$((RUNS + 1)) worst_seed=""
    for s in $SEEDS; do
        out="$("$PTSC" robustness --behavior "$b" --runs "$RUNS" --seed "$s" "$@")"
        printf '%s\n' "$out"
        line="$(grep "^robustness $b" <<<"$out")"
        ok_runs="$(sed -E 's/.*: ([0-9]+)\/[0-9]+ succeeded.*/\1/' <<<"$line")"
        total=$((total + ok_runs))
        if [ "$ok_runs" -lt "$worst" ]; then worst=$ok_runs worst_seed=$s; fi
    done
    n=$(($(wc -w <<<"$SEEDS") * RUNS))
    summary+=("pooled $b: $total/$n over seeds $SEEDS, worst $worst (seed $worst_seed)")
done
printf '%s\n' "${summary[@]}"

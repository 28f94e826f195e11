#!/usr/bin/env bash
# Golden outputs of the CLI, so that a refactoring can show it changed nothing.
#
#   scripts/golden.sh record [PTSC]   run every case, write tests/golden/
#   scripts/golden.sh check  [PTSC]   run every case into target/golden/ and compare
#                                     with tests/golden/ byte for byte
#
# PTSC is the binary to run (default: target/release/ptsc, built first with
# `cargo build --release --bin ptsc`). The cases:
#   - `ptsc run --summary-json --out` for balance, kick and jump at 200 Hz and
#     1 kHz, arms free and locked, on flat, uneven and slippery ground (conic on
#     the dense solver, the defaults); the same six behavior × rate runs on flat
#     ground with `--formulation qp` and with `--solver clarabel`;
#   - `ptsc control --dump`, conic and QP, at states sampled every 0.2 s from the
#     two recorded sequences of `ptsc bench control` (tests/golden/states/);
#   - `ptsc robustness --runs 20` for the kick and the jump, with `--summaries`.
# Compared: every summary, the printed output, and a SHA-256 of each telemetry
# CSV and each level dump (tests/golden/hashes.txt). Wall-clock fields are
# blanked before anything is written: `solve_ms` (summary and CSV columns
# solve_ms, conic_ms, qp_ms), `timing_us`, and robustness's elapsed seconds.
# Takes about 10 minutes on 2 cores (the runs go two at a time).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

mode="${1:-}"
PTSC="$(realpath "${2:-target/release/ptsc}")"
GOLDEN=tests/golden
case "$mode" in
    record) OUT="$GOLDEN" ;;
    check) OUT=target/golden ;;
    *) die "usage: scripts/golden.sh record|check [PTSC]" ;;
esac
[ -x "$PTSC" ] || die "$PTSC not found: build it with cargo build --release --bin ptsc"
[ -d "$GOLDEN/states" ] || die "$GOLDEN/states missing"

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT/runs" "$OUT/control" "$OUT/robustness"

# The case list: one line per case, "NAME<TAB>command args".
cases="$WORK/cases"
: >"$cases"
for behavior in balance kick jump; do
    for hz in 200 1000; do
        for arms in free locked; do
            for terrain in flat uneven slippery; do
                flag=""; [ "$arms" = locked ] && flag="--arms-locked"
                printf '%s\t%s\n' "run_${behavior}_${hz}_${arms}_${terrain}" \
                    "run --behavior $behavior --control-hz $hz --terrain $terrain $flag" >>"$cases"
            done
        done
        printf '%s\t%s\n' "run_${behavior}_${hz}_free_flat_qp" "run --behavior $behavior --control-hz $hz --formulation qp" >>"$cases"
        printf '%s\t%s\n' "run_${behavior}_${hz}_free_flat_clarabel" "run --behavior $behavior --control-hz $hz --solver clarabel" >>"$cases"
    done
done
for state in "$GOLDEN"/states/*.json; do
    base="$(basename "$state" .json)"
    support="${base##*_}"
    for form in conic qp; do
        printf '%s\t%s\n' "control_${base}_${form}" \
            "control --state $state --support $support --formulation $form" >>"$cases"
    done
done
for behavior in kick jump; do
    printf '%s\t%s\n' "robustness_${behavior}" "robustness --behavior $behavior --runs 20" >>"$cases"
done

# One case: run it, blank the wall-clock fields, write NAME.* into $OUT.
run_case() {
    local name="$1" cmd="$2" dir="$WORK/$1" rc=0
    mkdir -p "$dir"
    case "$name" in
        run_*)
            "$PTSC" $cmd --summary-json "$dir/summary.json" --out "$dir/run.csv" >"$dir/stdout" 2>"$dir/stderr" || rc=$?
            python3 - "$dir" <<'EOF'
import csv, hashlib, re, sys
d = sys.argv[1]
def blank(text):
    return re.sub(r'"solve_ms":\s*\{[^}]*\}', '"solve_ms": "-"', text)
for f in ("summary.json", "stdout"):
    try:
        t = open(f"{d}/{f}").read()
    except FileNotFoundError:
        t = "(none)\n"
    open(f"{d}/{f}.golden", "w").write(blank(t))
h = hashlib.sha256()
try:
    with open(f"{d}/run.csv", newline="") as f:
        for row in csv.reader(f):
            h.update((",".join(v for i, v in enumerate(row) if i not in (2, 3, 4)) + "\n").encode())
    open(f"{d}/hash", "w").write(h.hexdigest())
except FileNotFoundError:
    open(f"{d}/hash", "w").write("(no csv)")
EOF
            ;;
        control_*)
            "$PTSC" $cmd --dump "$dir/dump" >"$dir/stdout" 2>"$dir/stderr" || rc=$?
            python3 - "$dir" <<'EOF'
import hashlib, glob, os, re, sys
d = sys.argv[1]
t = open(f"{d}/stdout").read()
open(f"{d}/stdout.golden", "w").write(re.sub(r'"timing_us":\s*\[[^\]]*\]', '"timing_us": "-"', t))
h = hashlib.sha256()
for f in sorted(glob.glob(f"{d}/dump/*.json")):
    h.update(os.path.basename(f).encode() + b"\n" + open(f, "rb").read())
open(f"{d}/hash", "w").write(h.hexdigest())
EOF
            ;;
        robustness_*)
            "$PTSC" $cmd --summaries "$dir/summaries.jsonl" >"$dir/stdout" 2>"$dir/stderr" || rc=$?
            python3 - "$dir" <<'EOF'
import re, sys
d = sys.argv[1]
t = open(f"{d}/stdout").read()
open(f"{d}/stdout.golden", "w").write(re.sub(r"\(\d+ s\)$", "(- s)", t, flags=re.M))
s = open(f"{d}/summaries.jsonl").read()
open(f"{d}/summaries.golden", "w").write(re.sub(r'"solve_ms":\s*\{[^}]*\}', '"solve_ms":"-"', s))
open(f"{d}/hash", "w").write("-")
EOF
            ;;
    esac
    echo "$rc" >"$dir/rc"
}
export -f run_case
export PTSC WORK

say "golden $mode: $(wc -l <"$cases") cases with $PTSC"
# Two at a time: the machine's two cores.
tr '\t' '\037' <"$cases" | xargs -P "${GOLDEN_JOBS:-2}" -I{} bash -c 'IFS=$'"'"'\037'"'"' read -r n c <<<"$1"; run_case "$n" "$c"' _ {}

# Collect into $OUT: one file per case plus the hash list.
: >"$OUT/hashes.txt"
while IFS=$'\t' read -r name _; do
    dir="$WORK/$name"
    [ -f "$dir/rc" ] || die "case $name did not run"
    echo "$name exit $(cat "$dir/rc") $(cat "$dir/hash")" >>"$OUT/hashes.txt"
    case "$name" in
        run_*) { cat "$dir/summary.json.golden"; echo; echo "--- stdout"; cat "$dir/stdout.golden"; } >"$OUT/runs/$name.txt" ;;
        control_*) cp "$dir/stdout.golden" "$OUT/control/$name.txt" ;;
        robustness_*) { cat "$dir/stdout.golden"; echo "--- summaries"; cat "$dir/summaries.golden"; } >"$OUT/robustness/$name.txt" ;;
    esac
done <"$cases"

if [ "$mode" = check ]; then
    if diff -r -x states "$GOLDEN" "$OUT" >"$WORK/diff"; then
        ok "golden check: every case is byte for byte the recorded one"
    else
        head -c 20000 "$WORK/diff"
        die "golden check: outputs differ from $GOLDEN (full diff: diff -r -x states $GOLDEN $OUT)"
    fi
else
    ok "recorded $(wc -l <"$OUT/hashes.txt") cases in $GOLDEN"
fi

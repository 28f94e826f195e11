#!/usr/bin/env bash
# Two builds of the CLI benchmarked side by side, in alternating rounds, so
# that a shared or throttled machine slows both alike:
#
#   scripts/bench-compare.sh [BASE_COMMIT] [ROUNDS]     (defaults: 4ef55b3, 5)
#
# Builds BASE_COMMIT in its own work tree and target dir (target/bench-base/,
# release profile, as users build it) and the working tree (release), then runs
# `ptsc bench dynamics`, `ptsc bench control --passes 4` and `ptsc bench frozen`
# (the frozen level problems of tests/fixtures/frozen/) ROUNDS times each,
# alternating base and head, and prints per benchmark line the median over the
# rounds of each build's median and their ratio head/base. A base without
# `bench frozen` (older than the fixtures, as 4ef55b3) cannot read them: the
# script says so and reports the frozen lines of the head alone (their
# conic/QP ratios are within one build). The CPU and the load are printed.
# Wall-clock medians, so run it on a quiet machine.
#
# Environment:
#   BASE_BIN=PATH   use this base binary instead of building BASE_COMMIT
#   ONLY=LIST       the control configurations to run (PTSC_BENCH_ONLY of
#                   `ptsc bench control`, e.g. conic_dense,qp_dense)
#   SKIP=LIST       benchmarks to leave out, of: dynamics control frozen
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

BASE="${1:-4ef55b3}"
ROUNDS="${2:-5}"
SKIP="${SKIP:-}"
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
if [ -z "${BASE_BIN:-}" ]; then
    WORK="target/bench-base"
    mkdir -p "$WORK"
    if [ ! -d "$WORK/tree/.git" ] && [ ! -f "$WORK/tree/.git" ]; then
        git worktree add --detach "$WORK/tree" "$BASE" >/dev/null
    fi
    git -C "$WORK/tree" checkout --quiet --detach "$BASE"
    say "building $BASE (base), release, in $WORK/target"
    (cd "$WORK/tree" && CARGO_TARGET_DIR="$ROOT/$WORK/target" cargo build --release --bin ptsc --quiet)
    BASE_BIN="$WORK/target/release/ptsc"
fi
say "building the working tree (head), release"
cargo build --release --bin ptsc --quiet
HEAD_BIN="$TARGET/release/ptsc"

echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') ($(nproc) cores); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "base: $BASE_BIN ($BASE); head: $HEAD_BIN ($(git rev-parse --short HEAD)$(git diff --quiet || echo ', with uncommitted changes'))"
frozen_sides="base head"
if ! "$BASE_BIN" bench frozen --help >/dev/null 2>&1; then
    echo "base has no \`ptsc bench frozen\`: it cannot read the frozen fixtures; frozen problems on the head only"
    frozen_sides="head"
fi
skipped() { case " $SKIP " in *" $1 "*) return 0 ;; esac; return 1; }
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
for r in $(seq 1 "$ROUNDS"); do
    for side in base head; do
        bin="$BASE_BIN"; [ "$side" = head ] && bin="$HEAD_BIN"
        {
            skipped dynamics || "$bin" bench dynamics
            skipped control || PTSC_BENCH_ONLY="${ONLY:-}" "$bin" bench control --passes 4
            case " $frozen_sides " in *" $side "*) skipped frozen || "$bin" bench frozen ;; esac
        } 2>/dev/null | awk '$1 ~ /^[a-z_0-9]+$/ && $2 ~ /^[0-9.]+$/ { print $1, $2 }' >"$OUT/$side.$r"
    done
    echo "round $r of $ROUNDS done (load average $(cut -d' ' -f1 /proc/loadavg))"
done
python3 - "$OUT" "$ROUNDS" <<'EOF'
import statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def load(side):
    runs = {}
    for r in range(1, rounds + 1):
        for line in open(f"{out}/{side}.{r}"):
            name, us = line.split()
            runs.setdefault(name, []).append(float(us))
    return {k: statistics.median(v) for k, v in runs.items()}
base, head = load("base"), load("head")
ratio = lambda name: "ratio" in name or "speedup" in name
print(f"{'benchmark':32} {'base µs':>10} {'head µs':>10} {'head/base':>10}")
for name in base:
    if name in head and not ratio(name):
        print(f"{name:32} {base[name]:10.3f} {head[name]:10.3f} {head[name] / base[name]:10.3f}")
print("within each build (medians over the rounds):")
for name in head:
    if ratio(name):
        print(f"{name:32} {base.get(name, float('nan')):10.3f} {head[name]:10.3f}")
only = [n for n in head if n not in base and not ratio(n)]
if only:
    print("head only:")
    for name in only:
        print(f"{name:32} {'':10} {head[name]:10.3f}")
EOF

#!/usr/bin/env bash
# Two builds of the CLI benchmarked side by side, in alternating rounds, so
# that a shared or throttled machine slows both alike:
#
#   scripts/bench-compare.sh [BASE_COMMIT] [ROUNDS]     (defaults: 4ef55b3, 5)
#
# Builds BASE_COMMIT in its own work tree and target dir (target/bench-base/,
# release profile, as users build it) and the working tree (release), then runs
# `ptsc bench dynamics` and `ptsc bench control --passes 4` ROUNDS times each,
# alternating base and head, and prints per benchmark line the median over the
# rounds of each build's median and their ratio head/base. The CPU is named on
# the first line. Wall-clock medians, so run it on a quiet machine.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

BASE="${1:-4ef55b3}"
ROUNDS="${2:-5}"
WORK="target/bench-base"
mkdir -p "$WORK"
if [ ! -d "$WORK/tree/.git" ] && [ ! -f "$WORK/tree/.git" ]; then
    git worktree add --detach "$WORK/tree" "$BASE" >/dev/null
fi
git -C "$WORK/tree" checkout --quiet --detach "$BASE"
say "building $BASE (base) and the working tree (head), release"
(cd "$WORK/tree" && CARGO_TARGET_DIR="$ROOT/$WORK/target" cargo build --release --bin ptsc --quiet)
cargo build --release --bin ptsc --quiet
BASE_BIN="$WORK/target/release/ptsc"
HEAD_BIN="target/release/ptsc"

echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') ($(nproc) cores)"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
for r in $(seq 1 "$ROUNDS"); do
    for side in base head; do
        bin="$BASE_BIN"; [ "$side" = head ] && bin="$HEAD_BIN"
        { "$bin" bench dynamics; "$bin" bench control --passes 4; } 2>/dev/null \
            | awk -v r="$r" '$1 ~ /^[a-z_0-9]+$/ && $2 ~ /^[0-9.]+$/ { print $1, $2 }' >"$OUT/$side.$r"
    done
    echo "round $r of $ROUNDS done"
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
print(f"{'benchmark':32} {'base µs':>10} {'head µs':>10} {'head/base':>10}")
for name in base:
    if name in head and not name.startswith("control_ratio") and not name.startswith("control_speedup"):
        print(f"{name:32} {base[name]:10.3f} {head[name]:10.3f} {head[name] / base[name]:10.3f}")
EOF

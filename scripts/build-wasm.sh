#!/usr/bin/env bash
# Builds the wasm package for the demo page into www/pkg (wasm-pack --target web),
# and copies the robots the page offers into www/models (scripts/copy-models.mjs).
#
#   scripts/build-wasm.sh            release build (the page's normal package)
#   scripts/build-wasm.sh --dev      unoptimized build with debug info (slow to run)
#
# Idempotent: cargo rebuilds only what changed, and wasm-pack rewrites
# www/pkg in place. wasm-opt stays off (Cargo.toml
# [package.metadata.wasm-pack.profile.release]): Debian's binaryen corrupts
# wasm-bindgen's output. wasm-pack and wasm-bindgen-cli (the exact version in
# Cargo.lock) must be on PATH: scripts/setup.sh wasm installs them.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

profile=--release
case "${1:-}" in
    "") ;;
    --dev) profile=--dev ;;
    *) die "unknown argument '$1' (use --dev or nothing)" ;;
esac

have wasm-pack || die "wasm-pack not found: run scripts/setup.sh wasm"
have wasm-bindgen || die "wasm-bindgen (CLI) not found: run scripts/setup.sh wasm"

say "Building the wasm package into www/pkg (wasm-pack build --target web $profile)"
# --no-pack: no package.json/README in www/pkg (the page imports ptsc.js directly).
timed wasm-pack build "$profile" --target web --out-dir www/pkg --out-name ptsc --no-pack
rm -f www/pkg/.gitignore
# The robots the page offers (models/robots.json) into www/models/.
node scripts/copy-models.mjs
size=$(wc -c <www/pkg/ptsc_bg.wasm)
ok "www/pkg/ptsc_bg.wasm: $((size / 1024)) KiB"

# ptsc: two entry points.
#
#   make demo   build the wasm package and serve the demo page on localhost (scripts/demo.sh)
#   make test   install what is missing (scripts/setup.sh), then run every test:
#               native, wasm build, wasm tests in Node, MuJoCo cross-check, browser test
#   make fuzz   the long fuzzing run (SECONDS=300 by default; not in `make test`, which runs a seeded part)
#   make bench-wasm / bench-browser / bench-memory   benchmarks (not in `make test`):
#               wasm vs native control step in Node, the page's rate at 1 kHz, a 10-minute memory run
#
# Both are safe to run again; the second time is quick. The single steps
# below can also be run on their own (`make test-wasm`, ...).
# A fresh machine spends ~5 minutes once building wasm-pack and
# wasm-bindgen-cli from source (see scripts/setup.sh).

SHELL := bash
.SHELLFLAGS := -euo pipefail -c
# The steps run in the order written, also under `make -j`.
.NOTPARALLEL:

# Tools that `cargo install` puts here must be found even from a plain CI shell.
export PATH := $(or $(CARGO_HOME),$(HOME)/.cargo)/bin:$(PATH)

STEP := scripts/step.sh

# Only the wasm test file(s) are built for wasm32: the native tests in tests/
# may use threads, files or criterion. Add more with `--test NAME`.
WASM_TESTS := --test wasm_smoke

.PHONY: all demo test setup test-native build-wasm test-wasm test-mujoco test-browser bench-wasm bench-browser bench-memory fuzz

all: test

demo:
	scripts/demo.sh

setup:
	scripts/setup.sh

test: setup test-native build-wasm test-wasm test-mujoco test-browser
	@echo "==> make test: all steps passed"

# 1. Every native test (unit, integration, doc), optimized without LTO
#    (profile opt-test in Cargo.toml; binaries in target/opt-test/).
test-native: setup
	$(STEP) "Native tests: cargo test --profile opt-test" cargo test --profile opt-test

# 2. The library must build for the browser.
build-wasm: setup
	$(STEP) "wasm32 build of the library" cargo build --target wasm32-unknown-unknown --lib --release

# 3. The wasm tests, compiled to wasm32 and run in Node by wasm-bindgen-test-runner.
# Own target dir: wasm-bindgen-test turns on extra features of shared
# dependencies (serde_json, num-traits), and a cdylib crate built with two
# feature sets in one target dir is rebuilt each time they alternate (~2 min
# each way). So the plain wasm builds (step 2, later wasm-pack build) keep
# target/ and the tests get target/wasm-test.
WASM_TEST_TARGET_DIR := $(or $(CARGO_TARGET_DIR),target)/wasm-test
# The release profile without LTO and with parallel codegen, as the native
# tests' opt-test profile (wasm-pack test knows only dev/release/profiling):
# the same code, a third of the build time.
test-wasm: setup
	CARGO_TARGET_DIR=$(WASM_TEST_TARGET_DIR) CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
		$(STEP) "wasm tests in Node: wasm-pack test --node --release (no LTO)" \
		wasm-pack test --node --release -- $(WASM_TESTS)

# 4. Same model, same states, MuJoCo's numbers against ours (skips until the tool exists).
test-mujoco: setup
	scripts/mujoco-check.sh

# 5. The demo page in headless Chromium: build the wasm package, then the
#    end-to-end test serves www/ itself, presses the buttons, saves screenshots
#    (target/browser-test/).
test-browser: setup
	$(STEP) "wasm package for the page" scripts/build-wasm.sh
	$(STEP) "Browser end-to-end test (headless Chromium)" node tests/browser/e2e.mjs
	$(STEP) "Every robot the page offers (headless Chromium)" node tests/browser/robots.mjs
	$(STEP) "The page's drawing against its previous implementation (Node)" node tests/browser/drawing.mjs

# --- Benchmarks (not part of `make test`) -----------------------------------

# The control step as wasm in Node beside the native one, same source tree:
# builds target/wasm-node/pkg (wasm-pack --target nodejs; the page's www/pkg is
# left alone) and target/release/ptsc, runs `ptsc bench control` and the wasm
# export benchControl over the same recorded sequences, and the Demo loop flat
# out. ARGS="--committed --rounds 3": HEAD as committed, median of 3 rounds.
bench-wasm:
	node scripts/bench-wasm-node.mjs $(ARGS)

# The page's achieved control rate and real-time factor in headless Chromium,
# at 1 kHz and 200 Hz, conic and QP (tests/browser/rate.mjs).
bench-browser:
	$(STEP) "wasm package for the page" scripts/build-wasm.sh
	node tests/browser/rate.mjs $(ARGS)

# Ten minutes of kicks, jumps, pushes and resets in headless Chromium, sampling
# wasm memory and the JS heap (after a forced GC) every 10 s; prints a table and
# a verdict. A smoke run: make bench-memory ARGS="--duration 30".
bench-memory:
	$(STEP) "wasm package for the page" scripts/build-wasm.sh
	node tests/browser/memory.mjs --json target/browser-test/memory.json $(ARGS)

# --- Fuzzing (not part of `make test`) ----------------------------------------

# The fuzzing harness's long run: mutated humanoid26 documents, random MJCF
# trees, state JSON and world options (tests/support/fuzz_gen.rs) with fresh
# seeds for SECONDS seconds; prints cases/s per generator, writes each failure
# (shrunk) and each case slower than FUZZ_BUDGET seconds to target/fuzz/, exits
# non-zero if it wrote any. `make test` runs the same generators from fixed
# seeds (tests/model/fuzz.rs). ARGS="--seed 42 --only tree": one seed, one generator.
SECONDS ?= 300
FUZZ_BUDGET ?= 2
fuzz:
	cargo run --profile opt-test --example fuzz -- --seconds $(SECONDS) --budget $(FUZZ_BUDGET) \
		--out $(or $(CARGO_TARGET_DIR),target)/fuzz $(ARGS)

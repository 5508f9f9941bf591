#!/usr/bin/env bash
# Benchmarks: native flight speed, then the same flights in wasm under Node against native in
# one run (tests/bench/wasm_vs_native.mjs). Pinned to one core (the two cores differ in
# speed); figures only, nothing fails on a timing. The browser's figures:
# node tests/bench/browser_drag.mjs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-native.sh >/dev/null
scripts/build-wasm.sh --bench >/dev/null
pin="taskset -c 0"
command -v taskset >/dev/null || pin=""
$pin build/native/tests/bench/flight_bench
echo
node tests/bench/wasm_vs_native.mjs

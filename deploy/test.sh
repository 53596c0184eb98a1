#!/usr/bin/env bash
# Installs everything, builds (warnings as errors) and runs every test.
# This is the README's test command; .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
phase() { echo "== test.sh: $1 at $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s =="; }
bash deploy/install-deps.sh
phase "dependencies installed"
cmake --preset release
cmake --build --preset release --parallel 2
phase "release tree built"
# The two clang trees (ASan + UBSan with the libFuzzer targets, then TSan)
# build behind the release tests at idle CPU priority: they take only the CPU
# the tests leave unused (tests/sanitizers/build_behind.sh; log in
# build/sanitizers-behind.log). Stopped if the test command stops early.
source tests/sanitizers/build_behind.sh --functions
bash tests/sanitizers/build_behind.sh asan tsan > build/sanitizers-behind.log 2>&1 &
behind=$!
trap 'kill "$behind" 2> /dev/null || true' EXIT
ctest --preset release 2>&1 | tee build/release/ctest.log
phase "release tests passed"
# The network, web-server, recording and protocol tests under ASan + UBSan
# (tests/sanitizers/run.sh: its build step finds the tree built).
wait_built asan "$behind"
bash tests/sanitizers/run.sh asan
phase "ASan tests passed"
# Every decoder and loader under libFuzzer for a short while (tests/fuzz/run.sh;
# the targets link against the asan tree's libraries, built above).
FUZZ_SECONDS="${FUZZ_SECONDS:-15}" bash tests/fuzz/run.sh
phase "fuzz targets ran"
# The same four test programs under ThreadSanitizer.
wait_built tsan "$behind"
bash tests/sanitizers/run.sh tsan
wait "$behind" || true
trap - EXIT
phase "TSan tests passed; all done"
grep -h -E "tests passed|Total Test time" build/release/ctest.log build/asan/ctest.log build/tsan/ctest.log

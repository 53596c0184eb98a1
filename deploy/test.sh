#!/usr/bin/env bash
# Installs everything, builds (warnings as errors) and runs every test.
# This is the README's test command; .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake --preset release
cmake --build --preset release --parallel 2
ctest --preset release 2>&1 | tee build/release/ctest.log
# The C++ suite under ASan + UBSan, the threaded parts under TSan (tests/sanitizers/run.sh).
bash tests/sanitizers/run.sh asan tsan
# Every decoder and loader under libFuzzer for a short while, from the asan tree (tests/fuzz/run.sh).
FUZZ_SECONDS="${FUZZ_SECONDS:-15}" bash tests/fuzz/run.sh

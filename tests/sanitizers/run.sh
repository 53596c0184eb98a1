#!/usr/bin/env bash
# The C++ suite under sanitizers (issue 14), as deploy/test.sh runs it:
#   asan  every C++ test under AddressSanitizer + UBSan (clang; the same tree
#         builds the libFuzzer targets that tests/fuzz/run.sh then runs)
#   tsan  the network, web-server and recording tests — the threaded parts —
#         under ThreadSanitizer
# The browser tests run against the release build only (deploy/test.sh).
# A sanitizer report fails its test (halt_on_error); suppressions, for system
# libraries only, are in tests/sanitizers/*.supp.
#   bash tests/sanitizers/run.sh [asan] [tsan]
set -euo pipefail
cd "$(dirname "$0")/../.."
kinds=("$@")
[ ${#kinds[@]} -gt 0 ] || kinds=(asan tsan)
for k in "${kinds[@]}"; do
  case "$k" in asan|tsan) ;; *) echo "run.sh: unknown sanitizer '$k' (asan or tsan)" >&2; exit 2 ;; esac
  start=$(date +%s)
  echo "== $k: configure and build =="
  cmake --preset "$k" > "build-$k-configure.log" 2>&1 || { cat "build-$k-configure.log"; exit 1; }
  rm -f "build-$k-configure.log"
  cmake --build --preset "$k" --parallel 2
  built=$(date +%s)
  echo "== $k: tests =="
  ctest --preset "$k" 2>&1 | tee "build/$k/ctest.log"
  echo "== $k: built in $((built - start)) s, tested in $(( $(date +%s) - built )) s =="
done

#!/usr/bin/env bash
# Builds the sanitizer trees *behind* other work (deploy/test.sh starts it
# before the release tests): the asan tree with the libFuzzer harnesses, then
# the tsan tree, at idle CPU priority (SCHED_IDLE, else nice 19), so they use
# only the CPU time the tests leave unused and the tests' timing is as it is
# without them. Measured (docs/testing.md "CI time"): the release tests leave
# ~13 % of two cores idle and the fuzz run one core idle;
# what is not built by then is built at full speed when a tree is needed.
#
# When each tree is done its exit code goes to build/<tree>.built (0 = built);
# `wait_built TREE` (below, sourced) blocks until then. A failed build is not
# reported here: tests/sanitizers/run.sh builds the tree again in the
# foreground and shows the compiler's error.
#   bash tests/sanitizers/build_behind.sh [TREE...]      (default: asan tsan)
#   source tests/sanitizers/build_behind.sh --functions; wait_built asan [PID]
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

wait_built() {  # TREE [PID]: until its background build (PID) has finished
  local t0=$SECONDS
  while [ ! -f "build/$1.built" ]; do
    if [ -n "${2:-}" ] && ! kill -0 "$2" 2> /dev/null; then
      echo "== $1 tree: the background build stopped before it (build/sanitizers-behind.log) ==" >&2
      return 1
    fi
    sleep 2
  done
  echo "== $1 tree: built behind the tests (waited $((SECONDS - t0)) s more; rc $(cat "build/$1.built")) =="
}

[ "${1:-}" = "--functions" ] && return 0

trees=("$@")
[ ${#trees[@]} -gt 0 ] || trees=(asan tsan)
mkdir -p build
for t in "${trees[@]}"; do rm -f "build/$t.built"; done

# Idle priority for this shell and everything it starts (ninja, the compilers).
if ! chrt -i -p 0 $$ 2> /dev/null; then renice -n 19 -p $$ > /dev/null || true; fi

# Stopped (deploy/test.sh when a test fails): stop the build in flight too,
# cmake, ninja and the compilers (cmake --build does not pass SIGTERM on).
# Not with setsid: a new session is a new scheduler autogroup, which gets a
# fair share of the CPU whatever the priority of the tasks inside it, and the
# build would take half the CPU from the tests instead of what they leave.
descendants() { local c; for c in $(pgrep -P "$1"); do echo "$c"; descendants "$c"; done; }
child=""
trap 'if [ -n "$child" ]; then kill $(descendants "$child") "$child" 2> /dev/null; wait "$child"; fi; exit 143' TERM INT
step() { "$@" & child=$!; wait "$child"; local rc=$?; child=""; return $rc; }

for t in "${trees[@]}"; do
  start=$SECONDS
  rc=0
  {
    step cmake --preset "$t" &&
    step cmake --build --preset "$t" --parallel 2 &&
    if [ "$t" = asan ]; then step cmake --build --preset fuzz --parallel 2; fi
  } || rc=$?
  echo "== $t: built behind in $((SECONDS - start)) s, rc $rc =="
  echo "$rc" > "build/$t.built"
done

#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer: the core, the plugin, the
# material-point driver and the test programs are built with -fsanitize=address,undefined (LAMMPS
# itself as in the normal build) in build-sanitize/ (or $CRUSHABLE_SANITIZE_DIR), then ctest runs
# every test but the fuzzing (scripts/fuzz.sh has its own sanitized build). bin/lmp is not
# sanitized itself: there it loads the sanitizers' runtimes first (LD_PRELOAD). Any finding
# stops the test that made it (-fno-sanitize-recover), so a failed test is a finding or a bug.
# Leaks are checked in the core's tests; elsewhere not (Open MPI and LAMMPS keep allocations to exit).
# usage: scripts/sanitize.sh [ctest arguments...]   (run scripts/crushable setup first)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="${CRUSHABLE_SANITIZE_DIR:-$repo/build-sanitize}"
jobs="${CRUSHABLE_JOBS:-$(nproc 2> /dev/null || echo 2)}"
lammps_src=$("$repo/scripts/fetch_lammps.sh" | tail -n 1)
mkdir -p "$build"
echo "[sanitize] configuring and building $build"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLAMMPS_SOURCE_DIR="$lammps_src" \
  -DCRUSHABLE_SANITIZE=address,undefined > "$build/configure.log" 2>&1 || { tail -n 40 "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" > "$build/build.log" 2>&1 || { tail -n 60 "$build/build.log"; exit 1; }
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
echo "[sanitize] ctest"
ctest -E "fuzz_readers" -j "$jobs" --output-on-failure "$@"
echo "[sanitize] core tests again, with leak checking"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" tests/test_core --gtest_brief=1

#!/usr/bin/env bash
# Memory-safety check: builds the whole C++ test suite (every tests/**/*.test.cpp, the CLI
# and the ctest CLI checks) with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-asan/ (-DSLIDEBEAM_SANITIZE=ON: -fsanitize=address,undefined -fno-omit-frame-pointer
# -fno-sanitize-recover=all, i.e. every UBSan check is fatal; Debug, -O1 -g) and runs ctest there.
# Exits non-zero if any test fails or any sanitizer report (ASan, LeakSanitizer, UBSan)
# is written -- including reports from tests that are expected to fail (WILL_FAIL), which
# ctest alone would count as passing.
#
#   tools/sanitize.sh                 # configure + build + ctest
#   JOBS=1 tools/sanitize.sh          # build/ctest parallelism (default: nproc)
#   JOBS=1 nice -n 10 tools/sanitize.sh > /tmp/asan.log 2>&1 &   # on a shared machine
#   tools/sanitize.sh -R io           # extra arguments go to ctest (here: only io tests)
#
# Environment: BUILD_DIR (default build-asan), OPT_FLAGS (default "-O1 -g1": assertions on,
# line tables for the reports' file:line; instrumented -O2 builds of the AutoDiff-heavy tests
# take several times longer to compile), CXX (default clang++ when installed, else the system
# compiler), SLIDEBEAM_CMAKE_ARGS (extra cmake args).
# Why clang: GCC 12's ASan+UBSan instrumentation of the AutoDiff/HyperDual-heavy tests and of
# the CLI takes 10-40x their normal compile time and up to 10 GB per file
# (corotational_beam2d_inertia.test.cpp: 424 s with g++, 35 s with clang++ 14; the CLI
# main.cpp > 23 CPU min and 10 GB with g++): a whole-suite g++ build did not finish in an
# afternoon on 2 cores. Debian: apt-get install clang libclang-rt-14-dev libomp-14-dev (the last
# because Debian's SUNDIALS CMake config asks for OpenMP: without it IDA is not found).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build-asan}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
GEN=()
command -v ninja >/dev/null 2>&1 && GEN=(-G Ninja)
if [ -f "$BUILD_DIR/CMakeCache.txt" ]; then GEN=(); fi  # keep the generator an existing tree was made with

mkdir -p "$BUILD_DIR"
if [ -z "${CXX:-}" ] && command -v clang++ >/dev/null 2>&1; then export CXX=clang++; fi
cmake -S . -B "$BUILD_DIR" "${GEN[@]}" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="${OPT_FLAGS:--O1 -g1}" \
  -DSLIDEBEAM_SANITIZE=ON -DSLIDEBEAM_BUILD_TESTS=ON -DSLIDEBEAM_BUILD_APPS=ON -DSLIDEBEAM_BUILD_BENCHMARKS=OFF \
  ${SLIDEBEAM_CMAKE_ARGS:-} > "$BUILD_DIR/configure.log" || { cat "$BUILD_DIR/configure.log" >&2; exit 1; }
# What the build contains (e.g. "IDA integrator ... not built: SUNDIALS not found": with clang,
# Debian's SUNDIALS config needs OpenMP, i.e. libomp-14-dev, or the IDA tests are compiled out).
grep -E "^-- slidebeam:" "$BUILD_DIR/configure.log" || true
cmake --build "$BUILD_DIR" -j"$JOBS"   # all targets: slidebeam_tests, the CLI

# Every sanitizer report goes to a file (one per process) under $LOGS as well as being
# fatal to that process; any file there afterwards fails the script.
LOGS="$ROOT/$BUILD_DIR/sanitizer-logs"
rm -rf "$LOGS" && mkdir -p "$LOGS"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:log_path=$LOGS/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$LOGS/ubsan${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="log_path=$LOGS/lsan${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

status=0
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" "$@" || status=$?

reports=$(find "$LOGS" -type f 2>/dev/null | sort)
if [ -n "$reports" ]; then
  echo "tools/sanitize.sh: sanitizer reports found:" >&2
  for f in $reports; do echo "==== $f" >&2; cat "$f" >&2; done
  [ "$status" -ne 0 ] || status=1
fi
if [ "$status" -eq 0 ]; then
  echo "tools/sanitize.sh: all tests passed, no ASan/UBSan/LSan reports"
else
  echo "tools/sanitize.sh: FAILED (ctest status or sanitizer reports above)" >&2
fi
exit "$status"

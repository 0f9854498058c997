#!/usr/bin/env bash
# Memory check with valgrind memcheck: runs a fast subset of the C++ tests (element
# kernels, case files, axial motion laws, the end-moment analyses, time integrators;
# about 0.3 s natively, well under a minute under valgrind) from an existing build, then
# the CLI on a built-in example and on an invalid case. Any memcheck error or definite /
# indirect leak makes valgrind exit 1 (--error-exitcode=1) and the script fail.
#
#   cmake --build build && tools/valgrind.sh
#   TESTS='[io]' tools/valgrind.sh            # another Catch2 test spec
#
# Environment: BUILD_DIR (default build), TESTS (Catch2 test spec), VALGRIND_ARGS (extra).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
TESTS=${TESTS:-"[io],[elements],[element],[corotational],[inertia],[integrator],[sliding],[validation],[end-moment]"}  # [io] includes [sliding][io], [galerkin][io]
command -v valgrind >/dev/null 2>&1 || { echo "tools/valgrind.sh: valgrind not found (Debian: apt-get install valgrind)" >&2; exit 127; }
TEST_EXE=$BUILD_DIR/tests/slidebeam_tests
CLI_EXE=$BUILD_DIR/apps/slidebeam
[ -x "$TEST_EXE" ] || { echo "tools/valgrind.sh: $TEST_EXE not built (cmake --build $BUILD_DIR)" >&2; exit 2; }
VG=(valgrind --tool=memcheck --error-exitcode=1 --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect --track-origins=yes --num-callers=40 -q ${VALGRIND_ARGS:-})
status=0

echo "== valgrind: $TEST_EXE $TESTS"
"${VG[@]}" "$TEST_EXE" "$TESTS" || { echo "tools/valgrind.sh: test subset FAILED (exit $?)" >&2; status=1; }

if [ -x "$CLI_EXE" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  echo "== valgrind: $CLI_EXE run --example end-moment"
  "${VG[@]}" "$CLI_EXE" run --example end-moment -q -o "$tmp/em.csv" || { echo "tools/valgrind.sh: CLI run FAILED (exit $?)" >&2; status=1; }
  # the sliding-beam models: a few steps of a [sliding] case using every table, and a
  # [galerkin] case (fuzz seeds, each well under a second natively)
  for seed in fuzz/seeds/sliding-cc-cesm-channel-loads.toml fuzz/seeds/galerkin-clamped-constant-damping.toml; do
    echo "== valgrind: $CLI_EXE run $seed"
    "${VG[@]}" "$CLI_EXE" run "$seed" -q -o "$tmp/seed.csv" || { echo "tools/valgrind.sh: CLI run $seed FAILED (exit $?)" >&2; status=1; }
  done
  echo "== valgrind: $CLI_EXE validate tests/io/cases/negative_E.toml (expects exit 2)"
  rc=0
  "${VG[@]}" "$CLI_EXE" validate tests/io/cases/negative_E.toml 2>"$tmp/err" || rc=$?
  if [ "$rc" -ne 2 ]; then cat "$tmp/err" >&2; echo "tools/valgrind.sh: CLI validate exited $rc, expected 2" >&2; status=1; fi
fi
[ "$status" -eq 0 ] && echo "tools/valgrind.sh: no memcheck errors or leaks"
exit "$status"

#!/usr/bin/env bash
# Memory check with valgrind memcheck: runs a subset of the C++ tests (element kernels,
# case files, axial motion laws, sliding beams, the end-moment analyses, time integrators;
# tens of minutes under valgrind on a loaded machine) from an existing build, then
# the CLI on one case of every model -- a static frame (built-in example), a frame dynamic
# case (mass, damping, gravity, point masses, springs, trusses, initial conditions), a 3D
# frame ([frame3d]), a finite-element sliding beam ([sliding]) and a Galerkin modal model
# ([galerkin]); a few steps each -- and on an invalid case. Any memcheck error or definite /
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
# tests/fem/no_allocation.test.cpp replaces the global operator new/delete by malloc/free for
# the whole test executable; memcheck intercepts that operator new but not the inlined free and
# reports every std::string as "Mismatched free() / delete": not checked for this binary only.
"${VG[@]}" --show-mismatched-frees=no "$TEST_EXE" "$TESTS" || { echo "tools/valgrind.sh: test subset FAILED (exit $?)" >&2; status=1; }

if [ -x "$CLI_EXE" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  echo "== valgrind: $CLI_EXE run --example end-moment"
  "${VG[@]}" "$CLI_EXE" run --example end-moment -q -o "$tmp/em.csv" || { echo "tools/valgrind.sh: CLI run FAILED (exit $?)" >&2; status=1; }
  # every other model, a few steps or increments each (fuzz seeds, each well under a second
  # natively): frame dynamics with every dynamics table, a [frame3d] arc + leg, a [sliding]
  # case using every table, a [galerkin] case
  for seed in fuzz/seeds/frame-dynamic-all-tables.toml fuzz/seeds/frame3d-arc-multimesh-pin.toml \
              fuzz/seeds/sliding-cc-cesm-channel-loads.toml fuzz/seeds/galerkin-clamped-constant-damping.toml; do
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

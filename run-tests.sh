#!/usr/bin/env bash
# Runs every test: the C++ suite through ctest, then the Python suite through pytest
# (reinstalling the module from this tree first so it tests the current code).
set -euo pipefail
cd "$(dirname "$0")"
export PIP_BREAK_SYSTEM_PACKAGES=1 PIP_ROOT_USER_ACTION=ignore
PY=${PYTHON:-python3}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release ${SLIDEBEAM_CMAKE_ARGS:-} >/dev/null
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
"$PY" -m pip install -q --no-build-isolation .
"$PY" -m pytest

#!/usr/bin/env bash
# One command on a fresh Debian machine (as root, apt and pip reachable): installs every
# dependency, builds the C++ CLI and the Python module, and runs the main job on a
# built-in example, printing a short result table and writing a CSV.
set -euo pipefail
cd "$(dirname "$0")"
export DEBIAN_FRONTEND=noninteractive PIP_BREAK_SYSTEM_PACKAGES=1 PIP_ROOT_USER_ACTION=ignore
SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
if [ "${SLIDEBEAM_SKIP_APT:-0}" != 1 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends build-essential cmake ninja-build pkg-config \
    libeigen3-dev libspectra-dev libsundials-dev catch2 libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev \
    python3-dev python3-pip python3-venv >/dev/null
fi
PY=${PYTHON:-python3}
"$PY" -m pip install -q "scikit-build-core>=0.8" "pybind11>=2.10" "numpy>=1.21" "pytest>=7" matplotlib
"$PY" -m pip install -q "sympy==1.14.0"   # the generated kernels are its output (ctests derive_*_check compare)
"$PY" -m pip install -q "dask[distributed]" h5py mypy   # optional: the dask sweep, HDF5 results, stub checks (tests skip without them)
"$PY" -m pip install -q --no-build-isolation .
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target slidebeam_cli_exe
mkdir -p out
./build/apps/slidebeam run --example reverse-spaghetti -o out/reverse-spaghetti.csv

#!/usr/bin/env bash
# Install sedem's build and test dependencies on Debian 12 (as root, or with sudo available),
# and create the project's Python environment in .venv: numpy, matplotlib, pytest, h5py; bmipy and
# bmi-tester for the BMI face; gimli.units, with which bmi-tester also checks the units (0.3.4
# pinned: 0.4.1 installs here without an importable gimli.units); landlab for the Landlab component
# (requireit < 0.9: 0.9.0 uses Python 3.12 syntax, and Debian 12 has 3.11); meshio, which the
# tests read the VTK series with; Dask, distributed and dask-jobqueue for `sedem ensemble`
# (versions that support Python 3.11).
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
# swig, gfortran, python3-dev (Python.h) and python3-numpy (SWIG's numpy.i): the Python and
# Fortran bindings (bindings/).
pkgs=(cmake ninja-build g++ gcc libeigen3-dev libgtest-dev libgmock-dev libcmocka-dev
      pkg-config python3-venv python3-numpy libyaml-cpp-dev libhdf5-dev libcli11-dev
      swig gfortran python3-dev)
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
fi
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -c "import numpy, matplotlib, h5py, pytest, yaml, bmipy, bmi_tester, gimli.units, landlab, meshio, \
dask, distributed, dask_jobqueue" 2>/dev/null || \
  .venv/bin/pip install --quiet numpy matplotlib pytest h5py pyyaml bmipy bmi-tester "gimli.units==0.3.4" landlab \
                        "requireit<0.9" meshio "dask==2026.11.0" "distributed==2026.11.0" "dask-jobqueue==0.9.0"

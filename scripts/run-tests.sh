#!/usr/bin/env bash
# Build sedem and run every test suite (GoogleTest physics, CMocka C API, examples) through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
ctest --test-dir build --output-on-failure -j 2 --timeout 600

#!/usr/bin/env bash
# The main job: install dependencies, build sedem, settle a small pile of discs through the C API
# and write its snapshot (out/pile.csv) and a figure (out/pile.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
mkdir -p out
./build/examples/settle_pile out/pile.csv 600
.venv/bin/python tools/plot_pile.py out/pile.csv out/pile.png
echo "snapshot: out/pile.csv  figure: out/pile.png"

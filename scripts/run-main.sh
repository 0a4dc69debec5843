#!/usr/bin/env bash
# The main job: install dependencies, build sedem, grow the demo delta (Hardy 2018 Exp 1 at
# coarse resolution, ~1 min on 2 cores) and write its snapshots (out/demo/run.h5 + run.xdmf for
# ParaView) and a paper-like figure (out/demo/figure.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
mkdir -p out
./build/tools/cli/sedem run --out out/demo --quiet --overwrite
.venv/bin/python tools/plot_delta.py out/demo/run.h5 out/demo/figure.png
echo "snapshots: out/demo/run.h5 (ParaView: out/demo/run.xdmf)  figure: out/demo/figure.png"

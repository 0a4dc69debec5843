#!/usr/bin/env bash
# Run one scene and draw its figure:  scripts/run-experiment.sh SCENE_NAME [THREADS]
#   e.g. scripts/run-experiment.sh exp1_footwall_fault        (paper scale: hours)
#        scripts/run-experiment.sh exp1_half_resolution 1     (tens of minutes)
# Writes out/SCENE_NAME/{run.h5,run.xdmf,figure.png,log.txt}; assumes scripts/run-main.sh has built.
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?scene name (a file in examples/scenes without .yaml)}
threads=${2:-0}
scene=examples/scenes/$name.yaml
[ -f "$scene" ] || { echo "no scene $scene" >&2; exit 2; }
out=out/$name
mkdir -p "$out"
start=$(date +%s)
./build/tools/cli/sedem run "$scene" --out "$out" --log --threads "$threads" --overwrite 2>&1 | tee "$out/log.txt"
echo "wall time $(( $(date +%s) - start )) s" | tee -a "$out/log.txt"
.venv/bin/python tools/plot_delta.py "$out/run.h5" "$out/figure.png" | tee -a "$out/log.txt"

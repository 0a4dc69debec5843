#!/usr/bin/env bash
# The acceptance runs at half resolution: the paper's five experiments, two at a time on 1 thread
# each (about 15-30 min per experiment on the 2-core machine). Results in out/expN_half_resolution/.
set -euo pipefail
cd "$(dirname "$0")/.."
run() { bash scripts/run-experiment.sh "$1" 1 > /dev/null; echo "$1: $(tail -2 out/$1/log.txt | head -1)"; }
run exp1_half_resolution & run exp2_half_resolution & wait
run exp3_half_resolution & run exp4_half_resolution & wait
run exp5_half_resolution

#!/usr/bin/env bash
# Does the time-step factor change the delta? Runs the paper-scale Exp 1 scene for the first
# DURATION ka (default 50) at several time-step factors (seed 1) and at the finest factor with
# seeds 1-3, then compares each run's surface profile and toe with the finest run, against the
# seed-to-seed spread at the finest factor (DEM is chaotic: "converged" = within that spread).
#   bash bench/accuracy_cost/time_step_factor.sh [DURATION_KA] [FACTORS...]
# Writes bench/results/time_step_factor-<date>.txt. Needs the build of scripts/run-main.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
dur=${1:-50}; shift || true
factors=("${@:-0.1 0.2 0.3}"); factors=(${factors[@]})
work=$(mktemp -d /tmp/sedem-dt.XXXX)
base=examples/scenes/exp1_footwall_fault.yaml
run() {  # factor seed
    local f=$1 s=$2 dir=$work/f$1-s$2
    mkdir -p "$dir"
    sed -e "s/^  duration_ka: .*/  duration_ka: $dur/" -e "s/^  output_ka: .*/  output_ka: [$dur]/" \
        -e "s/^seed: .*/seed: $s/" -e "s/^  settle_model_seconds: \(.*\)/  settle_model_seconds: \1\n  time_step_safety: $f/" \
        "$base" > "$dir/scene.yaml"
    local t0; t0=$(date +%s.%N)
    ./build/tools/cli/sedem run "$dir/scene.yaml" --out "$dir" --log --threads 1 --overwrite > "$dir/log.txt" 2>&1
    echo "$f $s $(echo "$(date +%s.%N) - $t0" | bc)" >> "$work/times.txt"
}
finest=${factors[0]}
for s in 1 2 3; do run "$finest" "$s"; done
for f in "${factors[@]:1}"; do run "$f" 1; done
out=bench/results/time_step_factor-$(date +%Y-%m-%d-%H%M%S).txt
.venv/bin/python bench/accuracy_cost/compare_profiles.py "$work" "$finest" | tee "$out"
echo "runs in $work; table in $out"

#!/usr/bin/env bash
# Rotating discs with rolling resistance over (mu, mu_r): the angle of repose of 800-disc heaps and
# the biaxial bulk friction, peak cohesion intercept and critical angle of 1,000-disc samples at 1,
# 5 and 20 MPa, seeds 1-3 each, with the half-resolution experiment scene's material, radii,
# damping and time-step factor (docs/calibration.md, "Rotating discs with rolling resistance").
# One table row per pair on stdout; about 10 minutes on one core.
#   scripts/calibrate-rolling.sh [SEDEM]       (default build/tools/cli/sedem)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/tools/cli/sedem}
scene=examples/scenes/exp1_half_resolution.yaml
echo "| μ | μ_r | angle of repose | bulk friction tan φ_peak | peak cohesion intercept (MPa) | critical φ |"
echo "| --- | --- | --- | --- | --- | --- |"
for pair in "0.3 0" "0.3 0.1" "0.3 0.2" "0.2 0.5" "0.3 0.5" "0.5 0.5" "0.2 0.8" "0.3 0.8"; do
  set -- $pair
  rolling=(--rolling-mu "$2")
  r=$("$bin" calibrate repose $scene --discs 800 --rotation --mu "$1" "${rolling[@]}" --seeds 3 --threads 1 --quiet 2>&1 |
      sed -n 's/^angle of repose over 3 seeds: \([^(]*\) (.*/\1/p' | sed 's/ *$//; s/ deg$//; s/+-/±/')
  if [ "$2" = 0 ] || [ "$2" = 0.1 ] || [ "$2" = 0.2 ]; then
    echo "| $1 | $2 | ${r}° | – | – | – |"
    continue
  fi
  b=$("$bin" calibrate biaxial $scene --discs 1000 --rotation --mu "$1" "${rolling[@]}" --seeds 3 --threads 1 --quiet 2>&1)
  pick() { echo "$b" | sed -n "s/^$1 *\([^(]*\) (.*/\1/p" | sed 's/ *$//; s/ deg$//; s/ MPa$//; s/+-/±/'; }
  echo "| $1 | $2 | ${r}° | $(pick 'bulk friction (tan peak)') | $(pick 'peak cohesion intercept') | $(pick 'critical friction angle')° |"
done

#!/usr/bin/env bash
# The acceptance ensemble: the paper's five experiments at half resolution and Exp 1's failure
# record (an output every 5 ka over 300-500 ka) over seeds 1-3 (or the seeds given), two members
# at a time on one thread each, then the fidelity scorecard written into docs/experiments.md:
#   bash scripts/run-acceptance.sh ["SEEDS"]
# 18 members of 13-20 min each on the 2-core machine: about 2.5 hours. Members already run are
# skipped (scripts/run-seeds.sh), so an interrupted ensemble goes on where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-"1 2 3"}
for s in $seeds; do
  for e in 1 2 3 4 5; do echo "exp${e}_half_resolution $s"; done
  echo "exp1_failure_record $s"
done | xargs -P 2 -L 1 bash scripts/run-seeds.sh
.venv/bin/python tools/fidelity.py --update-doc docs/experiments.md

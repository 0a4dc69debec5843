#!/usr/bin/env bash
# The time left that `sedem run --log` prints halfway through the demo is within a factor of two of
# the time the run then takes (the estimate, in tools/cli/sedem_cli.cpp: the work left in
# disc-steps at the measured cost per disc-step).
#   check_eta.sh SEDEM_BINARY WORK_DIR
set -uo pipefail
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
"$bin" run --out "$work/demo" --log --threads 1 > "$work/log.txt" 2>&1 || { echo "check_eta: the demo failed"; cat "$work/log.txt"; exit 1; }
secs() { awk -F: '{ print $1 * 3600 + $2 * 60 + $3 }' <<< "$1"; }
half=$(grep -E '^ +250\.0 ka' "$work/log.txt") || { echo "check_eta: no line at 250 ka"; cat "$work/log.txt"; exit 1; }
elapsed=$(secs "$(sed -E 's/.*elapsed ([0-9:]+).*/\1/' <<< "$half")")
eta=$(secs "$(sed -E 's/.*ETA ([0-9:]+).*/\1/' <<< "$half")")
wall=$(secs "$(sed -nE 's/.*wall time ([0-9:]+).*/\1/p' "$work/log.txt")")
left=$(( wall - elapsed ))
echo "check_eta: at 250 ka elapsed ${elapsed} s, ETA ${eta} s; the run took ${left} s more (wall ${wall} s)"
# Times are printed in whole seconds: one second either way is allowed besides the factor of two.
awk -v e="$eta" -v l="$left" 'BEGIN { exit !((e + 1) * 2 >= l && (e - 1) <= 2 * (l + 1)) }' \
  && echo "check_eta: passed" || { echo "check_eta: the estimate is off by more than a factor of two"; cat "$work/log.txt"; exit 1; }

#!/usr/bin/env bash
# `sedem run` then `sedem analyse --no-write` on the demo scene shortened to 30 ka: the table has
# the front and failure-depth columns, every snapshot with strain has a failure entry, the run file
# is left unchanged, and --band-strain is used.
#   check_analyse.sh SEDEM_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
sed -e 's/^  duration_ka: .*/  duration_ka: 30/' -e 's/^  output_ka: .*/  output_ka: [1, 15, 30]/' \
  "$src/examples/scenes/demo.yaml" > "$work/scene.yaml"
"$bin" run "$work/scene.yaml" --out "$work/run" --quiet --threads 1 > "$work/run.log" 2>&1
before=$(sha256sum "$work/run/run.h5" | cut -d' ' -f1)
"$bin" analyse "$work/run/run.h5" --no-write --csv "$work/front.csv" --band-strain 0.02 > "$work/analyse.log"
after=$(sha256sum "$work/run/run.h5" | cut -d' ' -f1)
[ "$before" = "$after" ] || { echo "check_analyse: --no-write changed the run file"; exit 1; }
# By default the run file is left unchanged too; --write stores the analysis in it.
"$bin" analyse "$work/run/run.h5" --csv "$work/front_default.csv" > /dev/null
[ "$(sha256sum "$work/run/run.h5" | cut -d' ' -f1)" = "$before" ] || { echo "check_analyse: analyse without --write changed the run file"; exit 1; }
cp "$work/run/run.h5" "$work/written.h5"
"$bin" analyse "$work/written.h5" --write --csv "$work/front_written.csv" > "$work/written.log"
grep -q "into the run file" "$work/written.log" || { echo "check_analyse: --write did not say it wrote"; cat "$work/written.log"; exit 1; }
head -1 "$work/front.csv" | grep -q ',trajectory_since_previous,failure_depth_m,failure_depth_fraction,failure_bands$' \
  || { echo "check_analyse: header lacks the failure columns"; head -1 "$work/front.csv"; exit 1; }
[ "$(wc -l < "$work/front.csv")" = 4 ] || { echo "check_analyse: expected 3 snapshot rows"; cat "$work/front.csv"; exit 1; }
# The 1 ka output is earlier than one strain window (1.5 ka) into the run: no strain, empty failure
# columns; the others have strain: a band count.
awk -F, 'NR == 2 && ($12 != "" || $14 != "") { print "check_analyse: 1 ka row has failure values"; exit 1 }
         NR > 2 && $14 !~ /^[0-9]+$/ { print "check_analyse: row " NR " has no band count"; exit 1 }' "$work/front.csv"
grep -q 'bands of max shear >= 0.02' "$work/analyse.log" || { echo "check_analyse: --band-strain not used"; exit 1; }
echo "check_analyse: passed"

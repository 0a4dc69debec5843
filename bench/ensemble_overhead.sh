#!/usr/bin/env bash
# What sedem ensemble costs over running the same members by hand: N members (the demo shortened
# to DURATION ka, seeds 1..N) on 2 workers with `sedem ensemble`, against the same scenes run two
# at a time by `xargs -P 2`, both on one thread per member, alternating R times; prints each wall
# time, their medians, the ratio and the overhead per member.
#   bash bench/ensemble_overhead.sh [N=8] [R=3] [DURATION=250]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-8} reps=${2:-3} dur=${3:-250}
cli=$PWD/build/tools/cli/sedem
work=$(mktemp -d /tmp/sedem_ensemble_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
sed -e "s/^  duration_ka: .*/  duration_ka: $dur/" -e "s/^  output_ka: .*/  output_ka: [$dur]/" \
  examples/scenes/demo.yaml > "$work/scene.yaml"
printf 'scene: scene.yaml\nout: ens\nseeds: {first: 1, count: %d}\nthreads_per_member: 1\ncheckpoint_every_ka: 0\ncluster: {workers: 2}\n' \
  "$n" > "$work/ensemble.yaml"
for s in $(seq 1 "$n"); do mkdir -p "$work/hand/$s"; sed "s/^seed: .*/seed: $s/" "$work/scene.yaml" > "$work/hand/$s/scene.yaml"; done
ens=() hand=()
for r in $(seq 1 "$reps"); do
  rm -rf "$work/ens"
  t0=$(date +%s.%N)
  "$cli" ensemble "$work/ensemble.yaml" --quiet > /dev/null 2>&1
  t1=$(date +%s.%N)
  seq 1 "$n" | xargs -P 2 -I{} "$cli" run "$work/hand/{}/scene.yaml" --out "$work/hand/{}" --quiet --threads 1 --overwrite \
    > /dev/null 2>&1
  t2=$(date +%s.%N)
  ens+=("$(awk "BEGIN {print $t1 - $t0}")") hand+=("$(awk "BEGIN {print $t2 - $t1}")")
  echo "repetition $r: ensemble ${ens[-1]} s, by hand ${hand[-1]} s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
me=$(median "${ens[@]}") mh=$(median "${hand[@]}")
echo "median: ensemble $me s, by hand $mh s, ratio $(awk "BEGIN {printf \"%.3f\", $me / $mh}")," \
     "overhead per member $(awk "BEGIN {printf \"%.2f\", ($me - $mh) * 2 / $n}") s" \
     "(2 workers; $(nproc) cores: $(lscpu | sed -n 's/^Model name: *//p'))"

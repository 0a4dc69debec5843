#!/usr/bin/env bash
# Wall and CPU time of one experiment scene, appended to bench/results/experiment_times.csv:
#   bench/experiment_times.sh SCENE THREADS [TIME_STEP_FACTOR]
#   e.g. bench/experiment_times.sh exp1_footwall_fault 2 0.5     (paper scale, ~19 min on 2 cores)
#        bench/experiment_times.sh exp3_half_resolution 2          (the scene's own factor)
# SCENE is a file of examples/scenes without .yaml. With a factor, the run uses a copy of the
# scene with time.time_step_safety replaced (the accuracy study, docs/accuracy-cost.md, says which
# factors are converged). The run's outputs go to out/timed/SCENE-f<factor>-t<threads>/. Uses the
# sedem CLI of build/ (scripts/run-main.sh builds it). Run it on a quiet machine.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
name=${1:?scene name (examples/scenes/NAME.yaml)}
threads=${2:?threads}
factor=${3:-}
scene=$ROOT/examples/scenes/$name.yaml
[ -f "$scene" ] || { echo "no scene $scene" >&2; exit 2; }
[[ $threads =~ ^[0-9]+$ ]] || { echo "threads must be an integer" >&2; exit 2; }
CLI=${SEDEM_CLI:-$ROOT/build/tools/cli/sedem}
[ -x "$CLI" ] || { echo "$CLI not built (bash scripts/run-main.sh)" >&2; exit 2; }
scene_factor=$(sed -n 's/^ *time_step_safety: *\([0-9.]*\).*/\1/p' "$scene" | head -1)
tag=${factor:-${scene_factor:-default}}
out=$ROOT/out/timed/$name-f$tag-t$threads
mkdir -p "$out"
run_scene=$scene
if [ -n "$factor" ]; then
    [[ $factor =~ ^[0-9.]+$ ]] || { echo "factor must be a number" >&2; exit 2; }
    grep -q '^ *time_step_safety:' "$scene" || { echo "$scene has no time_step_safety to replace" >&2; exit 2; }
    run_scene=$out/scene.yaml
    sed "s/^\( *time_step_safety:\) *[0-9.]*/\1 $factor/" "$scene" >"$run_scene"
fi
/usr/bin/time -f "TIME wall=%e user=%U sys=%S maxrss_kb=%M" -o "$out/time.txt" \
    "$CLI" run "$run_scene" --out "$out" --log --threads "$threads" --overwrite >"$out/log.txt" 2>&1
wall=$(sed -n 's/.*wall=\([0-9.]*\).*/\1/p' "$out/time.txt")
cpu=$(awk '{for (i = 1; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] } } END { print v["user"] + v["sys"] }' "$out/time.txt")
rss=$(sed -n 's/.*maxrss_kb=\([0-9]*\).*/\1/p' "$out/time.txt")
done_line=$(grep 'done at' "$out/log.txt" | tail -1)
discs=$(echo "$done_line" | sed -n 's/.*: \([0-9]*\) discs.*/\1/p')
steps=$(echo "$done_line" | sed -n 's/.*, \([0-9]*\) steps.*/\1/p')
ka=$(echo "$done_line" | sed -n 's/.*done at \([0-9.]*\) ka.*/\1/p')
csv=${SEDEM_RESULTS_DIR:-$ROOT/bench/results}/experiment_times.csv
[ -f "$csv" ] || echo "date,commit,scene,time_step_factor,threads,model_ka,discs,steps,wall_s,cpu_s,max_rss_kb" >"$csv"
commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "$(date -u +%Y-%m-%dT%H:%M:%SZ),$commit,$name,$tag,$threads,$ka,$discs,$steps,$wall,$cpu,$rss" | tee -a "$csv"

#!/usr/bin/env bash
# Run one scene over several seeds, two members at a time on one thread each, and draw each figure:
#   scripts/run-seeds.sh SCENE_NAME "SEEDS" [JOBS]      e.g. scripts/run-seeds.sh exp3_half_resolution "1 2 3"
# Member k runs the scene with `seed: k` in out/SCENE_NAME/seed-k/ (scene.yaml, run.h5, run.xdmf,
# figure.png, log.txt); a member whose log already ends in its wall time is skipped, and one that
# was stopped or killed resumes from its checkpoint (written every CHECKPOINT_KA, default 10 ka, of
# geological time), its run file ending as if it had never stopped. The binary is copied first, so
# that a rebuild does not change a run in flight. tools/fidelity.py reads the result.
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?scene name (a file in examples/scenes without .yaml)}
seeds=${2:-"1 2 3"}
jobs=${3:-2}
scene=examples/scenes/$name.yaml
[ -f "$scene" ] || { echo "no scene $scene" >&2; exit 2; }
grep -q '^seed: ' "$scene" || { echo "$scene has no top-level 'seed:' line" >&2; exit 2; }
bin=out/$name/bin
mkdir -p "$bin"
# Copied under a new name and renamed, so members of this scene still running keep their binary.
cp build/tools/cli/sedem "$bin/sedem.$$" && mv -f "$bin/sedem.$$" "$bin/sedem"
member() {
  local seed=$1 dir=out/$name/seed-$1
  if [ -f "$dir/log.txt" ] && tail -n 1 "$dir/log.txt" | grep -q '^wall time'; then return 0; fi
  mkdir -p "$dir"
  local start; start=$(date +%s)
  local rc=0
  if [ -f "$dir/checkpoint.h5" ] && [ -f "$dir/run.h5" ]; then
    "$bin/sedem" resume "$dir" --log --threads 1 >> "$dir/log.txt" 2>&1 || rc=$?
  else
    sed "s/^seed: .*/seed: $seed/" "$scene" > "$dir/scene.yaml"
    "$bin/sedem" run "$dir/scene.yaml" --out "$dir" --log --threads 1 --checkpoint-every "${CHECKPOINT_KA:-10}" --overwrite \
      > "$dir/log.txt" 2>&1 || rc=$?
  fi
  if [ "$rc" != 0 ]; then  # stopped or failed: the next call resumes it from its checkpoint
    echo "stopped (exit $rc) after $(( $(date +%s) - start )) s" >> "$dir/log.txt"
    return 0
  fi
  .venv/bin/python tools/plot_delta.py "$dir/run.h5" "$dir/figure.png" >> "$dir/log.txt" 2>&1 || true
  echo "wall time $(( $(date +%s) - start )) s (this part; earlier parts above)" >> "$dir/log.txt"
}
export -f member; export name bin scene
printf '%s\n' $seeds | xargs -P "$jobs" -I{} bash -c 'member {}'

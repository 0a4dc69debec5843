#!/usr/bin/env bash
# A run stopped by --until or by Ctrl-C and continued by `sedem resume` in a new process, on another
# thread count, ends with a run file bitwise the same as one run without stopping; bad checkpoints
# end in a message and exit code 2.
#   check_resume.sh SEDEM_BINARY COMPARE_RUNS_BINARY SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1 compare=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
# The demo shortened to 250 ka (outputs at 100, 200, 250 ka).
sed -e 's/^  duration_ka: .*/  duration_ka: 250/' -e 's/^  output_ka: .*/  output_ka: [100, 200, 250]/' \
  "$src/examples/scenes/demo.yaml" > "$work/scene.yaml"
fail=0
say() { echo "check_resume: $*"; fail=1; }

"$bin" run "$work/scene.yaml" --quiet --threads 2 --out "$work/whole" > "$work/whole.log" 2>&1 || say "whole run failed: $(cat "$work/whole.log")"

# --until: stops at 120 ka with a checkpoint (and a snapshot marked interrupted), exit 0.
"$bin" run "$work/scene.yaml" --quiet --threads 2 --until 120 --checkpoint-every 50 --out "$work/until" > "$work/until.log" 2>&1
rc=$?
[ "$rc" = 0 ] && grep -q "^stopped at 120.0 ka" "$work/until.log" && [ -f "$work/until/checkpoint.h5" ] ||
  say "--until 120 gave exit $rc and: $(cat "$work/until.log")"
if [ -x "$src/.venv/bin/python" ]; then
  st=$("$src/.venv/bin/python" -c "import h5py,sys; print(h5py.File(sys.argv[1], 'r')['run'].attrs['status'])" "$work/until/run.h5" 2>/dev/null)
  [ -z "$st" ] || [ "$st" = "stopped at 120 ka" ] || say "status of a stopped run: $st"
fi
"$bin" resume "$work/until" --quiet --threads 1 > "$work/until_resume.log" 2>&1
rc=$?
[ "$rc" = 0 ] && grep -q "resuming .* at 120.0 ka" "$work/until_resume.log" && grep -q "removed 1 snapshot" "$work/until_resume.log" ||
  say "resume gave exit $rc and: $(cat "$work/until_resume.log")"
"$compare" "$work/whole/run.h5" "$work/until/run.h5" > "$work/cmp_until.log" 2>&1 || say "--until then resume: $(cat "$work/cmp_until.log")"

# Ctrl-C part way: exit 130, a checkpoint, and the resumed run ends the same.
"$bin" run "$work/scene.yaml" --quiet --threads 1 --out "$work/sigint" > "$work/sigint.log" 2>&1 &
pid=$!
sleep 1.5
kill -INT "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$rc" = 130 ]; then
  [ -f "$work/sigint/checkpoint.h5" ] || say "no checkpoint after Ctrl-C: $(cat "$work/sigint.log")"
  "$bin" resume "$work/sigint" --quiet --threads 2 > "$work/sigint_resume.log" 2>&1 || say "resume after Ctrl-C: $(cat "$work/sigint_resume.log")"
  "$compare" "$work/whole/run.h5" "$work/sigint/run.h5" > "$work/cmp_sigint.log" 2>&1 || say "Ctrl-C then resume: $(cat "$work/cmp_sigint.log")"
elif [ "$rc" = 0 ]; then
  echo "check_resume: note: the run finished before Ctrl-C reached it; the --until case stands alone"
else
  say "Ctrl-C gave exit $rc: $(cat "$work/sigint.log")"
fi

# Resuming a finished run does nothing and keeps the file.
"$bin" resume "$work/until" --quiet > "$work/again.log" 2>&1 || say "resume of a finished run: $(cat "$work/again.log")"
"$compare" "$work/whole/run.h5" "$work/until/run.h5" > /dev/null 2>&1 || say "a second resume changed the run file"

# The run file says how each run ended.
status() { "$src/.venv/bin/python" -c "import h5py,sys; print(h5py.File(sys.argv[1], 'r')['run'].attrs['status'])" "$1" 2>/dev/null; }
if [ -x "$src/.venv/bin/python" ] && "$src/.venv/bin/python" -c "import h5py" 2>/dev/null; then
  [ "$(status "$work/whole/run.h5")" = completed ] || say "status of a finished run: $(status "$work/whole/run.h5")"
  [ "$(status "$work/until/run.h5")" = completed ] || say "status of a resumed run: $(status "$work/until/run.h5")"
fi
# A directory that holds a run is not overwritten unless asked.
"$bin" run "$work/scene.yaml" --quiet --out "$work/whole" > "$work/again.log" 2>&1
rc=$?
[ "$rc" = 2 ] && grep -q "exists (a run, completed): pass --force" "$work/again.log" || say "rerun into a run: exit $rc: $(cat "$work/again.log")"
"$compare" "$work/whole/run.h5" "$work/until/run.h5" > /dev/null 2>&1 || say "a refused run changed the file"

# Bad checkpoints: exit 2 with a message naming the file.
expect2() {  # expect2 MESSAGE_PART DIR
  "$bin" resume "$2" --quiet > "$work/bad.log" 2>&1
  local rc=$?
  [ "$rc" = 2 ] && grep -q -- "$1" "$work/bad.log" || say "resume $2 gave exit $rc (want 2) and: $(cat "$work/bad.log")"
}
mkdir -p "$work/empty"
expect2 "no such file" "$work/empty"
mkdir -p "$work/truncated" && cp "$work/until/run.h5" "$work/truncated/" && cp "$work/until/checkpoint.h5" "$work/truncated/"
truncate -s 20000 "$work/truncated/checkpoint.h5"
expect2 "truncated or damaged" "$work/truncated"
mkdir -p "$work/foreign" && cp "$work/until/run.h5" "$work/foreign/checkpoint.h5"
expect2 "not a sedem checkpoint" "$work/foreign"

[ "$fail" = 0 ] && echo "check_resume: passed"
exit "$fail"

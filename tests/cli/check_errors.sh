#!/usr/bin/env bash
# `sedem run` on ordinary environment errors ends with one message and exit code 2 (input or
# environment) or 3 (out of memory), never an abort or a crash; SIGTERM stops a run like Ctrl-C
# (exit 130, the snapshots so far written).
#   check_errors.sh SEDEM_BINARY SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
scene="$src/examples/scenes/demo.yaml"
touch "$work/afile"
fail=0
expect() {  # expect CODE MESSAGE_PART -- ARGS...
  local code=$1 part=$2; shift 3
  "$bin" "$@" > "$work/out.log" 2>&1
  local rc=$?
  if [ "$rc" != "$code" ] || ! grep -q -- "$part" "$work/out.log"; then
    echo "check_errors: 'sedem $*' gave exit $rc (want $code) and:"; cat "$work/out.log"; fail=1
  fi
}
expect 2 "cannot create directories" -- run "$scene" --quiet --out ""
expect 2 "Not a directory" -- run "$scene" --quiet --out "$work/afile"
expect 2 "Not a directory" -- run "$scene" --quiet --out "$work/afile/below"
expect 2 "not a regular file" -- run /dev/zero --quiet --out "$work/z"
expect 2 "No such file" -- run "$work/missing.yaml" --quiet --out "$work/m"
expect 2 "threads must be in \[0, 1024\]" -- run "$scene" --quiet --threads 2000000000 --out "$work/t"
expect 2 "No such file\|cannot open" -- analyse "$work/missing.h5" --no-write
expect 0 "^sedem [0-9]" -- --version
# `sedem check` validates without running: the demo passes, an edited one fails at its line.
expect 0 "a valid scene" -- check "$scene"
sed 's/^    friction: 0.3 .*/    friction: -1/' "$scene" > "$work/bad.yaml"
grep -q "friction: -1" "$work/bad.yaml" || { echo "check_errors: could not edit the demo scene"; fail=1; }
expect 2 "bad.yaml:[0-9]*:[0-9]*: materials\[0\].friction: must be >= 0" -- check "$work/bad.yaml"
# SIGTERM mid-run: stopped cleanly, exit 130.
"$bin" run "$scene" --quiet --threads 1 --out "$work/term" > "$work/term.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do grep -q "ka " "$work/term.log" 2>/dev/null && break; sleep 0.1; done
kill -TERM "$pid"
wait "$pid"
rc=$?
if [ "$rc" != 130 ] || ! grep -q "^stopped at" "$work/term.log"; then
  echo "check_errors: SIGTERM gave exit $rc:"; cat "$work/term.log"; fail=1
fi
[ "$fail" = 0 ] && echo "check_errors: passed"
exit "$fail"

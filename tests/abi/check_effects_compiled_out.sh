#!/usr/bin/env bash
# Effects that are off cost nothing (issue 6, target 4): a combination's stepping loop is the same
# machine code in this build, which compiles every combination, and in a build that compiles only
# rotation and viscous damping (SEDEM_COMPILED_EFFECTS=5: the loops of Scene A without and with
# rotation, the first what bench/perf.py times against), so the other effects (dashpot, body
# motion, energy tracking, rolling resistance) cost them nothing. Configures that lean build with
# this build's compiler and flags, compiles its stepper units, and compares their disassembly with
# this build's objects for the same combinations.
#   check_effects_compiled_out.sh SRC WORK GENERATOR CXX BUILD_TYPE NATIVE "CXX_FLAGS" OBJECT...
set -euo pipefail
src=$1 work=$2 generator=$3 cxx=$4 build_type=$5 native=$6 cxx_flags=$7
shift 7
objects=()
for arg in "$@"; do IFS=';' read -ra part <<<"$arg"; objects+=("${part[@]}"); done  # CMake passes a ;-list
lean_mask=5
rm -rf "$work" && mkdir -p "$work"
cmake -S "$src" -B "$work/lean" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$build_type" \
    -DCMAKE_CXX_FLAGS="$cxx_flags" -DSEDEM_NATIVE="$native" -DSEDEM_COMPILED_EFFECTS=$lean_mask \
    -DSEDEM_BUILD_TESTS=OFF -DSEDEM_BUILD_PYTHON=OFF -DSEDEM_BUILD_FORTRAN=OFF \
    -DSEDEM_BUILD_EXAMPLES=OFF -DSEDEM_BUILD_BENCH=OFF >"$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; exit 1; }
cmake --build "$work/lean" --target sedem_core -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
code() { objdump -d "$1" | tail -n +4; }  # the disassembly without the header naming the file
for mask in 0 1 4 5; do
    full=""
    for o in "${objects[@]}"; do [[ $(basename "$o") == stepper_effects_$mask.* ]] && full=$o; done
    lean=$(find "$work/lean" -name "stepper_effects_$mask.*o" | head -1)
    [ -n "$full" ] || { echo "no object for effect combination $mask in this build" >&2; exit 1; }
    [ -n "$lean" ] || { echo "no object for effect combination $mask in the lean build" >&2; exit 1; }
    if ! cmp -s <(code "$full") <(code "$lean"); then
        echo "effect combination $mask compiles to different code with all effects compiled in" >&2
        diff <(code "$full") <(code "$lean") | head -20 >&2
        exit 1
    fi
    # Two empty disassemblies (objdump failing inside the substitutions) would compare equal.
    n=$(code "$full" | grep -c '^ ' || true)
    [ "$n" -gt 0 ] || { echo "no instructions disassembled from $full" >&2; exit 1; }
    echo "effect combination $mask: $n instructions, the same code in both builds"
done

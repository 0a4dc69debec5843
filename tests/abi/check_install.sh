#!/usr/bin/env bash
# Install sedem into a scratch prefix, then build consumers outside the tree, the C program and a
# C BMI host, each with find_package(sedem) and with pkg-config alone (no rpath of their own, no
# LD_LIBRARY_PATH: the installed libraries find each other), and run them.
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
unset LD_LIBRARY_PATH
scene="$src/examples/scenes/demo.yaml"
cmake -S "$src/tests/abi/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
"$work/consumer/bmi_host" "$scene"
libdir=$(dirname "$(find "$work/prefix" -name 'libsedem.so.1' | head -1)")
export PKG_CONFIG_PATH="$libdir/pkgconfig"
# Debian's linker defaults to --as-needed; say so, so the check holds on any distribution.
cc -std=c99 -Wall -Werror -Wl,--as-needed "$src/tests/abi/consumer/consumer.c" $(pkg-config --cflags --libs sedem) \
  -o "$work/consumer_pc"
"$work/consumer_pc"
cc -std=c99 -Wall -Werror -Wl,--as-needed "$src/tests/abi/consumer/bmi_host.c" $(pkg-config --cflags --libs sedem-bmi) \
  -o "$work/bmi_host_pc"
"$work/bmi_host_pc" "$scene"
for lib in libsedem_bmi.so.1; do
  readelf -d "$libdir/$lib" | grep -q 'RUNPATH.*\$ORIGIN' || { echo "$lib has no \$ORIGIN RUNPATH" >&2; exit 1; }
done
echo "install ok: find_package and pkg-config consumers (C, C BMI) ran"

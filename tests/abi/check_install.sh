#!/usr/bin/env bash
# Install sedem into a scratch prefix, then build a consumer with find_package(sedem) and with
# pkg-config, and run both.
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/tests/abi/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
libdir=$(dirname "$(find "$work/prefix" -name 'libsedem.so.1' | head -1)")
PKG_CONFIG_PATH="$libdir/pkgconfig" cc -std=c99 -Wall -Werror "$src/tests/abi/consumer/consumer.c" \
  $(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --cflags --libs sedem) -Wl,-rpath,"$libdir" -o "$work/consumer_pc"
"$work/consumer_pc"
echo "install ok: find_package and pkg-config consumers ran"

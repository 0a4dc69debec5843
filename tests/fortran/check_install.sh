#!/usr/bin/env bash
# Install the build into a scratch prefix, then build the docs/fortran.md example against the
# installed module and libraries three ways (the documented command line, pkg-config,
# find_package(sedem) in CMake), and a Fortran BMI host with pkg-config and find_package, and run
# each with no LD_LIBRARY_PATH (pkg-config and CMake consumers with no rpath of their own).
set -euo pipefail
build=$1 src=$2 fc=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
prefix="$work/prefix"
unset LD_LIBRARY_PATH
scene="$src/examples/scenes/demo.yaml"
example="$src/tests/fortran/consumer/free_fall.f90"
libdir=$(dirname "$(find "$prefix" -name 'libsedem_fortran.so' | head -1)")
"$fc" -std=f2008 -Wall -Werror "$example" -I"$prefix/include/sedem/fortran" \
  -L"$libdir" -lsedem_fortran -lsedem -Wl,-rpath,"$libdir" -o "$work/free_fall"
"$work/free_fall"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
"$fc" -Wl,--as-needed "$example" $(pkg-config --cflags --libs sedem-fortran) -o "$work/free_fall_pc"
"$work/free_fall_pc"
"$fc" -Wl,--as-needed "$src/tests/fortran/consumer/bmi_host.f90" $(pkg-config --cflags --libs sedem-bmi-fortran) \
  -o "$work/bmi_host_pc"
"$work/bmi_host_pc" "$scene"
cmake -S "$src/tests/fortran/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_Fortran_COMPILER="$fc" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/free_fall"
"$work/consumer/bmi_host" "$scene"
echo "fortran install ok: command line, pkg-config and find_package consumers (OO and BMI) ran"

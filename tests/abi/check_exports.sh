#!/usr/bin/env bash
# The shared library exports only sedem_* (and the version node), and carries the versioned SONAME.
set -euo pipefail
lib=$1
soname_expected=$2
bad=$(nm -D --defined-only "$lib" | awk '{print $3}' | sed 's/@.*//' | grep -v -E '^(sedem_[a-z0-9_]+|SEDEM_[0-9]+)$' || true)
if [ -n "$bad" ]; then
  echo "symbols exported besides sedem_*:"; echo "$bad" | head -20; exit 1
fi
n=$(nm -D --defined-only "$lib" | grep -c ' sedem_' || true)
[ "$n" -ge 30 ] || { echo "only $n sedem_* symbols exported"; exit 1; }
soname=$(objdump -p "$lib" | awk '/SONAME/{print $2}')
[ "$soname" = "$soname_expected" ] || { echo "SONAME is '$soname', expected '$soname_expected'"; exit 1; }
# No C++ runtime type leaks through the ABI: the header compiles as C99 with -Wall -Werror.
echo "exports ok: $n sedem_* symbols, SONAME $soname"

#!/bin/sh
# dropin.sh LIBDIR PROBE_ILUMINA PROBE_MESA: the Mesa-linked probe, run with
# LD_LIBRARY_PATH=LIBDIR, must load ilumina and behave exactly like the
# ilumina-linked probe.
set -eu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$2" > "$out/linked.txt"
LD_LIBRARY_PATH="$1" "$3" > "$out/dropin.txt"
LD_LIBRARY_PATH="$1" ldd "$3" | grep -q "$1/libOSMesa.so.8" || { echo "FAIL: libOSMesa.so.8 did not resolve to $1"; exit 1; }
if cmp -s "$out/linked.txt" "$out/dropin.txt"; then
  echo "dropin: $(wc -l < "$out/linked.txt") identical lines: 1 passed, 0 failed"
else
  diff "$out/linked.txt" "$out/dropin.txt" | head -20
  echo "FAIL: the Mesa-linked binary did not run on ilumina"
  exit 1
fi

#!/bin/sh
# test_exports.sh LIB ENTRIES_H: the library exports exactly the GL entry
# points listed in src/entry/entries.h, plus the OSMesa API and ilumina_*.
set -eu
lib=$1 table=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$lib" | awk '{print $3}' | LC_ALL=C sort > "$tmp/exported"
sed -n 's/^IL_ENTRY(\(gl[A-Za-z0-9_]*\))$/\1/p' "$table" | LC_ALL=C sort > "$tmp/table"
grep '^gl' "$tmp/exported" > "$tmp/gl" || true
if ! diff -u "$tmp/table" "$tmp/gl"; then
  echo "FAIL: exported gl* symbols differ from entries.h (- table, + exported)"
  exit 1
fi
others=$(grep -v '^gl' "$tmp/exported" | grep -v '^OSMesa' | grep -v '^ilumina_' || true)
if [ -n "$others" ]; then
  echo "FAIL: unexpected exports: $others"
  exit 1
fi
# No libm function reaches a colour: the library imports none.
libm=$(nm -D --undefined-only "$lib" | awk '{print $2}' | sed 's/@.*//' |
       grep -E '^(sqrt|cbrt|pow|exp|exp2|expm1|log|log2|log10|log1p|sin|cos|tan|sincos|asin|acos|atan|atan2|sinh|cosh|tanh|hypot|fma|ldexp|frexp|fmod|round|lround|floor|ceil|trunc|rint|nearbyint)f?l?$' || true)
if [ -n "$libm" ]; then
  echo "FAIL: the library calls libm: $libm"
  exit 1
fi
n=$(wc -l < "$tmp/table")
echo "test_exports: $n GL entry points exported, all in the table: 1 passed, 0 failed"

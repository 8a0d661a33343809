#!/bin/sh
# test_exports.sh LIB GENERATED [glx]: the library exports exactly what the
# command table generates (GENERATED is build/generated/entry): the GL
# commands of entries.h, the OSMesa functions of osmesa_entries.h, with
# glx also the GLX functions of glx_entries.h, a stub for every other
# registry function (unimplemented.txt), ilumina_* and the linker's
# markers; and it imports no libm function.
set -eu
lib=$1 gen=$2 glx=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$lib" | awk '{print $3}' | LC_ALL=C sort > "$tmp/exported"
entries() { sed -n 's/^IL_ENTRY(\([A-Za-z0-9_]*\))$/\1/p' "$1"; }
{
    entries "$gen/entries.h"
    entries "$gen/osmesa_entries.h"
    if [ -n "$glx" ]; then
        entries "$gen/glx_entries.h"
        awk '{print $1}' "$gen/unimplemented.txt"
    else
        awk '{print $1}' "$gen/unimplemented.txt" | grep -v '^glX'
    fi
    grep '^ilumina_' "$tmp/exported" || true
    printf '%s\n' __bss_start _edata _end
} | LC_ALL=C sort -u > "$tmp/table"
if ! diff -u "$tmp/table" "$tmp/exported" > "$tmp/diff"; then
    head -40 "$tmp/diff"
    echo "FAIL: the exports differ from the generated tables (- table, + exported)"
    exit 1
fi
# No libm function reaches a colour: the library imports none.
libm=$(nm -D --undefined-only "$lib" | awk '{print $2}' | sed 's/@.*//' |
       grep -E '^(sqrt|cbrt|pow|exp|exp2|expm1|log|log2|log10|log1p|sin|cos|tan|sincos|asin|acos|atan|atan2|sinh|cosh|tanh|hypot|fma|ldexp|frexp|fmod|round|lround|floor|ceil|trunc|rint|nearbyint)f?l?$' || true)
if [ -n "$libm" ]; then
    echo "FAIL: the library calls libm: $libm"
    exit 1
fi
echo "test_exports: $(wc -l < "$tmp/exported") symbols exported, $(entries "$gen/entries.h" | wc -l) GL commands implemented, $(wc -l < "$gen/unimplemented.txt") stubs, all from the tables: 1 passed, 0 failed"

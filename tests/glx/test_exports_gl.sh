#!/bin/sh
# test_exports_gl.sh LIBGL ENTRIES_H TEST_PROCS: libGL.so.1 exports exactly
# entries.h's GL functions, the OSMesa API, ilumina_* and glX*, and
# glXGetProcAddressARB finds each GL and GLX function it exports.
set -eu
lib=$1 table=$2 procs=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$lib" | awk '{print $3}' | LC_ALL=C sort > "$tmp/exported"
sed -n 's/^IL_ENTRY(\(gl[A-Za-z0-9_]*\))$/\1/p' "$table" | LC_ALL=C sort > "$tmp/table"
grep '^gl' "$tmp/exported" | grep -v '^glX' > "$tmp/gl" || true
if ! diff -u "$tmp/table" "$tmp/gl"; then
  echo "FAIL: exported gl* symbols differ from entries.h (- table, + exported)"
  exit 1
fi
# the linker's own markers aside
others=$(grep -v '^gl' "$tmp/exported" | grep -v '^OSMesa' | grep -v '^ilumina_' | grep -vx -e __bss_start -e _edata -e _end || true)
if [ -n "$others" ]; then
  echo "FAIL: unexpected exports: $others"
  exit 1
fi
echo "test_exports_gl: $(grep -c '^glX' "$tmp/exported") GLX and $(wc -l < "$tmp/gl") GL functions exported"
grep '^gl' "$tmp/exported" | "$procs" "$lib"

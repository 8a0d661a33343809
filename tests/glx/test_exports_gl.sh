#!/bin/sh
# test_exports_gl.sh LIB GENERATED TEST_PROCS: GetProcAddress finds every
# GL and GLX function ilumina implements and none of the stubs, which are
# exported and record GL_INVALID_OPERATION (test_procs.c).
set -eu
lib=$1 gen=$2 procs=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -n 's/^IL_ENTRY(\([A-Za-z0-9_]*\))$/\1/p' "$gen/entries.h" "$gen/glx_entries.h" > "$tmp/implemented"
"$procs" "$lib" "$tmp/implemented" "$gen/unimplemented.txt"

#!/bin/sh
# test_no_plt.sh LIB ENTRIES: the library calls none of its own GL entry
# points through the PLT (or the GOT): every call inside it, a display
# list's replay included, goes to the hidden il_glX/call_glX functions, so
# no other library in the process can interpose on it. A call through the
# PLT needs a JUMP_SLOT relocation for the symbol, one through the GOT
# (-fno-plt) a GLOB_DAT: there must be neither for a name in ENTRIES (the
# generated list of exports). The GetProcAddress table's pointers are data
# (R_X86_64_64 and the like) and are not calls.
set -eu
lib=$1
entries=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -n 's/^IL_ENTRY(\(gl[A-Za-z0-9_]*\))$/\1/p' "$entries" | LC_ALL=C sort -u > "$tmp/gl"
if [ ! -s "$tmp/gl" ]; then
  echo "FAIL: no entry points in $entries"
  exit 1
fi
readelf -rW "$lib" | awk '/JUMP_SLOT|GLOB_DAT/ { print $5 }' | sed 's/@.*//' | LC_ALL=C sort -u > "$tmp/relocs"
LC_ALL=C comm -12 "$tmp/gl" "$tmp/relocs" > "$tmp/bad"
if [ -s "$tmp/bad" ]; then
  echo "FAIL: $lib calls its own GL entry points through the PLT/GOT: $(wc -l < "$tmp/bad") of them"
  head -20 "$tmp/bad"
  exit 1
fi
echo "ok: $lib makes no PLT or GOT call to any of its $(wc -l < "$tmp/gl") GL entry points"

#!/bin/sh
# test_layers.sh SRC: every #include "..." under SRC keeps the layering
# rule of docs/design.md ("Layers"): a folder includes only its own layer
# and the ones below it.
#   core/                 core/
#   state/                core/ state/
#   vertex/ raster/       core/ state/ vertex/ raster/
#   explain/              the above and explain/
#   api/ entry/           the above and api/ entry/
#   platform/             everything
# An include naming no folder of src/ (the public ilumina/ilumina.h, a
# file beside the includer) is not a layer's and is always allowed.
set -eu
src=${1:?usage: test_layers.sh SRC}
cd "$src"
bad=$(find . -type f \( -name '*.c' -o -name '*.h' -o -name '*.inc' \) | LC_ALL=C sort | while read -r f; do
  f=${f#./}
  awk -v file="$f" -v shown="$src/$f" '
    BEGIN {
      n = split(file, part, "/"); from = n > 1 ? part[1] : ""
      allowed["core"] = " core "
      allowed["state"] = " core state "
      allowed["vertex"] = " core state vertex raster "
      allowed["raster"] = allowed["vertex"]
      allowed["explain"] = " core state vertex raster explain "
      allowed["api"] = " core state vertex raster explain api entry "
      allowed["entry"] = allowed["api"]
      allowed["platform"] = " core state vertex raster explain api entry platform "
      layer[" core "] = layer[" state "] = layer[" vertex "] = layer[" raster "] = 1
      layer[" explain "] = layer[" api "] = layer[" entry "] = layer[" platform "] = 1
    }
    /^[ \t]*#[ \t]*include[ \t]*"/ {
      s = $0; sub(/^[^"]*"/, "", s); sub(/".*$/, "", s)
      if (index(s, "/") == 0) next
      to = s; sub(/\/.*$/, "", to)
      if (!((" " to " ") in layer)) next
      if (!(from in allowed)) { printf "%s:%d: %s is in no layer, and includes %s\n", shown, FNR, file, s; next }
      if (index(allowed[from], " " to " ") == 0)
        printf "%s:%d: %s/ may not include %s\n", shown, FNR, from, s
    }' "$f"
done)
if [ -n "$bad" ]; then
  echo "$bad"
  echo "FAIL: $(echo "$bad" | wc -l) includes break the layering rule (docs/design.md, Layers)"
  exit 1
fi
echo "ok: every include under $src points down"

#!/bin/sh
# test_layers.sh SRC [OBJECTS]: the layering rule of docs/design.md
# ("Layers"): a folder of src/ includes, and calls, only its own layer and
# the ones below it.
#   core/                 core/
#   state/                core/ state/
#   vertex/ raster/       core/ state/ vertex/ raster/
#   explain/              the above and explain/
#   api/ entry/           the above and api/ entry/
#   platform/             everything
# Every #include "..." under SRC is read; an include naming no folder of
# src/ (the public ilumina/ilumina.h, a file beside the includer) is not a
# layer's and is always allowed. OBJECTS (the library's object files,
# separated by ';' as CMake lists them, each under a folder named as its
# source's): no object references a symbol that an object of a higher
# layer defines (the inspector's hooks, the sinks and
# draw_queued are reached through pointers, never by name).
set -eu
src=${1:?usage: test_layers.sh SRC [OBJECTS]}
objects=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/rule" <<'RULE'
core core
state core state
vertex core state vertex raster
raster core state vertex raster
explain core state vertex raster explain
api core state vertex raster explain api entry
entry core state vertex raster explain api entry
platform core state vertex raster explain api entry platform
RULE

# includes: "file line included" for every include naming a layer
(cd "$src" && find . -type f \( -name '*.c' -o -name '*.h' -o -name '*.inc' \) | LC_ALL=C sort | while read -r f; do
  f=${f#./}
  awk -v file="$f" '/^[ \t]*#[ \t]*include[ \t]*"/ {
      s = $0; sub(/^[^"]*"/, "", s); sub(/".*$/, "", s)
      if (index(s, "/")) print file, FNR, s
    }' "$f"
done) > "$tmp/includes"
awk -v src="$src" '
  NR == FNR { for (i = 2; i <= NF; i++) ok[$1 " " $i] = 1; layer[$1] = 1; next }
  {
    split($1, p, "/"); from = p[1]; to = $3; sub(/\/.*$/, "", to)
    if (!(to in layer)) next
    if (!(from in layer)) { printf "%s/%s:%d: in no layer, includes %s\n", src, $1, $2, $3; next }
    if (!((from " " to) in ok)) printf "%s/%s:%d: %s/ may not include %s\n", src, $1, $2, from, $3
  }' "$tmp/rule" "$tmp/includes" > "$tmp/bad"

if [ -n "$objects" ]; then
  # "layer object" for each object, its layer the folder above its file
  echo "$objects" | tr ';' '\n' | while read -r o; do
    [ -n "$o" ] || continue
    d=$(dirname "$o"); echo "$(basename "$d") $o"
  done > "$tmp/objects"
  while read -r l o; do
    nm -g --defined-only "$o" | awk -v l="$l" 'NF == 3 && $2 ~ /[TDRBVW]/ { print $3, l }'
  done < "$tmp/objects" | LC_ALL=C sort -u > "$tmp/defined"
  while read -r l o; do
    nm -u "$o" | awk -v l="$l" -v o="$o" '{ print $NF, l, o }'
  done < "$tmp/objects" > "$tmp/used"
  awk '
    FILENAME == ARGV[1] { for (i = 2; i <= NF; i++) ok[$1 " " $i] = 1; layer[$1] = 1; next }
    FILENAME == ARGV[2] { def[$1] = def[$1] " " $2; next }
    ($1 in def) && ($2 in layer) {
      n = split(def[$1], ls, " ")
      for (i = 1; i <= n; i++)
        if (ls[i] == $2 || ((($2 " " ls[i]) in ok))) next
      printf "%s: %s/ names %s, defined in %s/\n", $3, $2, $1, ls[1]
    }' "$tmp/rule" "$tmp/defined" "$tmp/used" >> "$tmp/bad"
fi

if [ -s "$tmp/bad" ]; then
  cat "$tmp/bad"
  echo "FAIL: $(wc -l < "$tmp/bad") references break the layering rule (docs/design.md, Layers)"
  exit 1
fi
echo "ok: every include under $src${objects:+, and every call between the objects,} points down"

#!/bin/sh
# images.sh SCENES_ILUMINA SCENES_MESA SCENECMP KNOWN: render both, compare.
set -eu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mkdir "$out/ilumina" "$out/mesa"
"$1" "$out/ilumina"
"$2" "$out/mesa"
"$3" "$out/ilumina" "$out/mesa" "$4"

#!/bin/sh
# run.sh PROBE_ILUMINA PROBE_MESA COMPARE KNOWN: run both probes, compare.
set -eu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$1" > "$out/ilumina.txt"
"$2" > "$out/mesa.txt"
"$3" "$out/ilumina.txt" "$out/mesa.txt" "$4"

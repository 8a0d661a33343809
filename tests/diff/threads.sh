#!/bin/sh
# threads.sh SCENES: every image scene drawn with 1, 2, 3, 5 and 8 rasterizer
# threads (the parallel path forced on, however small the scene) must be
# the same bytes as with one (issue 7: determinism at every thread count).
set -eu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for t in 1 2 3 5 8; do
    mkdir "$out/$t"
    ILUMINA_THREADS=$t ILUMINA_PARALLEL_PIXELS=0 "$1" "$out/$t"
done
n=$(ls "$out/1" | wc -l)
[ "$n" -gt 0 ] || { echo "no scenes"; exit 1; }
status=0
for t in 2 3 5 8; do
    if diff -r "$out/1" "$out/$t" >/dev/null; then
        echo "ILUMINA_THREADS=$t: all $n scenes identical to ILUMINA_THREADS=1"
    else
        echo "ILUMINA_THREADS=$t: differs:"; diff -rq "$out/1" "$out/$t" || true
        status=1
    fi
done
exit $status

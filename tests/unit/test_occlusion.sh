#!/bin/sh
# test_occlusion.sh TEST SIMD_LEVEL: the occlusion query tests
# (test_occlusion.c) at every rasterizer thread count the determinism test
# uses (1, 2, 3, 5, 8), with the parallel paths at their usual thresholds
# and forced on however small the draw (ILUMINA_PARALLEL_PIXELS=0), at
# every SIMD level the processor has (ILUMINA_SIMD): each run asserts the
# same exact counts. SIMD_LEVEL prints the level in use, which tells the
# levels this processor lacks (they fall back to another) from those it
# runs.
set -eu
test=$1 level=$2
status=0 runs=0
for s in scalar sse2 avx2 neon; do
    got=$(ILUMINA_SIMD=$s "$level")
    if [ "$got" != "$s" ]; then
        echo "ILUMINA_SIMD=$s: this processor lacks it (runs $got), not tested"
        continue
    fi
    for t in 1 2 3 5 8; do
        for p in usual 0; do
            if [ "$p" = usual ]; then
                out=$(ILUMINA_SIMD=$s ILUMINA_THREADS=$t "$test" 2>&1) || { status=1; echo "$out"; }
            else
                out=$(ILUMINA_SIMD=$s ILUMINA_THREADS=$t ILUMINA_PARALLEL_PIXELS=0 "$test" 2>&1) || { status=1; echo "$out"; }
            fi
            echo "ILUMINA_SIMD=$s ILUMINA_THREADS=$t parallel pixels $p: $(echo "$out" | tail -n 1)"
            runs=$((runs + 1))
        done
    done
done
[ "$runs" -gt 0 ] || { echo "nothing ran"; exit 1; }
exit $status

#!/bin/sh
# determinism.sh SCENES SIMD_LEVEL: every image scene must be the same bytes
# at every rasterizer thread count (1, 2, 3, 5, 8, the parallel path forced
# on however small the scene) and at every SIMD level the processor has
# (ILUMINA_SIMD=scalar, sse2, avx2, neon): issue 7's determinism. The
# reference is one thread and the scalar kernels. SIMD_LEVEL is a program
# printing the level in use, which tells the levels this processor lacks
# (they fall back to another) from those it runs.
set -eu
scenes=$1 level=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
render() { # NAME THREADS SIMD
    mkdir "$out/$1"
    ILUMINA_THREADS=$2 ILUMINA_SIMD=$3 ILUMINA_PARALLEL_PIXELS=0 "$scenes" "$out/$1"
}
render ref 1 scalar
n=$(ls "$out/ref" | wc -l)
[ "$n" -gt 0 ] || { echo "no scenes"; exit 1; }
status=0
compare() { # NAME WHAT
    if diff -r "$out/ref" "$out/$1" >/dev/null; then
        echo "$2: all $n scenes identical to 1 thread, scalar"
    else
        echo "$2: differs:"; diff -rq "$out/ref" "$out/$1" || true
        status=1
    fi
}
for s in scalar sse2 avx2 neon; do
    got=$(ILUMINA_SIMD=$s "$level")
    if [ "$got" != "$s" ]; then
        echo "ILUMINA_SIMD=$s: this processor lacks it (runs $got), not tested"
        continue
    fi
    for t in 1 2 3 5 8; do
        [ "$s" = scalar ] && [ "$t" = 1 ] && continue
        render "$s.$t" "$t" "$s"
        compare "$s.$t" "ILUMINA_SIMD=$s ILUMINA_THREADS=$t"
    done
done
exit $status

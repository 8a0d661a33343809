#!/bin/sh
# run.sh BUILD_DIR [RUNS] [FRAMES]: run each workload with ilumina, with
# Mesa's llvmpipe and (as a reference point) Mesa's softpipe, RUNS rounds,
# each round running every workload on all three in turn (so that a change
# in the machine's load falls on all of them), and print the median
# milliseconds per frame and the ratios. softpipe is slow: it draws a tenth
# of the frames (at least one). Absolute times on shared machines are
# noise; the ratios, measured side by side, are the result. The ratio is
# ilumina's time over llvmpipe's: below 1 ilumina is faster.
set -eu
build=$1 runs=${2:-5} frames=${3:-20}
il=$build/bin/bench_ilumina mesa=$build/bin/bench_mesa
workloads="immediate list immediate_unlit list_unlit mesh8 mesh1 fill lists_flat textured_fog"
soft_frames=$(( frames / 10 > 0 ? frames / 10 : 1 ))
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -n | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
echo "$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $runs rounds of $frames frames (softpipe $soft_frames), interleaved"
for r in $(seq "$runs"); do
    for w in $workloads; do
        "$il" "$w" "$frames" | awk '{ print $2 }' >> "$tmp/il.$w"
        "$mesa" "$w" "$frames" | awk '{ print $2 }' >> "$tmp/mesa.$w"
        GALLIUM_DRIVER=softpipe "$mesa" "$w" "$soft_frames" | awk '{ print $2 }' >> "$tmp/soft.$w"
    done
done
printf '%-14s %12s %12s %12s %17s\n' workload ilumina_ms llvmpipe_ms softpipe_ms ilumina/llvmpipe
for w in $workloads; do
    a=$(median < "$tmp/il.$w") b=$(median < "$tmp/mesa.$w") c=$(median < "$tmp/soft.$w")
    printf '%-14s %12s %12s %12s %17s\n' "$w" "$a" "$b" "$c" "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", a / b }')"
done

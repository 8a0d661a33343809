#!/bin/sh
# run.sh BUILD_DIR [RUNS] [FRAMES]: run each workload with ilumina and with
# Mesa's llvmpipe, RUNS rounds, each round running every workload on both
# in turn (so that a change in the machine's load falls on all of them),
# and print the median milliseconds per frame and the ratios. Absolute
# times on shared machines are noise; the ratios, measured side by side,
# are the result.
set -eu
build=$1 runs=${2:-5} frames=${3:-20}
il=$build/bin/bench_ilumina mesa=$build/bin/bench_mesa
workloads="immediate list immediate_unlit list_unlit"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -n | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
echo "$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $runs rounds of $frames frames, interleaved"
for r in $(seq "$runs"); do
    for w in $workloads; do
        "$il" "$w" "$frames" | awk '{ print $2 }' >> "$tmp/il.$w"
        "$mesa" "$w" "$frames" | awk '{ print $2 }' >> "$tmp/mesa.$w"
    done
done
printf '%-12s %12s %12s %14s\n' workload ilumina_ms llvmpipe_ms ilumina/llvmpipe
for w in $workloads; do
    a=$(median < "$tmp/il.$w") b=$(median < "$tmp/mesa.$w")
    printf '%-12s %12s %12s %14s\n' "$w" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", a / b }')"
    eval "il_$w=$a"
done
echo "ilumina: display list / immediate mode = $(awk -v a="$il_list" -v b="$il_immediate" 'BEGIN { printf "%.2f", a / b }') lit, $(awk -v a="$il_list_unlit" -v b="$il_immediate_unlit" 'BEGIN { printf "%.2f", a / b }') unlit"

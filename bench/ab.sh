#!/bin/sh
# ab.sh BUILD_A BUILD_B [RUNS] [FRAMES] [WORKLOADS]: compare two builds of
# ilumina (A, the one before a change; B, the one after) on the benchmark's
# workloads. Each round runs every workload on A and then on B, so that a
# change in the machine's load falls on both; the order of the two swaps
# every round, so that neither always runs second on a warm cache. Prints
# the median milliseconds per frame of each and the ratio B/A (above 1 the
# change made the workload slower), and the same for the fastest run of
# each, which load from elsewhere on the machine disturbs least. Each build's bench_ilumina loads its own
# library (its RUNPATH names its build's lib/).
set -eu
a=$1 b=$2 runs=${3:-7} frames=${4:-10}
workloads=${5:-"immediate list immediate_unlit list_unlit mesh8 mesh1 fill lists_flat textured_fog"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
fastest() { sort -n | head -n 1; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b / a }'; }
echo "$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $runs rounds of $frames frames, A and B alternating"
for r in $(seq "$runs"); do
    for w in $workloads; do
        if [ $((r % 2)) -eq 1 ]; then order="a b"; else order="b a"; fi
        for side in $order; do
            if [ "$side" = a ]; then dir=$a; else dir=$b; fi
            "$dir/bin/bench_ilumina" "$w" "$frames" | awk '{ print $2 }' >> "$tmp/$side.$w"
        done
    done
done
printf '%-16s %10s %10s %8s %10s %10s %8s\n' workload A_median B_median B/A A_fastest B_fastest B/A
for w in $workloads; do
    ma=$(median < "$tmp/a.$w") mb=$(median < "$tmp/b.$w") fa=$(fastest < "$tmp/a.$w") fb=$(fastest < "$tmp/b.$w")
    printf '%-16s %10s %10s %8s %10s %10s %8s\n' "$w" "$ma" "$mb" "$(ratio "$ma" "$mb")" "$fa" "$fb" "$(ratio "$fa" "$fb")"
done

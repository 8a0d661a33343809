#!/bin/sh
# run.sh BUILD_DIR [RUNS] [FRAMES]: run each workload with ilumina and with
# Mesa's llvmpipe alternately, RUNS times each, and print the median
# milliseconds per frame and the ratios. Absolute times on shared machines
# are noise; the ratios, measured side by side, are the result.
set -eu
build=$1 runs=${2:-5} frames=${3:-20}
il=$build/bin/bench_ilumina mesa=$build/bin/bench_mesa
median() { sort -n | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
echo "$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $runs runs of $frames frames, alternating"
printf '%-12s %12s %12s %14s\n' workload ilumina_ms llvmpipe_ms ilumina/llvmpipe
for w in immediate list; do
    : > /tmp/bench.il.$$; : > /tmp/bench.mesa.$$
    for r in $(seq "$runs"); do
        "$il" "$w" "$frames" | awk '{ print $2 }' >> /tmp/bench.il.$$
        "$mesa" "$w" "$frames" | awk '{ print $2 }' >> /tmp/bench.mesa.$$
    done
    a=$(median < /tmp/bench.il.$$) b=$(median < /tmp/bench.mesa.$$)
    printf '%-12s %12s %12s %14s\n' "$w" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", a / b }')"
    eval "il_$w=$a"
done
rm -f /tmp/bench.il.$$ /tmp/bench.mesa.$$
echo "ilumina: display list / immediate mode = $(awk -v a="$il_list" -v b="$il_immediate" 'BEGIN { printf "%.2f", a / b }')"

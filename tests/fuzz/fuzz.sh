#!/bin/sh
# fuzz.sh FUZZ_GL CORPUS SECONDS: the bounded fuzz of CI. Runs the
# libFuzzer target for SECONDS, starting from the regression corpus (which
# it only reads: new inputs go to a scratch directory). Any crash, leak,
# sanitizer report or timeout fails it, and the input that did it is
# printed (base64) and left in the scratch directory, to become a
# regression input in tests/fuzz/corpus.
set -u
fuzzer=$1 corpus=$2 seconds=$3
work=$(mktemp -d)
"$fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=3000 -print_final_stats=1 \
    -artifact_prefix="$work/" "$work" "$corpus" > "$work/log" 2>&1
status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
found=$(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' || true)
if [ $status -ne 0 ] || [ -n "$found" ]; then
    grep -m1 -A30 'ERROR\|runtime error' "$work/log"
    for f in $found; do echo "input $f: $(base64 -w0 "$work/$f")"; done
    echo "fuzz: FAILED after ${runs:-?} runs (inputs kept in $work)"
    exit 1
fi
echo "fuzz: ${runs:-0} runs in ${seconds}s from $(ls "$corpus" | wc -l) corpus inputs: 1 passed, 0 failed"
rm -rf "$work"

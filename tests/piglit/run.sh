#!/bin/sh
# run.sh ILUMINA_RUN [PASSING]: each piglit test of tests.txt on ilumina and
# on Mesa (Debian's libGL: llvmpipe through Xvfb's GLX), side by side. Run
# under tests/glx/xvfb.sh. Prints "test ilumina mesa" per line. Exits 1 if
# a test named in the PASSING file (default passing.txt: what ilumina is
# known to pass) does not pass.
set -u
run=$1
here=$(dirname "$0")
list=$here/tests.txt
passing=${2:-$here/passing.txt}
bin=${PIGLIT_BIN:-/usr/lib/x86_64-linux-gnu/piglit/bin}
result() { # the piglit result word of one run: pass, fail, skip, warn, or crash/rcN
    out=$("$@" -auto 2>&1)
    rc=$?
    r=$(printf '%s\n' "$out" | sed -n 's/^PIGLIT: {"result": "\([a-z]*\)".*/\1/p' | tail -1)
    if [ -z "$r" ]; then
        if [ $rc -eq 124 ]; then r=timeout; elif [ $rc -gt 124 ]; then r=crash; else r=rc$rc; fi
    fi
    echo "$r"
}
table=$(mktemp)
trap 'rm -f "$table"' EXIT
grep -v '^#' "$list" | while read -r t args; do
    [ -n "$t" ] || continue
    # shellcheck disable=SC2086
    # ILUMINA_PRELOAD: the sanitizer runtimes, for a sanitized ilumina
    # PIGLIT_TIMEOUT: seconds a test may take on ilumina (the sanitizer
    # tree's unoptimized build needs more)
    il=$(result timeout "${PIGLIT_TIMEOUT:-120}" env LD_PRELOAD="${ILUMINA_PRELOAD:-}" "$run" "$bin/$t" $args)
    # shellcheck disable=SC2086
    # Mesa is the comparison, not the subject: some tests take it minutes
    # (gl-1.0-blend-func), so it gets 30 s
    mesa=$(LP_NUM_THREADS=1 result timeout 30 "$bin/$t" $args)
    printf '%-58s %-8s %s\n' "$(echo $t $args)" "$il" "$mesa"
done > "$table"
printf '%-58s %-8s %s\n' test ilumina mesa
cat "$table"
echo "piglit: $(awk '$(NF-1) == "pass"' "$table" | wc -l) of $(wc -l < "$table") pass on ilumina, $(awk '$(NF) == "pass"' "$table" | wc -l) on Mesa"
status=0
grep -v '^#' "$passing" | while read -r t; do
    [ -n "$t" ] || continue
    awk -v t="$t" '{ r = $(NF-1); $(NF-1) = ""; $NF = ""; sub(/ +$/, ""); if ($0 == t) print r }' "$table" | grep -qx pass ||
        echo "FAIL: $t no longer passes"
done > "$table.fail"
if [ -s "$table.fail" ]; then cat "$table.fail"; status=1; fi
rm -f "$table.fail"
exit $status

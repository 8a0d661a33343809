#!/bin/sh
# test_abi.sh LIB [require]: ilumina's library exports every symbol that
# the system's libraries of the names it stands in for export: Debian 12's
# libglvnd libGL.so.1, libOpenGL.so.0 and libGLX.so.0, and Mesa's
# libOSMesa.so.8 (found through the loader's cache, ldconfig -p). With
# "require", a missing system library fails the test instead of being
# skipped.
#
# Left out, each for its reason: the linker's own markers (__bss_start,
# _edata, _end), and the two symbols by which libglvnd's libGL.so.1 reaches
# its own libGLX.so.0 (__GLXGL_CORE_FUNCTIONS, __glXGLLoadGLXFunction),
# which no program calls and which ilumina, one library, has no need of.
set -eu
lib=$1 require=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
symbols() { nm -D --defined-only "$1" | awk '{print $3}' | sed 's/@.*//' | LC_ALL=C sort -u; }
symbols "$lib" > "$tmp/ours"
status=0 compared=0
for name in libGL.so.1 libOpenGL.so.0 libGLX.so.0 libOSMesa.so.8; do
    path=$(ldconfig -p | awk -v n="$name" '$1 == n && /x86-64|AArch64|64bit/ {print $NF; exit}')
    [ -n "$path" ] || path=$(ldconfig -p | awk -v n="$name" '$1 == n {print $NF; exit}')
    if [ -z "$path" ]; then
        if [ -n "$require" ]; then
            echo "FAIL: the system has no $name to compare with"
            status=1
        else
            echo "skip: the system has no $name"
        fi
        continue
    fi
    symbols "$path" | grep -vx -e __bss_start -e _edata -e _end \
        -e __GLXGL_CORE_FUNCTIONS -e __glXGLLoadGLXFunction > "$tmp/theirs"
    LC_ALL=C comm -23 "$tmp/theirs" "$tmp/ours" > "$tmp/missing"
    echo "$name ($(readlink -f "$path")): $(wc -l < "$tmp/theirs") symbols, ilumina lacks $(wc -l < "$tmp/missing")"
    if [ -s "$tmp/missing" ]; then
        head -20 "$tmp/missing" | sed 's/^/  missing: /'
        status=1
    fi
    compared=$((compared + 1))
done
echo "test_abi: ilumina exports $(wc -l < "$tmp/ours") symbols; $compared libraries compared"
exit $status

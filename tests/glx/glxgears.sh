#!/bin/sh
# glxgears.sh ILUMINA_RUN GRAB: Debian's glxgears (mesa-utils) on ilumina
# draws three lit gears. Run under xvfb.sh.
set -eu
run=$1 grab=$2
out=$(mktemp)
# ILUMINA_PRELOAD: the sanitizer runtimes, for a sanitized ilumina
LD_PRELOAD=${ILUMINA_PRELOAD:-} "$run" stdbuf -oL glxgears -info > "$out" 2>&1 &
pid=$!
sleep 3
status=0
"$grab" || status=1
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
grep -q "GL_RENDERER *= ilumina" "$out" || { echo "FAIL: glxgears did not run on ilumina:"; cat "$out"; status=1; }
rm -f "$out"
exit $status

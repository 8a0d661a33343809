#!/bin/sh
# xvfb.sh COMMAND [ARGS]: run COMMAND with DISPLAY set to a private Xvfb
# (24-bit screen, MIT-SHM on) that goes away afterwards. XVFB_ARGS adds
# server options (-extension GLX: a server without GLX).
set -eu
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp ${XVFB_ARGS:-} 3>"$fifo" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -f "$fifo"' EXIT
read -r display < "$fifo"
DISPLAY=:$display
export DISPLAY
"$@"

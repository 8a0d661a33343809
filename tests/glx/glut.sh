#!/bin/sh
# glut.sh ILUMINA_RUN GLUT_SCENES SCENECMP KNOWN: the freeglut program on
# ilumina and on Mesa (Debian's libGL, llvmpipe through Xvfb's GLX), the
# windows' pixels compared. Run under xvfb.sh.
set -eu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mkdir "$out/ilumina" "$out/mesa"
"$1" "$2" "$out/ilumina"
LP_NUM_THREADS=1 "$2" "$out/mesa"
"$3" "$out/ilumina" "$out/mesa" "$4"

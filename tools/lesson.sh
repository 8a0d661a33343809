#!/bin/sh
# lesson.sh [--port N]: build ilumina and serve the interactive lesson at
# http://localhost:8000/ (examples/lesson_web): each image drawn by
# ilumina through PyOpenGL's osmesa platform. Installs what it needs on
# Debian 12 when run as root.
set -eu
cd "$(dirname "$0")/.."
. tools/packages.sh
need_packages cmake gcc libc6-dev make pkg-config libgl-dev khronos-api python3 python3-opengl
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j "$(nproc)" --target ilumina > /dev/null
PYOPENGL_PLATFORM=osmesa LD_LIBRARY_PATH=$PWD/build/lib exec /usr/bin/python3 examples/lesson_web/server.py "$@"

#!/bin/sh
# demo.sh: build ilumina, walk through the lesson (the GL calls of each
# concept and the colours they give), and render the gallery: one image per
# concept and a contact sheet, in build/gallery/. Installs what it needs on
# Debian 12 when run as root.
set -eu
cd "$(dirname "$0")/.."
. tools/packages.sh
need_packages cmake gcc libc6-dev make pkg-config libgl-dev khronos-api python3 libpng-dev
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF > /dev/null
cmake --build build -j "$(nproc)" --target lesson gallery > /dev/null
./build/bin/lesson
mkdir -p build/gallery
echo
echo "The gallery:"
./build/bin/gallery build/gallery

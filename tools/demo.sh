#!/bin/sh
# demo.sh: build ilumina and run the main example, the lesson walkthrough.
# Installs what it needs on Debian 12 when run as root.
set -eu
cd "$(dirname "$0")/.."
. tools/packages.sh
need_packages cmake gcc libc6-dev make libgl-dev
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF > /dev/null
cmake --build build -j "$(nproc)" --target lesson > /dev/null
./build/bin/lesson

#!/bin/sh
# test.sh: build ilumina and run the whole test suite, twice: an optimized
# build, and a build with AddressSanitizer and UndefinedBehaviorSanitizer;
# then the tests that draw on several threads once more, in a build with
# ThreadSanitizer (any report fails them); then a clang build with
# libFuzzer, ASan and UBSan, which replays the fuzz corpus and fuzzes for
# a minute (tests/fuzz). Naming configurations (release asan tsan fuzz)
# runs only those.
# Installs what it needs on Debian 12 when run as root (Mesa's libOSMesa is
# the reference the differential tests compare with; libclang-rt-14-dev
# holds clang's sanitizer and libFuzzer runtimes, only recommended by clang,
# and need_packages installs no recommendations). The lesson page's test
# drives Debian's chromium with Playwright, which comes from PyPI into
# .venv (a virtual environment that also sees Debian's PyOpenGL). PyOpenGL
# as users install it from PyPI (the version pinned in
# tests/python/requirements-pyopengl4.txt) goes into .venv-pyopengl4, which
# does not see Debian's, so that the pyopengl4_* tests run it and the
# pyopengl_* tests Debian's 3.1.6. MuJoCo and dm_control from PyPI (pinned
# in tests/python/requirements-mujoco.txt) go into .venv-mujoco for the
# mujoco_* and dm_control_* tests.
set -eu
cd "$(dirname "$0")/.."
. tools/packages.sh
need_packages cmake gcc libc6-dev make binutils pkg-config libgl-dev khronos-api libpng-dev libosmesa6-dev python3 python3-opengl \
    libx11-dev libxext-dev xvfb mesa-utils freeglut3-dev piglit gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user clang libclang-rt-14-dev \
    chromium python3-venv
# tests/programs: X tools that read a window back, and the programs from
# Debian's archive that programs.txt lists
need_packages x11-utils x11-apps imagemagick apitrace rss-glx billard-gl chromium-bsu gltron gl-117 armagetronad crack-attack \
    blockout2 extremetuxracer openuniverse g3dviewer geomview dreamchess openscad
if ! .venv/bin/python -c 'import playwright' 2>/dev/null; then
    { /usr/bin/python3 -m venv --system-site-packages .venv && .venv/bin/pip install -q playwright==1.66.0; } ||
        echo "Playwright could not be installed into .venv: the lesson_page test will fail"
fi
pyopengl4=$(sed -n 's/^PyOpenGL==//p' tests/python/requirements-pyopengl4.txt)
if ! .venv-pyopengl4/bin/python -c "import OpenGL, sys; sys.exit(OpenGL.__version__ != '$pyopengl4')" 2>/dev/null; then
    { /usr/bin/python3 -m venv .venv-pyopengl4 && .venv-pyopengl4/bin/pip install -q -r tests/python/requirements-pyopengl4.txt; } ||
        echo "PyOpenGL $pyopengl4 could not be installed into .venv-pyopengl4: the pyopengl4_* tests will fail"
fi
mujoco=$(sed -n 's/^mujoco==//p' tests/python/requirements-mujoco.txt)
dm_control=$(sed -n 's/^dm_control==//p' tests/python/requirements-mujoco.txt)
if ! .venv-mujoco/bin/python -c "import sys, importlib.metadata as m; sys.exit(m.version('mujoco') != '$mujoco' or m.version('dm_control') != '$dm_control')" 2>/dev/null; then
    { /usr/bin/python3 -m venv .venv-mujoco && .venv-mujoco/bin/pip install -q -r tests/python/requirements-mujoco.txt; } ||
        echo "MuJoCo $mujoco and dm_control $dm_control could not be installed into .venv-mujoco (is PyPI reachable?): the mujoco_* and dm_control_* tests will fail"
fi
jobs=$(nproc)
status=0
for config in ${*:-release asan tsan fuzz}; do
    dir=build
    flags="-DCMAKE_BUILD_TYPE=Release"
    tests=.
    if [ "$config" = asan ]; then
        dir=build-asan
        flags="-DCMAKE_BUILD_TYPE=Debug -DILUMINA_SANITIZE=ON"
    elif [ "$config" = tsan ]; then
        dir=build-tsan
        flags="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DILUMINA_TSAN=ON"
        tests='^(paths|lists|raster|fork|stress|determinism|occlusion|osmesa|threads|glx_threads|explain|multisample_threads3)$'
    elif [ "$config" = fuzz ]; then
        dir=build-fuzz
        flags="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DILUMINA_FUZZ=ON -DCMAKE_C_COMPILER=clang"
        tests='^fuzz'
    fi
    echo "== $config build ($dir)"
    cmake -S . -B "$dir" $flags -DBUILD_TESTING=ON -DILUMINA_REQUIRE_MESA=ON > /dev/null
    if [ "$config" = fuzz ]; then
        cmake --build "$dir" -j "$jobs" --target fuzz_gl fuzz_replay > /dev/null
    else
        cmake --build "$dir" -j "$jobs" > /dev/null
    fi
    (cd "$dir" && ctest --output-on-failure -j "$jobs" -R "$tests") || status=1
done
exit $status

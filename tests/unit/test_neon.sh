#!/bin/sh
# test_neon.sh SOURCE_DIR CC QEMU: the NEON lighting kernel, which x86
# machines cannot run, cross-compiled for AArch64 with the project's
# floating-point flags and run under qemu: test_simd holds it to the
# scalar kernel's bits, as it holds SSE2 and AVX2 natively.
set -eu
src=$1 cc=$2 qemu=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# GL's headers are the same on every architecture: the host's, alone
mkdir "$tmp/inc"
ln -s /usr/include/GL "$tmp/inc/GL"
[ -d /usr/include/KHR ] && ln -s /usr/include/KHR "$tmp/inc/KHR"
"$cc" -std=c11 -O2 -Wall -Wextra -Werror -ffp-contract=off -fno-math-errno -fno-tree-slp-vectorize \
    -DGL_GLEXT_PROTOTYPES -I"$src/include" -I"$src/src" -I"$tmp/inc" \
    "$src/tests/unit/test_simd.c" "$src/src/vertex/light.c" "$src/src/vertex/light_neon.c" \
    "$src/src/vertex/light_sse2.c" "$src/src/vertex/light_avx2.c" "$src/src/core/math.c" "$src/src/core/simd.c" \
    -o "$tmp/test_simd" -lm -lpthread
sysroot=$("$cc" -print-sysroot)
case $sysroot in ""|/) sysroot=/usr/aarch64-linux-gnu ;; esac
QEMU_LD_PREFIX=$sysroot "$qemu" "$tmp/test_simd"

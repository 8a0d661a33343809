#!/bin/sh
# test_install.sh BUILD_DIR SOURCE_DIR: cmake --install into a scratch
# prefix, then build a program against the installed headers through
# pkg-config and run it on the installed library.
set -eu
build=$1 src=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
libdir=$(ls -d "$prefix"/lib* | head -n 1)
for f in "$libdir/libilumina.so.0" "$libdir/libOSMesa.so.8" "$prefix/include/ilumina/ilumina.h" \
         "$prefix/include/ilumina/compat/GL/osmesa.h" "$libdir/pkgconfig/ilumina.pc"; do
    [ -e "$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cflags=$(pkg-config --cflags ilumina) libs=$(pkg-config --libs ilumina)
cc $cflags -o "$prefix/lesson" "$src/examples/lesson.c" $libs -lm $EXTRA_LDFLAGS
LD_LIBRARY_PATH="$libdir" "$prefix/lesson" > "$prefix/out.txt" || { tail -5 "$prefix/out.txt"; exit 1; }
grep -q "ilumina" "$prefix/out.txt" || { echo "FAIL: did not run on the installed library"; exit 1; }
echo "test_install: installed, built with pkg-config, ran: 1 passed, 0 failed"

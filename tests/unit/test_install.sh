#!/bin/sh
# test_install.sh BUILD_DIR SOURCE_DIR NAME...: cmake --install into a
# scratch prefix; check that every NAME of the library is installed as the
# one library file; then build a program against the installed headers
# through pkg-config and run it on the installed library.
set -eu
build=$1 src=$2
shift 2
NAMES="$*"
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
libdir=$(ls -d "$prefix"/lib* | head -n 1)
for f in "$libdir/libilumina.so.0" "$libdir/libOSMesa.so.8" "$prefix/include/ilumina/ilumina.h" \
         "$prefix/include/ilumina/compat/GL/osmesa.h" "$libdir/pkgconfig/ilumina.pc"; do
    [ -e "$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
# every name of the library, in <libdir>/ilumina (ilumina-run's directory),
# and libOSMesa's in <libdir> too, is the one installed file
lib=$(readlink -f "$libdir/libilumina.so.0")
for name in $NAMES; do
    for f in "$libdir/ilumina/$name" $(case $name in libOSMesa*) echo "$libdir/$name";; esac); do
        [ "$(readlink -f "$f")" = "$lib" ] || { echo "FAIL: $f is not $lib"; exit 1; }
    done
done
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cflags=$(pkg-config --cflags ilumina) libs=$(pkg-config --libs ilumina)
cc $cflags -o "$prefix/lesson" "$src/examples/lesson.c" $libs -lm $EXTRA_LDFLAGS
LD_LIBRARY_PATH="$libdir" "$prefix/lesson" > "$prefix/out.txt" || { tail -5 "$prefix/out.txt"; exit 1; }
grep -q "ilumina" "$prefix/out.txt" || { echo "FAIL: did not run on the installed library"; exit 1; }
echo "test_install: installed, built with pkg-config, ran: 1 passed, 0 failed"

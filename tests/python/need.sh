#!/bin/sh
# need.sh FILE COMMAND [ARGS]: run COMMAND when FILE (a virtual
# environment's python) exists; else say what makes it and exit 77, which
# ctest counts as a skip only outside strict (ILUMINA_REQUIRE_MESA) builds,
# or exit 1 when NEED_STRICT=1 (for tests that count 77 as a skip in every
# build, where it also means a known failure).
if [ ! -x "$1" ]; then
    echo "$1 is absent: tools/test.sh makes it (python3 -m venv, then pip install -r tests/python/requirements-*.txt)" >&2
    [ "${NEED_STRICT:-0}" = 1 ] && exit 1
    exit 77
fi
shift
exec "$@"

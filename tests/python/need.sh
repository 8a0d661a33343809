#!/bin/sh
# need.sh FILE COMMAND [ARGS]: run COMMAND when FILE (a virtual
# environment's python) exists; else say what makes it and exit 77, which
# ctest counts as a skip only outside strict (ILUMINA_REQUIRE_MESA) builds.
if [ ! -x "$1" ]; then
    echo "$1 is absent: tools/test.sh makes it (python3 -m venv, then pip install -r tests/python/requirements-pyopengl4.txt)" >&2
    exit 77
fi
shift
exec "$@"

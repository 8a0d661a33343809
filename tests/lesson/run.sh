#!/bin/sh
# run.sh LIBDIR: the lesson page's end-to-end test, with the Python that
# has Playwright: the repository's .venv (tools/test.sh makes it), else
# the system's (the test then skips, exit 77, if it lacks Playwright).
here=$(cd "$(dirname "$0")" && pwd)
python=$here/../../.venv/bin/python
[ -x "$python" ] || python=python3
exec "$python" "$here/test_lesson_page.py" "$@"

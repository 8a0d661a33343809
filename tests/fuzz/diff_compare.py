#!/usr/bin/env python3
"""diff_compare.py ILUMINA_OUT MESA_OUT KNOWN: compares the two outputs of
diff_calls (a line naming the state queries, then one line per call:
session, call, name, error, result and a digest of each query).

Sessions are compared call by call. A call agrees when its error, result
and every digest agree. Where they do not, the difference is named:

  error NAME ILUMINA_ERROR MESA_ERROR   the two errors differ (then
                                        non-finite when a query differs
                                        too, holding such a value)
  result NAME                           the return values differ
  state NAME QUERY                      a query differs after the call
  state NAME QUERY non-finite           ... and one side's value is not
                                        finite (2.1.1: unspecified)
  state NAME CURRENT_... after glEvalCoord   a current value differs, in
                                        a session that has evaluated maps

Where one side rejects a call (an error) and the other takes it, the
state the call sets differs after it; that is the error difference, which
alone is named.

and each name must match a pattern of KNOWN (shell wildcards; each line a
pattern, then | and the reason), or the run fails. Where both rejected a
call with different errors and the states agree, the comparison goes on;
after any other difference the states have parted (or may have, in what
no query sees), and the session is compared no further. Prints the agreement: the calls that agree, of those compared,
and the differences by kind."""
import fnmatch
import sys
from collections import Counter


def read(path):
    queries, out = [], {}
    for line in open(path):
        if line.startswith('# queries'):
            queries = line.split()[2:]
            continue
        f = line.split()
        if len(f) < 6 or f[5] != 'state':
            continue
        # a verbose session's digests carry their values after a colon: for
        # people, not for the comparison
        out.setdefault(int(f[0]), []).append((f[2], f[3][6:], f[4][7:], [d.split(':')[0] for d in f[6:]]))
    return queries, out


CURRENT = ('CURRENT_COLOR', 'CURRENT_NORMAL', 'CURRENT_TEXTURE_COORDS')  # what an evaluation may set


def differences(x, y, queries, evaluated):
    """The names of the differences between one call's two lines."""
    if x[0] != y[0]:
        return ['desync %s %s' % (x[0], y[0])]
    names = []
    # a difference where one side holds a value that is not finite
    nonfinite = any('~' in a + b for a, b in zip(x[3], y[3]) if a != b)
    if x[1] != y[1]:
        names.append('error %s %s %s%s' % (x[0], x[1], y[1], ' non-finite' if nonfinite else ''))
    if x[2] != y[2]:
        names.append('result %s' % x[0])
    for i, (a, b) in enumerate(zip(x[3], y[3])):
        if a != b:
            q = queries[i] if i < len(queries) else str(i)
            names.append('state %s %s%s%s' % (x[0], q, ' non-finite' if '~' in a + b else '',
                                               ' after glEvalCoord' if evaluated and q.startswith(CURRENT) else ''))
    if len(x[3]) != len(y[3]):
        names.append('state %s digests' % x[0])
    if any(n.startswith('state %s CURRENT_RASTER_POSITION_VALID' % x[0]) for n in names):
        # one side's raster position is invalid: its colour is undefined (2.13)
        names = [n for n in names if not n.startswith('state %s CURRENT_RASTER_COLOR' % x[0])]
    errors = [n for n in names if n.startswith('error ')]
    if errors and ' 0x0' in errors[0]:
        # one side took the call the other rejected: what the call sets
        # differs after it, and that is the error difference itself
        names = errors + [n for n in names if n.startswith('result ')]
    return names


def main():
    queries, il = read(sys.argv[1])
    _, mesa = read(sys.argv[2])
    known = []
    for line in open(sys.argv[3]):
        line = line.strip()
        if line and not line.startswith('#'):
            known.append(line.split('|')[0].strip())
    def is_known(name):
        # a known difference is known whether or not a value is also not finite
        plain = name[:-len(' non-finite')] if name.endswith(' non-finite') else name
        return any(fnmatch.fnmatchcase(name, k) or fnmatch.fnmatchcase(plain, k) for k in known)
    compared = agreed = documented = whole = 0
    kinds, unknown = Counter(), Counter()
    for s in sorted(set(il) | set(mesa)):
        a, b = il.get(s, []), mesa.get(s, [])
        parted = evaluated = False
        for x, y in zip(a, b):
            compared += 1
            evaluated |= x[0].startswith('glEval') and x[1] == '0x0'
            if x == y:
                agreed += 1
                continue
            names = differences(x, y, queries, evaluated)
            kinds[names[0]] += 1
            for n in names:
                if not is_known(n):
                    unknown[n] += 1
            # both rejected the call, with different errors, and the states
            # agree: the comparison goes on. Where one side took the call,
            # the states may have parted in what no query sees (yet).
            same_state = x[3] == y[3]
            both_rejected = x[1] != '0x0' and y[1] != '0x0'
            if all(is_known(n) for n in names) and same_state and both_rejected:
                documented += 1
                continue
            parted = True
            break
        if not parted and len(a) != len(b):
            kinds['length %d %d' % (len(a), len(b))] += 1
            unknown['length %d %d' % (len(a), len(b))] += 1
            parted = True
        if not parted:
            whole += 1
    n = len(set(il) | set(mesa))
    rate = 100.0 * agreed / compared if compared else 0.0
    print('diff: %d sessions, %d compared to the end; of %d calls compared, %d agree (%.2f%%), '
          '%d are rejected by both with different errors, as documented' % (n, whole, compared, agreed, rate, documented))
    for k, c in kinds.most_common():
        print('  %5d  %s%s' % (c, k, '   <- not in the known list' if k in unknown else ''))
    for k, c in unknown.most_common():
        if k not in kinds:
            print('  %5d  %s   <- not in the known list' % (c, k))
    if unknown:
        print('diff: FAILED: %d differences not in %s' % (sum(unknown.values()), sys.argv[3]))
        return 1
    print('diff: every difference is a documented one: 1 passed, 0 failed')
    return 0


sys.exit(main())

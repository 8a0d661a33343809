#!/usr/bin/env python3
"""gen_commands.py: the GL command table, generated at build time.

Reads the Khronos registry (gl.xml, for every prototype, and glx.xml),
the hand-kept src/entry/commands.txt (one row per command ilumina
implements: how a display list compiles it, and whether its effect is all
in the vertex stage), src/entry/platform.txt (the GLX and OSMesa functions
ilumina implements) and src/entry/abi.txt (what Debian's libraries export
beyond the registry), and writes into the build tree:

  entry/commands.h   the opcodes, the internal functions' declarations
                     (il_glX, from the registry's prototypes), call_glX
                     (the command as a client calls it: compiled or run)
  entry/commands.c   the exported entry points, the recorders, the replay
                     switch (commands_replay), the opcodes' properties
  entry/entries.h    IL_ENTRY(name) for every implemented GL command,
                     sorted (the GetProcAddress table, procs.c, and the
                     tests)
  entry/glx_entries.h, entry/osmesa_entries.h
                     IL_ENTRY(name) for every implemented GLX and OSMesa
                     function, sorted (their GetProcAddress tables)
  entry/stubs_gl.c, entry/stubs_glx.c
                     every other function of the registry and of abi.txt,
                     exported so that programs link: it records
                     GL_INVALID_OPERATION and touches no argument
                     (entry/unimplemented.c)
  entry/unimplemented.txt
                     the stubs: name, result type (void, word, float) and
                     value, for the tests

Usage: gen_commands.py gl.xml glx.xml commands.txt platform.txt abi.txt outdir
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

# How each GL type travels in a union il_arg (api/lists.h), and how it is
# read back for the call.
ARG_FIELD = {
    'GLenum': 'e', 'GLint': 'i', 'GLsizei': 'i', 'GLshort': 'i', 'GLbyte': 'i',
    'GLuint': 'u', 'GLbitfield': 'u', 'GLboolean': 'u', 'GLubyte': 'u', 'GLushort': 'u',
    'GLfloat': 'f', 'GLclampf': 'f', 'GLdouble': 'd', 'GLclampd': 'd',
}


def fail(msg):
    sys.stderr.write('gen_commands.py: %s\n' % msg)
    sys.exit(1)


class Param:
    def __init__(self, elem):
        self.name = elem.find('name').text
        text = ''.join(elem.itertext()).strip()
        self.decl = re.sub(r'\s+', ' ', text)
        self.type = self.decl[:len(self.decl) - len(self.name)].strip()
        ptype = elem.find('ptype')
        self.base = ptype.text if ptype is not None else 'void'
        self.pointer = '*' in self.type


class Command:
    def __init__(self, elem):
        proto = elem.find('proto')
        self.name = proto.find('name').text
        text = re.sub(r'\s+', ' ', ''.join(proto.itertext()).strip())
        self.ret = text[:len(text) - len(self.name)].strip()
        self.params = [Param(p) for p in elem.findall('param')]

    def decl_params(self):
        return ', '.join(p.decl for p in self.params) if self.params else 'void'

    def args(self):
        return ', '.join(p.name for p in self.params)


def read_registry(path):
    """name -> Command, for every command of gl.xml or glx.xml"""
    root = ET.parse(path).getroot()
    cmds = {}
    for block in root.findall('commands'):
        for c in block.findall('command'):
            cmd = Command(c)
            cmds[cmd.name] = cmd
    return cmds


class Row:
    """One line of commands.txt: name, list, flags."""
    def __init__(self, line, where):
        f = line.split()
        if len(f) != 3:
            fail('%s: want "name list flags"' % where)
        self.name, self.list, flags = f
        self.flags = set() if flags == '-' else set(flags.split(','))
        for fl in self.flags:
            if fl not in ('vertex', 'current'):
                fail('%s: unknown flag %s' % (where, fl))
        self.where = where
        self.kind = self.list
        self.vec = None
        m = re.fullmatch(r'vec(\d+)(?:\((\w+)\))?', self.list)
        if m:
            self.kind = 'vec'
            self.vec = (int(m.group(1)), m.group(2))
        m = re.fullmatch(r'custom\((\w+)\)', self.list)
        self.custom_op = None
        if m:
            self.kind = 'custom'
            self.custom_op = m.group(1)
        if self.kind not in ('exec', 'body', 'args', 'vec', 'attr', 'custom'):
            fail('%s: unknown list kind %s' % (where, self.list))
        if self.kind in ('exec', 'body') and self.flags:
            fail('%s: a command without an op has no flags' % where)

    def op(self):
        if self.kind == 'custom':
            return 'OP_' + self.custom_op
        if self.kind in ('args', 'vec', 'attr'):
            return 'OP_' + self.name
        return None


def read_table(path):
    rows = []
    seen = set()
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split('#', 1)[0].strip()
            if not line:
                continue
            row = Row(line, '%s:%d' % (path, n))
            if row.name in seen:
                fail('%s: %s twice' % (row.where, row.name))
            seen.add(row.name)
            rows.append(row)
    return rows


def check(rows, cmds):
    for r in rows:
        if r.name not in cmds:
            fail('%s: %s is not in gl.xml' % (r.where, r.name))
        c = cmds[r.name]
        if r.kind in ('args', 'attr'):
            for p in c.params:
                if p.pointer or p.base not in ARG_FIELD:
                    fail('%s: %s has a parameter (%s) a list cannot hold as is' % (r.where, r.name, p.decl))
        if r.kind == 'vec':
            last = c.params[-1] if c.params else None
            if not last or not last.pointer or last.base not in ARG_FIELD:
                fail('%s: %s has no vector last' % (r.where, r.name))
            for p in c.params[:-1]:
                if p.pointer or p.base not in ARG_FIELD:
                    fail('%s: %s: %s' % (r.where, r.name, p.decl))
        if r.kind != 'exec' and c.ret != 'void':
            fail('%s: %s returns a value: only exec' % (r.where, r.name))
    # ops shared by custom rows must agree on their flags
    flags = {}
    for r in rows:
        op = r.op()
        if op and op in flags and flags[op] != r.flags:
            fail('%s: %s disagrees with another row of %s' % (r.where, r.name, op))
        if op:
            flags[op] = r.flags


def ops_of(rows):
    ops = []
    for r in rows:
        op = r.op()
        if op and all(op != o for o, _ in ops):
            ops.append((op, r))
    return ops


def arg_get(p, k):
    """The call's argument k from the op's arguments a[]."""
    f = ARG_FIELD[p.base]
    v = 'a[%d].%s' % (k, f)
    if p.base in ('GLboolean', 'GLubyte', 'GLushort', 'GLshort', 'GLbyte'):
        v = '(%s)%s' % (p.base, v)
    return v


HEADER = '/* Generated by tools/gen_commands.py from gl.xml and src/entry/commands.txt: do not edit. */\n'


def write_header(out, rows, cmds):
    o = [HEADER,
         '/* commands.h: every GL command ilumina implements (docs/design.md, "The command table"). */',
         '#ifndef IL_ENTRY_COMMANDS_H', '#define IL_ENTRY_COMMANDS_H', '',
         '#include "core/glheaders.h"', '',
         'struct il_context;', 'union il_arg;', '',
         '/* The ops a display list holds: one per compiled command, one per custom',
         ' * recorder, and the list\'s own run of vertices (OP_GEOMETRY, lists.c). */',
         'enum il_op_code {']
    for op, _ in ops_of(rows):
        o.append('    %s,' % op)
    o += ['    OP_GEOMETRY,', '    IL_OP_COUNT', '};', '',
          '/* An op whose effect is all in the vertex stage: a list runs it without',
          ' * drawing the triangles queued before it (the entry point\'s prologue is',
          ' * IL_OUTSIDE_BEGIN_END_VERTEX_STAGE, or it is allowed inside glBegin/glEnd). */',
          'extern const unsigned char il_op_vertex_stage[IL_OP_COUNT];',
          '/* An op that may change the current values (lists.c forgets what it knew). */',
          'extern const unsigned char il_op_changes_current[IL_OP_COUNT];', '',
          '/* Replay: the command an op holds, run as the list executes (never recorded). */',
          'void commands_replay(struct il_context *ctx, enum il_op_code code, const union il_arg *a);', '']
    customs = sorted({r.custom_op for r in rows if r.kind == 'custom'})
    o.append('/* The custom recorders\' ops, replayed by hand-written functions (lists.c). */')
    for c in customs:
        o.append('void replay_%s(struct il_context *ctx, const union il_arg *a);' % c.lower())
    o += ['', '/* il_glX: the command itself (api/), which a list\'s replay calls.',
          ' * call_glX: the command as a client calls it, compiled into the list being',
          ' * made, run, or both; what one command made of others calls. */']
    for r in rows:
        c = cmds[r.name]
        o.append('%s il_%s(%s);' % (c.ret, c.name, c.decl_params()))
    o.append('')
    for r in rows:
        c = cmds[r.name]
        if r.kind in ('args', 'vec'):
            o.append('void call_%s(%s);' % (c.name, c.decl_params()))
        else:
            o.append('#define call_%s il_%s' % (c.name, c.name))
    o += ['', '#endif', '']
    write(out, 'commands.h', o)


def write_source(out, rows, cmds):
    o = [HEADER,
         '/* commands.c: the exported GL entry points, their display-list recorders and',
         ' * the replay of every op (5.4). */',
         '#include "api/api.h"', '',
         '#include "api/lists.h"', '',
         '/* <GL/gl.h> writes a few vectors as arrays (m[16]) where the registry has',
         ' * pointers: the same type, which GCC 11 and later would warn about. */',
         '#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11',
         '#pragma GCC diagnostic ignored "-Warray-parameter"',
         '#endif', '']
    for r in rows:
        c = cmds[r.name]
        ps = c.decl_params()
        if r.kind in ('args', 'vec'):
            n = len(c.params)
            o.append('void call_%s(%s)' % (c.name, ps))
            o.append('{')
            o.append('    struct il_context *ctx = il_current();')
            o.append('    if (!ctx)')
            o.append('        return;')
            if r.kind == 'args':
                o.append('    if (il_recording(ctx)) {')
                if n:
                    init = ', '.join('{ .%s = %s }' % (ARG_FIELD[p.base], p.name) for p in c.params)
                    o.append('        const union il_arg a[%d] = { %s };' % (n, init))
                    o.append('        list_record(ctx, %s, %d, a);' % (r.op(), n))
                else:
                    o.append('        list_record(ctx, %s, 0, NULL);' % r.op())
            else:
                size, count = r.vec
                v = c.params[-1]
                scalars = c.params[:-1]
                o.append('    if (il_recording(ctx) && %s) { /* a NULL vector is the command\'s own business */' % v.name)
                o.append('        union il_arg a[%d];' % (len(scalars) + size))
                for k, p in enumerate(scalars):
                    o.append('        a[%d].%s = %s;' % (k, ARG_FIELD[p.base], p.name))
                cnt = '%s(%s)' % (count, scalars[-1].name) if count else str(size)
                if count:
                    o.append('        const int n = %s; /* the values the command reads; zeros after */' % cnt)
                    o.append('        for (int k = 0; k < %d; k++)' % size)
                    o.append('            a[%d + k].%s = k < n ? %s[k] : 0;' % (len(scalars), ARG_FIELD[v.base], v.name))
                else:
                    o.append('        for (int k = 0; k < %d; k++)' % size)
                    o.append('            a[%d + k].%s = %s[k];' % (len(scalars), ARG_FIELD[v.base], v.name))
                o.append('        list_record(ctx, %s, %d, a);' % (r.op(), len(scalars) + size))
            o.append('        if (ctx->list_mode == GL_COMPILE)')
            o.append('            return;')
            o.append('    }')
            o.append('    il_%s(%s);' % (c.name, c.args()))
            o.append('}')
            o.append('IL_EXPORT %s GLAPIENTRY %s(%s) __attribute__((alias("call_%s")));' % (c.ret, c.name, ps, c.name))
        else:
            ret = '' if c.ret == 'void' else 'return '
            o.append('IL_EXPORT %s GLAPIENTRY %s(%s) { %sil_%s(%s); }' % (c.ret, c.name, ps, ret, c.name, c.args()))
        o.append('')
    # replay
    o += ['void commands_replay(struct il_context *ctx, enum il_op_code code, const union il_arg *a)',
          '{',
          '    (void)ctx;',
          '    switch (code) {']
    for op, r in ops_of(rows):
        c = cmds[r.name]
        if r.kind == 'custom':
            o.append('    case %s: replay_%s(ctx, a); break;' % (op, r.custom_op.lower()))
        elif r.kind in ('args', 'attr'):
            o.append('    case %s: il_%s(%s); break;' % (op, c.name, ', '.join(arg_get(p, k) for k, p in enumerate(c.params))))
        else:
            size, _ = r.vec
            v = c.params[-1]
            scalars = c.params[:-1]
            vals = ', '.join('a[%d].%s' % (len(scalars) + k, ARG_FIELD[v.base]) for k in range(size))
            args = [arg_get(p, k) for k, p in enumerate(scalars)] + ['(const %s[%d]){ %s }' % (v.base, size, vals)]
            o.append('    case %s: il_%s(%s); break;' % (op, c.name, ', '.join(args)))
    o += ['    case OP_GEOMETRY: case IL_OP_COUNT: break; /* lists.c runs geometry itself */',
          '    }', '}', '']
    for table, flag, extra in (('il_op_vertex_stage', 'vertex', '[OP_GEOMETRY] = 1, '),
                               ('il_op_changes_current', 'current', '')):
        marks = ['[%s] = 1' % op for op, r in ops_of(rows) if flag in r.flags]
        o.append('const unsigned char %s[IL_OP_COUNT] = {' % table)
        o.append('    %s%s,' % (extra, ', '.join(marks)))
        o.append('};')
    o.append('')
    write(out, 'commands.c', o)


def write_entries(out, rows):
    o = [HEADER,
         '/* entries.h: IL_ENTRY(name) for every exported GL entry point, sorted. */']
    for name in sorted((r.name for r in rows), key=lambda s: s.encode()):
        o.append('IL_ENTRY(%s)' % name)
    o.append('')
    write(out, 'entries.h', o)


def read_rows(path, width):
    """The rows of a whitespace-separated table, comments and blank lines out."""
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split('#', 1)[0].strip()
            if line:
                f_ = line.split()
                if len(f_) != width:
                    fail('%s:%d: want %d columns' % (path, n, width))
                rows.append(('%s:%d' % (path, n), f_))
    return rows


def read_platform(path, glx):
    """platform.txt: name -> platform (glx or osmesa)"""
    out = {}
    for where, (name, platform) in read_rows(path, 2):
        if platform not in ('glx', 'osmesa'):
            fail('%s: unknown platform %s' % (where, platform))
        if platform == 'glx' and name not in glx:
            fail('%s: %s is not in glx.xml' % (where, name))
        if name in out:
            fail('%s: %s twice' % (where, name))
        out[name] = platform
    return out


def read_abi(path, registry):
    names = []
    for where, (name, _lib) in read_rows(path, 2):
        if name in registry:
            fail('%s: %s is in the registry now: the row can go' % (where, name))
        names.append(name)
    return names


# What a stub returns: the value the GL or GLX gives on failure where the
# type has one, else zero (False, 0, NULL). Every integer or pointer result
# travels as one machine word, so a stub needs only three C types.
GLX_BAD_CONTEXT = 5


def stub_result(name, ret):
    if ret == 'void':
        return 'void', None
    if ret in ('GLfloat', 'float'):
        return 'float', '0.0f'
    if ret == 'GLint':  # the location queries: -1 is "no such" and the error result
        return 'intptr_t', '-1'
    if ret == 'int' and name.startswith('glX'):  # a GLX status: 0 would be Success
        return 'intptr_t', '%d /* GLX_BAD_CONTEXT */' % GLX_BAD_CONTEXT
    return 'intptr_t', '0'


def write_stubs(out, name, what, stubs):
    o = [HEADER,
         '/* %s: every %s function of the registry (and of src/entry/abi.txt)' % (name, what),
         ' * that ilumina does not implement, exported so that a program linked',
         ' * against another libGL starts. Each records GL_INVALID_OPERATION and',
         ' * returns the type\'s failure value; it is declared without parameters,',
         ' * so it touches none of the caller\'s arguments. GetProcAddress knows',
         ' * none of them (entry/unimplemented.c). */',
         '#include "entry/unimplemented.h"', '',
         '#include <stdint.h>', '',
         '#define IL_STUB __attribute__((visibility("default")))', '']
    for n, ret in stubs:
        ctype, value = stub_result(n, ret)
        body = 'static atomic_flag warned; entry_unimplemented("%s", &warned);' % n
        if value is not None:
            body += ' return %s;' % value
        o.append('IL_STUB %s %s(void) { %s }' % (ctype, n, body))
    o.append('')
    write(out, name, o)


def write_names(out, name, what, names):
    o = [HEADER, '/* %s: IL_ENTRY(name) for every %s function ilumina implements, sorted. */' % (name, what)]
    for n in sorted(names, key=lambda s: s.encode()):
        o.append('IL_ENTRY(%s)' % n)
    o.append('')
    write(out, name, o)


def write(out, name, lines):
    path = os.path.join(out, name)
    text = '\n'.join(lines)
    try:
        with open(path) as f:
            if f.read() == text:
                return  # unchanged: nothing rebuilds
    except OSError:
        pass
    with open(path, 'w') as f:
        f.write(text)


def main():
    if len(sys.argv) != 7:
        fail('usage: gen_commands.py gl.xml glx.xml commands.txt platform.txt abi.txt outdir')
    gl_xml, glx_xml, table, platform_txt, abi_txt, out = sys.argv[1:]
    cmds = read_registry(gl_xml)
    glx = read_registry(glx_xml)
    rows = read_table(table)
    check(rows, cmds)
    platform = read_platform(platform_txt, glx)
    abi = read_abi(abi_txt, set(cmds) | set(glx))
    implemented = {r.name for r in rows} | set(platform)
    # the ABI: every registry function and every abi.txt name; an unknown
    # prototype (abi.txt) returns a word
    every = {n: c.ret for n, c in list(cmds.items()) + list(glx.items())}
    every.update({n: None for n in abi})
    stubs = sorted(((n, r) for n, r in every.items() if n not in implemented),
                   key=lambda nr: nr[0].encode())
    os.makedirs(out, exist_ok=True)
    write_header(out, rows, cmds)
    write_source(out, rows, cmds)
    write_entries(out, rows)
    write_names(out, 'glx_entries.h', 'GLX', [n for n, p in platform.items() if p == 'glx'])
    write_names(out, 'osmesa_entries.h', 'OSMesa', [n for n, p in platform.items() if p == 'osmesa'])
    write_stubs(out, 'stubs_gl.c', 'GL', [s for s in stubs if not s[0].startswith('glX')])
    write_stubs(out, 'stubs_glx.c', 'GLX', [s for s in stubs if s[0].startswith('glX')])
    lines = []
    for n, r in stubs:
        ctype, value = stub_result(n, r)
        kind = {'void': 'void', 'float': 'float'}.get(ctype, 'word')
        lines.append('%s %s %s' % (n, kind, (value or '-').split()[0].rstrip('f')))
    write(out, 'unimplemented.txt', lines + [''])


if __name__ == '__main__':
    main()

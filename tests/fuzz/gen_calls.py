#!/usr/bin/env python3
"""gen_calls.py [--mesa LIBOSMESA] ENTRIES_H GL_H GLEXT_H > calls_gen.inc
gen_calls.py --enums GL_H GLEXT_H > enums_gen.inc

Writes the fuzz interpreter's table of entry points (tests/fuzz/calls.c):
one caller for every GL entry point ilumina exports (src/entry/entries.h),
drawing each argument from the input by its type in the prototype of
the system's GL headers. Entry points whose arguments the library reads
or writes through pointers of a size the other arguments decide (images,
arrays, buffers) are written by hand in calls.c and only named here; the
generated file fails to compile if one of them is missing, so every
entry point is in the table.

With --mesa, the entry points that Mesa's library does not export (it has
some only through OSMesaGetProcAddress: glClipControl, the EXT name of
glBlitFramebuffer, ...) are called, in the differential run's Mesa build
(FZ_MESA), through the pointer OSMesaGetProcAddress gives."""
import re
import subprocess
import sys

# Entry points calls.c writes by hand: their pointers' sizes depend on the
# other arguments or on state, or their arguments are bounded so that one
# input cannot ask for hours of work (grids, draw counts) or for memory
# the harness must own (client arrays, feedback and selection buffers).
SPECIAL = set("""
glAreTexturesResident glBitmap glCallList glCallLists glColorPointer glColorPointerEXT
glCompressedTexImage1D glCompressedTexImage2D glCompressedTexImage3D glCompressedTexSubImage1D
glCompressedTexSubImage2D glCompressedTexSubImage3D glDeleteTextures glDrawArrays glDrawArraysEXT
glDrawElements glDrawPixels glDrawRangeElements glEdgeFlagPointer glEdgeFlagPointerEXT glEvalMesh1
glEvalMesh2 glFeedbackBuffer glFogCoordPointer glFogCoordPointerEXT glGenTextures
glGetCompressedTexImage glGetMapdv glGetMapfv glGetMapiv glGetPixelMapfv glGetPixelMapuiv
glGetPixelMapusv glGetPointerv glGetPointervEXT glGetPolygonStipple glGetString glGetTexImage
glIndexPointer glIndexPointerEXT glInterleavedArrays glMap1d glMap1f glMap2d glMap2f glMapGrid1d
glMapGrid1f glMapGrid2d glMapGrid2f glMultiDrawArrays glMultiDrawElements glNewList glEndList
glNormalPointer glNormalPointerEXT glPixelMapfv glPixelMapuiv glPixelMapusv glPixelStoref
glPixelStorei glPolygonStipple glPrioritizeTextures glReadPixels glSecondaryColorPointer
glSelectBuffer glTexCoordPointer glTexCoordPointerEXT glTexImage1D glTexImage2D glTexImage3D
glTexImage3DEXT glTexSubImage1D glTexSubImage2D glTexSubImage3D glTexSubImage3DEXT glVertexPointer
glVertexPointerEXT glArrayElement glArrayElementEXT glGenLists glDeleteLists
glDebugMessageCallback glDebugMessageControl glDebugMessageInsert glPushDebugGroup glGetDebugMessageLog
glObjectLabel glGetObjectLabel glObjectPtrLabel glGetObjectPtrLabel
glGenBuffers glGenBuffersARB glDeleteBuffers glDeleteBuffersARB glBindBuffer glBindBufferARB
glBufferData glBufferDataARB glBufferSubData glBufferSubDataARB glGetBufferSubData glGetBufferSubDataARB
glMapBuffer glMapBufferARB glGetBufferPointerv glGetBufferPointervARB
glGenQueries glGenQueriesARB glDeleteQueries glDeleteQueriesARB glBeginQuery glBeginQueryARB glEndQuery
glEndQueryARB glGetQueryiv glGetQueryivARB glGetQueryObjectiv glGetQueryObjectivARB glGetQueryObjectuiv
glGetQueryObjectuivARB glIsQuery glIsQueryARB
glGenRenderbuffers glGenRenderbuffersEXT glDeleteRenderbuffers glDeleteRenderbuffersEXT
glGenFramebuffers glGenFramebuffersEXT glDeleteFramebuffers glDeleteFramebuffersEXT
glBindRenderbuffer glBindRenderbufferEXT glRenderbufferStorage glRenderbufferStorageEXT
glGetRenderbufferParameteriv glGetRenderbufferParameterivEXT glBindFramebuffer glBindFramebufferEXT
glCheckFramebufferStatus glCheckFramebufferStatusEXT glFramebufferRenderbuffer glFramebufferRenderbufferEXT
glFramebufferTexture1D glFramebufferTexture1DEXT glFramebufferTexture2D glFramebufferTexture2DEXT
glFramebufferTexture3D glFramebufferTexture3DEXT glFramebufferTextureLayer
glGetFramebufferAttachmentParameteriv glGetFramebufferAttachmentParameterivEXT glGenerateMipmap glGenerateMipmapEXT
glBlitFramebuffer glBlitFramebufferEXT
""".split())

SCALAR = {
    'GLenum': 'fz_enum(f)', 'GLbitfield': 'fz_bits(f)', 'GLboolean': 'fz_bool(f)',
    'GLint': 'fz_int(f)', 'GLuint': '(GLuint)fz_int(f)', 'GLsizei': 'fz_int(f)',
    'GLshort': '(GLshort)fz_int(f)', 'GLushort': '(GLushort)fz_int(f)',
    'GLbyte': '(GLbyte)fz_int(f)', 'GLubyte': '(GLubyte)fz_int(f)',
    'GLfloat': 'fz_float(f)', 'GLclampf': 'fz_float(f)',
    'GLdouble': 'fz_double(f)', 'GLclampd': 'fz_double(f)',
}
ELEM = {  # pointer element types: the fz_type that fills them
    'GLfloat': 'FZ_FLOAT', 'GLclampf': 'FZ_FLOAT', 'GLdouble': 'FZ_DOUBLE', 'GLint': 'FZ_INT',
    'GLuint': 'FZ_UINT', 'GLshort': 'FZ_SHORT', 'GLushort': 'FZ_USHORT', 'GLbyte': 'FZ_BYTE',
    'GLubyte': 'FZ_UBYTE', 'GLboolean': 'FZ_UBYTE', 'GLsizei': 'FZ_INT',
}
FAMILY = [  # (name pattern, pname family of calls.c's table)
    (r'^glGet', None),
    (r'^glLightModel', 'FZ_LIGHTMODEL'), (r'^glLight', 'FZ_LIGHT'), (r'^glMaterial', 'FZ_MATERIAL'),
    (r'^glFog[if]v', 'FZ_FOG'), (r'^glTexEnv', 'FZ_TEXENV'), (r'^glTexGen', 'FZ_TEXGEN'),
    (r'^glTexParameter', 'FZ_TEXPARAM'), (r'^glPointParameter', 'FZ_POINTPARAM'),
]
UNIT = re.compile(r'^gl(MultiTexCoord|ActiveTexture|ClientActiveTexture)')
VECTOR = re.compile(r'^gl(Color|Vertex|Normal|TexCoord|MultiTexCoord|RasterPos|Rect|Index|EvalCoord|'
                    r'SecondaryColor|FogCoord|WindowPos|EdgeFlag)(\d?)[a-z]*v(ARB|EXT)?$')


def count_of(name, args):
    """The number of elements the entry point's pointer holds, as C."""
    m = VECTOR.match(name)
    if m:
        if m.group(1) == 'Rect':
            return '2'
        if m.group(1) == 'Normal':
            return '3'
        return m.group(2) or '1'
    if re.search(r'Matrix[fd]', name):
        return '16'
    if name in ('glClipPlane', 'glGetClipPlane'):
        return '4'
    if name.startswith('glGet'):
        return '16'  # every state query returns at most a matrix
    for pat, fam in FAMILY:
        if re.search(pat, name) and fam:
            pname = [a for a in args if a[1] == 'pname']
            return 'fz_pcount(%s, a%d)' % (fam, pname[0][2])
    return None


def defines(text):
    return {int(m.group(1), 0) for m in re.finditer(r'^#define\s+GL_\w+\s+(0x[0-9A-Fa-f]+|\d+)\s*$', text, re.M)
            if int(m.group(1), 0) < 1 << 32}


def enums():
    gl, glext = open(sys.argv[2]).read(), open(sys.argv[3]).read()
    values = defines(gl) | defines(glext)
    # the careful run's: GL 1.4's constants only (gl.h, and glext.h's 1.2 to
    # 1.4 sections), so that what Mesa's later versions add is not a case
    old = set(defines(gl))
    for v in ('1_2', '1_3', '1_4'):
        m = re.search(r'^#ifndef GL_VERSION_%s\n(.*?)^#endif /\* GL_VERSION_%s \*/' % (v, v), glext, re.M | re.S)
        if m:
            old |= defines(m.group(1))
    print('/* Generated by tests/fuzz/gen_calls.py --enums from the GL headers. */')
    table('fz_enums', values)
    table('fz_enums14', old)


def table(name, values):
    out = ['static const GLenum %s[] = {' % name]
    vals = sorted(values)
    for i in range(0, len(vals), 8):
        out.append('    ' + ' '.join('0x%xu,' % v for v in vals[i:i + 8]))
    out.append('};')
    print('\n'.join(out))


def main():
    if sys.argv[1] == '--enums':
        return enums()
    argv = sys.argv[1:]
    mesa = None
    if argv[0] == '--mesa':
        nm = subprocess.run(['nm', '-D', '--defined-only', argv[1]], capture_output=True, text=True, check=True)
        mesa = {line.split()[-1] for line in nm.stdout.splitlines() if line.strip()}
        argv = argv[2:]
    entries = re.findall(r'^IL_ENTRY\((\w+)\)$', open(argv[0]).read(), re.M)
    text = ''.join(open(p).read() for p in argv[1:])
    text = re.sub(r'/\*.*?\*/', '', text, flags=re.S)
    protos = {}
    for m in re.finditer(r'GLAPI\s+([\w\s\*]+?)\s*(?:GLAPIENTRY|APIENTRY)\s+(gl\w+)\s*\(([^)]*)\)\s*;', text):
        protos.setdefault(m.group(2), (m.group(1).strip(), m.group(3)))
    out = ['/* Generated by tests/fuzz/gen_calls.py from src/entry/entries.h and the GL headers. */']
    if mesa is not None:
        lacking = [n for n in entries if n not in mesa and n not in SPECIAL]
        out.append('#ifdef FZ_MESA /* not exported by Mesa\'s libOSMesa: through its OSMesaGetProcAddress */')
        out += ['#define %s (*(__typeof__(&%s))OSMesaGetProcAddress("%s"))' % (n, n, n) for n in lacking]
        out.append('#endif')
    table = []
    for name in entries:
        if name not in protos:
            sys.exit('gen_calls.py: no prototype for %s' % name)
        if name in SPECIAL:
            table.append(name)
            continue
        ret, params = protos[name]
        args = []
        for a in (x.strip() for x in params.split(',')):
            if a in ('void', ''):
                continue
            ptr = '*' in a or '[' in a
            a = re.sub(r'\[\d*\]', '', a).replace('*', ' ')
            const = a.startswith('const ')
            words = a.replace('const ', ' ').split()
            args.append((words[0], words[-1], len(args), const, ptr))
        body = []
        for base, pname, i, const, ptr in args:
            if ptr:
                if base not in ELEM:
                    sys.exit('gen_calls.py: %s: pointer to %s' % (name, base))
                n = count_of(name, args)
                if n is None:
                    sys.exit('gen_calls.py: %s: no count for its pointer; write it in calls.c' % name)
                fn = 'fz_in' if const else 'fz_out'
                body.append('    %s%s *a%d = %s(f, %s, %s);' % ('const ' if const else '', base, i, fn, n, ELEM[base]))
            else:
                if base not in SCALAR:
                    sys.exit('gen_calls.py: %s: argument type %s' % (name, base))
                value = SCALAR[base]
                if base == 'GLenum' and UNIT.match(name) and pname in ('target', 'texture'):
                    value = 'fz_unit(f)'  # a texture unit, more often than any enum would be
                body.append('    %s a%d = %s;' % (base, i, value))
        call = '%s(%s)' % (name, ', '.join('a%d' % a[2] for a in args))
        if ret != 'void':
            call = 'fz_result(f, (long long)%s)' % call
        if not body:
            body = ['    (void)f;']
        out.append('static void call_%s(struct fz *f)\n{\n%s\n    %s;\n}' % (name, '\n'.join(body), call))
        table.append(name)
    out.append('static const struct fz_entry fz_gl_entries[] = {')
    out += ['    { "%s", call_%s },' % (n, n) for n in table]
    out.append('};')
    print('\n'.join(out))


main()

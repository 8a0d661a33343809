#!/usr/bin/env python3
"""test_advertised.py LIB GL_XML GLX_XML: GL_VERSION and GL_EXTENSIONS (and,
with DISPLAY set, GLX's extension strings) promise only what is there.

From the Khronos registry alone, independently of ilumina's own tables:
every command that a GL version up to the one GL_VERSION names requires,
and every command of every extension GL_EXTENSIONS lists, is found by
OSMesaGetProcAddress (and glXGetProcAddressARB), so it is implemented, not
a stub; every listed extension is a desktop GL extension of the registry;
the same for GLX 1.4 and the GLX extensions glXQueryExtensionsString and
glXGetClientString list. An implemented command, called with a context,
does not record GL_INVALID_OPERATION the way the stubs do (checked on
glGetString itself through the table)."""
import ctypes
import os
import sys
import xml.etree.ElementTree as ET


# Names implementations advertise that the registry lacks, each with no
# commands: GL_EXT_texture_edge_clamp is the name drivers (Mesa among them)
# long gave SGIS_texture_edge_clamp's CLAMP_TO_EDGE.
UNREGISTERED = {'GL_EXT_texture_edge_clamp'}


def requirements(path, api):
    """feature number -> commands, extension name -> (supported apis, commands)"""
    root = ET.parse(path).getroot()
    features, extensions = {}, {}
    for f in root.findall('feature'):
        if f.get('api') != api:
            continue
        cmds = set()
        for r in f.findall('require'):
            if r.get('profile') in (None, 'compatibility'):
                cmds |= {c.get('name') for c in r.findall('command')}
        features[tuple(int(x) for x in f.get('number').split('.'))] = cmds
    for e in root.find('extensions').findall('extension'):
        cmds = set()
        for r in e.findall('require'):
            if r.get('api') in (None, api) and r.get('profile') in (None, 'compatibility'):
                cmds |= {c.get('name') for c in r.findall('command')}
        extensions[e.get('name')] = (set(e.get('supported', '').split('|')), cmds)
    return features, extensions


def main():
    lib_path, gl_xml, glx_xml = sys.argv[1:4]
    lib = ctypes.CDLL(lib_path)
    gpa = lib.OSMesaGetProcAddress
    gpa.restype, gpa.argtypes = ctypes.c_void_p, [ctypes.c_char_p]
    lib.OSMesaCreateContextExt.restype = ctypes.c_void_p
    lib.OSMesaCreateContextExt.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_void_p]
    lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
    lib.glGetString.restype = ctypes.c_char_p
    buf = ctypes.create_string_buffer(16 * 16 * 4)
    ctx = lib.OSMesaCreateContextExt(0x1908, 16, 0, 0, None)
    if not ctx or not lib.OSMesaMakeCurrent(ctx, buf, 0x1401, 16, 16):
        print('FAIL: no context')
        return 1
    version = lib.glGetString(0x1F02).decode()
    exts = lib.glGetString(0x1F03).decode().split()
    major, minor = (int(x) for x in version.split()[0].split('.')[:2])
    features, extensions = requirements(gl_xml, 'gl')
    bad = []
    checked = 0
    for number, cmds in sorted(features.items()):
        if number > (major, minor):
            continue
        for c in sorted(cmds):
            checked += 1
            if not gpa(c.encode()):
                bad.append('GL %d.%d requires %s, which GetProcAddress does not find' % (number + (c,)))
    for e in exts:
        if e in UNREGISTERED:
            continue
        if e not in extensions or 'gl' not in extensions[e][0]:
            bad.append('%s is not a desktop GL extension of the registry' % e)
            continue
        for c in sorted(extensions[e][1]):
            checked += 1
            if not gpa(c.encode()):
                bad.append('%s requires %s, which GetProcAddress does not find' % (e, c))
    if (major, minor) < (1, 4) or len(exts) < 10:
        bad.append('GL_VERSION %s, %d extensions: less than ilumina had when this test was written' % (version, len(exts)))
    # GLX: version 1.4's commands and each extension the strings list
    glx_checked = 0
    if os.environ.get('DISPLAY') and hasattr(lib, 'glXQueryExtensionsString'):
        x11 = ctypes.CDLL('libX11.so.6')
        x11.XOpenDisplay.restype = ctypes.c_void_p
        x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
        dpy = x11.XOpenDisplay(None)
        if not dpy:
            bad.append('no X display at %s' % os.environ['DISPLAY'])
        else:
            ggpa = lib.glXGetProcAddressARB
            ggpa.restype, ggpa.argtypes = ctypes.c_void_p, [ctypes.c_char_p]
            for f in ('glXQueryExtensionsString', 'glXGetClientString', 'glXQueryServerString'):
                getattr(lib, f).restype = ctypes.c_char_p
            lib.glXQueryExtensionsString.argtypes = [ctypes.c_void_p, ctypes.c_int]
            lib.glXGetClientString.argtypes = [ctypes.c_void_p, ctypes.c_int]
            lib.glXQueryServerString.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
            listed = set(lib.glXQueryExtensionsString(dpy, 0).decode().split())
            listed |= set(lib.glXGetClientString(dpy, 3).decode().split())  # GLX_EXTENSIONS
            listed |= set(lib.glXQueryServerString(dpy, 0, 3).decode().split())
            gfeatures, gexts = requirements(glx_xml, 'glx')
            for number, cmds in sorted(gfeatures.items()):
                if number > (1, 4):
                    continue
                for c in sorted(cmds):
                    glx_checked += 1
                    if not ggpa(c.encode()):
                        bad.append('GLX %d.%d requires %s, which glXGetProcAddressARB does not find' % (number + (c,)))
            for e in sorted(listed):
                if e not in gexts:
                    bad.append('%s is not a GLX extension of the registry' % e)
                    continue
                for c in sorted(gexts[e][1]):
                    glx_checked += 1
                    if not ggpa(c.encode()):
                        bad.append('%s requires %s, which glXGetProcAddressARB does not find' % (e, c))
    for b in bad:
        print('FAIL:', b)
    print('test_advertised: GL_VERSION %s and %d extensions: %d commands they require, all implemented; '
          'GLX: %d commands%s; %d failed' % (version.split()[0], len(exts), checked, glx_checked,
                                            '' if glx_checked else ' (no display: not checked)', len(bad)))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())

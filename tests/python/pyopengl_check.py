"""What the PyOpenGL tests check about the process they run in.

usage (from a test): args = pyopengl_check.parse(); then, once a context
is current, pyopengl_check.ilumina_loaded(check, args, platform).

A test is run by more than one PyOpenGL (Debian's python3-opengl, PyPI's
4.x in .venv-pyopengl4), and each loads its libraries by its own names,
so a test must prove which PyOpenGL it imported and that every GL
function it reached is ilumina's: the version is compared with the one
the test was registered for, and the address of each entry point
PyOpenGL holds is looked up in /proc/self/maps and must lie in ilumina's
library, with no other GL implementation mapped beside it.
"""
import argparse
import ctypes
import os
import re

# The libraries that implement GL, GLX, EGL or OSMesa (libglvnd's, Mesa's
# drivers, ilumina's); libGLU and libglut only call them.
GL_FAMILY = re.compile(r"^lib(GL|GLX|OpenGL|OSMesa|EGL|GLES\w*|GLdispatch|glapi|gallium\S*|GLX_\w+|EGL_\w+|ilumina)\.so"
                       r"|_dri\.so$")


def parse():
    p = argparse.ArgumentParser()
    p.add_argument("--pyopengl", required=True, help="the PyOpenGL version this test must import")
    p.add_argument("--libdir", required=True, help="ilumina's library directory")
    return p.parse_args()


def mappings():
    """(start, end, path) of every file mapped into this process"""
    out = []
    with open("/proc/self/maps") as f:
        for line in f:
            fields = line.split(None, 5)
            if len(fields) == 6 and fields[5].startswith("/"):
                start, end = (int(x, 16) for x in fields[0].split("-"))
                out.append((start, end, fields[5].strip()))
    return out


def file_of(address):
    for start, end, path in mappings():
        if start <= address < end:
            return os.path.realpath(path)
    return None


def ilumina_loaded(check, args, platform, functions, allowed=()):
    """functions: {name: ctypes function} PyOpenGL calls; platform: 'osmesa'
    or 'glx'; allowed: basenames of GL-family libraries that may be mapped
    from elsewhere (each is reported)."""
    import OpenGL
    from OpenGL import GL
    check(OpenGL.__version__ == args.pyopengl,
          "PyOpenGL %s imported (from %s), expected %s" % (OpenGL.__version__, OpenGL.__file__, args.pyopengl))
    print("PyOpenGL %s from %s" % (OpenGL.__version__, os.path.dirname(OpenGL.__file__)))
    version = GL.glGetString(GL.GL_VERSION) or b""
    check(b"ilumina" in version, "GL_VERSION is ilumina's: %r" % version)
    own = os.path.realpath(os.path.join(args.libdir, "libOSMesa.so.8" if platform == "osmesa" else "libGL.so.1"))
    for name, fn in functions.items():
        where = file_of(ctypes.cast(fn, ctypes.c_void_p).value)
        check(where == own, "%s is %s's, expected %s" % (name, where, own))
    ours = set(os.path.realpath(os.path.join(args.libdir, name)) for name in ("libGL.so.1", "libOSMesa.so.8"))
    foreign = set()
    for _, _, path in mappings():
        if GL_FAMILY.search(os.path.basename(path)) and os.path.realpath(path) not in ours:
            foreign.add(path)
    for path in sorted(foreign):
        ok = any(os.path.basename(path).startswith(a + ".so") for a in allowed)
        print("also mapped: %s%s" % (path, " (allowed)" if ok else ""))
        check(ok, "%s is mapped beside ilumina" % path)


def unimplemented(check):
    """glCreateShader (GL 2.0) is not ilumina's: PyOpenGL finds no such
    function, or it is exported as a stub that records GL_INVALID_OPERATION,
    which PyOpenGL raises; either way the context goes on working."""
    from OpenGL import GL, error
    try:
        GL.glCreateShader(GL.GL_VERTEX_SHADER)
        check(False, "glCreateShader raised nothing")
    except error.NullFunctionError:
        check(not GL.glCreateShader, "NullFunctionError from a function PyOpenGL reports present")
    except GL.GLError as e:
        check(e.err == GL.GL_INVALID_OPERATION, "glCreateShader's error is %r, expected GL_INVALID_OPERATION" % e.err)
    check(GL.glGetError() == GL.GL_NO_ERROR, "the error was reported once")


def errors_raised(check):
    """An invalid call raises GLError from that call, with the spec's
    error, and leaves nothing behind. PyOpenGL 4 finds glDebugMessageCallback
    and checks errors through GL_KHR_debug's callback instead of glGetError;
    ilumina implements it, so 4.x must be in its debug-output mode and the
    error must arrive through the callback at once."""
    import OpenGL
    from OpenGL import GL
    if int(OpenGL.__version__.split(".")[0]) >= 4:
        from OpenGL import dispatch
        mode = dispatch.error_checking_mode()
        check(mode == "debug-output", "PyOpenGL 4 checks errors by %r, expected debug-output" % mode)
        check(GL.glIsEnabled(GL.GL_DEBUG_OUTPUT), "GL_DEBUG_OUTPUT is on")
    try:
        GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 100.0)
        check(False, "GL_INVALID_VALUE not raised")
    except GL.GLError as e:
        check(e.err == GL.GL_INVALID_VALUE, "error %r" % e.err)
        name = getattr(e.baseOperation, "__name__", repr(e.baseOperation))
        check(name == "glLightf", "raised from %s" % name)
    check(GL.glGetError() == GL.GL_NO_ERROR, "the error was reported once")

"""PyOpenGL's osmesa platform on ilumina, unmodified.

Run as: PYOPENGL_PLATFORM=osmesa ilumina-run python3 this.py --pyopengl
VERSION --libdir <build>/lib, with Debian's python3 (PyOpenGL 3.1.6) or
.venv-pyopengl4's (PyPI's 4.x). PyOpenGL loads libOSMesa by name
(libOSMesa.so first) and takes every gl* symbol from it; 4.x falls back to
OSMesaGetProcAddress for a name the library does not export. 3.1.6
calls glGetError after each call; 4.x uses GL_KHR_debug's callback. Exits 77 (skipped) without PyOpenGL.
"""
import sys

import pyopengl_check

args = pyopengl_check.parse()
try:
    from OpenGL import GL, arrays, osmesa
    from OpenGL.platform import PLATFORM
except ImportError:
    print("PyOpenGL is not installed: skipped")
    sys.exit(77)

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("check failed:", what)


ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 16, 0, 0, None)
check(bool(ctx), "context")
buf = arrays.GLubyteArray.zeros((4, 4, 4))
check(osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 4, 4), "make current")
check(bool(osmesa.OSMesaGetCurrentContext()), "a current context is reported")
pyopengl_check.ilumina_loaded(check, args, "osmesa", {
    "glGetString": PLATFORM.GL.glGetString,
    "OSMesaGetCurrentContext": PLATFORM.GL.OSMesaGetCurrentContext})

pyopengl_check.unimplemented(check)

# the default light and material, normal facing the light:
# 0.2 * 0.2 (scene ambient) + 0.8 (diffuse) = 0.84
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glNormal3f(0, 0, 1)
GL.glRasterPos3f(0, 0, 0)
c = [float(x) for x in GL.glGetFloatv(GL.GL_CURRENT_RASTER_COLOR)]
check(all(abs(a - b) < 1e-6 for a, b in zip(c, [0.84, 0.84, 0.84, 1.0])), "lit colour %r" % c)

GL.glClearColor(1, 0.5, 0, 1)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
check(list(buf[3][3]) == [255, 128, 0, 255], "cleared pixel %r" % list(buf[3][3]))

# errors surface as PyOpenGL exceptions, raised from the call: 3.1.6
# reads glGetError, 4.x GL_KHR_debug's callback
pyopengl_check.errors_raised(check)

osmesa.OSMesaDestroyContext(ctx)

# MuJoCo's and dm_control's context (python/mujoco/osmesa/__init__.py): a
# zeroed height x width x 4 float array made current with GL_FLOAT, then
# released with OSMesaMakeCurrent(None, None, GL_FLOAT, 0, 0)
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
check(bool(ctx), "MuJoCo's context")
fbuf = arrays.GLfloatArray.zeros((4, 8, 4))
check(osmesa.OSMesaMakeCurrent(ctx, fbuf, GL.GL_FLOAT, 8, 4), "a GL_FLOAT buffer made current")
GL.glClearColor(0.5, 0.25, 0.125, 1)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
GL.glFinish()
check([float(x) for x in fbuf[3][7]] == [0.5, 0.25, 0.125, 1.0], "float pixel %r" % list(fbuf[3][7]))
check(osmesa.OSMesaMakeCurrent(None, None, GL.GL_FLOAT, 0, 0), "released")
check(not osmesa.OSMesaGetCurrentContext(), "no context current after the release")
osmesa.OSMesaDestroyContext(ctx)
print("test_pyopengl_osmesa: %d failed" % failures)
sys.exit(1 if failures else 0)

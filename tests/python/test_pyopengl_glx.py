"""PyOpenGL's GLX platform (the default on X11) on ilumina, unmodified.

Run as: ilumina-run python3 this.py --pyopengl VERSION --libdir <build>/lib,
under an X server (tests/glx/xvfb.sh), with Debian's python3 (PyOpenGL
3.1.6) or .venv-pyopengl4's (PyPI's 4.x). 3.1.6 loads libGL.so; 4.x loads
libOpenGL.so for gl* and libGLX.so for glX* (unversioned names first), and
probes libEGL for a current context before GLX; ilumina-run makes each GL
and GLX name ilumina, and leaves EGL to the system (its loader is allowed
here, no EGL driver is). The window comes from freeglut through PyOpenGL's
GLUT module. The pixels are read back with glReadPixels and from the X
server. Exits 77 (skipped) without PyOpenGL.
"""
import ctypes
import sys

import pyopengl_check

args = pyopengl_check.parse()
try:
    from OpenGL import GL, GLUT, GLX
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


W, H = 32, 24


class XImage(ctypes.Structure):
    # the leading fields of Xlib's XImage, enough to decode a pixel
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.c_void_p), ("byte_order", ctypes.c_int),
                ("bitmap_unit", ctypes.c_int), ("bitmap_bit_order", ctypes.c_int),
                ("bitmap_pad", ctypes.c_int), ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int), ("red_mask", ctypes.c_ulong),
                ("green_mask", ctypes.c_ulong), ("blue_mask", ctypes.c_ulong)]


def shown(x, y_gl):
    """The RGB the X server holds for the window at GL pixel (x, y_gl), read
    on the connection ilumina presents on, so that its images come first."""
    xlib = ctypes.CDLL("libX11.so.6")
    xlib.XGetImage.restype = ctypes.POINTER(XImage)
    xlib.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                               ctypes.c_uint, ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    xlib.XGetPixel.restype = ctypes.c_ulong
    xlib.XGetPixel.argtypes = [ctypes.POINTER(XImage), ctypes.c_int, ctypes.c_int]
    xlib.XDestroyImage.argtypes = [ctypes.POINTER(XImage)]
    dpy = ctypes.cast(GLX.glXGetCurrentDisplay(), ctypes.c_void_p).value
    window = int(GLX.glXGetCurrentDrawable())
    if not dpy or not window:
        return None
    img = xlib.XGetImage(dpy, window, x, H - 1 - y_gl, 1, 1, ~0 & 0xffffffffffffffff, 2)  # ZPixmap
    if not img:
        return None
    pixel = xlib.XGetPixel(img, 0, 0)
    rgb = []
    for mask in (img.contents.red_mask, img.contents.green_mask, img.contents.blue_mask):
        shift = (mask & -mask).bit_length() - 1
        rgb.append((pixel & mask) >> shift)
    xlib.XDestroyImage(img)
    return tuple(rgb)


GLUT.glutInit([b"test_pyopengl_glx"])
GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
GLUT.glutInitWindowPosition(0, 0)
GLUT.glutInitWindowSize(W, H)
GLUT.glutCreateWindow(b"pyopengl")

renderer = GL.glGetString(GL.GL_RENDERER) or b""
check(renderer.startswith(b"ilumina"), "GL_RENDERER is ilumina's: %r" % renderer)
check(bool(GLX.glXGetCurrentContext()), "a current GLX context")
four = int(args.pyopengl.split(".")[0]) >= 4
if four:
    # 4.x asks EGL first, then GLX; the context must be found through GLX
    check(bool(PLATFORM.GetCurrentContext()), "PyOpenGL finds the current context")
    check(PLATFORM._active_api == "glx", "PyOpenGL's context API is %r, expected 'glx'" % PLATFORM._active_api)
pyopengl_check.ilumina_loaded(check, args, "glx", {
    "glGetString": PLATFORM.GL.glGetString,
    "glXGetCurrentContext": PLATFORM.GLX.glXGetCurrentContext,
    "glXGetProcAddressARB": PLATFORM.glXGetProcAddressARB,
}, allowed=("libEGL", "libGLdispatch") if four else ())
pyopengl_check.unimplemented(check)
pyopengl_check.errors_raised(check)
check(GL.glGetBooleanv(GL.GL_DOUBLEBUFFER), "GLUT_DOUBLE gives a double-buffered context")

# the upper half keeps the clear colour; on the lower half, a directional
# light on a diffuse quad: the colour is the spec's sum
GL.glClearColor(1.0, 0.6, 0.2, 1)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0, 0, 1, 0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.5, 0.25, 1.0, 1))
GL.glBegin(GL.GL_QUADS)
GL.glNormal3f(0, 0.6, 0.8)  # N.L = 0.8
for x, y in ((-1, -1), (1, -1), (1, 0), (-1, 0)):
    GL.glVertex2f(x, y)
GL.glEnd()
GLUT.glutSwapBuffers()
GL.glReadBuffer(GL.GL_FRONT)
lit = (round(0.5 * 0.8 * 255), round(0.25 * 0.8 * 255), round(1.0 * 0.8 * 255))
clear = (255, round(0.6 * 255), round(0.2 * 255))
for (x, y), want in (((16, 6), lit), ((16, 18), clear), ((0, 0), lit), ((W - 1, H - 1), clear)):
    px = tuple(bytearray(GL.glReadPixels(x, y, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)))
    check(px == want, "glReadPixels at (%d, %d): %r, expected %r" % (x, y, px, want))
    on_screen = shown(x, y)
    check(on_screen == want, "the window shows %r at GL (%d, %d), expected %r" % (on_screen, x, y, want))
check(GL.glGetError() == GL.GL_NO_ERROR, "no error")

print("test_pyopengl_glx: %d failed" % failures)
sys.exit(1 if failures else 0)

"""PyOpenGL's GLX platform (the default on X11) on ilumina, unmodified.

Run as: ilumina-run python3 this.py, under an X server (tests/glx/xvfb.sh).
PyOpenGL loads libOpenGL.so.0 and libGLX.so.0 (or libGL.so.1) by name;
ilumina-run makes each of them ilumina. The window comes from freeglut
through PyOpenGL's GLUT module. Exits 77 (skipped) without PyOpenGL.
"""
import sys

try:
    from OpenGL import GL, GLUT, GLX
except ImportError:
    print("PyOpenGL is not installed: skipped")
    sys.exit(77)

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("check failed:", what)


GLUT.glutInit([b"test_pyopengl_glx"])
GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
GLUT.glutInitWindowPosition(0, 0)
GLUT.glutInitWindowSize(32, 24)
GLUT.glutCreateWindow(b"pyopengl")

renderer = GL.glGetString(GL.GL_RENDERER)
check(renderer.startswith(b"ilumina"), "GL_RENDERER is ilumina's: %r" % renderer)
check(bool(GLX.glXGetCurrentContext()), "a current GLX context")
check(GL.glGetBooleanv(GL.GL_DOUBLEBUFFER), "GLUT_DOUBLE gives a double-buffered context")

# a directional light on a diffuse quad: the colour is the spec's sum
GL.glClearColor(0, 0, 0, 1)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0, 0, 1, 0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.5, 0.25, 1.0, 1))
GL.glBegin(GL.GL_QUADS)
GL.glNormal3f(0, 0.6, 0.8)  # N.L = 0.8
for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
    GL.glVertex2f(x, y)
GL.glEnd()
GLUT.glutSwapBuffers()
GL.glReadBuffer(GL.GL_FRONT)
px = GL.glReadPixels(16, 12, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
want = (round(0.5 * 0.8 * 255), round(0.25 * 0.8 * 255), round(1.0 * 0.8 * 255))
check(tuple(bytearray(px)) == want, "lit colour %r, expected %r" % (tuple(bytearray(px)), want))
check(GL.glGetError() == GL.GL_NO_ERROR, "no error")

print("test_pyopengl_glx: %d failed" % failures)
sys.exit(1 if failures else 0)

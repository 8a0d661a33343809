"""The chapters of the interactive lesson, in the order of the lesson in
shared/seed ("Iluminacion y sombreado en OpenGL").

Each chapter has a scene, drawn by its draw(gl, p) function through a
Recorder: every GL call the scene makes is made, and also written down as
the C call it is, so the page shows exactly the calls behind the image.
Geometry comes from display lists compiled once (draw_sphere, draw_floor);
their C source is SHAPES_SOURCE.

A parameter is (name, kind, default, low, high, step) for a slider, or
(name, "toggle", default) for a checkbox, or (name, "choice", default,
[values]) for a menu; its labels are in LABELS.
"""
import math

from OpenGL import GL

W = H = 512


# ---- recording the calls ----

def c_value(v):
    name = getattr(v, "name", None)
    if name:  # a PyOpenGL enum constant
        return name
    if isinstance(v, bool):
        return "GL_TRUE" if v else "GL_FALSE"
    if isinstance(v, float):
        s = ("%.4f" % v).rstrip("0")
        s = "0." if s in ("-0.", "") else s
        return s + "0f" if s.endswith(".") else s + "f"
    if isinstance(v, (list, tuple)):
        return "(GLfloat[]){" + ", ".join(c_value(float(x))[:-1] for x in v) + "}"
    return str(v)


class Bits(int):
    """A bitfield argument, written as its names."""

    def __new__(cls, *constants):
        b = int.__new__(cls, sum(int(c) for c in constants))
        b.name = " | ".join(c.name for c in constants)
        return b


class Recorder:
    """gl.glLightfv(...) calls GL.glLightfv(...) and records the C call."""

    def __init__(self):
        self.lines = []

    def comment(self, text):
        self.lines.append("/* %s */" % text)

    def blank(self):
        self.lines.append("")

    def __getattr__(self, name):
        fn = getattr(GL, name)

        def call(*args):
            text = ", ".join(c_value(a) for a in args)
            if name == "glClipPlane":  # its equation is GLdouble
                text = text.replace("(GLfloat[])", "(GLdouble[])")
            self.lines.append("%s(%s);" % (name, text))
            return fn(*args)
        return call

    def code(self):
        return "\n".join(self.lines)


# ---- geometry: compiled once, shown as source ----

SHAPES_SOURCE = """/* A unit sphere of quad strips, each vertex with its normal. */
void draw_sphere(int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            glNormal3d(cos(t1) * cos(p), sin(t1), -cos(t1) * sin(p));
            glVertex3d(cos(t1) * cos(p), sin(t1), -cos(t1) * sin(p));
            glNormal3d(cos(t0) * cos(p), sin(t0), -cos(t0) * sin(p));
            glVertex3d(cos(t0) * cos(p), sin(t0), -cos(t0) * sin(p));
        }
        glEnd();
    }
}

/* The floor y = 0 over [-4, 4]^2, in 48 x 48 quads: lighting is per
 * vertex, so a pool of light needs vertices to land on. */
void draw_floor(void)
{
    glNormal3f(0, 1, 0);
    for (int i = 0; i < 48; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 48; j++) {
            glVertex3d(-4 + 8.0 * j / 48, 0, -4 + 8.0 * (i + 1) / 48);
            glVertex3d(-4 + 8.0 * j / 48, 0, -4 + 8.0 * i / 48);
        }
        glEnd();
    }
}

/* A backdrop of unlit squares, to see through what is transparent. */
void draw_checker(void)
{
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            float v = (i + j) % 2 ? 0.85f : 0.35f;
            glColor3f(v, v, v);
            glVertex3f(-4 + i, -4 + j, -3); glVertex3f(-3 + i, -4 + j, -3);
            glVertex3f(-3 + i, -3 + j, -3); glVertex3f(-4 + i, -3 + j, -3);
        }
    glEnd();
}"""

_lists = {}


def _sphere(slices, stacks):
    for i in range(stacks):
        t0 = math.pi * i / stacks - math.pi / 2
        t1 = math.pi * (i + 1) / stacks - math.pi / 2
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), -math.cos(t) * math.sin(p)
                GL.glNormal3d(x, y, z)
                GL.glVertex3d(x, y, z)
        GL.glEnd()


def _floor():
    GL.glNormal3f(0, 1, 0)
    for i in range(48):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(49):
            GL.glVertex3d(-4 + 8.0 * j / 48, 0, -4 + 8.0 * (i + 1) / 48)
            GL.glVertex3d(-4 + 8.0 * j / 48, 0, -4 + 8.0 * i / 48)
        GL.glEnd()


def _checker():
    GL.glBegin(GL.GL_QUADS)
    for i in range(8):
        for j in range(8):
            v = 0.85 if (i + j) % 2 else 0.35
            GL.glColor3f(v, v, v)
            GL.glVertex3f(-4 + i, -4 + j, -3)
            GL.glVertex3f(-3 + i, -4 + j, -3)
            GL.glVertex3f(-3 + i, -3 + j, -3)
            GL.glVertex3f(-4 + i, -3 + j, -3)
    GL.glEnd()


def shape(gl, name, *args):
    """glCallList of a shape, compiled on first use; recorded as the call
    that would draw it directly."""
    key = (name,) + args
    if key not in _lists:
        n = GL.glGenLists(1)
        GL.glNewList(n, GL.GL_COMPILE)
        {"sphere": _sphere, "floor": _floor, "checker": _checker}[name](*args)
        GL.glEndList()
        _lists[key] = n
    gl.lines.append("draw_%s(%s);" % (name, ", ".join(str(a) for a in args)))
    GL.glCallList(_lists[key])


# ---- the scenes ----

def camera(gl, floor=False):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(GL.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 3.0, 20.0)
    gl.glMatrixMode(GL.GL_MODELVIEW)
    gl.glLoadIdentity()
    if floor:
        gl.glTranslatef(0.0, -1.0, -7.0)
        gl.glRotatef(35.0, 1.0, 0.0, 0.0)
    else:
        gl.glTranslatef(0.0, 0.0, -6.0)


def start(gl, floor=False):
    gl.glClearColor(0.08, 0.08, 0.12, 1.0)
    gl.glClear(Bits(GL.GL_COLOR_BUFFER_BIT, GL.GL_DEPTH_BUFFER_BIT))
    gl.glEnable(GL.GL_DEPTH_TEST)
    camera(gl, floor)


def lit_start(gl, position=(1.0, 1.0, 2.0, 0.0), floor=False):
    """start, with lighting and GL_LIGHT0 on at position."""
    start(gl, floor)
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, list(position))


def rgb(p, prefix):
    return [p[prefix + "_r"], p[prefix + "_g"], p[prefix + "_b"], 1.0]


def ch_enable(gl, p):
    start(gl)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [2.0, 2.0, 3.0, 0.0])
    gl.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, [-3.0, -1.0, 2.0, 0.0])
    gl.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, [0.2, 0.4, 1.0, 1.0])
    gl.glColor3f(0.9, 0.6, 0.2)
    for cap, on in ((GL.GL_LIGHTING, p["lighting"]), (GL.GL_LIGHT0, p["light0"]), (GL.GL_LIGHT1, p["light1"])):
        (gl.glEnable if on else gl.glDisable)(cap)
    for cap in (GL.GL_LIGHTING, GL.GL_LIGHT0, GL.GL_LIGHT1):
        gl.comment("glIsEnabled(%s) is %s" % (cap.name, "GL_TRUE" if GL.glIsEnabled(cap) else "GL_FALSE"))
    shape(gl, "sphere", 48, 24)


def ch_reflectivity(gl, p):
    lit_start(gl)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, rgb(p, "light"))
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, rgb(p, "refl"))
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    shape(gl, "sphere", 48, 24)


def ch_emission(gl, p):
    start(gl)
    gl.glEnable(GL.GL_LIGHTING)
    (gl.glEnable if p["light0"] else gl.glDisable)(GL.GL_LIGHT0)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    g = p["global"]
    gl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [g, g, g, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, [0.6, 0.6, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.6, 0.6, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_EMISSION, rgb(p, "emission"))
    shape(gl, "sphere", 48, 24)


def ch_ads(gl, p):
    start(gl)
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [2.0, 2.0, 2.0, 1.0])
    a, d, s = p["ambient"], p["diffuse"], p["specular"]
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, [a, a, a, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [d, d, d, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, [s, s, s, 1.0])
    if p["local_viewer"]:
        gl.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, [0.3, 0.5, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.3, 0.5, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, p["shininess"])
    shape(gl, "sphere", 64, 32)


def ch_dot(gl, p):
    start(gl)
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    az, el = math.radians(p["azimuth"]), math.radians(p["elevation"])
    d = [round(math.cos(el) * math.sin(az), 4), round(math.sin(el), 4), round(math.cos(el) * math.cos(az), 4), 0.0]
    gl.comment("w = 0: a directional light; VP is the unit vector towards it")
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, d)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 0.85, 0.4, 1.0])
    shape(gl, "sphere", 48, 24)


def light_marker(gl, x, y, z):
    """A small unlit ball where the light is."""
    gl.glDisable(GL.GL_LIGHTING)
    gl.glColor3f(1.0, 1.0, 0.6)
    gl.glPushMatrix()
    gl.glTranslatef(x, y, z)
    gl.glScalef(0.08, 0.08, 0.08)
    shape(gl, "sphere", 12, 6)
    gl.glPopMatrix()


def ch_attenuation(gl, p):
    start(gl, floor=True)
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, p["height"], 0.0, 1.0])
    gl.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, p["constant"])
    gl.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, p["linear"])
    gl.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, p["quadratic"])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.9, 0.9, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [0.3, 0.3, 0.3, 1.0])
    gl.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20.0)
    shape(gl, "floor")
    light_marker(gl, 0.0, p["height"], 0.0)


def ch_spot(gl, p):
    start(gl, floor=True)
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, 3.0, 0.0, 1.0])
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, [p["tilt"], -1.0, 0.0])
    gl.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 180.0 if p["no_cone"] else p["cutoff"])
    gl.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, p["exponent"])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 0.95, 0.8, 1.0])
    shape(gl, "floor")
    light_marker(gl, 0.0, 3.0, 0.0)


def ch_alpha(gl, p):
    start(gl)
    shape(gl, "checker")
    gl.glEnable(GL.GL_LIGHTING)
    gl.glEnable(GL.GL_LIGHT0)
    gl.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    gl.comment("the lit alpha is the material's diffuse alpha")
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.2, 0.7, 0.3, p["alpha"]])
    gl.comment("only the near side, so that each pixel is blended once")
    gl.glEnable(GL.GL_CULL_FACE)
    if p["blend"]:
        gl.glEnable(GL.GL_BLEND)
        gl.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    shape(gl, "sphere", 48, 24)


def ch_normal(gl, p):
    lit_start(gl)
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.8, 0.3, 0.3, 1.0])
    mode = p["fix"]
    if mode == "GL_NORMALIZE":
        gl.glEnable(GL.GL_NORMALIZE)
    elif mode == "GL_RESCALE_NORMAL":
        gl.glEnable(GL.GL_RESCALE_NORMAL)
    s = p["scale"]
    gl.glScalef(s, s, s)
    shape(gl, "sphere", 48, 24)


def ch_shade(gl, p):
    lit_start(gl)
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.4, 0.6, 0.9, 1.0])
    gl.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 30.0)
    gl.glShadeModel(GL.GL_FLAT if p["model"] == "GL_FLAT" else GL.GL_SMOOTH)
    n = int(p["slices"])
    shape(gl, "sphere", n, max(3, n // 2))


def ch_faces(gl, p):
    lit_start(gl)
    face = {"GL_FRONT": GL.GL_FRONT, "GL_BACK": GL.GL_BACK, "GL_FRONT_AND_BACK": GL.GL_FRONT_AND_BACK}[p["face"]]
    gl.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialfv(face, GL.GL_DIFFUSE, rgb(p, "mat"))
    gl.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if p["two_side"] else GL.GL_FALSE)
    gl.glRotatef(40.0, 1.0, 0.6, 0.0)
    gl.comment("cut away a cap (keep z <= 0.3, turned with the sphere), to see the inside: its back faces")
    gl.glClipPlane(GL.GL_CLIP_PLANE0, [0.0, 0.0, -1.0, 0.3])
    gl.glEnable(GL.GL_CLIP_PLANE0)
    shape(gl, "sphere", 48, 24)


def slider(name, default, low, high, step):
    return (name, "slider", default, low, high, step)


def color_sliders(prefix, r, g, b):
    return [slider(prefix + "_r", r, 0, 1, 0.01), slider(prefix + "_g", g, 0, 1, 0.01), slider(prefix + "_b", b, 0, 1, 0.01)]


CHAPTERS = [
    {"id": "enable", "draw": ch_enable, "params": [
        ("lighting", "toggle", True), ("light0", "toggle", True), ("light1", "toggle", False)]},
    {"id": "reflectivity", "draw": ch_reflectivity,
     "params": color_sliders("refl", 0.9, 0.5, 0.2) + color_sliders("light", 1.0, 1.0, 1.0)},
    {"id": "emission", "draw": ch_emission,
     "params": color_sliders("emission", 0.3, 0.0, 0.0) + [slider("global", 0.2, 0, 1, 0.01), ("light0", "toggle", True)]},
    {"id": "ads", "draw": ch_ads, "params": [
        slider("ambient", 0.2, 0, 1, 0.01), slider("diffuse", 0.8, 0, 1, 0.01), slider("specular", 1.0, 0, 1, 0.01),
        slider("shininess", 30, 0, 128, 1), ("local_viewer", "toggle", False)]},
    {"id": "dot", "draw": ch_dot, "params": [slider("azimuth", 30, -180, 180, 1), slider("elevation", 20, -90, 90, 1)]},
    {"id": "attenuation", "draw": ch_attenuation, "params": [
        slider("constant", 1.0, 0, 2, 0.01), slider("linear", 0.3, 0, 2, 0.01), slider("quadratic", 0.1, 0, 1, 0.01),
        slider("height", 1.5, 0.2, 4, 0.05)]},
    {"id": "spot", "draw": ch_spot, "params": [
        slider("cutoff", 30, 0, 90, 1), slider("exponent", 10, 0, 128, 1), slider("tilt", 0.0, -1, 1, 0.05),
        ("no_cone", "toggle", False)]},
    {"id": "alpha", "draw": ch_alpha, "params": [slider("alpha", 0.5, 0, 1, 0.01), ("blend", "toggle", True)]},
    {"id": "normal", "draw": ch_normal, "params": [
        slider("scale", 0.5, 0.2, 2.0, 0.05), ("fix", "choice", "none", ["none", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])]},
    {"id": "shade", "draw": ch_shade, "params": [
        ("model", "choice", "GL_SMOOTH", ["GL_SMOOTH", "GL_FLAT"]), slider("slices", 12, 4, 64, 1)]},
    {"id": "faces", "draw": ch_faces, "params": [
        ("two_side", "toggle", True), ("face", "choice", "GL_BACK", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])]
        + color_sliders("mat", 1.0, 0.3, 0.2)},
]
BY_ID = {c["id"]: c for c in CHAPTERS}


class BadRequest(Exception):
    pass


def parse_params(chapter, query):
    """The chapter's parameters from a query (dict of strings): defaults
    for those missing, BadRequest for an unknown or out-of-range one."""
    known = {q[0]: q for q in chapter["params"]}
    for name in query:
        if name not in known:
            raise BadRequest("chapter %r has no parameter %r" % (chapter["id"], name))
    p = {}
    for q in chapter["params"]:
        name, kind, default = q[0], q[1], q[2]
        if name not in query:
            p[name] = float(default) if kind == "slider" else default
            continue
        text = query[name]
        if kind == "toggle":
            if text not in ("0", "1", "true", "false"):
                raise BadRequest("%s must be 0 or 1, not %r" % (name, text))
            p[name] = text in ("1", "true")
        elif kind == "choice":
            if text not in q[3]:
                raise BadRequest("%s must be one of %s, not %r" % (name, ", ".join(q[3]), text))
            p[name] = text
        else:
            try:
                v = float(text)
            except ValueError:
                raise BadRequest("%s must be a number, not %r" % (name, text))
            if not (q[3] <= v <= q[4]):  # NaN fails too
                raise BadRequest("%s must be between %g and %g, not %s" % (name, q[3], q[4], text))
            p[name] = v
    return p

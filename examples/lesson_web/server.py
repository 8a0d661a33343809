"""The interactive lesson's server: a local web page, each image drawn by
ilumina through its OSMesa drop-in (PyOpenGL's osmesa platform).

    PYOPENGL_PLATFORM=osmesa LD_LIBRARY_PATH=build/lib python3 server.py [--port 8000]
    ... server.py --bench 20     the cost of a slider's change in each chapter

(tools/lesson.sh builds ilumina and runs this.) The page asks:
    GET /api/chapters?lang=en|es     the chapters, their texts and parameters
    GET /api/render?chapter=ID&...   {"png": base64, "code": the GL calls, "ms": time}
    GET /api/explain?chapter=ID&x=X&y=Y&...   the inspector's breakdown of image pixel (X, Y)
A bad request gets status 400 and {"error": "..."}; the server stays up.
"""
import argparse
import base64
import ctypes
import json
import os
import struct
import sys
import threading
import time
import traceback
import urllib.parse
import zlib
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
from OpenGL import GL, osmesa  # noqa: E402

import chapters  # noqa: E402
import texts  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
STATIC = os.path.join(HERE, "static")
W, H = chapters.W, chapters.H


class Renderer:
    """One OSMesa context, used by one request at a time."""

    def __init__(self):
        self.lock = threading.Lock()
        lib = self.lib = ctypes.CDLL("libOSMesa.so.8")  # the library PyOpenGL loaded: the same handle
        lib.OSMesaCreateContextExt.restype = ctypes.c_void_p
        lib.OSMesaCreateContextExt.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
        lib.ilumina_explain_json.restype = ctypes.c_char_p
        lib.ilumina_explain_text.restype = ctypes.c_char_p
        lib.ilumina_explain_pixel.argtypes = [ctypes.c_int, ctypes.c_int]
        self.buf = (ctypes.c_ubyte * (W * H * 4))()
        self.ctx = lib.OSMesaCreateContextExt(int(osmesa.OSMESA_RGBA), 24, 0, 0, None)
        if not self.ctx or not self.acquire():
            raise RuntimeError("cannot make an OSMesa context")
        version = GL.glGetString(GL.GL_VERSION).decode()
        if "ilumina" not in version:
            raise RuntimeError("this is not ilumina's libOSMesa (GL_VERSION %r): set LD_LIBRARY_PATH" % version)
        self.version = version
        self.release()

    def acquire(self):
        return self.lib.OSMesaMakeCurrent(self.ctx, self.buf, int(GL.GL_UNSIGNED_BYTE), W, H)

    def release(self):
        """A context is current on one thread at a time: requests come on many."""
        self.lib.OSMesaMakeCurrent(None, None, 0, 0, 0)

    def render(self, chapter, params, pixel=None):
        with self.lock:
            self.acquire()
            GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)  # every scene starts from GL's defaults
            if pixel:
                self.lib.ilumina_explain_pixel(pixel[0], pixel[1])
            gl = chapters.Recorder()
            try:
                chapter["draw"](gl, params)
                GL.glFinish()
                explanation = None
                if pixel:
                    explanation = (json.loads(self.lib.ilumina_explain_json().decode()),
                                   self.lib.ilumina_explain_text().decode())
            finally:
                self.lib.ilumina_explain_off()
                GL.glPopAttrib()
                rgba = bytes(self.buf)
                self.release()
        return rgba, gl.code(), explanation


def png(rgba):
    """RGBA rows, bottom row first (OSMesa's), as a PNG file."""
    row = W * 4
    raw = b"".join(b"\0" + rgba[(H - 1 - y) * row:(H - y) * row] for y in range(H))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 1)) + chunk(b"IEND", b""))


def chapter_list(lang):
    out = []
    for c in chapters.CHAPTERS:
        title, body, spec = texts.CHAPTERS[c["id"]][lang]
        params = []
        for q in c["params"]:
            d = {"name": q[0], "kind": q[1], "default": q[2], "label": texts.LABELS[lang][q[0]]}
            if q[1] == "slider":
                d.update(low=q[3], high=q[4], step=q[5])
            elif q[1] == "choice":
                d["values"] = q[3]
            params.append(d)
        out.append({"id": c["id"], "title": title, "body": body, "spec": spec[lang] if spec else None,
                    "params": params})
    return {"chapters": out, "ui": texts.UI[lang], "shapes": chapters.SHAPES_SOURCE}


class Handler(BaseHTTPRequestHandler):
    renderer = None
    server_version = "ilumina-lesson"

    def log_message(self, fmt, *args):
        if os.environ.get("LESSON_LOG"):
            sys.stderr.write("%s %s\n" % (self.address_string(), fmt % args))

    def send(self, status, body, kind="application/json"):
        if isinstance(body, (dict, list)):
            body = json.dumps(body).encode()
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def do_POST(self):
        self.send(405, {"error": "only GET requests are served"})

    do_PUT = do_DELETE = do_POST

    def do_GET(self):
        try:
            self.route()
        except chapters.BadRequest as e:
            self.send(400, {"error": str(e)})
        except BrokenPipeError:
            pass
        except Exception as e:  # the server stays up, and says what went wrong
            traceback.print_exc()
            self.send(500, {"error": "internal error: %s" % e})

    def route(self):
        url = urllib.parse.urlsplit(self.path)
        query = dict(urllib.parse.parse_qsl(url.query, keep_blank_values=True))
        if url.path in ("/", "/index.html"):
            return self.static("index.html")
        if url.path.startswith("/static/"):
            return self.static(url.path[len("/static/"):])
        if url.path == "/api/chapters":
            lang = query.get("lang", "en")
            if lang not in texts.UI:
                raise chapters.BadRequest("lang must be en or es, not %r" % lang)
            return self.send(200, chapter_list(lang))
        if url.path in ("/api/render", "/api/explain"):
            name = query.pop("chapter", None)
            if name not in chapters.BY_ID:
                raise chapters.BadRequest("unknown chapter %r (there are: %s)" % (name, ", ".join(chapters.BY_ID)))
            pixel = None
            if url.path == "/api/explain":
                try:
                    x, y = int(query.pop("x", "")), int(query.pop("y", ""))
                except ValueError:
                    raise chapters.BadRequest("x and y must be integers")
                if not (0 <= x < W and 0 <= y < H):
                    raise chapters.BadRequest("pixel (%d, %d) is outside the %dx%d image" % (x, y, W, H))
                pixel = (x, H - 1 - y)  # image rows go down, GL's window y up
            chapter = chapters.BY_ID[name]
            params = chapters.parse_params(chapter, query)
            t0 = time.perf_counter()
            rgba, code, explanation = self.renderer.render(chapter, params, pixel)
            image = base64.b64encode(png(rgba)).decode()
            ms = (time.perf_counter() - t0) * 1000.0  # drawing, reading and encoding: all but the network
            body = {"png": image, "code": code, "ms": round(ms, 1)}
            if explanation:
                body["explanation"], body["text"] = explanation
            return self.send(200, body)
        self.send(404, {"error": "no such page: %s" % url.path})

    def static(self, name):
        path = os.path.normpath(os.path.join(STATIC, name))
        if not path.startswith(STATIC + os.sep) or not os.path.isfile(path):
            return self.send(404, {"error": "no such file: %s" % name})
        kind = {"html": "text/html; charset=utf-8", "js": "text/javascript; charset=utf-8",
                "css": "text/css; charset=utf-8", "png": "image/png"}.get(name.rsplit(".", 1)[-1], "text/plain")
        with open(path, "rb") as f:
            self.send(200, f.read(), kind)


def bench(renderer, rounds):
    """What a slider's change costs in each chapter: its first parameter
    moved between two values, each image drawn, read and encoded as the
    server does it (all but the network); the median and the worst; and
    the median of the same with the centre pixel explained (a click)."""
    print("%d x %d, %d changes per chapter, on %s" % (W, H, rounds, renderer.version))
    print("%-14s %10s %10s %12s" % ("chapter", "median_ms", "max_ms", "explain_ms"))
    for chapter in chapters.CHAPTERS:
        first = chapter["params"][0]
        values = ([first[3], first[4]] if first[1] == "slider" else [True, False] if first[1] == "toggle"
                  else first[3][:2])
        times, explain = [], []
        for i in range(rounds + 1):
            params = chapters.parse_params(chapter, {})
            params[first[0]] = values[i % 2]
            t0 = time.perf_counter()
            rgba, code, _ = renderer.render(chapter, params)
            png(rgba)
            if i:  # the first draw compiles the shapes' lists
                times.append((time.perf_counter() - t0) * 1000.0)
            t0 = time.perf_counter()
            rgba, code, _ = renderer.render(chapter, params, (W // 2, H // 2))
            png(rgba)
            explain.append((time.perf_counter() - t0) * 1000.0)
        times.sort()
        explain.sort()
        print("%-14s %10.1f %10.1f %12.1f" % (chapter["id"], times[len(times) // 2], times[-1],
                                             explain[len(explain) // 2]))


def main():
    parser = argparse.ArgumentParser(description="The interactive lighting lesson, drawn by ilumina.")
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--bench", type=int, metavar="N", help="time N slider changes per chapter, then exit")
    args = parser.parse_args()
    Handler.renderer = Renderer()
    if args.bench:
        return bench(Handler.renderer, args.bench)
    server = ThreadingHTTPServer((args.host, args.port), Handler)
    print("the lesson, drawn by %s: http://%s:%d/" % (Handler.renderer.version, args.host, server.server_address[1]),
          flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()

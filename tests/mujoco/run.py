#!/usr/bin/env python3
"""run.py: MuJoCo and dm_control on ilumina against Mesa's llvmpipe (issue
20, "Acceptance: MuJoCo").

    run.py --python VENV/bin/python --lib BUILD/lib --out DIR
           [--gl osmesa|glx] [--size WxH] [--samples 4,0] [--shadowsize N]
           [--expect FILE]
           [--dm-control] NAME...

NAME is a model of models/ (without .xml), or with --dm-control a suite task
DOMAIN_TASK (cartpole_swingup). child.py renders every NAME twice, each time
in a subprocess of its own:
  * on ilumina: LD_LIBRARY_PATH=BUILD/lib, where libOSMesa.so.8, libGL.so.1
    and libGLX.so.0 are ilumina;
  * on Mesa: Debian's libOSMesa.so.8 (llvmpipe), or for glx the system's
    libGL with LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe.
--gl osmesa sets MUJOCO_GL=osmesa and PYOPENGL_PLATFORM=osmesa; glx sets
MUJOCO_GL=glx (dm_control: glfw, its name for the same GLFW/GLX context) and
runs both sides under a private Xvfb each (the server of
tests/programs/run.py).

Each side must prove which library drew: on ilumina, ilumina's library file
is mapped into the child and no Mesa GL library is, and GL_RENDERER is
ilumina's; on Mesa, the reverse, and GL_RENDERER names llvmpipe.

The images are compared with the bounds of issue 6's scenes, for every NAME,
multisample count and mode:
  * coverage: the segmentation images (object id and type per pixel,
    background -1) identical on >= 99.5% of pixels;
  * colour (the colour image; for text* models and dm_control also the image
    with overlay text): every channel within +-8 on >= 99.5% of pixels;
  * depth: window depth (in [0, 1], the depth range) within 1e-4 on >= 99.5%
    of pixels.
A GL error ilumina raises and Mesa does not (glGetError after each render,
or MuJoCo's own "OpenGL error" warnings) fails the run too. Each line printed
gives the measured fraction, so that the results can be
quoted. The images are written to DIR/NAME (--name) as PNG (NAME-SAMPLES-MODE-SIDE.png;
depth stretched over its drawn range, segmentation in false colour), and all of them
in DIR/NAME/sheet.png, a row an image, ilumina's on the left.

--self-test PERTURB:MODES tests the test: both sides draw on Mesa, one of
them with child.py's perturbation PERTURB (shadow, znear, camera,
samples0 or softpipe), and the
run passes when exactly the checks of MODES (comma-separated: colour, depth,
segmentation) fail, for some image, and every other check passes.

--expect FILE names known failures: lines "NAME  reason", NAME the --name
given (ctest's test name), or else the first NAME, with "@glx" for glx. A NAME listed there that fails on ilumina is reported
as a KNOWN FAILURE and the script exits 77 (ctest shows it skipped); one
that passes exits 1, so that the list is corrected. Mesa must always
render: a failure on Mesa is a failure of the test.

Exit status: 0 pass, 1 fail, 77 known failure reproduced.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile
import time
import zlib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

COVERAGE_NEED = 0.995
COLOUR_TOL, COLOUR_NEED = 8, 0.995
DEPTH_TOL, DEPTH_NEED = 1e-4, 0.995
MESA_LIBS = ("libOSMesa.so.8.0.0", "libGLX_mesa", "swrast_dri", "libgallium")


def write_png(path, img):
    """img: (h, w, 3) uint8; rows top to bottom."""
    h, w = img.shape[:2]
    raw = b"".join(b"\0" + img[y].tobytes() for y in range(h))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def viewable(mode, img):
    if mode == "depth":
        # reversed Z: near is 1, the background 0; the drawn range stretched
        # to 40..255, nearest brightest
        d = img.astype(np.float64)
        drawn = d > 0
        lo, hi = (d[drawn].min(), d[drawn].max()) if drawn.any() else (0.0, 1.0)
        v = np.where(drawn, 40 + 215 * (d - lo) / max(hi - lo, 1e-12), 0).astype(np.uint8)
        return np.repeat(v[:, :, None], 3, axis=2)
    if mode == "segmentation":
        ids = img[:, :, 0].astype(np.int64) * 7 + img[:, :, 1].astype(np.int64) * 131 + 1
        out = np.stack([(ids * 67) % 256, (ids * 151) % 256, (ids * 29) % 256], axis=2).astype(np.uint8)
        out[img[:, :, 0] < 0] = 0
        return out
    return img


def sheet(path, rows):
    """rows: a list of lists of (h, w, 3) images; one image, rows stacked,
    the images of a row side by side, 2 black pixels between them."""
    gap = 2
    width = max(sum(im.shape[1] for im in row) + gap * (len(row) - 1) for row in rows)
    height = sum(max(im.shape[0] for im in row) for row in rows) + gap * (len(rows) - 1)
    out = np.zeros((height, width, 3), np.uint8)
    y = 0
    for row in rows:
        x = 0
        for im in row:
            out[y:y + im.shape[0], x:x + im.shape[1]] = im
            x += im.shape[1] + gap
        y += max(im.shape[0] for im in row) + gap
    write_png(path, out)


def compare(mode, a, b):
    """(fraction, bound, tolerance text, maximum difference)"""
    if a.shape != b.shape:
        return 0.0, None, "shapes %s and %s" % (a.shape, b.shape), None
    n = a.shape[0] * a.shape[1]
    if mode == "segmentation":
        same = np.all(a == b, axis=2)
        return same.sum() / n, COVERAGE_NEED, "identical (coverage)", int((~same).sum())
    if mode == "depth":
        d = np.abs(a.astype(np.float64) - b.astype(np.float64))
        return (d <= DEPTH_TOL).sum() / n, DEPTH_NEED, "within %g" % DEPTH_TOL, float(d.max())
    d = np.abs(a.astype(np.int32) - b.astype(np.int32)).max(axis=2)
    return (d <= COLOUR_TOL).sum() / n, COLOUR_NEED, "within +-%d" % COLOUR_TOL, int(d.max())


def side_env(side, lib, gl, display):
    env = dict(os.environ)
    env.pop("ILUMINA_MUJOCO_PERTURB", None)
    if side.startswith("perturbed:"):
        env["ILUMINA_MUJOCO_PERTURB"] = side.split(":", 1)[1]
        side = "mesa"
    for k in ("LD_LIBRARY_PATH", "LIBGL_ALWAYS_SOFTWARE", "GALLIUM_DRIVER", "PYOPENGL_PLATFORM", "DISPLAY"):
        env.pop(k, None)
    env["LP_NUM_THREADS"] = env.get("LP_NUM_THREADS", "1")
    if side == "ilumina":
        env["LD_LIBRARY_PATH"] = lib
    else:
        env.update(LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe")
        if env.get("ILUMINA_MUJOCO_PERTURB") == "softpipe":  # Mesa's other software rasterizer
            env["GALLIUM_DRIVER"] = "softpipe"
        # the sanitizer runtimes a sanitized ilumina needs are not Mesa's
        env.pop("LD_PRELOAD", None)
    if gl == "osmesa":
        env.update(MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa")
    else:
        env["MUJOCO_GL"] = gl
        env["DISPLAY"] = display
    return env


def programs_xvfb():
    """tests/programs/run.py's private X server (a display number chosen
    under a lock, so that parallel tests do not collide)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("programs_run", os.path.join(HERE, "..", "programs", "run.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.Xvfb


def run_side(side, args, job, gl):
    tmp = tempfile.mkdtemp(prefix="ilumina-mujoco-")
    job_path = os.path.join(tmp, "job.json")
    out = os.path.join(tmp, "out.npz")
    with open(job_path, "w") as f:
        json.dump(job, f)
    t0 = time.time()
    if gl == "osmesa":
        proc = subprocess.run([args.python, os.path.join(HERE, "child.py"), out, job_path],
                              env=side_env(side, args.lib, gl, None), capture_output=True, text=True)
    else:
        with programs_xvfb()() as x:
            proc = subprocess.run([args.python, os.path.join(HERE, "child.py"), out, job_path],
                                  env=side_env(side, args.lib, gl, x.display), capture_output=True, text=True)
    seconds = time.time() - t0
    result = {"status": proc.returncode, "stderr": proc.stderr, "seconds": seconds, "images": {}, "info": {}}
    if os.path.exists(out):
        z = np.load(out)
        result["info"] = json.loads(str(z["info"]))
        result["images"] = {k: z[k] for k in z.files if k != "info"}
    for p in (out, job_path):
        if os.path.exists(p):
            os.unlink(p)
    os.rmdir(tmp)
    return result


def check_library(side, res, lib):
    """A list of complaints; empty when the side drew on the intended library."""
    libs = res["info"].get("libraries", [])
    ilumina = os.path.realpath(os.path.join(lib, "libilumina.so"))
    has_ilumina = any(os.path.realpath(l) == ilumina or os.path.dirname(l) == os.path.realpath(lib) for l in libs)
    has_mesa = [l for l in libs if any(m in os.path.basename(l) for m in MESA_LIBS)]
    renderer = res["info"].get("renderer") or ""
    bad = []
    if side.startswith("perturbed:"):
        side = "mesa"
    if side == "ilumina":
        if not has_ilumina:
            bad.append("ilumina's library (%s) is not mapped" % ilumina)
        if has_mesa:
            bad.append("Mesa's %s is mapped beside ilumina" % ", ".join(has_mesa))
        if renderer and "ilumina" not in renderer.lower():
            bad.append("GL_RENDERER is %r" % renderer)
    else:
        if has_ilumina:
            bad.append("ilumina is mapped in the Mesa run")
        if not has_mesa:
            bad.append("no Mesa library is mapped (%s)" % ", ".join(libs))
        if renderer and "llvmpipe" not in renderer and "softpipe" not in renderer:
            bad.append("GL_RENDERER is %r, not llvmpipe" % renderer)
    return bad


def read_expect(path):
    known = {}
    if path and os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line and not line.startswith("#"):
                    name, _, reason = line.partition(" ")
                    known[name] = reason.strip()
    return known


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--python", required=True)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--gl", default="osmesa", choices=("osmesa", "glx"))
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--samples", help="offscreen multisample counts (default 4,0; dm_control: one count, default the task's)")
    ap.add_argument("--shadowsize", type=int, help="every model's shadow map size (0: no shadows, no shadow framebuffer)")
    ap.add_argument("--expect", default=os.path.join(HERE, "known-failures.txt"))
    ap.add_argument("--dm-control", action="store_true")
    ap.add_argument("--self-test", metavar="PERTURB:MODES")
    ap.add_argument("--name", help="the test's name, as --expect lists it (default: the first NAME)")
    ap.add_argument("names", nargs="+")
    a = ap.parse_args()
    if not os.path.exists(a.python):
        print("%s is absent: tools/test.sh makes it (python3 -m venv .venv-mujoco, then pip install -r "
              "tests/python/requirements-mujoco.txt)" % a.python, file=sys.stderr)
        return 77
    a.lib = os.path.abspath(a.lib)
    a.out = os.path.join(os.path.abspath(a.out), a.name or "_".join(a.names))
    os.makedirs(a.out, exist_ok=True)
    w, h = (int(x) for x in a.size.split("x"))
    if a.dm_control:
        job = {"kind": "dm_control", "tasks": [n.split("_", 1) for n in a.names], "width": w, "height": h,
               "shadowsize": a.shadowsize, "samples": int(a.samples) if a.samples and "," not in a.samples else None}
        gl = "glfw" if a.gl == "glx" else "osmesa"
    else:
        job = {"kind": "mujoco", "models": [os.path.join(HERE, "models", n + ".xml") for n in a.names],
               "width": w, "height": h, "samples": [int(s) for s in (a.samples or "4,0").split(",")],
               "shadowsize": a.shadowsize}
        gl = a.gl
    label = a.name or " ".join(a.names) + ("" if a.gl == "osmesa" else "@" + a.gl)
    known = read_expect(a.expect)
    res = {}
    first = "ilumina"
    if a.self_test:
        perturb, _, modes = a.self_test.partition(":")
        first = "perturbed:" + perturb
        expect_fail = set(m for m in modes.split(",") if m)
    for side in (first, "mesa"):
        r = run_side(side, a, job, gl)
        res["ilumina" if side == first else side] = r
        info = r["info"]
        print("%s on %s (MUJOCO_GL=%s): %.1f s, exit %d; GL_RENDERER %r, GL_VERSION %r; mapped: %s" % (
            label, side, gl, r["seconds"], r["status"], info.get("renderer"), info.get("version"),
            ", ".join(info.get("libraries", [])) or "nothing"))
        if info.get("error"):
            print("  %s stopped: %s" % (side, info["error"]))
        seen = []
        for line in r["stderr"].splitlines():
            if line.strip() and line not in seen:
                seen.append(line)
        for line in seen[:60]:
            print("  stderr: " + line)
        for wmsg in info.get("warnings", []):
            print("  MuJoCo warning: %s" % wmsg)
        errs = {k: v for k, v in info.get("errors", {}).items() if v}
        for k, v in sorted(errs.items()):
            print("  GL errors after %s: %s" % (k, " ".join(v)))
        r["ok"] = r["status"] == 0 and not info.get("error") and bool(r["images"])
        complaints = check_library(side, r, a.lib)
        for c in complaints:
            print("  WRONG LIBRARY: " + c)
        r["ok"] = r["ok"] and not complaints
    # a GL error on ilumina that Mesa does not raise is something missing
    # (MuJoCo reports the errors it finds itself as warnings, "OpenGL error
    # 0x500 in or before mjr_makeContext")
    def gl_errors(info):
        errs = set(e for v in info.get("errors", {}).values() for e in v)
        errs.update(w for w in info.get("warnings", []) if "OpenGL error" in w)
        return errs
    extra = gl_errors(res["ilumina"]["info"]) - gl_errors(res["mesa"]["info"])
    if extra:
        print("ilumina raised GL errors Mesa does not: %s" % "; ".join(sorted(extra)))
        res["ilumina"]["ok"] = False
    if not res["mesa"]["ok"]:
        print("FAIL: Mesa did not render %s: the test cannot compare" % label)
        return 1
    good = res["ilumina"]["ok"]
    failed_modes = set()
    keys = sorted(res["mesa"]["images"])
    rows = []
    if res["ilumina"]["images"]:
        print("%-40s %10s %8s  %s" % ("image", "measured", "need", "max difference"))
    else:
        print("no images from ilumina to compare")
    for key in keys:
        mode = key.rsplit("/", 1)[1]
        b = res["mesa"]["images"][key]
        stem = key.replace("/", "-")
        write_png(os.path.join(a.out, stem + "-mesa.png"), viewable(mode, b))
        if not res["ilumina"]["images"]:
            continue
        if key not in res["ilumina"]["images"]:
            print("%-40s %10s  FAIL" % (key, "missing"))
            good = False
            continue
        im = res["ilumina"]["images"][key]
        write_png(os.path.join(a.out, stem + "-ilumina.png"), viewable(mode, im))
        rows.append([viewable(mode, im), viewable(mode, b)])
        frac, need, what, maxd = compare(mode, im, b)
        ok = need is not None and frac >= need
        print("%-40s %9.3f%% %7.1f%%  %s, %s %s%s" % (key, 100 * frac, 100 * (need or 1), what,
                                                     "pixels differ" if mode == "segmentation" else "max", maxd,
                                                     "" if ok else "  FAIL"))
        good = good and ok
        if not ok:
            failed_modes.add("colour" if mode == "overlay" else mode)
    if rows:
        sheet(os.path.join(a.out, "sheet.png"), rows)
        print("ilumina (left) and Mesa (right), every image: %s" % os.path.join(a.out, "sheet.png"))
    if a.self_test:
        right = res["ilumina"]["ok"] and failed_modes == expect_fail
        print("self-test %s: the checks that failed: %s; expected: %s: %s" % (
            a.self_test, ",".join(sorted(failed_modes)) or "none", ",".join(sorted(expect_fail)) or "none",
            "pass" if right else "FAIL"))
        return 0 if right else 1
    name = a.name or a.names[0] + ("" if a.gl == "osmesa" else "@" + a.gl)
    if name in known:
        if good:
            print("FAIL: %s passes on ilumina but is listed as a known failure (%s)" % (label, known[name]))
            return 1
        print("KNOWN FAILURE on ilumina: %s: %s" % (label, known[name]))
        return 77
    print("%s: %s" % (label, "pass" if good else "FAIL"))
    return 0 if good else 1


if __name__ == "__main__":
    sys.exit(main())

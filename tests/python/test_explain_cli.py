"""ilumina-explain gives valid JSON in the shape docs/explain.md documents.

usage: test_explain_cli.py ILUMINA_EXPLAIN GALLERY LESSON [XVFB_SH]

Runs the command on the gallery and the lesson (OSMesa) at several pixels,
and on glxgears under Xvfb when XVFB_SH is given and glxgears exists;
checks every documented field and its type, that the terms of each lit
vertex add up to its sum (in the documented order), and that bad
arguments are refused with a message.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

failures = []


def fail(what):
    failures.append(what)
    print("FAIL", what)


def number(v):
    return v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))


def vec(d, key, n, where):
    v = d.get(key)
    if not (isinstance(v, list) and len(v) == n and all(number(x) for x in v)):
        fail("%s: %s is not %d numbers: %r" % (where, key, n, v))


def check_breakdown(b, where):
    for key in ("emission", "scene_ambient", "scene", "secondary_sum"):
        vec(b, key, 3, where)
    for key in ("sum", "clamped", "secondary"):
        vec(b, key, 4, where)
    if not isinstance(b.get("lights"), list):
        fail(where + ": no lights list")
        return
    if not isinstance(b.get("material"), dict) or "shininess" not in b["material"]:
        fail(where + ": no material")
    total = [b["scene"][k] for k in range(3)]
    for light in b["lights"]:
        w = "%s light %s" % (where, light.get("index"))
        for key in ("index", "ambient", "diffuse", "specular", "attenuation", "spot", "n_dot_vp", "n_dot_h"):
            if key not in light:
                fail(w + ": no " + key)
        for key in ("ambient", "diffuse", "specular", "primary", "secondary"):
            vec(light, key, 3, w)
        if not isinstance(light.get("index"), int):
            fail(w + ": index is not an integer")
        if not light.get("outside_cone"):
            total = [total[k] + light["primary"][k] for k in range(3)]
    # JSON's 17 digits give back the same doubles, so the sum is exact
    if total != b["sum"][:3]:
        fail("%s: terms add to %r, sum is %r" % (where, total, b["sum"][:3]))


def check(doc, where):
    for key in ("pixel", "color", "primitive", "vertices", "written", "writer", "fragment"):
        if key not in doc:
            fail("%s: no %s" % (where, key))
            return
    vec(doc, "pixel", 2, where)
    vec(doc, "color", 4, where)
    if not all(isinstance(c, int) and 0 <= c <= 255 for c in doc["color"]):
        fail(where + ": color is not 8-bit values")
    if doc["written"] and doc["fragment"] is None:
        fail(where + ": written, but no fragment")
    if doc["fragment"] is not None and doc["fragment"]["written"] != doc["color"] and doc["fragment"]["color_mask"] == [True] * 4:
        fail("%s: the fragment wrote %r, the pixel is %r" % (where, doc["fragment"]["written"], doc["color"]))
    prim = doc["primitive"]
    if prim is not None:
        for key in ("type", "mode", "draw", "index", "face", "clipped", "shading"):
            if key not in prim:
                fail("%s: primitive has no %s" % (where, key))
        n = {"triangle": 3, "line": 2, "point": 1}.get(prim.get("type"))
        if len(doc["vertices"]) != n:
            fail("%s: a %s with %d vertices" % (where, prim.get("type"), len(doc["vertices"])))
    for i, v in enumerate(doc["vertices"]):
        w = "%s vertex %d" % (where, i)
        for key in ("weight", "color"):
            if key not in v:
                fail(w + ": no " + key)
        vec(v, "color", 4, w)
        if v.get("lit"):
            if "front" not in v or "back" not in v:
                fail(w + ": lit, but no front/back")
                continue
            check_breakdown(v["front"], w + " front")
            if v["back"] is not None:
                check_breakdown(v["back"], w + " back")


def run(cmd, where, env=None):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, timeout=300)
    if p.returncode != 0:
        fail("%s: exit %d: %s" % (where, p.returncode, p.stderr.decode()[-500:]))
        return None
    return p.stdout.decode()


def main():
    explain, gallery, lesson = sys.argv[1:4]
    xvfb = sys.argv[4] if len(sys.argv) > 4 else None
    tmp = tempfile.mkdtemp()
    docs = 0
    try:
        for px in ("64,64", "30,90", "100,40", "0,0", "127,127"):
            for name, prog in (("gallery", [gallery, tmp]), ("lesson", [lesson])):
                where = "%s at %s" % (name, px)
                out = run([explain, "--pixel", px, "--json", "--"] + prog, where)
                if out is None:
                    continue
                try:
                    doc = json.loads(out)
                except ValueError as e:
                    fail("%s: not JSON (%s): %r" % (where, e, out[:200]))
                    continue
                check(doc, where)
                docs += 1
        text = run([explain, "--pixel", "64,64", "--", gallery, tmp], "gallery text")
        if text is not None and not text.startswith("pixel (64, 64): RGBA ("):
            fail("the text form begins %r" % text[:60])
        glxgears = shutil.which("glxgears")
        if xvfb and glxgears:
            out = run(["sh", xvfb, explain, "--pixel", "150,150", "--json", "--frames", "3", "--", glxgears],
                      "glxgears")
            if out is not None:
                doc = json.loads(out)
                check(doc, "glxgears")
                docs += 1
                if doc["writer"] != "triangle" or doc["primitive"]["shading"] != "flat":
                    fail("glxgears' pixel (150, 150): %s, %r" % (doc["writer"], doc["primitive"]))
        else:
            print("glxgears under Xvfb skipped (no glxgears, or no Xvfb script given)")
        for bad in (["--pixel", "1"], ["--pixel", "-1,3"], ["--pixel", "a,b"], ["--pixel", "1,1"]):
            p = subprocess.run([explain] + bad + (["--", gallery, tmp] if bad[1] != "1,1" else []),
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            if p.returncode != 2 or not p.stderr:
                fail("%r was not refused with a message (exit %d)" % (bad, p.returncode))
        p = subprocess.run([explain, "--pixel", "1,1", "--", "/nonexistent/program"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        if p.returncode != 127:
            fail("a missing program gave exit %d" % p.returncode)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d explanations checked, %d failures" % (docs, len(failures)))
    return 1 if failures or docs == 0 else 0


if __name__ == "__main__":
    sys.exit(main())

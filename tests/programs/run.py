#!/usr/bin/env python3
"""run.py: unmodified GLX programs from Debian's archive, on ilumina and on
Mesa (issue 19, item 5).

    run.py --lib BUILD/lib --out DIR [--list programs.txt] [NAME...]

For each program of the list (programs.txt beside this file; all of them
when no NAME is given) it runs the program twice, each time under a fresh
private Xvfb (1024x768x24):
  * on ilumina: LD_LIBRARY_PATH=BUILD/lib, where libGL.so.1, libGLX.so.0 and
    libOpenGL.so.0 are ilumina;
  * on Mesa: the system's libGL (libglvnd) with LIBGL_ALWAYS_SOFTWARE=1,
    GALLIUM_DRIVER=llvmpipe.
It lets the program run for the row's number of seconds, reads its window
back with X (xwd on the largest viewable top-level window, which includes
the pixels of its child windows), saves it as DIR/NAME-ilumina.png and
DIR/NAME-mesa.png, and kills the program's process group.

A run passes when all of these hold:
  * the loader loaded the intended GL: on ilumina, ilumina's libGL file and
    neither the system's libGL.so.1 nor libGLX_mesa; on Mesa, libGLX_mesa
    and not ilumina (read from LD_DEBUG=libs "calling init" lines of every
    process of the run, so libraries dlopen'ed later by SDL or Qt count);
  * the program did not crash: it is still alive when its window is read,
    or it exited with status 0; not killed by a signal, and its output has
    no "symbol lookup error" / "undefined symbol";
  * its image is not blank: at least BLANK_FRACTION of the image's pixels
    differ from the image's most common colour (so a window of one colour,
    or one colour with a few stray pixels, fails).
A row with a compare tolerance (e.g. "2%") also compares the two images:
they must have the same size, and at most that fraction of the pixels may
differ by more than COMPARE_LEVEL (of 255) in some channel.

A row whose expectation is "fail: REASON" is a known failure on ilumina:
the Mesa run must still pass; if the ilumina run fails (or its image,
where the row compares, differs from Mesa's) the script prints
"KNOWN FAILURE" and exits 77 (ctest shows the test as skipped); if it
passes it exits 1, so that the list is corrected.

Exit status: 0 pass, 1 fail, 77 known failure reproduced.
"""
import argparse
import collections
import glob
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCREEN = "1024x768x24"
BLANK_FRACTION = 0.005
COMPARE_LEVEL = 24
SYSTEM_LIBGL = "/usr/lib/x86_64-linux-gnu/libGL.so.1"
# ImageMagick's own convert (Debian's imagemagick), not whatever else is
# first in PATH
CONVERT = shutil.which("convert", path="/usr/bin:/bin") or "convert"


def read_list(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = [x.strip() for x in line.split("|")]
            if len(fields) != 6:
                sys.exit("%s: a row needs 6 fields separated by |: %s" % (path, line))
            name, package, seconds, compare, expect, command = fields
            rows.append(dict(name=name, package=package, seconds=float(seconds),
                             compare=None if compare == "-" else float(compare.rstrip("%")) / 100,
                             expect=expect, command=command))
    return rows


class Xvfb:
    """A private Xvfb on a display of its own. Xvfb -displayfd, as
    tests/glx/xvfb.sh uses it, races when several servers start at once
    (ctest -j): two of them may take one display number, and a program then
    fails with "Couldn't open X11 display". Here the number is chosen under
    an exclusive lock, from 100 up (away from the low numbers -displayfd
    takes), and the lock is held until the server listens. -noreset: an X
    server resets when its last client disconnects, and SDL 1.2 opens a
    display, closes it and opens it again, which then fails at random
    ("Couldn't open X11 display") when it falls into the reset."""
    def __enter__(self):
        import fcntl
        with open(os.path.join(tempfile.gettempdir(), "ilumina-programs-xvfb.lock"), "w") as lk:
            fcntl.flock(lk, fcntl.LOCK_EX)
            n = 100
            while os.path.exists("/tmp/.X%d-lock" % n) or os.path.exists("/tmp/.X11-unix/X%d" % n):
                n += 1
            self.display = ":%d" % n
            self.proc = subprocess.Popen(["Xvfb", self.display, "-screen", "0", SCREEN, "-nolisten", "tcp", "-noreset"],
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            deadline = time.time() + 20
            while not self.listening(n):
                if self.proc.poll() is not None or time.time() > deadline:
                    sys.exit("Xvfb %s did not start" % self.display)
                time.sleep(0.05)
        return self

    @staticmethod
    def listening(n):
        import socket
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as c:
            try:
                c.connect("/tmp/.X11-unix/X%d" % n)
                return True
            except OSError:
                return False

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait()


def top_window(display):
    """The largest viewable child of the root window, as (id, w, h)."""
    env = dict(os.environ, DISPLAY=display)
    tree = subprocess.run(["xwininfo", "-root", "-children"], env=env,
                          capture_output=True, text=True).stdout
    best = None
    for wid in re.findall(r"^\s+(0x[0-9a-f]+) ", tree, re.M):
        info = subprocess.run(["xwininfo", "-id", wid], env=env,
                              capture_output=True, text=True).stdout
        if "IsViewable" not in info:
            continue
        w = int(re.search(r"Width: (\d+)", info).group(1))
        h = int(re.search(r"Height: (\d+)", info).group(1))
        if best is None or w * h > best[1] * best[2]:
            best = (wid, w, h)
    return best


def load_rgb(png):
    """(width, height, bytes) of a PNG, through ImageMagick's binary PPM."""
    ppm = subprocess.run([CONVERT, png, "-strip", "-depth", "8", "ppm:-"], capture_output=True, check=True).stdout
    m = re.match(rb"P6\s+(\d+)\s+(\d+)\s+(\d+)\s", ppm)
    w, h = int(m.group(1)), int(m.group(2))
    return w, h, ppm[m.end():m.end() + w * h * 3]


def blank_check(png):
    w, h, px = load_rgb(png)
    counts = collections.Counter(px[i:i + 3] for i in range(0, len(px), 3))
    colour, n = counts.most_common(1)[0]
    others = w * h - n
    ok = others >= BLANK_FRACTION * w * h
    msg = "%dx%d, %d colours, %d pixels (%.2f%%) differ from the most common #%s (need %.1f%%)" % (
        w, h, len(counts), others, 100.0 * others / (w * h), colour.hex(), 100 * BLANK_FRACTION)
    return ok, msg


def compare(a, b, tolerance):
    wa, ha, pa = load_rgb(a)
    wb, hb, pb = load_rgb(b)
    if (wa, ha) != (wb, hb):
        return False, "sizes differ: %dx%d vs %dx%d" % (wa, ha, wb, hb)
    bad = 0
    exact = sum(1 for i in range(0, len(pa), 3) if pa[i:i + 3] == pb[i:i + 3])
    for i in range(0, len(pa), 3):
        if (abs(pa[i] - pb[i]) > COMPARE_LEVEL or abs(pa[i + 1] - pb[i + 1]) > COMPARE_LEVEL
                or abs(pa[i + 2] - pb[i + 2]) > COMPARE_LEVEL):
            bad += 1
    frac = bad / (wa * ha)
    return frac <= tolerance, "%d pixels (%.2f%%) differ by more than %d/255 (tolerance %.1f%%); %d of %d identical" % (
        bad, 100 * frac, COMPARE_LEVEL, 100 * tolerance, exact, wa * ha)


def loaded_libraries(lddir):
    libs = set()
    for f in glob.glob(os.path.join(lddir, "ld.*")):
        with open(f, errors="replace") as fh:
            for line in fh:
                m = re.search(r"calling init: (\S+)", line)
                if m:
                    libs.add(os.path.realpath(m.group(1)))
    return libs


def run_once(row, side, lib, out):
    """One run; returns (ok, png or None, list of messages)."""
    msgs = []
    png = os.path.join(out, "%s-%s.png" % (row["name"], side))
    log = os.path.join(out, "%s-%s.log" % (row["name"], side))
    if os.path.exists(png):
        os.unlink(png)
    tmp = tempfile.mkdtemp(prefix="ilumina-prog-")
    home = os.path.join(tmp, "home")
    os.makedirs(home)
    lddir = os.path.join(tmp, "ld")
    os.makedirs(lddir)
    env = dict(os.environ)
    for k in ("LD_LIBRARY_PATH", "LIBGL_ALWAYS_SOFTWARE", "GALLIUM_DRIVER", "LD_PRELOAD"):
        env.pop(k, None)
    env.update(HOME=home, XDG_CONFIG_HOME=os.path.join(home, ".config"),
               XDG_DATA_HOME=os.path.join(home, ".local/share"), XDG_RUNTIME_DIR=tmp,
               SDL_AUDIODRIVER="dummy", AUDIODEV="null", ALSA_CONFIG_PATH="/dev/null",
               QT_QPA_PLATFORM="xcb", LP_NUM_THREADS="1",
               PATH=os.environ.get("PATH", "/usr/bin:/bin") + ":/usr/games",
               LD_DEBUG="libs", LD_DEBUG_OUTPUT=os.path.join(lddir, "ld"))
    if side == "ilumina":
        env["LD_LIBRARY_PATH"] = lib
    else:
        env.update(LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe")
    export = "{png}" in row["command"]
    argv = shlex.split(row["command"].replace("{png}", png))
    if not shutil.which(argv[0], path=env["PATH"]):
        return False, None, ["%s is not installed: apt-get install %s" % (argv[0], row["package"])]
    ok = True
    with Xvfb() as x, open(log, "w") as logf:
        env["DISPLAY"] = x.display
        proc = subprocess.Popen(argv, env=env, cwd=home, stdin=subprocess.DEVNULL,
                                stdout=logf, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = time.time() + row["seconds"]
        while time.time() < deadline and proc.poll() is None:
            time.sleep(0.1)
        status = proc.poll()
        if not export and status is None:
            win = top_window(x.display)
            if win is None:
                msgs.append("no viewable window")
                ok = False
            else:
                xwd = os.path.join(tmp, "w.xwd")
                with open(xwd, "wb") as f:
                    subprocess.run(["xwd", "-silent", "-id", win[0]], env=dict(os.environ, DISPLAY=x.display),
                                   stdout=f, check=False)
                subprocess.run([CONVERT, "xwd:" + xwd, png], check=False)
            status = proc.poll()
        if status is None:
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                proc.wait(3)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            msgs.append("still running after %gs (killed)" % row["seconds"])
        elif status < 0:
            msgs.append("CRASH: killed by signal %d" % -status)
            ok = False
        elif status != 0:
            msgs.append("exited with status %d" % status)
            ok = False
        else:
            msgs.append("exited with status 0")
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # any child left behind
        except ProcessLookupError:
            pass
    with open(log, errors="replace") as f:
        text = f.read()
    # the dynamic linker's own message when a program or library it needs
    # lacks a symbol (a plugin that fails to dlopen says "undefined symbol"
    # without it, and the program goes on)
    for line in text.splitlines():
        if "symbol lookup error" in line:
            msgs.append("output: " + line.strip())
            ok = False
            break
    libs = loaded_libraries(lddir)
    ilumina_gl = os.path.realpath(os.path.join(lib, "libGL.so.1"))
    mesa_glx = any("libGLX_mesa" in l for l in libs)
    if side == "ilumina":
        if ilumina_gl not in libs:
            msgs.append("ilumina's %s was not loaded" % ilumina_gl)
            ok = False
        if mesa_glx or os.path.realpath(SYSTEM_LIBGL) in libs:
            msgs.append("the system's libGL/libGLX_mesa was loaded beside ilumina")
            ok = False
    else:
        if not mesa_glx:
            msgs.append("Mesa's libGLX_mesa was not loaded")
            ok = False
        if ilumina_gl in libs:
            msgs.append("ilumina was loaded in the Mesa run")
            ok = False
    if os.path.exists(png) and os.path.getsize(png) == 0:
        msgs.append("an empty image file")
        ok = False
        png = None
    elif os.path.exists(png):
        good, m = blank_check(png)
        msgs.append(("image: " if good else "BLANK image: ") + m)
        ok = ok and good
    else:
        msgs.append("no image")
        ok = False
        png = None
    shutil.rmtree(tmp, ignore_errors=True)
    return ok, png, msgs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--list", default=os.path.join(HERE, "programs.txt"))
    ap.add_argument("names", nargs="*")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    rows = read_list(a.list)
    if a.names:
        rows = [r for r in rows if r["name"] in a.names]
        missing = set(a.names) - {r["name"] for r in rows}
        if missing:
            sys.exit("not in the list: " + " ".join(sorted(missing)))
    worst = 0
    for row in rows:
        known = row["expect"].startswith("fail")
        res = {}
        for side in ("ilumina", "mesa"):
            ok, png, msgs = run_once(row, side, os.path.abspath(a.lib), a.out)
            res[side] = (ok, png)
            print("%s on %s: %s: %s" % (row["name"], side, "pass" if ok else "FAIL", "; ".join(msgs)))
        status = 0
        if not res["mesa"][0]:
            print("FAIL: %s does not run on Mesa either: the row is not a test of ilumina" % row["name"])
            status = 1
        else:
            # the ilumina run passes when it ran and, for a row that compares,
            # its image agrees with Mesa's: a known failure may be either
            good = res["ilumina"][0]
            if good and row["compare"] is not None:
                good, m = compare(res["ilumina"][1], res["mesa"][1], row["compare"])
                print("%s ilumina vs Mesa: %s: %s" % (row["name"], "pass" if good else "FAIL", m))
            if known and good:
                print("FAIL: %s passes on ilumina but is listed as a known failure (%s)" % (row["name"], row["expect"]))
                status = 1
            elif known:
                print("KNOWN FAILURE on ilumina: %s: %s" % (row["name"], row["expect"][5:].strip()))
                status = 77
            else:
                status = 0 if good else 1
        print("%s: %s" % (row["name"], {0: "pass", 1: "FAIL", 77: "known failure"}[status]))
        if status == 1 or worst == 0:
            worst = status
    return worst


if __name__ == "__main__":
    sys.exit(main())

"""The interactive lesson, end to end, in headless Chromium driven by
Playwright (Debian's chromium: no browser download).

usage: test_lesson_page.py LIBDIR [SCREENSHOT.png]

Starts examples/lesson_web/server.py on a free port with ilumina's
libOSMesa from LIBDIR, then, in the page:
  - every chapter of the lesson is there, in order, and draws;
  - moving a slider changes the image and the GL calls shown, and a
    progress state shows while a render is on its way;
  - clicking a pixel of the sphere shows the inspector's breakdown, whose
    terms are checked against the JSON the server sent;
  - the Spanish text replaces the English;
  - bad requests get status 400 with a message, and the server still
    answers afterwards.
Exits 77 (skipped) when Playwright or Chromium is missing.
"""
import json
import os
import subprocess
import sys
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
SERVER = os.path.join(HERE, "..", "..", "examples", "lesson_web", "server.py")
CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
ORDER = ["enable", "reflectivity", "emission", "ads", "dot", "attenuation", "spot", "alpha", "normal", "shade",
         "faces"]

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what, flush=True)


def get(url):
    try:
        with urllib.request.urlopen(url, timeout=30) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def main():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        print("Playwright is not installed: skipped")
        return 77
    if not os.path.exists(CHROMIUM):
        print("no %s: skipped" % CHROMIUM)
        return 77
    libdir = sys.argv[1]
    shot = sys.argv[2] if len(sys.argv) > 2 else None
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa",
               LD_LIBRARY_PATH=libdir + (":" + os.environ["LD_LIBRARY_PATH"] if os.environ.get("LD_LIBRARY_PATH") else ""))
    if os.environ.get("LESSON_SERVER_PRELOAD"):  # a sanitized build: the server alone
        env["LD_PRELOAD"] = os.environ["LESSON_SERVER_PRELOAD"]
    server = subprocess.Popen([sys.executable, SERVER, "--port", "0"], env=env, stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        if "http://" not in line:
            print("the server did not start: %r" % line)
            return 1
        base = line.strip().split(" ")[-1].rstrip("/")

        # bad requests: a clear error, and the server stays up
        for query, word in (("/api/render?chapter=nope", "unknown chapter"),
                            ("/api/render?chapter=ads&shininess=500", "between 0 and 128"),
                            ("/api/render?chapter=ads&shininess=nan", "between"),
                            ("/api/render?chapter=ads&bogus=1", "no parameter"),
                            ("/api/explain?chapter=ads&x=600&y=1", "outside"),
                            ("/api/explain?chapter=ads&x=a&y=1", "integers"),
                            ("/api/chapters?lang=fr", "lang")):
            status, body = get(base + query)
            check(status == 400 and word in body.get("error", ""), "%s gave %d %r" % (query, status, body))
        status, body = get(base + "/nowhere")
        check(status == 404, "an unknown page gave %d" % status)
        status, body = get(base + "/api/render?chapter=ads")
        check(status == 200 and body.get("png"), "the server stopped answering after bad requests")

        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS,
                                         ignore_default_args=["--headless=new", "--headless=old"])
            page = browser.new_page(viewport={"width": 1500, "height": 1300})
            page.on("pageerror", lambda e: check(False, "page error: %s" % e))
            page.goto(base + "/")
            page.wait_for_function("document.getElementById('image').src.startsWith('data:image/png')")
            ids = page.eval_on_selector_all("#chapters button", "bs => bs.map(b => b.dataset.chapter)")
            check(ids == ORDER, "the chapters, in the lesson's order: %r" % ids)

            def image_src():
                return page.get_attribute("#image", "src")

            def wait_idle():
                page.wait_for_function("document.getElementById('busy').hidden")

            # every chapter draws an image and shows its calls
            for cid in ORDER:
                page.click("#chapters button[data-chapter=%s]" % cid)
                wait_idle()
                check("glEnable" in page.inner_text("#code") or "glDisable" in page.inner_text("#code"),
                      "chapter %s shows its GL calls" % cid)
                check(page.is_hidden("#error"), "chapter %s: %s" % (cid, page.inner_text("#error")))

            # a slider changes the image and the code
            page.click("#chapters button[data-chapter=ads]")
            wait_idle()
            before, code_before = image_src(), page.inner_text("#code")
            check("glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);" in code_before, "the code shows the shininess")
            page.fill("#param-shininess", "90")  # a range input: sets the value and fires input
            page.wait_for_function("document.getElementById('code').textContent.includes('GL_SHININESS, 90.0f')")
            wait_idle()
            check(image_src() != before, "moving the shininess slider changed the image")
            check("rendered in" in page.inner_text("#status"), "the status says it rendered")
            ms = float(page.inner_text("#status").split(" in ")[1].split(" ")[0])
            print("a slider's change re-rendered in %.1f ms (in the server)" % ms)
            # the progress state: while a render is on its way (held back
            # here), the overlay and the status say so
            def slow(route):
                time.sleep(0.4)
                route.continue_()
            page.route("**/api/render*", slow)
            page.fill("#param-shininess", "60")
            page.wait_for_function("!document.getElementById('busy').hidden")
            check(page.inner_text("#status") == "rendering…", "the status while rendering: %r" % page.inner_text("#status"))
            wait_idle()
            page.unroute("**/api/render*")
            check("GL_SHININESS, 60.0f" in page.inner_text("#code"), "the held-back render arrived")
            page.fill("#param-diffuse", "0.3")
            page.wait_for_function("document.getElementById('code').textContent.includes('GL_LIGHT0, GL_DIFFUSE, (GLfloat[]){0.3, 0.3, 0.3, 1.0}')")

            # a click on the sphere shows the breakdown
            with page.expect_response(lambda r: "/api/explain" in r.url) as info:
                page.click("#image", position={"x": 230, "y": 230})
            data = info.value.json()
            wait_idle()
            text = page.inner_text("#breakdown")
            e = data["explanation"]
            check(e["written"] and e["writer"] == "triangle", "the click hit the sphere: %r" % e.get("writer"))
            check("GL_LIGHT0" in text and "written last by a triangle" in text, "the breakdown names the light")
            v = e["vertices"][0]["front"]
            light = v["lights"][0]
            check(("%.4f" % light["n_dot_vp"]) in text, "the breakdown shows n.VP %.4f" % light["n_dot_vp"])
            total = [v["scene"][k] + light["primary"][k] for k in range(3)]
            check(total == v["sum"][:3], "scene + the light's part = the sum: %r %r" % (total, v["sum"]))
            check("RGBA (%d, %d, %d, %d)" % tuple(e["color"]) in text, "the breakdown gives the pixel's colour")
            # the click at (230, 230) of the image (a CSS pixel is an image pixel), y flipped for GL
            check(abs(e["pixel"][0] - 230) <= 1 and abs(e["pixel"][1] - (511 - 230)) <= 1,
                  "the pixel, in GL's window coordinates: %r" % e["pixel"])
            check("pixel (" in page.text_content("#full-text"), "the full text form is there")
            if shot:
                page.screenshot(path=shot)

            # Spanish
            page.click("#language")
            page.wait_for_function("document.getElementById('title').textContent.includes('Iluminación')")
            check("Ambiente, difusa y especular" in page.inner_text("#chapter-title"), "the chapter title in Spanish")
            browser.close()
        status, body = get(base + "/api/render?chapter=faces")
        check(status == 200, "the server is still up at the end")
    finally:
        server.terminate()
        server.wait(10)
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

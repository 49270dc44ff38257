#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Open flatride reports in a real browser (Debian's chromium, headless, no network).

usage: browser_test.py FLATRIDE_BINARY WORK_DIR [TEMPLATES_DIR]

Builds the Jaguar report, its self-contained version and its slides (PNG and SVG figures),
then drives chromium
over the DevTools protocol (--remote-debugging-pipe, python3 standard library only):
  - every <img> has decoded (complete and naturalWidth > 0);
  - nothing was logged to the console as an error, no exception was thrown, no request
    failed;
  - a screenshot of the page is not blank (many distinct colours, enough dark pixels);
  - print-to-PDF of the slides gives exactly one page per slide, each 16:9 (pdfinfo);
  - with --figures svg the printed slides hold no raster image (the figures stay vector),
    with PNG figures one image per figure at least (pdfimages).
  - at 1920x1080, for the Jaguar's, the course car's and an SI car's slides, no slide's
    content reaches past its footer or edges, every chart is drawn at least 70% as
    wide as the slide, and a short table alone on its slide is set for the room (14 pt or
    more, or 30% of the slide's height) (one screenshot per Jaguar slide in WORK_DIR/slides-shots/;
    FLATRIDE_SLIDE_SHOTS=all shoots every deck).
Screenshots and the PDF stay in WORK_DIR for people to look at.
Exit 77 (ctest SKIP_RETURN_CODE) when chromium or pdfinfo is absent.
"""
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--disable-extensions", "--mute-audio",
    "--hide-scrollbars", "--remote-debugging-pipe",
]


def skip(msg):
    print("SKIP: " + msg)
    sys.exit(77)


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name) or (os.path.exists("/usr/bin/" + name) and "/usr/bin/" + name)
        if path:
            return path
    return None


class Browser:
    """A chromium process spoken to over fds 3 (commands in) and 4 (replies out)."""

    def __init__(self, exe, profile_dir):
        to_chrome_r, self.to_chrome_w = os.pipe()
        self.from_chrome_r, from_chrome_w = os.pipe()

        def child_fds():
            # Copy out of the way first (either end may already be 3 or 4), then place them;
            # dup2 onto the same number is a no-op, so clear close-on-exec explicitly.
            r, w = os.dup(to_chrome_r), os.dup(from_chrome_w)
            os.dup2(r, 3)
            os.dup2(w, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        self.proc = subprocess.Popen(
            [exe] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile_dir, "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            preexec_fn=child_fds, close_fds=False)  # the pipe fds are CLOEXEC; 3 and 4 are not
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buf = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def _read_message(self, timeout_s):
        deadline = time.time() + timeout_s
        while b"\0" not in self.buf:
            if time.time() > deadline:
                raise TimeoutError("no reply from chromium")
            import select
            r, _, _ = select.select([self.from_chrome_r], [], [], 0.5)
            if r:
                chunk = os.read(self.from_chrome_r, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe: " +
                                       self.proc.stderr.read().decode(errors="replace")[-2000:])
                self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=True, timeout_s=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_chrome_w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._read_message(timeout_s)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout_s=60):
        for i, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(i)
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            e = self._read_message(deadline - time.time())
            if e.get("method") == method:
                return e
            self.events.append(e)
        raise TimeoutError("no " + method)

    def open(self, url):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        att = self.send("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True},
                        session=False)
        self.session = att["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.send(domain + ".enable")
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False})
        self.events = []
        self.send("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")
        # Let layout and image decoding settle.
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")

    def evaluate(self, expr):
        r = self.send("Runtime.evaluate", {"expression": expr, "awaitPromise": True,
                                           "returnByValue": True})
        if "exceptionDetails" in r:
            raise RuntimeError("evaluate failed: %s" % r["exceptionDetails"])
        return r["result"].get("value")

    def close(self):
        try:
            self.send("Browser.close", session=False, timeout_s=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def problems_in(events):
    """Console errors, exceptions and failed requests among the events seen so far."""
    out = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console.%s: %s" % (p["type"], [a.get("value") for a in p.get("args", [])]))
        elif m == "Runtime.exceptionThrown":
            out.append("exception: %s" % p.get("exceptionDetails", {}).get("text"))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            out.append("log error: %s %s" % (p["entry"].get("text"), p["entry"].get("url", "")))
        elif m == "Network.loadingFailed":
            out.append("request failed: %s" % p.get("errorText"))
    return out


def png_pixels(data):
    """Decode an 8-bit RGB/RGBA PNG (what chromium writes) into (width, height, rows)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width, height, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "unexpected PNG format"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def check_screenshot(png, name):
    width, height, bpp, rows = png_pixels(png)
    colours, dark, total = set(), 0, 0
    for y in range(0, height, 3):
        row = rows[y]
        for x in range(0, width, 3):
            px = row[x * bpp:x * bpp + 3]
            colours.add(px)
            total += 1
            if px[0] + px[1] + px[2] < 300:
                dark += 1
    ok = len(colours) > 50 and dark > total * 0.005
    print("%s: %dx%d, %d distinct colours, %.1f%% dark pixels" %
          (name, width, height, len(colours), 100.0 * dark / total))
    return ok


def print_width_problems(browser):
    """Tables wider than an A4 page's text (180 mm, 680 CSS px) in print: paper does not
    scroll, so their last columns would be cut off."""
    browser.send("Emulation.setEmulatedMedia", {"media": "print"})
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": 680, "height": 960, "deviceScaleFactor": 1, "mobile": False})
    wide = browser.evaluate(
        "Array.from(document.querySelectorAll('main table')).filter(t =>"
        " t.getBoundingClientRect().right > document.querySelector('main')"
        ".getBoundingClientRect().right + 1).map(t => (t.closest('figure') || t)"
        ".querySelector('figcaption') ? t.closest('figure').querySelector('figcaption')"
        ".textContent.trim().slice(0, 40) : 'a table')")
    browser.send("Emulation.setEmulatedMedia", {"media": ""})
    browser.send("Emulation.clearDeviceMetricsOverride")
    return ["printed, %s is wider than the page" % w for w in wide]


def pdf_pages(pdf_path):
    out = subprocess.run(["pdfinfo", pdf_path], capture_output=True, text=True, check=True).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", out, re.M).group(1))
    size = re.search(r"^Page size:\s+([\d.]+) x ([\d.]+) pts", out, re.M)
    return pages, float(size.group(1)), float(size.group(2))


def pdf_images(pdf_path):
    """Number of raster images in a PDF (pdfimages -list: two header lines, one per image)."""
    out = subprocess.run(["pdfimages", "-list", pdf_path], capture_output=True, text=True,
                         check=True).stdout
    return max(0, len(out.splitlines()) - 2)
# Every slide: nothing of the head or body reaches past the footer or the slide's edges, and
# every chart is drawn at least 70% as wide as the slide (object-fit: contain draws the
# picture at the smaller of the box's width and its height times the aspect ratio).
SLIDE_LAYOUT_JS = r"""
Array.from(document.querySelectorAll('section.slide:not(.title-slide)')).flatMap(s => {
  const r = s.getBoundingClientRect();
  const foot = s.querySelector('.slide-foot');
  const limit = foot ? foot.getBoundingClientRect().top : r.bottom;
  const out = [];
  s.querySelectorAll('.slide-head *, .slide-body *').forEach(e => {
    const b = e.getBoundingClientRect();
    if (b.width === 0 && b.height === 0) return;
    if (getComputedStyle(e).display === 'none') return;
    if (b.bottom > limit + 1 || b.right > r.right + 1 || b.left < r.left - 1)
      out.push(s.id + ': ' + e.tagName.toLowerCase() + (e.className ? '.' + e.className : '') +
               ' leaves its page (bottom ' + Math.round(b.bottom - limit) + ' px past the footer)');
  });
  s.querySelectorAll('.slide-main img').forEach(i => {
    const b = i.getBoundingClientRect();
    const drawn = Math.min(b.width, b.height * i.naturalWidth / i.naturalHeight);
    if (drawn < 0.7 * r.width)
      out.push(s.id + ': chart drawn ' + Math.round(100 * drawn / r.width) +
               '% of the slide width (needs >= 70%)');
  });
  // a short table alone on its slide is set for the room: type of 14 pt or more, or a table
  // at least 30% of the slide's height (the 13 pt default left two thirds empty)
  const tab = s.querySelector('.slide-main figure.table table');
  if (tab && !s.querySelector('.slide-main img') && !s.querySelector('.bullets li') &&
      !s.querySelector('.worked')) {
    const rows = tab.querySelectorAll('tbody tr').length;
    const cols = tab.querySelectorAll('thead th').length;
    const cell = tab.querySelector('tbody td');
    const pt = cell ? parseFloat(getComputedStyle(cell).fontSize) * 0.75 : 0;
    const share = tab.getBoundingClientRect().height / r.height;
    if (rows <= 8 && cols <= 6 && pt < 14 && share < 0.3)
      out.push(s.id + ': a ' + rows + '-row table alone on its slide is set in ' + pt.toFixed(1) +
               ' pt and fills ' + Math.round(100 * share) + '% of the height');
  }
  return out.slice(0, 3);
})
"""


def slide_layout_problems(browser):
    return browser.evaluate(SLIDE_LAYOUT_JS)


def save_slide_shots(browser, out_dir):
    """One 1920x1080 screenshot per slide, for people to look at."""
    os.makedirs(out_dir, exist_ok=True)
    rects = browser.evaluate(
        "Array.from(document.querySelectorAll('section.slide')).map(s => {"
        " const r = s.getBoundingClientRect();"
        " return [s.id, r.left + window.scrollX, r.top + window.scrollY, r.width, r.height]; })")
    for sid, x, y, w, h in rects:
        shot = browser.send("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": x, "y": y, "width": w, "height": h, "scale": 1920.0 / w}})
        with open(os.path.join(out_dir, sid + ".png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    flatride, work = sys.argv[1], os.path.abspath(sys.argv[2])
    templates = sys.argv[3] if len(sys.argv) > 3 else None
    exe = find_chromium()
    if not exe:
        skip("chromium not found (apt-get install chromium): real-browser test not run")
    if not shutil.which("pdfinfo"):
        skip("pdfinfo not found (apt-get install poppler-utils): real-browser test not run")
    # A fresh work directory: reports left by an older build are not ones this build may replace.
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ, SOURCE_DATE_EPOCH="1765670400")
    src = os.environ.get("FLATRIDE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
    si_car = os.path.join(src, "tests", "report", "cars", "si_hatch.ini")
    builds = {"report": [], "single": ["--self-contained"], "slides": ["--template", "slides"],
              "slides-course": ["--template", "slides", "-v", "course"],
              "slides-si": ["--template", "slides", "-v", si_car],
              "slides-svg": ["--template", "slides", "--figures", "svg"]}
    for name, extra in builds.items():
        # one vehicle per deck: the Jaguar unless the build names its own
        vehicle = [] if "-v" in extra else ["-v", "jaguar"]
        cmd = [flatride, "report"] + vehicle + ["-o", os.path.join(work, name), "--quiet"] + extra
        if templates:
            cmd += ["--templates", templates]
        subprocess.run(cmd, check=True, env=env)

    with open(os.path.join(work, "report", "manifest.json")) as f:
        manifest = json.load(f)
    n_figures = sum(1 for e in manifest["files"] if e["path"].startswith("figures/"))
    failures = []
    profile = tempfile.mkdtemp(prefix="flatride-chromium-")
    browser = Browser(exe, profile)
    try:
        for name in builds:
            index = os.path.join(work, name, "index.html")
            browser.open("file://" + index)
            if name.startswith("slides"):
                browser.send("Emulation.setDeviceMetricsOverride",
                             {"width": 1920, "height": 1080, "deviceScaleFactor": 1,
                              "mobile": False})
            images = browser.evaluate(
                "Array.from(document.images).map(i => [i.getAttribute('src').slice(0, 48),"
                " i.complete, i.naturalWidth, i.naturalHeight])")
            bad = [i for i in images if not i[1] or i[2] <= 0]
            print("%s: %d images, %d not decoded" % (name, len(images), len(bad)))
            if "-" not in name and len(images) != n_figures:
                failures.append("%s: %d images on the page, the report has %d figures" %
                                (name, len(images), n_figures))
            for b in bad:
                failures.append("%s: image %s did not decode" % (name, b[0]))
            maths = browser.evaluate("document.getElementsByTagName('math').length")
            print("%s: %d MathML equations" % (name, maths))
            for p in problems_in(browser.events):
                failures.append("%s: %s" % (name, p))
            shot = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"})["data"])
            shot_path = os.path.join(work, name + "-screenshot.png")
            with open(shot_path, "wb") as f:
                f.write(shot)
            if not check_screenshot(shot, shot_path):
                failures.append("%s: the screenshot looks blank" % name)
            if name == "report":
                full = browser.send("Page.captureScreenshot",
                                    {"format": "png", "captureBeyondViewport": True})
                with open(os.path.join(work, "report-full.png"), "wb") as f:
                    f.write(base64.b64decode(full["data"]))
                failures += ["report: %s" % p for p in print_width_problems(browser)]
            if name.startswith("slides"):
                failures += ["%s: %s" % (name, p) for p in slide_layout_problems(browser)]
                if name == "slides" or os.environ.get("FLATRIDE_SLIDE_SHOTS") == "all":
                    save_slide_shots(browser, os.path.join(work, name + "-shots"))
            if name in ("slides", "slides-svg"):
                n_slides = browser.evaluate("document.querySelectorAll('section.slide').length")
                pdf = browser.send("Page.printToPDF", {"preferCSSPageSize": True,
                                                       "printBackground": True}, timeout_s=120)
                pdf_path = os.path.join(work, name + ".pdf")
                with open(pdf_path, "wb") as f:
                    f.write(base64.b64decode(pdf["data"]))
                pages, w_pt, h_pt = pdf_pages(pdf_path)
                print("%s: %d slides, PDF %d pages of %.0f x %.0f pt" % (name, n_slides, pages, w_pt, h_pt))
                # PNG figures print as images; SVG figures stay vector (no image at all)
                n_images = pdf_images(pdf_path)
                print("%s: %d raster images in the PDF" % (name, n_images))
                if name == "slides-svg" and n_images != 0:
                    failures.append("slides-svg: %d raster images in the printed PDF, expected "
                                    "none (SVG figures)" % n_images)
                if name == "slides" and n_images < n_figures:
                    failures.append("slides: %d raster images in the printed PDF for %d PNG "
                                    "figures" % (n_images, n_figures))
                if pages != n_slides:
                    failures.append("slides: %d slides printed to %d PDF pages" % (n_slides, pages))
                if abs(w_pt / h_pt - 16.0 / 9.0) > 0.01:
                    failures.append("slides: PDF page %.0f x %.0f pt is not 16:9" % (w_pt, h_pt))
                overflow = browser.evaluate(
                    "Array.from(document.querySelectorAll('section.slide')).filter(s =>"
                    " s.scrollHeight > s.clientHeight + 2).map(s => s.id)")
                if overflow:
                    failures.append("slides: content overflows on %s" % ", ".join(overflow))
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print("browser test: %s" % ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

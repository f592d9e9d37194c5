#!/usr/bin/python3
"""Opens an `aoplan report` page in headless Chromium (Debian's /usr/bin/chromium), driven over the
DevTools protocol on a pipe (--remote-debugging-pipe: no port, no network), and checks it:

  - no console error and no uncaught exception while it loads and steps;
  - the number of steps the page shows (its work order's rows, and "Step K of N") is the plan's,
    given by the caller from `aoplan replace|plan ... --best --json`;
  - a screenshot of the first and of the last step: neither blank (one colour over most of the
    picture), and the two different;
  - clicking a node of the AND/OR graph that has alternatives shows more of the graph.

    report_browser.py PAGE.html STEPS OUT_DIR [--3d]
    report_browser.py --picture PAGE.html SECTION_ID STEP FILE.png   (a picture of one section, for docs/images)

Writes OUT_DIR/first.png and OUT_DIR/last.png. Exit status 0 when every check holds, 1 when one
fails (the message says which), 77 when there is no chromium (ctest's SKIP_RETURN_CODE).
"""
import base64
import fcntl
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

CHROMIUM = os.environ.get("AOPLAN_CHROMIUM", "/usr/bin/chromium")


class Browser:
    """One headless Chromium, spoken to in DevTools messages separated by NUL bytes."""

    def __init__(self):
        self.profile = tempfile.mkdtemp(prefix="aoplan-chromium-")
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        # The child reads commands on fd 3 and writes answers on fd 4 (copied above 10 first, so
        # that neither end is overwritten by the other).
        def fds():
            high_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10)
            high_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)
            os.close(high_r)
            os.close(high_w)
        args = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--use-gl=angle",
                "--user-data-dir=" + self.profile, "--remote-debugging-pipe", "--window-size=1200,900",
                "about:blank"]
        self.process = subprocess.Popen(args, preexec_fn=fds, pass_fds=(3, 4, to_child_r, from_child_w),
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def close(self):
        try:
            self.send("Browser.close", session=False, wait=False)
        except OSError:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("chromium did not answer in time")
            chunk = os.read(self.from_child, 1 << 20)
            if not chunk:
                raise EOFError("chromium closed its pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=True, wait=True, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        if not wait:
            return None
        deadline = time.monotonic() + timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def wait_for(self, method, timeout=60):
        deadline = time.monotonic() + timeout
        for k, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(k)
        while True:
            e = self._read_message(deadline)
            if e.get("method") == method:
                return e
            self.events.append(e)

    def open_page(self):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        attached = self.send("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True}, session=False)
        self.session = attached["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.send(domain + ".enable")
        self.send("Emulation.setDeviceMetricsOverride", {"width": 1200, "height": 900, "deviceScaleFactor": 1, "mobile": False})

    def evaluate(self, expression):
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def errors(self):
        """The console errors and uncaught exceptions seen so far."""
        found = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                found.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:500])
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                found.append("console.error: " + json.dumps(p.get("args", []))[:500])
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                found.append("log: " + p["entry"].get("text", "")[:500])
        return found

    def screenshot(self, clip):
        shot = self.send("Page.captureScreenshot", {"format": "png", "clip": dict(clip, scale=1), "captureBeyondViewport": True})
        return base64.b64decode(shot["data"])


def png_pixels(png):
    """The RGB(A) rows of an 8-bit PNG, as bytes per row (enough PNG for Chromium's screenshots)."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, idat, width, height, channels = 8, b"", 0, 0, 0
    while at < len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        body = png[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), f"unexpected PNG format (depth {depth}, colour type {colour})"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 1:
            for i in range(channels, stride):
                row[i] = (row[i] + row[i - channels]) & 255
        elif kind == 2:
            for i in range(stride):
                row[i] = (row[i] + previous[i]) & 255
        elif kind == 3:
            for i in range(stride):
                left = row[i - channels] if i >= channels else 0
                row[i] = (row[i] + ((left + previous[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                a = row[i - channels] if i >= channels else 0
                b = previous[i]
                c = previous[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(row))
        previous = row
    return width, height, channels, rows


def colour_share(png):
    """The share of the picture's pixels that have its most common colour, and how many colours."""
    width, height, channels, rows = png_pixels(png)
    counts = {}
    for row in rows:
        for x in range(0, width * channels, channels):
            key = row[x:x + 3]
            counts[key] = counts.get(key, 0) + 1
    return max(counts.values()) / (width * height), len(counts)


def section_clip(browser, section):
    return browser.evaluate(f"(() => {{ const r = document.getElementById('{section}').getBoundingClientRect();"
                            " return {x: Math.max(0, r.left - 4), y: Math.max(0, r.top + window.scrollY - 4), width: r.width + 8, height: r.height + 8}; })()")


def load(browser, page):
    browser.open_page()
    browser.send("Page.navigate", {"url": "file://" + os.path.abspath(page)})
    browser.wait_for("Page.loadEventFired")
    for _ in range(100):
        if browser.evaluate("document.body && document.body.dataset.ready === 'true'"):
            return True
        time.sleep(0.1)
    return False


def picture(page, section, step, file):
    browser = Browser()
    try:
        if not load(browser, page):
            print("the page never finished setting itself up", file=sys.stderr)
            return 1
        browser.evaluate(f"window.aoplanReport.show({step})")
        time.sleep(0.3)
        with open(file, "wb") as f:
            f.write(browser.screenshot(section_clip(browser, section)))
        errors = browser.errors()
    finally:
        browser.close()
    for e in errors:
        print("FAIL: " + e, file=sys.stderr)
    return 1 if errors else 0


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "--picture":
        return picture(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5])
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    page, expected_steps, out = os.path.abspath(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    want_3d = "--3d" in sys.argv[4:]
    if not os.access(CHROMIUM, os.X_OK):
        print(f"SKIP: {CHROMIUM} is not installed (Debian package chromium; scripts/install-deps installs it)")
        return 77
    os.makedirs(out, exist_ok=True)
    failures = []
    browser = Browser()
    try:
        if not load(browser, page):
            failures.append("the page never finished setting itself up (body[data-ready])")
        steps = browser.evaluate("window.aoplanReport ? window.aoplanReport.steps : -1")
        rows = browser.evaluate("document.querySelectorAll('#work-order tbody tr').length")
        bars = browser.evaluate("document.querySelectorAll('#gantt .bar').length")
        if steps != expected_steps or rows != expected_steps or bars != expected_steps:
            failures.append(f"the plan has {expected_steps} steps; the page says {steps}, its work order has {rows} rows, "
                            f"its Gantt chart {bars} bars")
        has_3d = browser.evaluate("window.aoplanReport.has3d")
        if want_3d and not has_3d:
            failures.append("the page has no 3D view (no meshes in it, or no WebGL in this browser)")
        clip = section_clip(browser, "steps-section")
        shots = {}
        for name, step in (("first", 1), ("last", expected_steps)):
            browser.evaluate(f"window.aoplanReport.show({step})")
            caption = browser.evaluate("document.getElementById('step-caption').textContent")
            if not caption.startswith(f"Step {step} of {expected_steps}"):
                failures.append(f"step {step}: the caption reads {caption!r}")
            time.sleep(0.3)
            shots[name] = browser.screenshot(clip)
            with open(os.path.join(out, name + ".png"), "wb") as f:
                f.write(shots[name])
            share, colours = colour_share(shots[name])
            print(f"{name} step ({step}): {len(shots[name])} bytes of PNG, {colours} colours, the commonest on {share:.0%}")
            if share > 0.97 or colours < 8:
                failures.append(f"the screenshot of step {step} is blank ({colours} colours, one on {share:.0%})")
        if expected_steps > 1 and png_pixels(shots["first"])[3] == png_pixels(shots["last"])[3]:
            failures.append("the screenshots of the first and the last step are the same picture")
        # The graph: opening a node's alternatives draws more nodes.
        before = browser.evaluate("document.querySelectorAll('#graph .node').length")
        opened = browser.evaluate("(() => { const n = document.querySelector('#graph .node.clickable');"
                                  " if (!n) return false; n.dispatchEvent(new MouseEvent('click', {bubbles: true})); return true; })()")
        after = browser.evaluate("document.querySelectorAll('#graph .node').length")
        if opened and after <= before:
            failures.append(f"clicking a graph node with alternatives drew no more nodes ({before} before, {after} after)")
        print(f"graph: {before} nodes shown, {after} after opening a node's alternatives" if opened else
              f"graph: {before} nodes shown, none with alternatives")
        # Stepping by the buttons animates the step (in the 3D view): it must end at that step.
        browser.evaluate("window.aoplanReport.show(0); document.getElementById('next').click()")
        time.sleep(2.0)
        if browser.evaluate("window.aoplanReport.current()") != 1:
            failures.append("the Next button did not go to step 1")
        if has_3d:
            browser.evaluate("document.getElementById('make-pictures').click()")
            pictures = browser.evaluate("document.querySelectorAll('#pictures img').length")
            if pictures != expected_steps + 1:
                failures.append(f"{pictures} pictures for printing, for {expected_steps} steps and the start")
        time.sleep(0.2)
        browser.evaluate("1")  # collects the events of the last actions
        failures += browser.errors()
    finally:
        browser.close()
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

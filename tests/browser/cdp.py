"""A headless Chromium driven over the DevTools protocol, on a pipe: Python's standard library
and the browser, nothing else (no websocket client, no Node, no browser download).

Chromium started with --remote-debugging-pipe reads protocol messages from its file
descriptor 3 and writes them to 4, each a JSON object ended by a NUL byte. One Browser is one
Chromium process with a fresh profile; page() opens a tab and attaches to it ("flat" sessions:
a tab's messages carry its sessionId on the same pipe).
"""

import json
import os
import select
import shutil
import subprocess
import tempfile
import time

# What keeps a headless Chromium off the network and quiet: no first-run, sync, component
# updates or background fetches (this machine's network is closed; a browser that tries it
# waits and logs errors), no GPU, no QUIC. --no-sandbox because tests and CI run as root.
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-default-apps",
    "--metrics-recording-only",
    "--mute-audio",
    "--hide-scrollbars",
    "--remote-debugging-pipe",
]


# WebGL 2 without a GPU: ANGLE on SwiftShader, Chromium's software renderer (in place of
# --disable-gpu, which leaves a page no WebGL).
WEBGL_FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]


def find_chromium():
    """The browser to run: $FDIT_CHROMIUM (None if that is not a program), else chromium
    (Debian) or a Chrome on PATH."""
    if os.environ.get("FDIT_CHROMIUM"):
        path = os.environ["FDIT_CHROMIUM"]
        return path if os.access(path, os.X_OK) else None
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return None


class ProtocolError(RuntimeError):
    pass


class Browser:
    def __init__(self, executable, timeout=30.0, webgl=False):
        self.timeout = timeout
        flags = [f for f in FLAGS if not (webgl and f == "--disable-gpu")]
        if webgl:
            flags += WEBGL_FLAGS
        self.profile = tempfile.mkdtemp(prefix="fdit-chromium-")
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()

        def wire():  # in the child: its fd 3 reads our messages, its fd 4 writes its own
            # (through copies above both, in case either pipe end is 3 or 4 already)
            r, w = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self.log = open(os.path.join(self.profile, "chromium.log"), "wb")
        self.process = subprocess.Popen(
            [executable, *flags, "--user-data-dir=" + self.profile, "about:blank"],
            stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log,
            preexec_fn=wire, pass_fds=(3, 4))  # kept when the others are closed
        os.close(to_child_r)
        os.close(from_child_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []  # every event received, in order: (sessionId or None, method, params)

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        for fd in (self._to_child, self._from_child):
            try:
                os.close(fd)
            except OSError:
                pass
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            ready, _, _ = select.select([self._from_child], [], [], left)
            if not ready:
                return None
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                raise ProtocolError("Chromium closed the pipe (exit code %s); see %s" %
                                    (self.process.poll(), self.log.name))
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=None):
        """Sends one command and waits for its answer; events that arrive meanwhile are kept."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_child, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            reply = self._read_message(deadline)
            if reply is None:
                raise ProtocolError("no answer to %s within %g s" % (method, timeout or self.timeout))
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise ProtocolError("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append((reply.get("sessionId"), reply["method"], reply.get("params", {})))

    def wait_for(self, method, session=None, timeout=None, since=0):
        """The first event `method` (of `session`) from events[since:] on, waiting for it."""
        deadline = time.monotonic() + (timeout or self.timeout)
        seen = since
        while True:
            for i in range(seen, len(self.events)):
                s, m, p = self.events[i]
                if m == method and (session is None or s == session):
                    return p
            seen = len(self.events)
            reply = self._read_message(deadline)
            if reply is None:
                raise ProtocolError("no %s event within %g s" % (method, timeout or self.timeout))
            if "method" in reply:
                self.events.append((reply.get("sessionId"), reply["method"], reply.get("params", {})))

    def page(self, width, height):
        return Page(self, width, height)


class Page:
    """One tab, its viewport width x height CSS px, with console, errors and requests recorded."""

    def __init__(self, browser, width, height):
        self.browser = browser
        target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = browser.call("Target.attachToTarget",
                                    {"targetId": target, "flatten": True})["sessionId"]
        self.target = target
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")
        self.resize(width, height)

    def call(self, method, params=None):
        return self.browser.call(method, params, session=self.session)

    def resize(self, width, height):
        self.width, self.height = width, height
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def open(self, url):
        """Navigates and waits for the load event; returns the index into browser.events where
        this page's story begins."""
        start = len(self.browser.events)
        self.call("Page.navigate", {"url": url})
        self.browser.wait_for("Page.loadEventFired", session=self.session, since=start)
        return start

    def eval(self, expression):
        result = self.call("Runtime.evaluate",
                           {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in result:
            raise ProtocolError("%s: %s" % (expression, result["exceptionDetails"].get("text")))
        return result["result"].get("value")

    def key(self, key, code=None, key_code=None):
        """A real key press: keyDown then keyUp, as the keyboard sends them."""
        codes = {"ArrowLeft": 37, "ArrowUp": 38, "ArrowRight": 39, "ArrowDown": 40,
                 "Home": 36, "End": 35, "PageUp": 33, "PageDown": 34}
        params = {"key": key, "code": code or key,
                  "windowsVirtualKeyCode": key_code or codes.get(key, 0)}
        self.call("Input.dispatchKeyEvent", dict(params, type="rawKeyDown"))
        self.call("Input.dispatchKeyEvent", dict(params, type="keyUp"))

    def click(self, x, y):
        """A real left click at viewport position (x, y)."""
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent",
                      {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})

    def click_element(self, selector):
        box = self.eval("(() => { const r = document.querySelector(%s).getBoundingClientRect();"
                        " return [r.x + r.width / 2, r.y + r.height / 2]; })()" % json.dumps(selector))
        self.click(box[0], box[1])

    def screenshot(self, path):
        import base64
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def problems(self, since=0):
        """Console errors and warnings, uncaught exceptions and log errors since events[since]."""
        found = []
        for s, method, p in self.browser.events[since:]:
            if s != self.session:
                continue
            if method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
                text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
                found.append("console.%s: %s" % (p["type"], text))
            elif method == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                found.append("exception: %s %s" % (d.get("text", ""),
                                                   d.get("exception", {}).get("description", "")))
            elif method == "Log.entryAdded" and p["entry"].get("level") in ("error", "warning"):
                e = p["entry"]
                found.append("log %s (%s): %s %s" % (e["level"], e.get("source"), e.get("text"),
                                                     e.get("url", "")))
            elif method == "Network.loadingFailed" and not p.get("canceled"):
                found.append("load failed: %s %s" % (p.get("errorText"), p.get("requestId")))
        return found

    def requests(self, since=0):
        """The URLs the page requested since events[since] (data: URIs are not requests)."""
        urls = []
        for s, method, p in self.browser.events[since:]:
            if s == self.session and method == "Network.requestWillBeSent":
                url = p["request"]["url"]
                if not url.startswith("data:"):
                    urls.append(url)
        return urls

#!/usr/bin/env python3
"""Opens the web inspector (scripts/web.sh) in a real headless Chromium, WebGL 2 on SwiftShader,
and uses it as a reviewer would, from file://.

    check_inspector.py --page inspector.html [--moment 'query=Q&step=S' --reference ref.png]
                       [--cut cut.html --cut-message TEXT] [--damaged bad.html --damaged-message TEXT]
                       [--match PAGE MOMENT REFERENCE]... [--traces FILE...]
                       [--oversized FILE] [--screenshots DIR]

--page is the page with a trace embedded. Checked there: no console error or warning, no
uncaught exception, no request but for the page itself; the first frame is drawn (the
screenshot is not one colour); Right and Down move the moment, as fditInspector.state() and the
address's fragment both say; with --moment, opened as PAGE#moment it shows that moment, and the
picture matches --reference (`fdit inspect --screenshot` of that moment at the same size) within the
tolerance below; each --match is one more page, moment and reference checked so (a robot
trace's, whose view has the 3D picture beside the slice). --cut and --damaged are pages with a cut and a damaged trace embedded: the
page's line must read exactly the given text (`fdit trace validate`'s). --traces are opened
one by one (every encoding), dropped on the page and chosen with its file picker in turn, and
must open; --oversized must be refused
by its size before it is read, with the trace opened before it still shown. Copy is pressed
and the clipboard must hold the `fdit render` line.

Exit code 0 when all pass, 1 when one does not (each failure printed), 77 without Chromium.
"""

import argparse
import base64
import json
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import png  # noqa: E402

# The picture test: a pixel differs when a channel is off by more than PIXEL_TOLERANCE (of 255);
# at most MAX_DIFFERING of the pixels may. The two rasterisers (Mesa's llvmpipe offscreen,
# SwiftShader in the browser) antialias edges and text a little differently; a wrong moment,
# layer or layout changes far more than that (another query of the test's run: about 6 %; a
# step apart at its query only about 1 %, so the test's negative is another query).
PIXEL_TOLERANCE = 48
MAX_DIFFERING = 0.01


class Check:
    def __init__(self):
        self.failures, self.count = [], 0

    def expect(self, ok, what):
        self.count += 1
        if not ok:
            self.failures.append(what)
            print("check_inspector: FAIL: " + what)
        return ok


def wait_until(page, test, what, timeout=20.0):
    """Polls fditInspector.state() until test(state) holds; the last state."""
    deadline = time.monotonic() + timeout
    state = None
    while time.monotonic() < deadline:
        state = page.eval("window.fditInspector ? fditInspector.state() : null")
        if state is not None and test(state):
            return state
        time.sleep(0.05)
    raise cdp.ProtocolError("%s: not within %g s (state %s)" % (what, timeout, json.dumps(state)))


def opened(page, url):
    start = page.open(url)
    state = wait_until(page, lambda s: s["open"] and s["frames"] > 0 and
                       page.eval("fditInspector.timings().firstFrame !== undefined"),
                       "the trace opens and its first frame is drawn")
    time.sleep(0.3)  # a few more frames: ImGui's windows settle in their first frames
    return start, state


def screenshot(page, path=None):
    data = base64.b64decode(page.call("Page.captureScreenshot", {"format": "png"})["data"])
    if path:
        with open(path, "wb") as f:
            f.write(data)
    return png.read(data)


def colours(image, step=7):
    return {image.pixel(x, y) for y in range(0, image.height, step) for x in range(0, image.width, step)}


def compare(a, b, skip):
    """Share of pixels of a and b (same size) that differ by more than the tolerance, outside
    the rectangles in skip ((x0, y0, x1, y1), CSS px = pixels here)."""
    differing = total = 0
    for y in range(a.height):
        row = y * a.width * 3
        boxes = [s for s in skip if s[1] <= y < s[3]]
        for x in range(a.width):
            if any(s[0] <= x < s[2] for s in boxes):
                continue
            i = row + x * 3
            total += 1
            if (abs(a.rgb[i] - b.rgb[i]) > PIXEL_TOLERANCE or
                    abs(a.rgb[i + 1] - b.rgb[i + 1]) > PIXEL_TOLERANCE or
                    abs(a.rgb[i + 2] - b.rgb[i + 2]) > PIXEL_TOLERANCE):
                differing += 1
    return differing / max(total, 1)


def moved(state, before):
    return (state.get("query"), state.get("step"), state.get("batch"), state["kind"]) != \
        (before.get("query"), before.get("step"), before.get("batch"), before["kind"])


def check_main_page(browser, args, check, width, height):
    page = browser.page(width, height)
    url = "file://" + os.path.abspath(args.page)
    start, state = opened(page, url)
    shot = screenshot(page, args.shot("first-frame"))
    check.expect(len(colours(shot)) > 40, "the first frame is drawn (the screenshot has %d colours)"
                 % len(colours(shot)))
    check.expect(state["message"] == "", "a whole trace opens without a line: %r" % state["message"])

    # From the end of the run (where it opens) Home goes to the first query; Right: the next step
    # (or on into the next query); Down: the next query. The address follows each.
    for key, what in (("Home", "first query"), ("ArrowRight", "step"), ("ArrowDown", "query")):
        before = page.eval("fditInspector.state()")
        page.key(key)
        try:
            after = wait_until(page, lambda s: moved(s, before), "%s moves the %s" % (key, what), 5)
        except cdp.ProtocolError as e:
            check.expect(False, str(e))
            continue
        if what == "query":
            check.expect(after.get("query") != before.get("query"),
                         "Down changes the query: %s -> %s" % (before.get("query"), after.get("query")))
        time.sleep(0.1)
        fragment = page.eval("decodeURIComponent(location.hash.slice(1))")
        check.expect(fragment == after["link"],
                     "after %s the address names the moment: #%s, the state says %s"
                     % (key, fragment, after["link"]))
    check.expect(page.eval("document.activeElement === document.getElementById('canvas')"),
                 "the canvas has the keyboard")

    # Copy: a click on the view panel's "copy" puts the `fdit render` line of the moment shown
    # on the clipboard.
    browser.call("Browser.grantPermissions",
                 {"permissions": ["clipboardReadWrite", "clipboardSanitizedWrite"]})
    state = page.eval("fditInspector.state()")
    for _ in range(12):  # the panels scroll: the wheel over them, as a user would
        x, y, w, h = state["copy_button"]
        if w > 0 and 0 <= y and y + h <= height:
            break
        page.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": width - 100,
                                               "y": 60})
        time.sleep(0.05)
        page.call("Input.dispatchMouseEvent", {"type": "mouseWheel", "x": width - 100,
                                               "y": 60, "deltaX": 0, "deltaY": 200})
        time.sleep(0.15)
        state = page.eval("fditInspector.state()")
    x, y, w, h = state["copy_button"]
    if check.expect(w > 0 and 0 <= y and y + h <= height, "the copy button is on screen: %s"
                    % state["copy_button"]):
        page.click(x + w / 2, y + h / 2)
        time.sleep(0.5)
        copied = page.eval("navigator.clipboard.readText()")
        want = "--query %s --step %s" % (state.get("query"), state.get("step"))
        check.expect(copied.startswith("fdit render " + state["trace"]) and want in copied,
                     "copy puts the moment's `fdit render` line on the clipboard: %r" % copied)
        size = re.search(r" --size (\S+)", copied)
        check.expect(size is None or re.fullmatch(r"[0-9]+x[0-9]+", size.group(1)),
                     "the copied --size is whole pixels: %r" % (size and size.group(1)))

    start2 = start
    if args.moment:
        start2 = check_moment(page, url, args, check)
    check_traces_in(page, args, check)
    problems = page.problems(start) + (page.problems(start2) if start2 != start else [])
    requested = [url] + ([url + "#" + args.moment] if args.moment else [])
    for other, moment, reference in args.match:
        other_url = "file://" + os.path.abspath(other)
        since = check_moment(page, other_url, args, check, moment, reference,
                             "match-" + os.path.splitext(os.path.basename(other))[0])
        problems += page.problems(since)
        requested += [other_url, other_url + "#" + moment]
    check.expect(not problems, "no console error, warning or exception: %s" % problems)
    requests = [u for u in page.requests(0) if u not in requested]
    check.expect(not requests, "the page asks for nothing: %s" % requests)


def check_moment(page, url, args, check, moment=None, reference_path=None, tag="moment"):
    """Opened at a moment: it shows that moment, and the picture matches the file's."""
    moment = moment or args.moment
    page.call("Page.navigate", {"url": "about:blank"})
    start2, state = opened(page, url + "#" + moment)
    want = dict(p.split("=") for p in moment.split("&"))
    check.expect(str(state.get("query")) == want.get("query") and
                 str(state.get("step")) == want.get("step", str(state.get("step"))),
                 "#%s opens that moment (the state: query %s step %s)"
                 % (moment, state.get("query"), state.get("step")))
    check.expect(state["link"].startswith(moment), "the link kept is %r" % state["link"])
    shot = screenshot(page, args.shot(tag))
    reference = png.read_file(reference_path or args.reference)
    if check.expect((shot.width, shot.height) == (reference.width, reference.height),
                    "page %dx%d, reference %dx%d" % (shot.width, shot.height, reference.width,
                                                     reference.height)):
        button = page.eval("(() => { const r = document.getElementById('open')"
                           ".getBoundingClientRect(); return [r.left - 2, r.top - 2, r.right + 2,"
                           " r.bottom + 2]; })()")
        share = compare(shot, reference, [button])
        print("check_inspector: %s: %.2f %% of the pixels differ from the reference by more than %d"
              % (tag, 100 * share, PIXEL_TOLERANCE))
        check.expect(share <= MAX_DIFFERING, "the picture matches `fdit inspect --screenshot`: "
                     "%.2f %% of the pixels differ (at most %.2f %%)" % (100 * share,
                                                                        100 * MAX_DIFFERING))
    return start2


def check_traces_in(page, args, check):
    """Every encoding through the file picker; then a file past the limit, refused unread."""
    # Every encoding through the file picker; then a file past the limit, refused unread.
    for i, path in enumerate(args.traces):
        name = os.path.basename(path)
        if i % 2 == 0:  # dropped on the page, as a file from the desktop
            how = "a drop opens "
            data = {"items": [], "files": [os.path.abspath(path)], "dragOperationsMask": 1}
            for kind in ("dragEnter", "dragOver", "drop"):
                page.call("Input.dispatchDragEvent", {"type": kind, "x": 300, "y": 300, "data": data})
        else:  # chosen with the page's file picker
            how = "the picker opens "
            doc = page.call("DOM.getDocument")["root"]["nodeId"]
            node = page.call("DOM.querySelector", {"nodeId": doc, "selector": "#file"})["nodeId"]
            page.call("DOM.setFileInputFiles", {"files": [os.path.abspath(path)], "nodeId": node})
        try:
            s = wait_until(page, lambda s: s.get("trace") == name, how + name, 10)
            check.expect(s["message"] == "", "%s opens without a line: %r" % (name, s["message"]))
        except cdp.ProtocolError as e:
            check.expect(False, str(e))
    if args.oversized:
        before = page.eval("fditInspector.state()")
        doc = page.call("DOM.getDocument")["root"]["nodeId"]
        node = page.call("DOM.querySelector", {"nodeId": doc, "selector": "#file"})["nodeId"]
        page.call("DOM.setFileInputFiles", {"files": [os.path.abspath(args.oversized)], "nodeId": node})
        time.sleep(0.5)
        line = page.eval("document.getElementById('message').textContent")
        check.expect("past this page's limit" in line and os.path.basename(args.oversized) in line,
                     "a trace past the limit is refused by its size: %r" % line)
        after = page.eval("fditInspector.state()")
        check.expect(after.get("trace") == before.get("trace"),
                     "the trace shown before stays: %s" % after.get("trace"))



def check_line(browser, path, expected, what, check, args):
    page = browser.page(1280, 720)
    url = "file://" + os.path.abspath(path)
    start = page.open(url)
    try:
        state = wait_until(page, lambda s: s["message"] != "", "the %s trace's line shows" % what)
    except cdp.ProtocolError as e:
        check.expect(False, str(e))
        return
    check.expect(state["message"] == expected,
                 "the %s trace shows validate's line:\n  page:     %s\n  validate: %s"
                 % (what, state["message"], expected))
    shown = page.eval("getComputedStyle(document.getElementById('bar')).display !== 'none' && "
                      "document.getElementById('message').textContent")
    check.expect(shown == expected, "the line is on the page: %r" % shown)
    time.sleep(0.3)
    screenshot(page, args.shot(what))
    problems = page.problems(start)
    check.expect(not problems, "the %s page logs nothing: %s" % (what, problems))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--page", required=True)
    parser.add_argument("--moment")
    parser.add_argument("--reference")
    parser.add_argument("--cut")
    parser.add_argument("--cut-message")
    parser.add_argument("--damaged")
    parser.add_argument("--damaged-message")
    parser.add_argument("--match", nargs=3, action="append", default=[],
                        metavar=("PAGE", "MOMENT", "REFERENCE"))
    parser.add_argument("--traces", nargs="*", default=[])
    parser.add_argument("--oversized")
    parser.add_argument("--screenshots")
    args = parser.parse_args()
    args.shot = lambda tag: (os.path.join(args.screenshots, "inspector-%s.png" % tag)
                             if args.screenshots else None)
    if args.screenshots:
        os.makedirs(args.screenshots, exist_ok=True)

    executable = cdp.find_chromium()
    if executable is None:
        print("check_inspector: no Chromium found (Debian: chromium)")
        return 77
    if bool(args.moment) != bool(args.reference):
        parser.error("--moment and --reference go together")
    width, height = 1280, 800
    if args.reference:
        reference = png.read_file(args.reference)
        width, height = reference.width, reference.height
    check = Check()
    with cdp.Browser(executable, timeout=60, webgl=True) as browser:
        try:
            check_main_page(browser, args, check, width, height)
            if args.cut:
                check_line(browser, args.cut, args.cut_message, "cut", check, args)
            if args.damaged:
                check_line(browser, args.damaged, args.damaged_message, "damaged", check, args)
        except cdp.ProtocolError as e:
            check.expect(False, str(e))
    print("check_inspector: %d checks, %d failed" % (check.count, len(check.failures)))
    return 1 if check.failures else 0


if __name__ == "__main__":
    sys.exit(main())

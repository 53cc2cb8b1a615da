#!/usr/bin/env python3
"""Opens fdit's HTML pages in a real (headless) Chromium and uses them as a person would.

    check_pages.py [--screenshots DIR] PAGE.html...

Each page is told apart by what it holds:
- a stepper (`fdit render ... --out F.html`): at three window sizes, the frame and its label
  must fit the window with no scroll; the arrow keys, Home and End, both buttons and the slider
  (clicked, then its own arrow keys) must show the frame they should, with the label that
  frame carries; the title and the heading must name the run;
- a gallery index (`fdit gallery`): every image loads (scrolled into view, as they load
  lazily), every link and anchor leads somewhere that exists, a "command" box opens, nothing
  is wider than the window;
- any other page (the artifacts' README.html): its links lead to files that exist.
On every page: no console error or warning, no uncaught exception, no failed load, and no
request but for files beside the page (a stepper asks for nothing but itself).

Exit code 0 when every page passes, 1 when one does not (each failure is printed), 77 when no
Chromium is found ($FDIT_CHROMIUM, chromium, chromium-browser, google-chrome).
Standard library only: the browser is driven over the DevTools protocol on a pipe (cdp.py).
"""

import argparse
import json
import os
import sys
import time
import urllib.parse
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

VIEWPORTS = [(1280, 720), (1920, 1080), (800, 600)]


class Failed(Exception):
    pass


class Checker:
    def __init__(self, page, path, screenshots):
        self.page, self.path, self.screenshots = page, path, screenshots
        self.url = path.resolve().as_uri()
        self.checks = 0
        self.failures = []

    def expect(self, ok, what):
        self.checks += 1
        if not ok:
            self.failures.append(what)
        return ok

    def shot(self, tag):
        if self.screenshots:
            os.makedirs(self.screenshots, exist_ok=True)
            self.page.screenshot(os.path.join(self.screenshots, "%s-%s.png" % (self.path.stem, tag)))

    # What is on the screen, as the page's own script and layout say.
    def state(self):
        return self.page.eval(r"""(() => {
          const box = (e) => { const r = e.getBoundingClientRect();
                               return [r.left, r.top, r.right, r.bottom]; };
          const figs = [...document.querySelectorAll('main figure')];
          const shown = figs.map((f, i) => [f, i]).filter(([f]) => !f.hidden &&
                                                          getComputedStyle(f).display !== 'none');
          const out = { frames: figs.length, shown: shown.map(([, i]) => i),
                        frame: +document.body.dataset.frame,
                        slider: +document.getElementById('at').value,
                        label: document.getElementById('label').textContent,
                        labelBox: box(document.getElementById('label')),
                        title: document.title,
                        heading: document.querySelector('h1').textContent,
                        prevDisabled: document.getElementById('prev').disabled,
                        nextDisabled: document.getElementById('next').disabled,
                        scroll: [document.documentElement.scrollWidth,
                                 document.documentElement.scrollHeight],
                        view: [innerWidth, innerHeight] };
          if (shown.length === 1) {
            const [f] = shown[0];
            const img = f.querySelector('img');
            // What object-fit: contain leaves of the img box: the picture itself.
            const [l, t, r, b] = box(img);
            const s = Math.min((r - l) / img.naturalWidth, (b - t) / img.naturalHeight);
            const w = img.naturalWidth * s, h = img.naturalHeight * s;
            out.picture = [l + (r - l - w) / 2, t + (b - t - h) / 2,
                           l + (r - l + w) / 2, t + (b - t + h) / 2];
            out.natural = [img.naturalWidth, img.naturalHeight];
            out.complete = img.complete;
            out.frameLabel = f.dataset.label;
          }
          return out;
        })()""")

    def inside(self, box, view, slack=0.5):
        return (box[0] >= -slack and box[1] >= -slack and box[2] <= view[0] + slack and
                box[3] <= view[1] + slack)

    def expect_frame(self, want, after):
        s = self.state()
        ok = self.expect(s["shown"] == [want], "%s: frame %s shown, not %s" % (after, s["shown"], want))
        self.expect(s["frame"] == want and s["slider"] == want,
                    "%s: page says frame %s, slider %s; want %s" % (after, s["frame"], s["slider"], want))
        if ok:
            self.expect(s["label"] == s["frameLabel"],
                        "%s: the label reads '%s', the frame's is '%s'" % (after, s["label"], s["frameLabel"]))
            self.expect_fits(s, after)
        self.expect(s["prevDisabled"] == (want == 0) and s["nextDisabled"] == (want == s["frames"] - 1),
                    "%s: buttons prev %s next %s at frame %d of %d" %
                    (after, s["prevDisabled"], s["nextDisabled"], want, s["frames"]))
        return s

    def expect_fits(self, s, when):
        view = s["view"]
        self.expect(self.inside(s["labelBox"], view),
                    "%s at %dx%d: the label %s is outside the window" % (when, view[0], view[1], s["labelBox"]))
        self.expect(s.get("complete") and s["natural"][0] > 0,
                    "%s: the frame's image did not load" % when)
        self.expect(self.inside(s["picture"], view),
                    "%s at %dx%d: the frame %s does not fit the window" % (when, view[0], view[1], s["picture"]))
        self.expect(s["scroll"][0] <= view[0] and s["scroll"][1] <= view[1],
                    "%s at %dx%d: the page needs a scroll (%dx%d)" % (when, view[0], view[1], *s["scroll"]))

    def stepper(self):
        p = self.page
        p.resize(*VIEWPORTS[0])
        start = p.open(self.url)
        s = self.state()
        n = s["frames"]
        self.expect(n >= 1, "no frames")
        self.expect(s["title"] and s["title"] == s["heading"],
                    "title '%s' and heading '%s' differ" % (s["title"], s["heading"]))
        self.expect(" seed " in s["title"], "the title '%s' does not name the run's seed" % s["title"])
        labels = p.eval("[...document.querySelectorAll('main figure')].map(f => f.dataset.label)")
        for i, label in enumerate(labels):
            if label.startswith("query "):
                for word in ("step ", "k = ", "negatives ", "\u03a6 = "):
                    self.expect(word in label, "frame %d's label '%s' has no '%s'" % (i, label, word))
                self.expect(("query " + label.split(" ")[1]) in s["title"],
                            "the title '%s' does not name the query of '%s'" % (s["title"], label))
            else:
                self.expect("samples" in label, "frame %d's label '%s' has no counts" % (i, label))
        last = n - 1
        self.expect_frame(0, "opened")
        self.shot("opened")
        p.key("ArrowRight")
        self.expect_frame(min(1, last), "ArrowRight")
        p.key("End")
        self.expect_frame(last, "End")
        self.shot("end")
        p.key("ArrowRight")
        self.expect_frame(last, "ArrowRight at the last frame")
        p.key("Home")
        self.expect_frame(0, "Home")
        p.key("ArrowLeft")
        self.expect_frame(0, "ArrowLeft at the first frame")
        p.click_element("#next")
        self.expect_frame(min(1, last), "the next button")
        p.click_element("#prev")
        self.expect_frame(0, "the previous button")
        # The slider, clicked at its ends, then moved by its own keys: one frame a key.
        track = p.eval("(() => { const r = document.getElementById('at').getBoundingClientRect();"
                       " return [r.left, r.right, r.top + r.height / 2]; })()")
        p.click(track[1] - 2, track[2])
        self.expect_frame(last, "a click at the slider's right end")
        p.click(track[0] + 2, track[2])
        self.expect_frame(0, "a click at the slider's left end")
        p.key("ArrowRight")
        self.expect_frame(min(1, last), "ArrowRight on the focused slider")
        for w, h in VIEWPORTS[1:]:
            p.resize(w, h)
            time.sleep(0.1)
            p.key("End")
            s = self.expect_frame(last, "End at %dx%d" % (w, h))
            self.shot("%dx%d" % (w, h))
        self.expect_no_problems(start, allow_files=False)

    def gallery(self):
        p = self.page
        p.resize(*VIEWPORTS[0])
        start = p.open(self.url)
        # Images load lazily: bring every one into view, then wait for them.
        height = p.eval("document.documentElement.scrollHeight")
        for y in range(0, height + VIEWPORTS[0][1], VIEWPORTS[0][1] // 2):
            p.eval("window.scrollTo(0, %d)" % y)
            time.sleep(0.05)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            if p.eval("[...document.images].every(i => i.complete)"):
                break
            time.sleep(0.1)
        bad = p.eval("[...document.images].filter(i => !(i.complete && i.naturalWidth > 0))"
                     ".map(i => i.getAttribute('src'))")
        images = p.eval("document.images.length")
        self.expect(images > 0, "the index shows no image")
        self.expect(not bad, "images that did not load: %s" % bad)
        self.expect(p.eval("document.documentElement.scrollWidth <= innerWidth"),
                    "the index is wider than the window")
        opened = p.eval("(() => { const d = document.querySelector('details'); if (!d) return null;"
                        " d.querySelector('summary').scrollIntoView(); return d.open; })()")
        if opened is not None:
            p.click_element("details summary")
            self.expect(p.eval("document.querySelector('details').open"), "a command box does not open")
        self.expect_links()
        p.eval("window.scrollTo(0, 0)")
        self.shot("top")
        self.expect_no_problems(start, allow_files=True)

    def plain(self):
        p = self.page
        p.resize(*VIEWPORTS[0])
        start = p.open(self.url)
        self.expect_links()
        self.shot("top")
        self.expect_no_problems(start, allow_files=True)

    def expect_links(self):
        links = self.page.eval("[...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href'))")
        ids = set(self.page.eval("[...document.querySelectorAll('[id]')].map(e => e.id)"))
        for href in links:
            parsed = urllib.parse.urlparse(href)
            if parsed.scheme or parsed.netloc:
                self.expect(False, "a link leaves the folder: %s" % href)
                continue
            if not parsed.path:
                self.expect(parsed.fragment in ids, "a link to a missing anchor: %s" % href)
                continue
            target = (self.path.parent / urllib.parse.unquote(parsed.path)).resolve()
            self.expect(target.exists(), "a link to a missing file: %s" % href)

    def expect_no_problems(self, since, allow_files):
        time.sleep(0.2)
        self.page.eval("1")  # collects the events that came meanwhile
        for problem in self.page.problems(since):
            self.expect(False, problem)
        folder = self.path.parent.resolve().as_uri() + "/"
        for url in self.page.requests(since):
            if url == self.url:
                continue
            self.expect(allow_files and url.startswith(folder),
                        "a request %s: %s" % ("outside the page's folder" if allow_files else
                                              "from a page that must ask for nothing", url))


def kind_of(page, url):
    page.open(url)
    return page.eval("document.querySelector('main figure') && document.getElementById('at') ? 'stepper'"
                     " : document.querySelector('.panels') ? 'gallery' : 'plain'")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("pages", nargs="+", type=Path)
    parser.add_argument("--screenshots", help="write a PNG of each page at each step checked")
    args = parser.parse_args()
    chromium = cdp.find_chromium()
    if not chromium:
        print("check_pages: no Chromium found (set FDIT_CHROMIUM, or install Debian's chromium)")
        return 77
    t0 = time.monotonic()
    failed = 0
    with cdp.Browser(chromium) as browser:
        for path in args.pages:
            if not path.is_file():
                print("FAIL %s: no such file" % path)
                failed += 1
                continue
            page = browser.page(*VIEWPORTS[0])
            checker = Checker(page, path, args.screenshots)
            try:
                kind = kind_of(page, checker.url)
                getattr(checker, kind)()
            except cdp.ProtocolError as e:
                checker.failures.append("the browser: %s" % e)
                kind = "page"
            browser.call("Target.closeTarget", {"targetId": page.target})
            if checker.failures:
                failed += 1
                print("FAIL %s (%s): %d of %d checks" % (path, kind, len(checker.failures), checker.checks))
                for f in checker.failures:
                    print("     " + f)
            else:
                print("ok   %s (%s): %d checks" % (path, kind, checker.checks))
    print("check_pages: %d of %d pages passed in %.1f s (%s)" %
          (len(args.pages) - failed, len(args.pages), time.monotonic() - t0, os.path.basename(chromium)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

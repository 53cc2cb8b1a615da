#!/usr/bin/env python3
"""How fast and how big the web inspector is, in headless Chromium with WebGL 2 on SwiftShader
(software: what CI and a machine without a GPU have). A benchmark, not a test: it prints what it
measured, against the targets the web inspector was built to (README, "The inspector in a
browser"); run it under `heavy`, with nothing else busy.

    bench_inspector.py PAGE.html TRACE_PAGE.html [--loads 5] [--moves 40]

PAGE.html is the page without a trace (build-web/fdit-inspect.html), TRACE_PAGE.html one with
the quickstart's trace embedded (scripts/web.sh --embed out/corridor.fdtrace.zst ...).

- size: PAGE.html's bytes (everything: code, WebAssembly, fonts);
- open: from navigation to the first frame that shows the trace, on a fresh tab each time,
  with its parts (the runtime ready, the trace read and indexed);
- move: from the key's event to the end of the frame that draws the new moment, and to the
  start of the frame after it (the picture handed to the screen), for Right and Down in turn;
- memory: WebAssembly memory and what malloc holds, before and after the trace, against the
  decoded trace (its bytes once decompressed).
"""

import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402


def wait(page, expression, timeout=30):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = page.eval(expression)
        if value:
            return value
        time.sleep(0.01)
    raise cdp.ProtocolError("waited %g s for %s" % (timeout, expression))


def spread(values):
    values = sorted(values)
    p90 = values[min(len(values) - 1, int(round(0.9 * (len(values) - 1))))]
    return "median %.1f, p90 %.1f, max %.1f (n = %d)" % (statistics.median(values), p90,
                                                         values[-1], len(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("page")
    parser.add_argument("trace_page")
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--moves", type=int, default=40)
    args = parser.parse_args()
    executable = cdp.find_chromium()
    if executable is None:
        print("bench_inspector: no Chromium found")
        return 77
    size = os.path.getsize(args.page)
    print("size: %s is %.2f MB (%d bytes); target <= 6 MB" % (os.path.basename(args.page),
                                                               size / 1e6, size))
    with cdp.Browser(executable, timeout=60, webgl=True) as browser:
        # Memory before any trace.
        page = browser.page(1280, 800)
        page.open("file://" + os.path.abspath(args.page))
        wait(page, "window.fditInspector && fditInspector.timings().ready !== undefined")
        empty = page.eval("fditInspector.state()")
        print("memory without a trace: WebAssembly %.1f MB, malloc in use %.1f MB"
              % (empty["heap_bytes"] / 1e6, empty["heap_in_use"] / 1e6))

        url = "file://" + os.path.abspath(args.trace_page)
        firsts, readies, reads = [], [], []
        for _ in range(args.loads):
            page.call("Page.navigate", {"url": "about:blank"})
            time.sleep(0.2)
            page.open(url)
            t = wait(page, "(() => { const t = window.fditInspector && fditInspector.timings();"
                           " return t && t.firstFrame !== undefined && t; })()")
            firsts.append(t["firstFrame"])
            readies.append(t["ready"])
            reads.append(t["openEnd"] - t["openStart"])
        print("open: navigation to the first frame with the trace, ms: %s; target <= 2000"
              % spread(firsts))
        print("      of which the runtime ready (code compiled, fonts rasterised): %s" % spread(readies))
        print("      and reading and indexing the trace: %s" % spread(reads))

        state = page.eval("fditInspector.state()")
        print("memory with %s (%.2f MB file, %.2f MB decoded): WebAssembly %.1f MB (%.1f x the "
              "decoded trace), malloc in use %.1f MB (%.1f x); target <= 4 x"
              % (state["trace"], state["file_bytes"] / 1e6, state["decoded_bytes"] / 1e6,
                 state["heap_bytes"] / 1e6, state["heap_bytes"] / state["decoded_bytes"],
                 state["heap_in_use"] / 1e6, state["heap_in_use"] / state["decoded_bytes"]))

        page.key("Home")
        wait(page, "fditInspector.state().kind === 'query'")
        frame_ms, presented_ms = {"ArrowRight": [], "ArrowDown": []}, {"ArrowRight": [], "ArrowDown": []}
        parts = {"ArrowRight": [], "ArrowDown": []}
        for i in range(args.moves):
            key = "ArrowRight" if i % 2 == 0 else "ArrowDown"
            before = page.eval("fditInspector.state().link")
            page.eval("fditInspector._lastMove = fditInspector.timings().inputToPresented")
            page.key(key)
            wait(page, "fditInspector.state().link !== %r" % before, 10)
            t = wait(page, "(() => { const t = fditInspector.timings();"
                           " return t.inputToPresented !== fditInspector._lastMove && t; })()", 10)
            frame_ms[key].append(t["inputToFrame"])
            parts[key].append((t["moveUiMs"], t["moveGlMs"]))
            presented_ms[key].append(t["inputToPresented"])
            time.sleep(0.05)
        for key, what in (("ArrowRight", "step (Right)"), ("ArrowDown", "query (Down)")):
            print("move %s: key to frame drawn, ms: %s" % (what, spread(frame_ms[key])))
            print("      key to the next animation frame after it: %s; target <= 50"
                  % spread(presented_ms[key]))
            print("      that frame: the UI built %s, handed to WebGL %s"
                  % (spread([u for u, _ in parts[key]]), spread([g for _, g in parts[key]])))
        problems = page.problems(0)
        if problems:
            print("problems: %s" % problems)
    return 0


if __name__ == "__main__":
    sys.exit(main())

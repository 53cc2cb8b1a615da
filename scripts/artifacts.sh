#!/usr/bin/env bash
# What a reviewer opens after CI (.ci/run calls it after the tests): out/artifacts/ with
#   README.html            a short page linking everything below
#   inspector.html         the inspector in the browser, this run's trace embedded: any
#                          query, step, batch, slice; inspector.html#query=N&step=S links one
#   gallery/index.html     every figure of gallery/ (PNG; 2-D also SVG, PDF), captions, commands
#   stepper-query.html     one query's refinement steps, to step through in a browser
#   stepper-run.html       the whole run, batch by batch
#   inspector-*.png        the inspector, drawn offscreen (a refined query; the final state)
#   corridor.fdtrace.zst   the trace all of those but the gallery draw (fdit trace info, ...)
# then opens every page in headless Chromium (tests/browser/check_pages.py) and fails if one
# does not work. The run is the quickstart's: deterministic, the same on every machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
bash scripts/web.sh >/dev/null  # the web inspector (built by the test command already)
fdit=./build/fdit
out=out/artifacts
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)

trace=$out/corridor.fdtrace.zst
$fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1 --batches 6 --time 60 \
  --trace "$trace" >/dev/null
$fdit render "$trace" --pick most-steps --all-steps --zoom steps --out "$out/stepper-query.html"
bash scripts/web.sh --embed "$trace" "$out/inspector.html"
$fdit render "$trace" --all-batches --out "$out/stepper-run.html"
$fdit inspect "$trace" --pick most-steps --screenshot "$out/inspector-query.png" >/dev/null
$fdit inspect "$trace" --screenshot "$out/inspector-final.png" >/dev/null
$fdit gallery gallery --out "$out/gallery" -j "${FDIT_JOBS:-2}" >"$out/gallery.log"
tail -n 1 "$out/gallery.log"
rm -rf "$out/gallery/logs"  # the jobs' own output; gallery.log has the summary

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
query=$(sed -n 's:.*<title>\(.*\)</title>.*:\1:p' "$out/stepper-query.html" | sed 's/&amp;/\&/g')
# The stepper's query, for a link into the inspector at its chosen step.
number=$(echo "$query" | sed -n 's/.*query \([0-9][0-9]*\).*/\1/p' | head -n 1)
size=$(du -h "$trace" | cut -f1)
cat >"$out/README.html" <<EOF
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>fdit CI artifacts (commit $commit)</title>
<style>
body { font-family: "DejaVu Sans", sans-serif; margin: 2em; max-width: 52em; color: #262626; }
li { margin: 0.5em 0; }
code { background: #f2f2f2; padding: 0 0.2em; }
img { max-width: 24em; border: 1px solid #ddd; vertical-align: top; }
</style>
</head>
<body>
<h1>fdit CI artifacts (commit $commit)</h1>
<p>What this commit's CI drew. Everything opens offline, from this folder.</p>
<ul>
<li><a href="inspector.html"><b>The inspector</b></a>: this run in your browser, from this
file alone (WebAssembly; nothing is fetched). Every query, refinement step and batch, the
charges, layers and slice axes; &larr; &rarr; step, &uarr; &darr; query, Page Up/Down the
refined queries. The address names what you look at, so a moment can be linked: for example
<a href="inspector.html#query=$number">query $number</a> of the stepper below. Drop any other
trace on the page to look at it instead.</li>
<li><a href="gallery/index.html">The gallery</a>: every figure of the paper that
<code>gallery/</code> makes, as PNG (the 2-D ones also as SVG and PDF), each with its caption
and the commands that remake it.</li>
<li><a href="stepper-query.html">A query's refinement steps</a> ($query), to step through with
&larr; &rarr;, the buttons or the slider.</li>
<li><a href="stepper-run.html">The whole run, batch by batch</a>.</li>
<li>The inspector, drawn offscreen: <a href="inspector-query.png">that query</a> and
<a href="inspector-final.png">the end of the run</a>.<br>
<a href="inspector-query.png"><img src="inspector-query.png" alt="the inspector at the query"></a></li>
<li><a href="corridor.fdtrace.zst">The trace</a> ($size) of the run the steppers and the inspector
draw: <code>fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1 --batches 6</code>
(the same on every machine). Read it with <code>fdit trace info</code>, <code>fdit-inspect</code>
or <code>fdit trace export --csv</code>.</li>
</ul>
</body>
</html>
EOF

pages=("$out/README.html" "$out/stepper-query.html" "$out/stepper-run.html" "$out/gallery/index.html")
set +e
python3 tests/browser/check_pages.py "${pages[@]}"
status=$?
if [ "$status" -eq 0 ]; then
  python3 tests/browser/check_inspector.py --page "$out/inspector.html"
  status=$?
fi
set -e
if [ "$status" -eq 77 ]; then
  if [ -n "${CI:-}" ]; then
    echo "artifacts: CI must check the pages in a browser (scripts/deps.sh --tests installs chromium)"
    exit 1
  fi
  echo "artifacts: no Chromium here, so the pages were not opened in a browser"
elif [ "$status" -ne 0 ]; then
  exit "$status"
fi
echo "artifacts: $out ($(du -sh "$out" | cut -f1), $(($(date +%s) - start)) s)"

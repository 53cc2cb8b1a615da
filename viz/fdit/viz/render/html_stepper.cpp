#include "fdit/viz/render/html_stepper.h"

#include <cstdint>
#include <stdexcept>

#include "fdit/common/output_file.h"
#include "fdit/viz/common/markup_escape.h"

namespace fdit::viz {
namespace {

std::string base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16 |
                            std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                            std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
    for (int shift = 18; shift >= 0; shift -= 6) out += kDigits[(v >> shift) & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Shows frame i, keeps the slider, the label and the buttons in step; the arrow keys, Home
// and End move too (not with a modifier: Alt+Left is the browser's Back).
constexpr const char* kScript = R"(
const frames = document.querySelectorAll('main figure');
const slider = document.getElementById('at');
const label = document.getElementById('label');
const prev = document.getElementById('prev'), next = document.getElementById('next');
function show(i) {
  i = Math.max(0, Math.min(frames.length - 1, i));
  frames.forEach((f, k) => { f.hidden = k !== i; });
  slider.value = i;
  label.textContent = frames[i].dataset.label;
  prev.disabled = i === 0;
  next.disabled = i === frames.length - 1;
  document.body.dataset.frame = i;
}
prev.onclick = () => show(+slider.value - 1);
next.onclick = () => show(+slider.value + 1);
slider.oninput = () => show(+slider.value);
document.addEventListener('keydown', (e) => {
  if (e.altKey || e.ctrlKey || e.metaKey) return;
  const moves = {ArrowLeft: -1, ArrowRight: 1, Home: -Infinity, End: Infinity};
  if (e.key in moves) { show(+slider.value + moves[e.key]); e.preventDefault(); }
});
show(0);
)";

// The header keeps its height; the frame takes the rest of the window and is scaled into it
// whole (object-fit), so the figure's own caption shows too.
constexpr const char* kStyle = R"(
html, body { height: 100%; margin: 0; }
body { display: flex; flex-direction: column; font-family: "DejaVu Sans", sans-serif;
       color: #262626; background: #f6f6f6; }
header { flex: none; padding: 0.5em 1em 0.5em; background: #fff; border-bottom: 1px solid #ddd; }
h1 { font-size: 1.1em; margin: 0; }
.sub { font-size: 0.8em; color: #666; margin: 0.2em 0 0.45em; }
nav { display: flex; flex-wrap: wrap; gap: 0.4em 0.8em; align-items: center; }
nav button { font-size: 1.05em; min-width: 2.6em; }
nav input[type=range] { flex: 0 1 22em; min-width: 8em; }
#label { font-weight: bold; }
main { flex: 1 1 0; min-height: 0; position: relative; }
main figure { position: absolute; top: 0.5em; right: 0.5em; bottom: 0.5em; left: 0.5em; margin: 0; }
main figure[hidden] { display: none; }
main figure img { display: block; width: 100%; height: 100%; object-fit: contain; }
)";

}  // namespace

std::string htmlStepper(const StepperPage& p) {
  if (p.frames.empty()) throw std::invalid_argument("a stepper page needs at least one frame");
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>";
  appendEscaped(page, p.title);
  page += "</title>\n<style>";
  page += kStyle;
  page += "</style>\n</head>\n<body data-frame=\"0\">\n<header>\n<h1>";
  appendEscaped(page, p.title);
  page += "</h1>\n";
  if (!p.subtitle.empty()) {
    page += "<p class=\"sub\">";
    appendEscaped(page, p.subtitle);
    page += "</p>\n";
  }
  page +=
      "<nav><button id=\"prev\" title=\"previous (left arrow; Home: the first)\">&larr;</button>";
  page += "<input id=\"at\" type=\"range\" aria-label=\"frame\" min=\"0\" max=\"" +
          std::to_string(p.frames.size() - 1) +
          "\" value=\"0\"><button id=\"next\" title=\"next (right arrow; End: the last)\">"
          "&rarr;</button>";
  page += "<span id=\"label\">";
  appendEscaped(page, p.frames.front().label);  // the page reads without the script too
  page += "</span></nav>\n</header>\n<main>\n";
  for (std::size_t i = 0; i < p.frames.size(); ++i) {
    page += "<figure data-label=\"";
    appendEscaped(page, p.frames[i].label);
    page += "\"";
    if (i > 0) page += " hidden";  // without the script: the first frame
    page += "><img alt=\"";
    appendEscaped(page, p.frames[i].label);
    page += "\" src=\"data:image/svg+xml;base64," + base64(p.frames[i].svg) + "\"></figure>\n";
  }
  page += "</main>\n<script>";
  page += kScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

void writeHtmlStepper(const std::string& path, const StepperPage& p) {
  const std::string page = htmlStepper(p);
  OutputFile out(path);
  out.stream() << page;
  out.commit();
}

}  // namespace fdit::viz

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

// Shows frame i of n, keeps the slider, the label and the buttons in step; arrow keys, Home
// and End move too.
constexpr const char* kScript = R"(
const frames = document.querySelectorAll('figure');
const slider = document.getElementById('at');
const label = document.getElementById('label');
function show(i) {
  i = Math.max(0, Math.min(frames.length - 1, i));
  frames.forEach((f, k) => { f.hidden = k !== i; });
  slider.value = i;
  label.textContent = (i + 1) + ' / ' + frames.length + ': ' + frames[i].dataset.label;
}
document.getElementById('prev').onclick = () => show(+slider.value - 1);
document.getElementById('next').onclick = () => show(+slider.value + 1);
slider.oninput = () => show(+slider.value);
document.addEventListener('keydown', (e) => {
  const moves = {ArrowLeft: -1, ArrowRight: 1, Home: -Infinity, End: Infinity};
  if (e.key in moves) { show(+slider.value + moves[e.key]); e.preventDefault(); }
});
show(0);
)";

}  // namespace

std::string htmlStepper(const std::string& title, const std::vector<StepperFrame>& frames) {
  if (frames.empty()) throw std::invalid_argument("a stepper page needs at least one frame");
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  appendEscaped(page, title);
  page +=
      "</title>\n<style>\n"
      "body { font-family: sans-serif; margin: 1em; color: #222; }\n"
      "nav { display: flex; gap: 0.6em; align-items: center; margin: 0.5em 0; }\n"
      "nav input[type=range] { flex: 1; max-width: 40em; }\n"
      "figure { margin: 0; } figure img { max-width: 100%; height: auto; border: 1px solid #ccc; "
      "}\n"
      "</style>\n</head>\n<body>\n<h1>";
  appendEscaped(page, title);
  page += "</h1>\n<nav><button id=\"prev\" title=\"previous (left arrow)\">&larr;</button>";
  page += "<input id=\"at\" type=\"range\" min=\"0\" max=\"" + std::to_string(frames.size() - 1) +
          "\" value=\"0\"><button id=\"next\" title=\"next (right arrow)\">&rarr;</button>";
  page += "<span id=\"label\"></span></nav>\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    page += "<figure data-label=\"";
    appendEscaped(page, frames[i].label);
    page += "\"";
    if (i > 0) page += " hidden";  // the page reads without the script: the first frame
    page += "><img alt=\"";
    appendEscaped(page, frames[i].label);
    page += "\" src=\"data:image/svg+xml;base64," + base64(frames[i].svg) + "\"></figure>\n";
  }
  page += "<script>";
  page += kScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

void writeHtmlStepper(const std::string& path, const std::string& title,
                      const std::vector<StepperFrame>& frames) {
  const std::string page = htmlStepper(title, frames);
  OutputFile out(path);
  out.stream() << page;
  out.commit();
}

}  // namespace fdit::viz

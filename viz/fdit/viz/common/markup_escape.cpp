#include "fdit/viz/common/markup_escape.h"

namespace fdit::viz {

void appendEscaped(std::string& out, std::string_view text, bool keep_space_runs) {
  char previous = 0;
  for (char c : text) {
    if (keep_space_runs && c == ' ' && previous == ' ') {
      out += "&#160;";
      continue;
    }
    previous = c;
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
}

}  // namespace fdit::viz

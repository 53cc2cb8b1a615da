#include "fdit/viz/inspector/inspector_fonts.h"

#include <imgui.h>
#include <stb_truetype.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <vector>

#include "fdit/viz/inspector/font_files.h"

namespace fdit::viz {
namespace {

// Everything the figures and panels write beyond ASCII: Latin-1 (· ±), Greek (Φ ρ), the
// subscript i, dashes and bullets, sub- and superscript digits, arrows, minus, ≤ ≥ and the
// triangles of the timeline's buttons, and the chosen step's tick.
const ImWchar kGlyphs[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x1D62, 0x1D62, 0x2010, 0x2027,
                           0x2030, 0x205E, 0x2070, 0x209F, 0x2190, 0x2199, 0x2211, 0x2212,
                           0x221A, 0x221A, 0x221E, 0x221E, 0x2248, 0x2248, 0x2260, 0x2265,
                           0x25A0, 0x25CF, 0x2713, 0x2713, 0};

// ImGui sizes of the figure's faces. Its text runs from about 0.5 to 1 times its base font
// (min(page) / 36): 12-25 px on a 900 px view, 14-29 in ImGui's units. Text is drawn from
// the next size up, scaled down by at most 1.4, which stays sharp. Bold marks a few labels
// and italic only the axis titles, so they get fewer sizes; each size costs atlas space and
// start-up time (about 10 ms each here).
constexpr float kRegularSizes[] = {13, 18, 25, 34};
constexpr float kBoldSizes[] = {13, 18, 25};
constexpr float kItalicSizes[] = {18, 25};

// (ascent - descent) / em of the font in `file`, from its own tables; 1 if it cannot be read.
double linePerEm(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (data.empty() ||
      !stbtt_InitFont(&info, data.data(), stbtt_GetFontOffsetForIndex(data.data(), 0)))
    return 1;
  return static_cast<double>(stbtt_ScaleForMappingEmToPixels(&info, 1)) /
         static_cast<double>(stbtt_ScaleForPixelHeight(&info, 1));
}

ImFont* addFont(ImFontAtlas& atlas, const std::string& file, float size) {
  ImFontConfig config;
  config.OversampleH = 2;
  config.OversampleV = 1;
  config.PixelSnapH = false;
  return atlas.AddFontFromFileTTF(file.c_str(), size, &config, kGlyphs);
}

}  // namespace

ImFont* InspectorFonts::figureFont(double size, bool bold_face, bool italic_face) const {
  const std::vector<ImFont*>& faces = bold_face && !bold.empty()       ? bold
                                      : italic_face && !italic.empty() ? italic
                                                                       : regular;
  if (faces.empty()) return ui;
  for (ImFont* f : faces) {
    if (f->FontSize >= size) return f;
  }
  return faces.back();
}

InspectorFonts loadInspectorFonts(ImFontAtlas& atlas, float ui_size) {
  InspectorFonts fonts;
  const DejaVuFiles files = findDejaVuFiles();
  const auto& sans = files.sans;
  const auto& sans_bold = files.bold;
  const auto& sans_italic = files.oblique;
  const auto& mono = files.mono;
  if (!sans) {
    fonts.warning =
        "DejaVu Sans was not found (Debian: fonts-dejavu-core); using ImGui's own font, "
        "which lacks Greek letters";
    ImFontConfig config;
    config.SizePixels = ui_size;
    fonts.ui = fonts.ui_bold = fonts.mono = atlas.AddFontDefault(&config);
    return fonts;
  }
  fonts.line_per_em = linePerEm(*sans);
  fonts.ui = addFont(atlas, *sans, ui_size);  // the first font is ImGui's default
  fonts.ui_bold = sans_bold ? addFont(atlas, *sans_bold, ui_size) : fonts.ui;
  fonts.mono = mono ? addFont(atlas, *mono, ui_size - 1) : fonts.ui;
  for (const float size : kRegularSizes) fonts.regular.push_back(addFont(atlas, *sans, size));
  for (const float size : kBoldSizes) {
    if (sans_bold) fonts.bold.push_back(addFont(atlas, *sans_bold, size));
  }
  for (const float size : kItalicSizes) {
    if (sans_italic) fonts.italic.push_back(addFont(atlas, *sans_italic, size));
  }
  return fonts;
}

}  // namespace fdit::viz

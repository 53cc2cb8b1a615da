#pragma once

// The inspector's type: DejaVu (the face the PNG and SVG figures use, found through
// fontconfig) rasterised into the ImGui font atlas for the panels and, at a few sizes and
// styles, for the slice figure, so its text reads as in the files.

#include <string>
#include <vector>

struct ImFont;
struct ImFontAtlas;

namespace fdit::viz {

struct InspectorFonts {
  ImFont* ui = nullptr;  // panels
  ImFont* ui_bold = nullptr;
  ImFont* mono = nullptr;  // numbers in tables
  // The figure's faces, each at ascending sizes.
  std::vector<ImFont*> regular, bold, italic;
  // ImGui sizes a font by its line (ascent + descent), Cairo and SVG by its em: a figure text
  // of `size` px is drawn at size * line_per_em in ImGui's units to come out the same.
  double line_per_em = 1;
  // Set when DejaVu was not found and ImGui's own font stands in (no Greek letters).
  std::string warning;

  // The face for `size` (ImGui's units): the smallest rasterised at or above it (text is scaled
  // down from it, which stays sharp), else the largest; a style not loaded falls back to regular.
  ImFont* figureFont(double size, bool bold_face, bool italic_face) const;
};

// Adds the fonts to `atlas` (before it is built) with panels at `ui_size` px.
InspectorFonts loadInspectorFonts(ImFontAtlas& atlas, float ui_size);

}  // namespace fdit::viz

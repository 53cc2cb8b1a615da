#pragma once

// DIR/index.html: one self-contained page listing every figure the gallery made, its panels
// (relative links to the PNG/SVG files), their captions and the exact commands that remake
// each file.

#include <string>
#include <vector>

namespace fdit::viz::gallery {

struct IndexPanel {
  std::string stem;
  std::vector<std::string> files;     // names relative to the page
  std::string caption;                // placeholders filled
  std::vector<std::string> commands;  // shell lines, run from the gallery's working directory
  std::string error;                  // non-empty: the panel failed, and why
};

struct IndexFigure {
  std::string figure, title, caption, recipe;
  std::vector<IndexPanel> panels;
};

// Writes the page (OutputFile: it appears only complete). `footer` says how it was made.
void writeIndexHtml(const std::string& path, const std::vector<IndexFigure>& figures,
                    const std::string& footer);

// The page's figures as JSON (DIR/index.json, schema fdit-gallery-index/1), so that a later
// `fdit gallery --only` can keep the entries it does not redraw. Reading throws
// std::runtime_error for a file that is not such a manifest.
void writeIndexManifest(const std::string& path, const std::vector<IndexFigure>& figures);
std::vector<IndexFigure> readIndexManifest(const std::string& path);

}  // namespace fdit::viz::gallery

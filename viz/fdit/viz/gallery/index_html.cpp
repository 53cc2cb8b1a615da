#include "fdit/viz/gallery/index_html.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "fdit/common/output_file.h"
#include "fdit/viz/common/markup_escape.h"

namespace fdit::viz::gallery {
namespace {

bool isSvg(const std::string& file) {
  return file.size() > 4 && file.compare(file.size() - 4, 4, ".svg") == 0;
}

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 2em; color: #262626; max-width: 110em; }
h1 { font-size: 1.5em; }
h2 { font-size: 1.2em; margin-top: 2.2em; border-bottom: 1px solid #ccc; }
.caption { max-width: 60em; }
.recipe { color: #777; font-size: 0.85em; }
.panels { display: flex; flex-wrap: wrap; gap: 1.2em; align-items: flex-start; }
figure { margin: 0; width: 26em; }
figure img { width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; margin-top: 0.3em; }
.files { font-family: monospace; font-size: 0.85em; }
details { font-size: 0.8em; margin-top: 0.3em; }
pre { white-space: pre-wrap; word-break: break-all; background: #f4f4f4; padding: 0.4em; }
.error { color: #b00; }
)";

}  // namespace

void writeIndexHtml(const std::string& path, const std::vector<IndexFigure>& figures,
                    const std::string& footer) {
  OutputFile file(path);
  std::ostream& out = file.stream();
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<title>fdit gallery</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
      << "<h1>fdit gallery: the paper's figures from real runs</h1>\n<p>Every panel below was "
         "drawn from a trace of a real planner run. Under each panel are the commands that "
         "remake it, run from the folder the gallery was made in.</p>\n";
  out << "<ul>\n";
  for (const IndexFigure& f : figures) {
    out << "<li><a href=\"#" << escaped(f.figure) << "\">"
        << escaped(f.title.empty() ? f.figure : f.title) << "</a></li>\n";
  }
  out << "</ul>\n";
  for (const IndexFigure& f : figures) {
    out << "<h2 id=\"" << escaped(f.figure) << "\">"
        << escaped(f.title.empty() ? f.figure : f.title) << "</h2>\n";
    if (!f.caption.empty()) out << "<p class=\"caption\">" << escaped(f.caption) << "</p>\n";
    out << "<p class=\"recipe\">recipe " << escaped(f.recipe) << "</p>\n<div class=\"panels\">\n";
    for (const IndexPanel& p : f.panels) {
      out << "<figure>\n";
      if (p.error.empty() && !p.files.empty()) {
        const std::string& shown = p.files.front();
        out << "<a href=\"" << escaped(shown) << "\"><img src=\"" << escaped(shown) << "\" alt=\""
            << escaped(p.stem) << "\"" << (isSvg(shown) ? "" : " loading=\"lazy\"") << "></a>\n";
      }
      out << "<figcaption>";
      if (!p.caption.empty()) out << escaped(p.caption) << "<br>";
      out << "<span class=\"files\">";
      for (std::size_t i = 0; i < p.files.size(); ++i) {
        out << (i ? " &middot; " : "") << "<a href=\"" << escaped(p.files[i]) << "\">"
            << escaped(p.files[i]) << "</a>";
      }
      out << "</span>";
      if (!p.error.empty()) out << "<br><span class=\"error\">" << escaped(p.error) << "</span>";
      out << "</figcaption>\n<details><summary>command</summary><pre>";
      for (const std::string& c : p.commands) out << escaped(c) << "\n";
      out << "</pre></details>\n</figure>\n";
    }
    out << "</div>\n";
  }
  out << "<hr>\n<p class=\"recipe\">" << escaped(footer) << "</p>\n</body>\n</html>\n";
  file.commit();
}

constexpr const char* kManifestSchema = "fdit-gallery-index/1";

void writeIndexManifest(const std::string& path, const std::vector<IndexFigure>& figures) {
  nlohmann::ordered_json j;
  j["schema"] = kManifestSchema;
  j["figures"] = nlohmann::ordered_json::array();
  for (const IndexFigure& f : figures) {
    nlohmann::ordered_json fig = {{"figure", f.figure},
                                  {"title", f.title},
                                  {"caption", f.caption},
                                  {"recipe", f.recipe},
                                  {"panels", nlohmann::ordered_json::array()}};
    for (const IndexPanel& p : f.panels) {
      fig["panels"].push_back({{"stem", p.stem},
                               {"files", p.files},
                               {"caption", p.caption},
                               {"commands", p.commands},
                               {"error", p.error}});
    }
    j["figures"].push_back(std::move(fig));
  }
  OutputFile file(path);
  file.stream() << j.dump(1) << "\n";
  file.commit();
}

std::vector<IndexFigure> readIndexManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("schema") != kManifestSchema)
      throw std::runtime_error("not " + std::string(kManifestSchema));
    std::vector<IndexFigure> figures;
    for (const auto& fig : j.at("figures")) {
      IndexFigure f{fig.at("figure"), fig.at("title"), fig.at("caption"), fig.at("recipe"), {}};
      for (const auto& p : fig.at("panels")) {
        f.panels.push_back({p.at("stem"), p.at("files").get<std::vector<std::string>>(),
                            p.at("caption"), p.at("commands").get<std::vector<std::string>>(),
                            p.at("error")});
      }
      figures.push_back(std::move(f));
    }
    return figures;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace fdit::viz::gallery

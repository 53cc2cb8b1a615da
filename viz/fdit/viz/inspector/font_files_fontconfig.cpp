// The desktop's DejaVu files, as fontconfig finds them.

#include <fontconfig/fontconfig.h>

#include "fdit/viz/inspector/font_files.h"

namespace fdit::viz {
namespace {

// The file of the face fontconfig picks for `pattern` if it is the DejaVu family asked for.
std::optional<std::string> dejaVuFile(const char* pattern) {
  FcPattern* asked = FcNameParse(reinterpret_cast<const FcChar8*>(pattern));
  if (asked == nullptr) return std::nullopt;
  FcConfigSubstitute(nullptr, asked, FcMatchPattern);
  FcDefaultSubstitute(asked);
  FcResult result = FcResultNoMatch;
  FcPattern* found = FcFontMatch(nullptr, asked, &result);
  FcPatternDestroy(asked);
  if (found == nullptr) return std::nullopt;
  std::optional<std::string> file;
  FcChar8* family = nullptr;
  FcChar8* path = nullptr;
  // fontconfig always answers with something; only DejaVu has every glyph the inspector uses.
  if (FcPatternGetString(found, FC_FAMILY, 0, &family) == FcResultMatch &&
      FcPatternGetString(found, FC_FILE, 0, &path) == FcResultMatch &&
      std::string(reinterpret_cast<const char*>(family)).rfind("DejaVu", 0) == 0) {
    file = reinterpret_cast<const char*>(path);
  }
  FcPatternDestroy(found);
  return file;
}

}  // namespace

DejaVuFiles findDejaVuFiles() {
  FcInit();
  DejaVuFiles files;
  files.sans = dejaVuFile("DejaVu Sans");
  files.bold = dejaVuFile("DejaVu Sans:bold");
  files.oblique = dejaVuFile("DejaVu Sans:oblique");
  files.mono = dejaVuFile("DejaVu Sans Mono");
  return files;
}

}  // namespace fdit::viz

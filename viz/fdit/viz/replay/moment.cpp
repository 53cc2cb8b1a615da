#include "fdit/viz/replay/moment.h"

#include <cstdio>

namespace fdit::viz {

std::string Moment::describe() const {
  switch (kind) {
    case Kind::kFinal:
      return "final";
    case Kind::kBatch:
      return "batch " + std::to_string(batch);
    case Kind::kTime: {
      char text[48];
      std::snprintf(text, sizeof text, "t = %g s", time);
      return text;
    }
    case Kind::kQuery:
      return "query " + std::to_string(query) + " step " + std::to_string(step);
  }
  return "";
}

}  // namespace fdit::viz

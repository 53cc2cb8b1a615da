#include "fdit/trace/records/events.h"

namespace fdit::trace {

const char* typeName(EventType type) {
  switch (type) {
    case EventType::kHeader:
      return "header";
    case EventType::kBatch:
      return "batch";
    case EventType::kQuery:
      return "query";
    case EventType::kTree:
      return "tree";
    case EventType::kSolution:
      return "solution";
    case EventType::kEnd:
      return "end";
  }
  return "?";
}

const char* kindName(TreeEvent::Kind kind) {
  switch (kind) {
    case TreeEvent::Kind::kAdd:
      return "add";
    case TreeEvent::Kind::kRewire:
      return "rewire";
    case TreeEvent::Kind::kPrune:
      return "prune";
    case TreeEvent::Kind::kInvalidEdge:
      return "invalid_edge";
  }
  return "?";
}

}  // namespace fdit::trace

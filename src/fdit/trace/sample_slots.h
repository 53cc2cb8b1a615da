#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "fdit/trace/records/events.h"

namespace fdit::trace {

// Where each sample id's state sits in a replay's list of samples. A flat table indexed by id
// while the ids stay dense (a planner numbers its samples 0, 1, 2, ...), so copying a replay
// state (a checkpoint, a jump in the inspector) copies one array instead of allocating a node
// per sample; a hash map from the first id far past the table on (a hand-made or damaged
// trace), so no id can make the table huge.
class SampleSlots {
 public:
  std::optional<std::size_t> find(SampleId id) const;
  // `id` must not be there yet.
  void insert(SampleId id, std::size_t position);

 private:
  static constexpr std::uint32_t kEmpty = UINT32_MAX;
  void goSparse();

  std::vector<std::uint32_t> dense_;  // by id: the position, or kEmpty
  std::size_t count_ = 0;
  bool sparse_ = false;
  std::unordered_map<SampleId, std::size_t> map_;  // once sparse_
};

}  // namespace fdit::trace

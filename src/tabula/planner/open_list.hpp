// tabula::planner (internal) — the open list of the best-first search.
//
// A binary min-heap of (key, h, insertion order, state id): lower key first, then lower h, then
// the entry inserted first (FIFO). Entries are never removed early; the search skips stale ones
// when they come out (lazy deletion). Growth goes through the MemoryBudget.
#pragma once

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <vector>

#include "tabula/planner/memory_budget.hpp"
#include "tabula/planner/state_registry.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

struct OpenEntry {
  Cost key = 0;
  Cost h = 0;
  std::uint64_t order = 0;  ///< insertion counter, the final tie-breaker
  StateId id = kNoState;
};

class OpenList {
 public:
  /// The budget must outlive the open list.
  explicit OpenList(MemoryBudget& budget) : budget_(budget) {}

  /// False (and nothing inserted) when the budget does not allow the heap to grow.
  bool push(Cost key, Cost h, StateId id) {
    if (!budget_.reserve(heap_, heap_.size() + 1)) return false;
    heap_.push_back({key, h, next_order_++, id});
    std::push_heap(heap_.begin(), heap_.end(), comes_later);
    return true;
  }

  bool empty() const { return heap_.empty(); }

  /// Removes and returns the first entry. Precondition: !empty().
  OpenEntry pop() {
    std::pop_heap(heap_.begin(), heap_.end(), comes_later);
    const OpenEntry first = heap_.back();
    heap_.pop_back();
    return first;
  }

 private:
  // The heap's "less than": std::*_heap keep the greatest entry at the front, so ordering by
  // "comes later" puts the entry that comes first there.
  static bool comes_later(const OpenEntry& a, const OpenEntry& b) {
    return std::tie(a.key, a.h, a.order) > std::tie(b.key, b.h, b.order);
  }

  MemoryBudget& budget_;
  std::vector<OpenEntry> heap_;
  std::uint64_t next_order_ = 0;
};

}  // namespace tabula::planner

// tabula::planner (internal) — the registry of the states a search has seen.
//
// States are stored bit-packed and back to back in one arena (state id i at word offset
// i · words_per_state), so a state costs only its words plus a slot of the hash table. The table
// is open addressing with linear probing over state ids; each slot keeps 32 bits of the state's
// hash, so a probe rarely reads the arena for a state that is not the one looked for. The table
// doubles before its load factor would exceed 7/10. All growth goes through the MemoryBudget.
#pragma once

#include <cstdint>
#include <vector>

#include "tabula/planner/memory_budget.hpp"
#include "tabula/planner/state.hpp"

namespace tabula::planner {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = UINT32_MAX;

/// 64-bit hash of a state's words (splitmix64's finalizer chained over the words).
std::uint64_t hash_state(StateView s);

class StateRegistry {
 public:
  enum class Outcome : std::uint8_t { Found, Inserted, OutOfMemory };

  struct InsertResult {
    StateId id = kNoState;  ///< kNoState on OutOfMemory
    Outcome outcome = Outcome::OutOfMemory;
  };

  /// The budget must outlive the registry.
  StateRegistry(int words_per_state, MemoryBudget& budget);
  StateRegistry(const StateRegistry&) = delete;
  StateRegistry& operator=(const StateRegistry&) = delete;

  /// The id of s, registering s (copying its words) if it is new. s must have words_per_state
  /// words and must not point into this registry.
  InsertResult insert(StateView s);

  /// The words of a registered state; invalidated by the next insert.
  StateView state(StateId id) const {
    return {arena_.data() + static_cast<std::size_t>(id) * words_, words_};
  }

  std::size_t size() const { return size_; }

 private:
  struct Slot {
    StateId id = kNoState;
    std::uint32_t hash = 0;  ///< the low 32 bits of hash_state; also gives the home position
  };

  bool equals(StateId id, StateView s) const;
  bool grow_table();  ///< doubles the table; false if the budget does not allow it

  std::size_t words_;
  MemoryBudget& budget_;
  std::vector<Word> arena_;
  std::vector<Slot> table_;  ///< size a power of two
  std::size_t mask_ = 0;     ///< table_.size() - 1
  std::size_t size_ = 0;     ///< number of registered states
};

}  // namespace tabula::planner

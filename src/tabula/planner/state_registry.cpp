#include "tabula/planner/state_registry.hpp"

#include <algorithm>

namespace tabula::planner {
namespace {

// splitmix64's output function: a bijective mix with full avalanche.
std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

constexpr std::uint64_t kHashSeed = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio
constexpr std::size_t kInitialSlots = 1024;                 // a power of two
// Maximum load factor kMaxLoadNumerator / kMaxLoadDenominator.
constexpr std::size_t kMaxLoadNumerator = 7;
constexpr std::size_t kMaxLoadDenominator = 10;

}  // namespace

std::uint64_t hash_state(StateView s) {
  std::uint64_t h = kHashSeed;
  for (Word w : s) h = mix64(h ^ w);
  return h;
}

StateRegistry::StateRegistry(int words_per_state, MemoryBudget& budget)
    : words_(static_cast<std::size_t>(words_per_state)), budget_(budget) {}

bool StateRegistry::equals(StateId id, StateView s) const {
  const StateView stored = state(id);
  return std::equal(stored.begin(), stored.end(), s.begin());
}

bool StateRegistry::grow_table() {
  const std::size_t slots = table_.empty() ? kInitialSlots : 2 * table_.size();
  const std::uint64_t new_bytes = slots * sizeof(Slot);
  const std::uint64_t old_bytes = table_.size() * sizeof(Slot);
  if (!budget_.allocate(new_bytes)) return false;
  std::vector<Slot> bigger(slots);
  const std::size_t mask = slots - 1;
  for (const Slot& slot : table_) {
    if (slot.id == kNoState) continue;
    std::size_t pos = slot.hash & mask;
    while (bigger[pos].id != kNoState) pos = (pos + 1) & mask;
    bigger[pos] = slot;
  }
  table_.swap(bigger);
  mask_ = mask;
  budget_.release(old_bytes);
  return true;
}

StateRegistry::InsertResult StateRegistry::insert(StateView s) {
  const auto hash = static_cast<std::uint32_t>(hash_state(s));
  std::size_t pos = hash & mask_;
  if (!table_.empty()) {
    for (; table_[pos].id != kNoState; pos = (pos + 1) & mask_) {
      if (table_[pos].hash == hash && equals(table_[pos].id, s)) {
        return {table_[pos].id, Outcome::Found};
      }
    }
  }
  // New state: make room first, so that a refused growth leaves the registry unchanged.
  if (size_ >= kNoState) return {};
  if (!budget_.reserve(arena_, (size_ + 1) * words_)) return {};
  if ((size_ + 1) * kMaxLoadDenominator > table_.size() * kMaxLoadNumerator) {
    if (!grow_table()) return {};
    for (pos = hash & mask_; table_[pos].id != kNoState; pos = (pos + 1) & mask_) {
    }
  }
  const auto id = static_cast<StateId>(size_);
  arena_.insert(arena_.end(), s.begin(), s.end());
  table_[pos] = {id, hash};
  ++size_;
  return {id, Outcome::Inserted};
}

}  // namespace tabula::planner

// tabula::planner (internal) — the byte budget the search's containers grow within.
//
// The search counts what its containers have actually reserved (capacity × element size) and asks
// the budget before every growth, so an exceeded limit is reported as a value instead of ending in
// a huge allocation the kernel answers by killing the process. While a container reallocates, the
// old and the new buffer are alive together; the budget counts both, so the peak it records is an
// upper bound of the search's own heap use.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tabula::planner {

class MemoryBudget {
 public:
  explicit MemoryBudget(std::uint64_t limit_bytes) : limit_bytes_(limit_bytes) {}

  /// Makes v.capacity() ≥ needed: doubles the capacity (at least kMinimumCapacity elements),
  /// clamped to what the budget still allows. Returns false, leaving v unchanged, when even
  /// `needed` elements would not fit.
  template <class T>
  bool reserve(std::vector<T>& v, std::size_t needed) {
    if (v.capacity() >= needed) return true;
    const std::uint64_t old_bytes = v.capacity() * sizeof(T);
    const std::size_t wanted = std::max({needed, 2 * v.capacity(), kMinimumCapacity});
    // During the reallocation the old buffer is still alive, so only the rest of the budget is
    // available for the new one.
    const std::uint64_t available = limit_bytes_ - used_bytes_;
    const std::size_t affordable = static_cast<std::size_t>(available / sizeof(T));
    const std::size_t capacity = std::min(wanted, affordable);
    if (capacity < needed) return false;
    v.reserve(capacity);
    const std::uint64_t new_bytes = v.capacity() * sizeof(T);
    peak_bytes_ = std::max(peak_bytes_, used_bytes_ + new_bytes);
    used_bytes_ = used_bytes_ - old_bytes + new_bytes;
    return true;
  }

  /// For a container rebuilt wholesale (the hash table): true, and counted, when `bytes` more fit.
  bool allocate(std::uint64_t bytes) {
    if (bytes > limit_bytes_ - used_bytes_) return false;
    used_bytes_ += bytes;
    peak_bytes_ = std::max(peak_bytes_, used_bytes_);
    return true;
  }

  /// Returns bytes counted by allocate() once their buffer is freed.
  void release(std::uint64_t bytes) { used_bytes_ -= bytes; }

  std::uint64_t used_bytes() const { return used_bytes_; }
  std::uint64_t peak_bytes() const { return peak_bytes_; }

  /// The smallest capacity a container grows to, so that small searches reallocate rarely.
  static constexpr std::size_t kMinimumCapacity = 1024;

 private:
  std::uint64_t limit_bytes_;
  std::uint64_t used_bytes_ = 0;  ///< invariant: used_bytes_ ≤ limit_bytes_
  std::uint64_t peak_bytes_ = 0;
};

}  // namespace tabula::planner

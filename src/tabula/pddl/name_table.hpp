// tabula::pddl — a hash table from names to small values, for the lookups the parser and the
// grounder make once per term and per atom.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tabula::pddl {

/// A name -> value table for the lookups made once per term and per atom (the parser's objects,
/// predicates and functions; the grounder's objects and predicates): open addressing with linear
/// probing in a power-of-two array of slots, each with its name's hash, so that a lookup is one
/// hash, a probe or two and one comparison, with no node to follow and no division
/// (std::unordered_map's per-lookup cost dominated the parse of a grounded domain). Names are
/// copied in; values are small and copyable. No removal.
template <typename Value>
class NameTable {
 public:
  /// Adds name -> value unless `name` is there already; returns whether it was added.
  bool emplace(std::string_view name, Value value) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    const std::uint32_t hash = hash_of(name);
    Slot& slot = slots_[probe(name, hash)];
    if (slot.key != kEmpty) return false;
    keys_.emplace_back(name);
    slot = Slot{hash, static_cast<std::uint32_t>(keys_.size() - 1), value};
    return true;
  }
  bool insert(std::string_view name) { return emplace(name, Value{}); }

  /// The value of `name`; null when it is not in the table.
  const Value* find(std::string_view name) const {
    if (slots_.empty()) return nullptr;
    const Slot& slot = slots_[probe(name, hash_of(name))];
    return slot.key == kEmpty ? nullptr : &slot.value;
  }
  std::size_t count(std::string_view name) const { return find(name) != nullptr ? 1 : 0; }
  /// The value of `name`, which must be in the table (std::out_of_range otherwise, as map::at).
  const Value& at(std::string_view name) const {
    const Value* value = find(name);
    if (value == nullptr) throw std::out_of_range("NameTable::at: no such name");
    return *value;
  }
  std::size_t size() const { return keys_.size(); }

 private:
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  /// Slots of an empty table's first allocation (a power of two).
  static constexpr std::size_t kFirstSlots = 16;
  struct Slot {
    std::uint32_t hash = 0;
    std::uint32_t key = kEmpty;  ///< index in keys_, kEmpty for a free slot
    Value value{};
  };

  /// Names of up to 16 bytes (nearly all) are hashed from two overlapping words of 8 (or 4)
  /// bytes, the first and the last: a few instructions instead of a loop over the bytes; names
  /// of 8 to 16 bytes are compared the same way, shorter ones byte by byte. Longer names fall
  /// back to FNV-1a and a byte comparison.
  static constexpr std::size_t kWordBytes = 8;
  static constexpr std::size_t kHalfWordBytes = 4;

  static std::uint64_t load(const char* p, std::size_t bytes) {
    if (bytes == kWordBytes) {
      std::uint64_t v = 0;
      std::memcpy(&v, p, kWordBytes);
      return v;
    }
    std::uint32_t v = 0;
    std::memcpy(&v, p, kHalfWordBytes);
    return v;
  }

  /// The first and last bytes of a name of at most 16 bytes, as two numbers that determine it
  /// (with its length).
  static std::pair<std::uint64_t, std::uint64_t> short_words(std::string_view name) {
    const std::size_t n = name.size();
    const char* const p = name.data();
    if (n >= kWordBytes) return {load(p, kWordBytes), load(p + n - kWordBytes, kWordBytes)};
    if (n >= kHalfWordBytes) {
      return {load(p, kHalfWordBytes), load(p + n - kHalfWordBytes, kHalfWordBytes)};
    }
    if (n == 0) return {0, 0};
    // 1 to 3 bytes: the first, middle and last byte are all of them.
    const auto byte = [](char c) {
      return static_cast<std::uint64_t>(static_cast<unsigned char>(c));
    };
    return {byte(p[0]) | (byte(p[n / 2]) << kBitsPerByte) |
                (byte(p[n - 1]) << (2 * kBitsPerByte)),
            0};
  }

  static constexpr std::size_t kMaxShortName = 2 * kWordBytes;
  static constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
  static constexpr std::uint64_t kFnvPrime = 1099511628211ULL;
  static constexpr unsigned kBitsPerByte = 8;
  static constexpr unsigned kHalfHashBits = 32;
  /// Odd 64-bit multipliers that spread every input bit over the high bits (2^64 / golden
  /// ratio, and splitmix64's first multiplier).
  static constexpr std::uint64_t kGoldenMultiplier = 0x9E3779B97F4A7C15ULL;
  static constexpr std::uint64_t kMixMultiplier = 0xBF58476D1CE4E5B9ULL;

  static bool same_bytes(std::string_view a, std::string_view b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] != b[i]) return false;
    }
    return true;
  }

  static std::uint32_t hash_of(std::string_view name) {
    if (name.size() > kMaxShortName) {
      std::uint64_t hash = kFnvOffsetBasis;  // FNV-1a
      for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * kFnvPrime;
      return static_cast<std::uint32_t>(hash ^ (hash >> kHalfHashBits));
    }
    const auto [first, last] = short_words(name);
    std::uint64_t h = (first * kGoldenMultiplier) ^ (last + name.size());
    h *= kMixMultiplier;
    return static_cast<std::uint32_t>(h >> kHalfHashBits);  // the well-mixed high half
  }

  /// Called once the hashes matched, so nearly always for equal names.
  static bool same_name(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    if (n != b.size()) return false;
    if (n < kWordBytes || n > kMaxShortName) return same_bytes(a, b);
    const std::size_t last = n - kWordBytes;
    return load(a.data(), kWordBytes) == load(b.data(), kWordBytes) &&
           load(a.data() + last, kWordBytes) == load(b.data() + last, kWordBytes);
  }

  /// The index of the slot holding `name`, or of the free slot where it would go (the table is
  /// never full).
  std::size_t probe(std::string_view name, std::uint32_t hash) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      const Slot& slot = slots_[i];
      if (slot.key == kEmpty) return i;
      if (slot.hash == hash && same_name(keys_[slot.key], name)) return i;
    }
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? kFirstSlots : 2 * old.size(), Slot{});
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.key == kEmpty) continue;
      std::size_t i = s.hash & mask;
      while (slots_[i].key != kEmpty) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::vector<std::string> keys_;
};

}  // namespace tabula::pddl

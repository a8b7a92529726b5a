// tabula::planner — the delete relaxation of a Task, built once and shared by the relaxation
// heuristics (hmax, lmcut, ff), plus the small tools their explorations use.
//
// Relaxed operators ("unary-or-multi-effect", as in Fast Downward's relaxation heuristics):
//   - per task operator o with a non-empty unconditional add list: pre = o.pre, adds = o.add;
//   - per conditional effect e of o with a non-empty add list: pre = o.pre ∪ e.condition,
//     adds = e.add;
//   both with cost o.cost and source o. Deletes are dropped; relaxed operators that add nothing
//   are dropped as well (they cannot matter in the relaxation);
//   - per axiom: pre = its body, adds = its head, cost 0, source kNoSourceOperator.
//   Complements of derived facts are dropped from every precondition (and the goal): they are
//   not monotone, so treating them as always reachable keeps the relaxation admissible (h^max
//   with axioms as zero-cost operators, as in Fast Downward's relaxation heuristics).
// Two artificial facts follow the task's facts: `always_true_fact()` holds in every state and is
// the only precondition of every relaxed operator whose precondition would otherwise be empty
// (LM-cut needs every operator to have a precondition to choose), and `goal_fact()` is added by the
// artificial goal operator (cost 0, pre = the goal, or always_true for an empty goal, source -1).
// Everything is stored in flat CSR arrays so the explorations touch contiguous memory.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "tabula/planner/state.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

using RelaxedOperatorId = std::int32_t;

/// The source of the artificial goal operator (it stands for no task operator).
inline constexpr OperatorId kNoSourceOperator = -1;

class RelaxedTask {
 public:
  explicit RelaxedTask(const Task& task);

  int num_task_facts() const { return num_task_facts_; }
  /// Task facts plus the two artificial ones.
  int num_facts() const { return num_task_facts_ + kNumArtificialFacts; }
  FactId always_true_fact() const { return num_task_facts_; }
  FactId goal_fact() const { return num_task_facts_ + 1; }

  /// Relaxed operators including the goal operator (which is the last one).
  int num_operators() const { return static_cast<int>(cost_.size()); }
  RelaxedOperatorId goal_operator() const { return num_operators() - 1; }

  /// Sorted, unique, never empty.
  std::span<const FactId> preconditions(RelaxedOperatorId op) const {
    return slice(pre_facts_, pre_begin_, op);
  }
  /// Sorted, unique, never empty.
  std::span<const FactId> adds(RelaxedOperatorId op) const {
    return slice(add_facts_, add_begin_, op);
  }
  /// The relaxed operators with fact f in their precondition, ascending.
  std::span<const RelaxedOperatorId> precondition_of(FactId f) const {
    return slice(precondition_of_, precondition_of_begin_, f);
  }
  /// The relaxed operators adding fact f, ascending.
  std::span<const RelaxedOperatorId> achievers(FactId f) const {
    return slice(achievers_, achievers_begin_, f);
  }
  Cost cost(RelaxedOperatorId op) const { return cost_[op]; }
  /// All operator costs, indexed by relaxed operator id (for copying into scratch arrays).
  const std::vector<Cost>& costs() const { return cost_; }
  /// The number of preconditions of every relaxed operator, indexed by relaxed operator id.
  const std::vector<int>& num_preconditions() const { return num_preconditions_; }
  /// The task operator a relaxed operator comes from, or kNoSourceOperator for the goal operator.
  OperatorId source(RelaxedOperatorId op) const { return source_[op]; }
  int num_task_operators() const { return num_task_operators_; }
  /// Sum over the relaxed operators of their number of adds (a bound used to reserve queues).
  std::size_t total_adds() const { return add_facts_.size(); }

 private:
  static constexpr int kNumArtificialFacts = 2;

  template <typename T>
  static std::span<const T> slice(const std::vector<T>& data, const std::vector<int>& begin,
                                  int index) {
    const auto first = static_cast<std::size_t>(begin[static_cast<std::size_t>(index)]);
    const auto last = static_cast<std::size_t>(begin[static_cast<std::size_t>(index) + 1]);
    return std::span<const T>(data.data() + first, last - first);
  }

  int num_task_facts_ = 0;
  int num_task_operators_ = 0;
  std::vector<int> pre_begin_;  ///< CSR offsets, num_operators() + 1 entries
  std::vector<FactId> pre_facts_;
  std::vector<int> add_begin_;
  std::vector<FactId> add_facts_;
  std::vector<Cost> cost_;
  std::vector<int> num_preconditions_;
  std::vector<OperatorId> source_;
  std::vector<int> precondition_of_begin_;  ///< num_facts() + 1 entries
  std::vector<RelaxedOperatorId> precondition_of_;
  std::vector<int> achievers_begin_;
  std::vector<RelaxedOperatorId> achievers_;
};

/// Calls visit(f) for every true fact f < num_facts of s, ascending, walking the set bits of each
/// word (std::countr_zero) rather than testing every fact.
template <typename Visit>
inline void for_each_true_fact(StateView s, int num_facts, Visit&& visit) {
  for (std::size_t w = 0; w < s.size(); ++w) {
    Word bits = s[w];
    while (bits != 0) {
      const auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      if (f >= num_facts) return;  // unused high bits are zero by contract; be safe anyway
      visit(f);
      bits &= bits - 1;
    }
  }
}

/// Calls visit(f) for the facts a relaxed exploration from s starts with, in this order: the
/// always-true fact, then the true facts of s (ascending).
template <typename Visit>
inline void for_each_start_fact(const RelaxedTask& relaxed, StateView s, Visit&& visit) {
  visit(relaxed.always_true_fact());
  for_each_true_fact(s, relaxed.num_task_facts(), visit);
}

/// Min-priority queue of (cost, fact) entries for the Dijkstra-style explorations: a radix heap
/// (Ahuja, Mehlhorn, Orlin & Tarjan 1990). It relies on the keys being monotone, as they are in
/// these explorations: no key pushed is smaller than the last key popped. Bucket i > 0 holds the
/// entries whose key first differs from the last popped key in bit i - 1, bucket 0 those equal to
/// it; popping from an empty bucket 0 moves the smallest non-empty bucket down. Push is O(1), pop
/// amortised O(log C) for keys up to C, with small constants: all entries of equal cost (for
/// example the facts of the state at cost 0) go through bucket 0 without any comparison. The
/// bucket vectors keep their capacity, so after the first evaluations nothing is allocated.
/// Entries of equal cost pop in a fixed (last in, first out) order: explorations are deterministic.
class FactQueue {
 public:
  void clear() {
    for (Word rest = non_empty_; rest != 0; rest &= rest - 1) {
      buckets_[static_cast<std::size_t>(std::countr_zero(rest))].clear();
    }
    non_empty_ = 0;
    last_ = 0;
  }
  bool empty() const { return non_empty_ == 0; }
  /// Requires cost ≥ the last popped cost (0 after clear()).
  void push(Cost cost, FactId fact) {
    assert(cost >= last_ && "FactQueue: keys must be monotone");
    const int b = bucket_of(cost);
    buckets_[static_cast<std::size_t>(b)].emplace_back(cost, fact);
    non_empty_ |= Word{1} << b;
  }
  /// Requires !empty().
  std::pair<Cost, FactId> pop() {
    if ((non_empty_ & 1u) == 0) refill_bucket_zero();
    std::vector<Entry>& zero = buckets_[0];
    const Entry top = zero.back();
    zero.pop_back();
    if (zero.empty()) non_empty_ &= ~Word{1};
    return top;
  }

 private:
  using Entry = std::pair<Cost, FactId>;
  // Keys are non-negative Costs, so key ^ last_ < 2^63 and bit_width ≤ 63: 64 buckets suffice.
  static constexpr std::size_t kNumBuckets = 64;

  int bucket_of(Cost cost) const {
    return std::bit_width(static_cast<std::uint64_t>(cost ^ last_));
  }
  void refill_bucket_zero() {
    const auto b = static_cast<std::size_t>(std::countr_zero(non_empty_));
    std::vector<Entry>& from = buckets_[b];
    last_ = std::min_element(from.begin(), from.end())->first;
    for (const Entry& e : from) {  // every entry moves to a bucket below b
      const int to = bucket_of(e.first);
      buckets_[static_cast<std::size_t>(to)].push_back(e);
      non_empty_ |= Word{1} << to;
    }
    from.clear();
    non_empty_ &= ~(Word{1} << b);
  }

  std::array<std::vector<Entry>, kNumBuckets> buckets_;
  Word non_empty_ = 0;  ///< bit i set when bucket i is not empty
  Cost last_ = 0;       ///< the last popped key
};

/// Marks on ids 0..size-1 (facts, operators) that are all cleared in O(1) by starting a new round
/// (an epoch counter), so the explorations need no O(size) reset loop for their flags.
class EpochMarks {
 public:
  explicit EpochMarks(int size = 0) : stamp_(static_cast<std::size_t>(size), 0) {}
  /// Unmarks every id.
  void new_round() {
    if (++round_ == 0) {  // wrapped around (after 2^32 rounds): really clear once
      std::fill(stamp_.begin(), stamp_.end(), 0);
      round_ = 1;
    }
  }
  bool marked(int id) const { return stamp_[static_cast<std::size_t>(id)] == round_; }
  void mark(int id) { stamp_[static_cast<std::size_t>(id)] = round_; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t round_ = 1;
};

}  // namespace tabula::planner

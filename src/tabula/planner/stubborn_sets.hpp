// tabula::planner — strong stubborn sets: partial-order reduction that keeps A* optimal.
//
// In a state s that is no goal, a strong stubborn set T is a set of operators such that
//   - T contains every achiever of some goal fact false in s;
//   - for every operator o in T not applicable in s, T contains every achiever of some
//     precondition fact of o false in s (a necessary enabling set);
//   - for every operator o in T applicable in s, T contains every operator whose precondition
//     o deletes (o disables it) and every operator that deletes a fact o adds or adds a fact o
//     deletes (conflict).
// Then every plan from s can be reordered, at the same cost and length, into a plan that starts
// with an applicable operator of T, so expanding only T ∩ applicable(s) is safe in the sense of
// pruning.hpp. Why: let o be the first operator of T in a plan π = b1 … bk o …. o is applicable
// in s (a false precondition would need one of its achievers, all in T, before o). Moving o to
// the front keeps every bi applicable (o disables none of them) and the state after o b1 … bk
// equal to the one after b1 … bk o (no bi conflicts with o). The literature's strong stubborn
// sets (Alcázar, Borrajo, Fernández & Fuentetaja 2013; Wehrle & Helmert 2014) also add the
// operators that disable an applicable member; the argument above does not need them, as o is
// applied in s, so they are left out and more is pruned. The sets are computed from the
// definition above (nothing here comes from another planner's code).
//
// Choices: among the false goal facts (and among the false preconditions of an inapplicable
// operator), the one with the fewest achievers is used, which tends to keep T small.
//
// Tasks with conditional effects or axioms are left unpruned (the definition above assumes
// unconditional effects on basic facts). The closure costs time in every expansion, and on tasks
// where operators interfere with nearly everything it prunes almost nothing: after
// Options::probe_expansions calls, if less than Options::min_pruned_ratio of the applicable
// operators was pruned, the method switches itself off for the rest of the search.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "tabula/planner/pruning.hpp"
#include "tabula/planner/state.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

class StubbornSets final : public PruningMethod {
 public:
  struct Options {
    /// Calls to prune() after which the pruned share is checked; 0: never check (always on).
    std::uint64_t probe_expansions = 1000;
    /// Below this share of pruned applicable operators (0..1) after the probe, pruning stops:
    /// the closure then costs more than the expansions it saves.
    double min_pruned_ratio = 0.2;
  };

  explicit StubbornSets(const Task& task) : StubbornSets(task, Options{}) {}
  StubbornSets(const Task& task, const Options& options);
  void prune(StateView s, std::vector<OperatorId>& applicable) override;

  /// False for tasks it does not handle, or once switched off by the probe.
  bool active() const { return active_; }

 private:
  /// Adds every achiever of the fact among `facts` that is false in s and has the fewest
  /// achievers. Returns false when every fact of the list holds.
  bool add_necessary_enabling_set(StateView s, const std::vector<FactId>& facts);
  void add(const std::vector<OperatorId>& ops);

  const Task& task_;
  Options options_;
  bool active_ = false;
  std::vector<std::vector<OperatorId>> achievers_;  ///< per fact: operators adding it
  std::vector<std::vector<OperatorId>> consumers_;  ///< per fact: operators needing it
  std::vector<std::vector<OperatorId>> deleters_;   ///< per fact: operators deleting it

  // Per-call scratch, marked by a stamp so that nothing is cleared between calls.
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> in_set_;      ///< == stamp_: the operator is in T
  std::vector<std::uint32_t> applicable_;  ///< == stamp_: the operator is applicable in s
  std::vector<OperatorId> queue_;

  std::uint64_t calls_ = 0;
  std::uint64_t seen_ = 0;    ///< applicable operators passed in, over all calls
  std::uint64_t pruned_ = 0;  ///< of which were pruned
};

/// The planner's combination with the safe pruning: commitment on all applicable operators
/// first (when it commits, that one operator is all); otherwise stubborn sets, then useless
/// operators. Each part is safe, and so is the combination: commitment is safe whatever else
/// is pruned, and a useless operator is never needed first, because every optimal plan with the
/// fewest steps can be reordered to start with a stubborn operator, and if that one were useless
/// (its successor a subset of s), dropping it would leave a shorter optimal plan. Either part may
/// be left out (null).
class SafeAndStubbornPruning final : public PruningMethod {
 public:
  SafeAndStubbornPruning(const Task& task, bool safe, bool stubborn);
  void prune(StateView s, std::vector<OperatorId>& applicable) override;

 private:
  std::unique_ptr<SafePruning> safe_;
  std::unique_ptr<StubbornSets> stubborn_;
};

}  // namespace tabula::planner

// tabula::planner — safe pruning of applicable operators.
//
// A pruning method shrinks the set of operators the search expands in a state. "Safe" means that
// whenever the state can reach the goal, some optimal plan from it starts with a kept operator;
// per-state guarantees of this kind compose along a path, so A* stays optimal and an exhausted
// search still proves unsolvability.
#pragma once

#include <memory>
#include <vector>

#include "tabula/planner/state.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

class PruningMethod {
 public:
  virtual ~PruningMethod() = default;
  /// Removes operators from `applicable` (ascending ids, all applicable in s); keeps the order.
  virtual void prune(StateView s, std::vector<OperatorId>& applicable) = 0;
};

/// Safe pruning for tasks without conditional effects (on other tasks it keeps everything). With
/// axioms only useless operators are pruned, and only when no derived complement fact exists.
///
/// Commitment. An operator a is *commit-safe* when (1) no operator deletes a fact a adds, (2) no
/// operator adds a fact a deletes, and (3) every fact that an operator b needing a deleted fact
/// adds beyond a's own adds is no goal and is needed only by such operators b or by a. If such an
/// a is applicable in s and is the only achiever of a goal fact false in s, it occurs in every
/// plan from s, and moving it to the front (dropping the b, which can no longer matter) gives a
/// plan that is no more expensive: a is the only successor kept. In table clearing this is "grasp
/// what can be grasped now" — it removes the factorial number of grasp orders.
///
/// Useless operators. An operator that makes no fact true that is not already true leads to a
/// subset of s; with positive preconditions and goals (which the grounder guarantees) the
/// subset reaches nothing s does not, so the operator is dropped. In table clearing this is "never
/// push an object twice".
class SafePruning final : public PruningMethod {
 public:
  explicit SafePruning(const Task& task);
  void prune(StateView s, std::vector<OperatorId>& applicable) override;

  /// Operators that may be committed to (for tests and statistics).
  const std::vector<bool>& commit_safe() const { return commit_safe_; }

 private:
  const Task& task_;
  bool enabled_ = false;
  bool prune_useless_ = false;
  std::vector<bool> commit_safe_;
  /// For each operator: the goal facts only it achieves.
  std::vector<std::vector<FactId>> sole_goal_achiever_of_;
};

/// Runs several methods in order, each on what the ones before kept. Safety does not compose in
/// general (two safe methods may keep disjoint sets); it does for the combination the planner
/// uses, stubborn sets (stubborn_sets.hpp) followed by SafePruning: commitment is safe whatever
/// the list it is given, and a useless operator is never needed first, because every optimal plan
/// with the fewest steps can be reordered to start with a stubborn operator, and if that one were
/// useless, dropping it would leave a shorter optimal plan.
class PruningSequence final : public PruningMethod {
 public:
  void add(std::unique_ptr<PruningMethod> method) { methods_.push_back(std::move(method)); }
  bool empty() const { return methods_.empty(); }
  void prune(StateView s, std::vector<OperatorId>& applicable) override {
    for (const std::unique_ptr<PruningMethod>& method : methods_) method->prune(s, applicable);
  }

 private:
  std::vector<std::unique_ptr<PruningMethod>> methods_;
};

}  // namespace tabula::planner

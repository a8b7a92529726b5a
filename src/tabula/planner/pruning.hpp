// tabula::planner — safe pruning of applicable operators.
//
// A pruning method shrinks the set of operators the search expands in a state. "Safe" means that
// whenever the state can reach the goal, some optimal plan from it starts with a kept operator;
// per-state guarantees of this kind compose along a path, so A* stays optimal and an exhausted
// search still proves unsolvability.
#pragma once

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
  /// commit(), and when it did not commit, drop_useless().
  void prune(StateView s, std::vector<OperatorId>& applicable) override;
  /// Commitment alone: when it applies, leaves the one operator committed to and returns true.
  bool commit(StateView s, std::vector<OperatorId>& applicable) const;
  /// Useless operators alone (when the task allows it).
  void drop_useless(StateView s, std::vector<OperatorId>& applicable) const;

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

}  // namespace tabula::planner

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

}  // namespace tabula::planner

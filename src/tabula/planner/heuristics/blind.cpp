#include "tabula/planner/heuristics/blind.hpp"

#include <algorithm>

namespace tabula::planner {

BlindHeuristic::BlindHeuristic(const Task& task) : task_(task) {
  if (!task.operators.empty()) {
    min_operator_cost_ = std::min_element(task.operators.begin(), task.operators.end(),
                                          [](const Operator& a, const Operator& b) {
                                            return a.cost < b.cost;
                                          })->cost;
  }
}

Cost BlindHeuristic::evaluate(StateView s) {
  return is_goal(task_, s) ? 0 : min_operator_cost_;
}

}  // namespace tabula::planner

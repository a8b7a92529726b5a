#include "tabula/planner/heuristics/hmax.hpp"

#include <algorithm>

namespace tabula::planner {

HMaxHeuristic::HMaxHeuristic(const Task& task)
    : relaxed_(task),
      fact_cost_(static_cast<std::size_t>(relaxed_.num_facts()), kDeadEnd),
      unsatisfied_(relaxed_.num_preconditions()) {}

Cost HMaxHeuristic::evaluate(StateView s) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kDeadEnd);
  const std::vector<int>& num_pre = relaxed_.num_preconditions();
  std::copy(num_pre.begin(), num_pre.end(), unsatisfied_.begin());
  queue_.clear();

  auto start = [this](FactId f) {
    fact_cost_[static_cast<std::size_t>(f)] = 0;
    queue_.push(0, f);
  };
  for_each_start_fact(relaxed_, s, start);

  const FactId goal = relaxed_.goal_fact();
  while (!queue_.empty()) {
    const auto [cost, fact] = queue_.pop();
    if (cost > fact_cost_[static_cast<std::size_t>(fact)]) continue;  // stale entry
    if (fact == goal) return cost;
    for (RelaxedOperatorId op : relaxed_.precondition_of(fact)) {
      // Facts pop in non-decreasing cost, so the last precondition popped is the most expensive.
      if (--unsatisfied_[static_cast<std::size_t>(op)] != 0) continue;
      const Cost reached = cost + relaxed_.cost(op);
      for (FactId added : relaxed_.adds(op)) {
        Cost& known = fact_cost_[static_cast<std::size_t>(added)];
        if (reached < known) {
          known = reached;
          queue_.push(reached, added);
        }
      }
    }
  }
  return kDeadEnd;
}

}  // namespace tabula::planner

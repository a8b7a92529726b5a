// tabula::planner — the blind heuristic: 0 in goal states, otherwise the cheapest operator cost
// (every plan from a non-goal state has at least one operator), 0 without operators. Admissible
// and consistent; never reports a dead end. O(|goal|) per evaluation.
#pragma once

#include <string_view>

#include "tabula/planner/heuristic.hpp"

namespace tabula::planner {

class BlindHeuristic final : public Heuristic {
 public:
  /// The task must outlive the heuristic.
  explicit BlindHeuristic(const Task& task);
  Cost evaluate(StateView s) override;
  bool is_admissible() const override { return true; }
  std::string_view name() const override { return "blind"; }

 private:
  const Task& task_;
  Cost min_operator_cost_ = 0;
};

}  // namespace tabula::planner

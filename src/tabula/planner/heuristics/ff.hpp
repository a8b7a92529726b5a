// tabula::planner — the FF heuristic (Hoffmann & Nebel 2001) with h^add best supporters, as in
// Fast Downward's ff_heuristic.
//
// h^add (costs of preconditions summed rather than maximised) picks for every reached fact its
// best supporter, the relaxed operator that reached it most cheaply (the first one on ties, in
// exploration order); the relaxed plan collects, backwards from the goal, the best supporters of
// the goal facts and, recursively, of their preconditions. h^FF is the summed cost of the distinct
// task operators in it (relaxed operators from conditional effects of one operator count that
// operator once). Not admissible. kDeadEnd when the goal is relaxed-unreachable.
//
// Cost per state: the h^add exploration (as for hmax.hpp, stopped when the goal fact pops),
// O(F + O + P + A log C), plus O(F + P) for extracting the relaxed plan. No allocation once the
// scratch has grown.
#pragma once

#include <string_view>
#include <vector>

#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/heuristics/relaxed_task.hpp"

namespace tabula::planner {

class FfHeuristic final : public Heuristic {
 public:
  explicit FfHeuristic(const Task& task);
  Cost evaluate(StateView s) override;
  bool is_admissible() const override { return false; }
  std::string_view name() const override { return "ff"; }

 private:
  static constexpr RelaxedOperatorId kNoSupporter = -1;

  Cost relaxed_plan_cost();

  RelaxedTask relaxed_;
  // Scratch of one evaluation, kept to avoid allocation.
  std::vector<Cost> fact_cost_;  ///< h^add, kDeadEnd when unreached
  std::vector<RelaxedOperatorId> best_supporter_;
  std::vector<int> unsatisfied_;
  std::vector<Cost> precondition_cost_sum_;
  EpochMarks in_plan_facts_;
  EpochMarks in_plan_operators_;  ///< task operators (sources) already counted
  std::vector<FactId> stack_;
  FactQueue queue_;
};

}  // namespace tabula::planner

// tabula::planner — the max heuristic h^max (Bonet & Geffner 2001) on the delete relaxation.
//
// h^max(s) is the cost of the most expensive goal fact, where a fact costs 0 if true in s and
// otherwise the cheapest achiever's cost plus the cost of its most expensive precondition.
// Admissible (h^max ≤ h+ ≤ h*), also with conditional effects, whose conditions join the
// operator's precondition in the relaxation. kDeadEnd when the goal is relaxed-unreachable.
//
// Evaluation is a Dijkstra-style exploration over facts (generalised to AND nodes: an operator
// fires when its last precondition pops) with a radix heap, stopped when the artificial goal fact
// pops: O(F + O + P + A log C) per state, for F facts, O relaxed operators, P = Σ|pre| and
// A = Σ|adds| over them, C the largest cost reached; no allocation once the scratch has grown.
#pragma once

#include <string_view>
#include <vector>

#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/heuristics/relaxed_task.hpp"

namespace tabula::planner {

class HMaxHeuristic final : public Heuristic {
 public:
  explicit HMaxHeuristic(const Task& task);
  Cost evaluate(StateView s) override;
  bool is_admissible() const override { return true; }
  std::string_view name() const override { return "hmax"; }

 private:
  RelaxedTask relaxed_;
  // Scratch of one evaluation, kept to avoid allocation.
  std::vector<Cost> fact_cost_;
  std::vector<int> unsatisfied_;  ///< per relaxed operator: preconditions not yet popped
  FactQueue queue_;
};

}  // namespace tabula::planner

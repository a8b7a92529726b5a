// tabula::planner — an independent plan validator with its own lifted semantics.
//
// It reads the parsed PDDL (pddl::Domain, pddl::Problem), not the grounded task, so that it can
// catch grounding bugs: for each step it binds the action's parameters (checking object types),
// evaluates the precondition formula (quantifiers over typed objects, equality, negation) in the
// current state, collects the effects (forall, when — conditions evaluated in the state before the
// step), applies deletes then adds, recomputes the derived predicates from their :derived rules
// (stratum by stratum, each to its least fixpoint), and accumulates the cost from the metric; at
// the end it checks the goal and, when given, the claimed cost.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tabula/pddl/ast.hpp"
#include "tabula/planner/plan.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

struct ValidationResult {
  bool valid = false;
  Cost cost = 0;          ///< cost of the executed prefix (the whole plan when valid)
  int failed_step = -1;   ///< 0-based index of the step that failed; -1 if none or goal failure
  /// Empty when valid, otherwise one line, e.g.
  /// "step 3 (push o1 dir2): precondition (not (block_push o3 o1 dir2)) is false"
  /// "goal not satisfied: (removed o4) is false"
  /// "plan cost 12 differs from the stated cost 11"
  std::string error;
};

ValidationResult validate_plan(const pddl::Domain& domain, const pddl::Problem& problem,
                               const std::vector<PlanStep>& plan,
                               std::optional<Cost> claimed_cost = std::nullopt);

}  // namespace tabula::planner

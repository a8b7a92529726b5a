// tabula::planner — grounding a PDDL domain and problem into a Task.
//
// 1. Relaxed-reachability exploration: operators are instantiated only for parameter bindings
//    whose positive (fluent) preconditions are reachable when deletes are ignored; static
//    predicates (never in an effect) are evaluated against :init and compiled away.
// 2. Quantifiers are expanded over the objects of their type (constants included), conditions
//    brought to disjunctive normal form; a precondition with several disjuncts yields one operator
//    per disjunct, a goal with several disjuncts an artificial zero-cost goal operator per disjunct.
// 3. Negative literals on fluents become complement facts "(not (p ...))"; a negative literal
//    whose atom can never be true is dropped (it always holds).
// 4. Facts that no precondition, goal or effect condition mentions are dropped (irrelevant).
// Operators keep the order schema order × bindings in object declaration order.
#pragma once

#include <stdexcept>

#include "tabula/pddl/ast.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

/// The problem cannot be grounded as written (e.g. a cost function without a value for a needed
/// argument tuple, a negative or fractional cost). what() names file, line and column.
class GroundingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GroundingOptions {
  /// Upper bound on the disjuncts of one condition in DNF before grounding gives up.
  std::size_t max_dnf_disjuncts = 4096;
};

Task ground(const pddl::Domain& domain, const pddl::Problem& problem,
            const GroundingOptions& options = {});

}  // namespace tabula::planner

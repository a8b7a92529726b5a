// tabula::pddl — instantiating action schemas into parameter-less actions, as the original
// table-clearing system wrote its "grounded" PDDL (one action per object and direction, costs
// as constants), which Fast Downward's LM-cut can handle.
#pragma once

#include <string>
#include <vector>

#include "tabula/pddl/ast.hpp"

namespace tabula::pddl {

/// `schema` with its parameters bound to `args` (object names), quantifiers expanded over the
/// objects of their type (problem objects and domain constants), and an
/// `(increase (total-cost) (f ...))` replaced by the constant value of f from the problem.
/// The result has no parameters and is called `name`. Throws std::invalid_argument for a wrong
/// number of arguments or a missing function value.
Action instantiate_action(const Domain& domain, const Problem& problem, const Action& schema,
                          const std::vector<std::string>& args, const std::string& name);

/// The grounded twin of a lifted domain and problem: every schema instantiated for every
/// binding of its parameters to objects of their types (named "schema-arg1-arg2"), the problem's
/// objects moved into the domain's constants, the cost functions other than total-cost dropped.
struct GroundedPddl {
  Domain domain;
  Problem problem;
};
GroundedPddl ground_to_parameterless(const Domain& domain, const Problem& problem);

}  // namespace tabula::pddl

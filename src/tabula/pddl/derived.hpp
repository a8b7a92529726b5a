// tabula::pddl — strata of derived predicates (PDDL 2.2 axioms).
//
// A set of `:derived` rules is stratified when no derived predicate depends on its own negation:
// with an edge p ← q for every derived q in a body of p (negative when q occurs under an odd
// number of negations, counting the first argument of imply as one), there is a stratum s with
// s(p) ≥ s(q) for positive and s(p) > s(q) for negative edges. Evaluating the rules stratum by
// stratum (each to its least fixpoint) then gives the unique intended model. Basic predicates
// (not derived) are fixed by the state and have no stratum.
#pragma once

#include <string>
#include <unordered_map>

#include "tabula/pddl/ast.hpp"

namespace tabula::pddl {

/// The smallest strata (0, 1, ...) of the domain's derived predicates, by name. Throws ParseError
/// (Unsupported, at the first rule of the predicate) when the rules are not stratified:
///   domain.pddl:12:3: derived predicate p depends on its own negation (the :derived rules are
///   not stratified; not supported)
std::unordered_map<std::string, int> derived_strata(const Domain& domain);

}  // namespace tabula::pddl

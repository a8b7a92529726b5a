// tabula::pddl — printing the AST back as standard PDDL that Fast Downward and VAL read.
//
// Every effect written is grammatical PDDL 3.1 (it parses in strict mode, parser.hpp; VAL
// rejects what is not): an `and` inside an effect `and` is spliced into it, a forall or when with
// several inner effects gets one `(and ...)`, and inside a when, where only literals and cost
// increases may stand, `(when c (when d e))` is written `(when (and c d) e)` and
// `(when c (forall (?x) e))` is written `(forall (?x) (when c e))` (unless c mentions a variable
// named ?x: then the forall stays, the one case that is not strict PDDL).
// Round trip: parse(write(x)) equals x up to source locations and these rewritings (the same
// meaning). Output is deterministic (declaration order is kept) and uses the requirement flags of
// the input.
#pragma once

#include <string>

#include "tabula/pddl/ast.hpp"

namespace tabula::pddl {

std::string write_domain(const Domain& domain);
std::string write_problem(const Problem& problem);

/// One condition / effect / atom in PDDL syntax, e.g. "(not (on ?x ?o))".
std::string write_condition(const Condition& condition);
std::string write_effect(const Effect& effect);
std::string write_atom(const Atom& atom);

}  // namespace tabula::pddl

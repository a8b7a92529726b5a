// tabula::pddl — printing the AST back as standard PDDL that Fast Downward and VAL read.
//
// Round trip: parse(write(x)) equals x up to source locations and the nesting of effect
// conjunctions: an `and` inside an effect `and` is spliced into it (the PDDL grammar does not
// allow nested effect conjunctions; VAL rejects them), and a forall or when with several inner
// effects gets one `(and ...)`. The output parses in strict mode (parser.hpp) unless the AST
// nests forall or when inside a when. Output is deterministic (declaration order is kept) and uses
// the requirement flags of the input.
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

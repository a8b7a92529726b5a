// tabula::pddl — reading PDDL domain and problem files into the AST.
//
// Supported: :strips :typing :negative-preconditions :equality :existential-preconditions
// :universal-preconditions :quantified-preconditions :conditional-effects :adl :action-costs
// (type hierarchies without `either`, constants, not/and/or/imply/exists/forall, `=`, forall and
// when in effects, `increase (total-cost)` by a constant or a function term, metric
// `minimize (total-cost)`). Requirement flags are accepted as declarations; what is rejected is a
// construct the file actually uses and tabula cannot plan with (derived predicates, durative
// actions, numeric fluents beyond total-cost, `either`, preferences, constraints):
//   domain.pddl:17:4: derived predicates are not supported
// Every error names file, line and column. The parser also checks names: undeclared predicates,
// types, constants, functions, unbound variables, arities.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tabula/pddl/ast.hpp"

namespace tabula::pddl {

/// Malformed or unsupported PDDL. what() is "file:line:column: message".
class ParseError : public std::runtime_error {
 public:
  ParseError(SourceLocation loc, const std::string& message);
  const SourceLocation& location() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation loc_;
  std::string message_;
};

/// Parses a domain. `file` is only used in locations and error messages.
Domain parse_domain(std::string_view text, const std::string& file = "domain.pddl");

/// Parses a problem and checks it against its domain (objects' types, predicates, arities,
/// function values). Throws ParseError naming the problem file.
Problem parse_problem(std::string_view text, const Domain& domain,
                      const std::string& file = "problem.pddl");

/// Reads and parses a file. A file that cannot be read throws ParseError at line 0.
Domain read_domain_file(const std::filesystem::path& path);
Problem read_problem_file(const std::filesystem::path& path, const Domain& domain);

}  // namespace tabula::pddl

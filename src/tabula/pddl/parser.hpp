// tabula::pddl — reading PDDL domain and problem files into the AST.
//
// Supported: :strips :typing :negative-preconditions :equality :existential-preconditions
// :universal-preconditions :quantified-preconditions :conditional-effects :adl :action-costs
// (type hierarchies; `either` only in predicate and function declarations, read as its types'
// nearest common ancestor; constants, not/and/or/imply/exists/forall, `=`, forall and
// when in effects, `increase (total-cost)` by a constant or a function term, metric
// `minimize (total-cost)`). Requirement flags are accepted as declarations; what is rejected is a
// construct the file actually uses and tabula cannot plan with (derived predicates, durative
// actions, numeric fluents beyond total-cost, `either` elsewhere, preferences, constraints, a
// metric other than minimize (total-cost), a cost beyond the planner's range), as
// ParseError::Kind::Unsupported:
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

/// Malformed or unsupported PDDL. what() is "file:line:column: message", or "file: message"
/// when there is no position (line 0: the file itself cannot be read). Names and tokens quoted in
/// the message are cut to 40 characters (then "…").
class ParseError : public std::runtime_error {
 public:
  /// Malformed: the text is not (our subset's) PDDL. Unsupported: valid PDDL that tabula cannot
  /// plan with (a construct, or a number beyond the planner's range); the CLI exits 32 for it.
  enum class Kind { Malformed, Unsupported };

  ParseError(SourceLocation loc, const std::string& message, Kind kind = Kind::Malformed);
  const SourceLocation& location() const { return loc_; }
  const std::string& message() const { return message_; }
  Kind kind() const { return kind_; }
  bool unsupported() const { return kind_ == Kind::Unsupported; }

 private:
  SourceLocation loc_;
  std::string message_;
  Kind kind_;
};

/// How strictly the text is held to the grammar.
///
/// Lenient (the default) accepts what Fast Downward accepts. Strict also rejects what the
/// PDDL 3.1 BNF does not allow, so that tests can hold the writer to the standard (VAL rejects
/// these):
/// - an effect conjunction inside an effect conjunction: `(and (and p) q)`;
/// - in a `when` effect's inner effect: forall, when or a nested and (the BNF's cond-effect is
///   `(and p-effect*)` or one p-effect);
/// - `()` anywhere but as the whole :precondition or :effect (or as an empty :parameters);
/// - domain sections out of the grammar's order (requirements, types, constants, predicates,
///   functions, then actions), problem sections out of order (domain, requirements, objects,
///   init, goal, metric);
/// - action fields out of order (:parameters, :precondition, :effect) or :parameters missing.
/// Not checked in either mode: that a construct's requirement flag is declared.
struct ParseOptions {
  bool strict = false;
};

/// Parses a domain. `file` is only used in locations and error messages.
Domain parse_domain(std::string_view text, const std::string& file = "domain.pddl",
                    const ParseOptions& options = {});

/// Parses a problem and checks it against its domain (objects' types, predicates, arities,
/// function values). Throws ParseError naming the problem file.
Problem parse_problem(std::string_view text, const Domain& domain,
                      const std::string& file = "problem.pddl", const ParseOptions& options = {});

/// Reads and parses a file. A file that cannot be read throws ParseError at line 0 with the
/// operating system's reason ("DIR: cannot read: Is a directory").
Domain read_domain_file(const std::filesystem::path& path, const ParseOptions& options = {});
Problem read_problem_file(const std::filesystem::path& path, const Domain& domain,
                          const ParseOptions& options = {});

}  // namespace tabula::pddl

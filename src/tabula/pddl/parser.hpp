// tabula::pddl — reading PDDL domain and problem files into the AST.
//
// Supported: :strips :typing :negative-preconditions :equality :existential-preconditions
// :universal-preconditions :quantified-preconditions :conditional-effects :adl :action-costs
// :derived-predicates (type hierarchies; `either` only in predicate and function declarations,
// read as its types' nearest common ancestor; constants, not/and/or/imply/exists/forall, `=`,
// forall and when in effects, `increase (total-cost)` by a constant or a function term, metric
// `minimize (total-cost)`, `(:derived (p ?x - t) CONDITION)` rules for declared predicates that
// no effect and no :init mentions, stratified: see derived.hpp). Requirement flags are accepted
// as declarations; what is rejected is a construct the file actually uses and tabula cannot plan
// with (durative actions, numeric fluents beyond total-cost, `either` elsewhere, preferences,
// constraints, a metric other than minimize (total-cost), a cost beyond the planner's range,
// derived rules that are not stratified), as ParseError::Kind::Unsupported:
//   domain.pddl:17:4: durative actions are not supported
// Every error names file, line and column. The parser also checks names: undeclared predicates,
// types, constants, functions, unbound variables, arities.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <limits>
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
  /// Parsing stops with ParseLimitExceeded once the steady clock passes this. The reader looks
  /// every few thousand tokens, the parser every few hundred atoms (each a fraction of a
  /// microsecond), so the overrun is well under a millisecond.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// ... or once the text and the reader's tree of it (the nodes, about 64 bytes a token, and
  /// lower-cased copies of words with upper-case letters; a lower bound of the heap the parse
  /// uses, as the AST is not counted) pass this many bytes. Each parse_* call counts its own text.
  std::uint64_t memory_limit_bytes = std::numeric_limits<std::uint64_t>::max();
};

/// Parsing ran past ParseOptions::deadline or memory_limit_bytes. what() is "out of time while
/// parsing FILE" or "out of memory while parsing FILE"; file() is FILE.
class ParseLimitExceeded : public std::runtime_error {
 public:
  enum class Limit { Time, Memory };
  ParseLimitExceeded(Limit limit, const std::string& file);
  Limit limit() const { return limit_; }
  const std::string& file() const { return file_; }

 private:
  Limit limit_;
  std::string file_;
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

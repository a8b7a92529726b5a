// libFuzzer target for the PDDL front end (see fuzz/README.md).
//
// The input is a domain and a problem: split at the first NUL byte, or else just before the first
// "(define (problem"; without either it is a domain alone. Whatever parses must survive the round
// trip: write it, parse the text again, and get the same AST (up to locations) and the same text.
// Only ParseError may escape the parser; anything else (a crash, another exception, a sanitizer
// report, a round-trip difference) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "tabula/pddl/ast_equal.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"

namespace {

using tabula::pddl::Domain;
using tabula::pddl::ParseError;
using tabula::pddl::Problem;

[[noreturn]] void round_trip_failed(const char* what, const std::string& detail,
                                    const std::string& written) {
  std::fprintf(stderr, "round trip of the %s failed: %s\n--- written text:\n%s\n", what,
               detail.c_str(), written.c_str());
  __builtin_trap();
}

/// Writes `domain`, parses it again and checks both come out the same; returns the re-parsed one.
/// The writer puts effects into the grammar's form (writer.hpp: nested `and` spliced, forall and
/// when lifted out of a when), so the first re-parse may differ from `domain` inside an action's
/// effect; then the re-parsed domain must round-trip exactly (the rewriting is a fixed point).
Domain check_domain_round_trip(const Domain& domain) {
  const std::string written = tabula::pddl::write_domain(domain);
  Domain again;
  try {
    again = tabula::pddl::parse_domain(written, "written-domain.pddl");
  } catch (const ParseError& e) {
    round_trip_failed("domain", std::string("re-parse: ") + e.what(), written);
  }
  const std::string difference = tabula::pddl::testing::first_difference(domain, again);
  const bool in_an_effect = difference.starts_with("actions[") &&
                            difference.find("].effect") != std::string::npos;
  if (!difference.empty() && !in_an_effect) round_trip_failed("domain", difference, written);
  if (in_an_effect) {
    Domain third;
    try {
      third = tabula::pddl::parse_domain(tabula::pddl::write_domain(again), "rewritten.pddl");
    } catch (const ParseError& e) {
      round_trip_failed("domain", std::string("re-parse of the rewritten: ") + e.what(), written);
    }
    const std::string again_difference = tabula::pddl::testing::first_difference(again, third);
    if (!again_difference.empty()) round_trip_failed("domain", again_difference, written);
  }
  if (tabula::pddl::write_domain(again) != written) {
    round_trip_failed("domain", "written text differs on the second write", written);
  }
  return again;
}

void check_problem_round_trip(const Problem& problem, const Domain& written_domain) {
  const std::string written = tabula::pddl::write_problem(problem);
  Problem again;
  try {
    again = tabula::pddl::parse_problem(written, written_domain, "written-problem.pddl");
  } catch (const ParseError& e) {
    round_trip_failed("problem", std::string("re-parse: ") + e.what(), written);
  }
  const std::string difference = tabula::pddl::testing::first_difference(problem, again);
  if (!difference.empty()) round_trip_failed("problem", difference, written);
  if (tabula::pddl::write_problem(again) != written) {
    round_trip_failed("problem", "written text differs on the second write", written);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view domain_text = input;
  std::string_view problem_text;
  bool has_problem = false;
  if (const std::size_t nul = input.find('\0'); nul != std::string_view::npos) {
    domain_text = input.substr(0, nul);
    problem_text = input.substr(nul + 1);
    has_problem = true;
  } else if (const std::size_t define = input.find("(define (problem");
             define != std::string_view::npos) {
    domain_text = input.substr(0, define);
    problem_text = input.substr(define);
    has_problem = true;
  }

  Domain domain;
  try {
    domain = tabula::pddl::parse_domain(domain_text, "domain.pddl");
  } catch (const ParseError&) {
    return 0;
  }
  const Domain written_domain = check_domain_round_trip(domain);
  if (!has_problem) return 0;

  Problem problem;
  try {
    problem = tabula::pddl::parse_problem(problem_text, domain, "problem.pddl");
  } catch (const ParseError&) {
    return 0;
  }
  check_problem_round_trip(problem, written_domain);
  return 0;
}

// ParseError's kind (valid-but-unsupported PDDL vs malformed text), huge numbers, and the
// 40-character cut of quoted names (fuzz/README.md's promise).
#include <gtest/gtest.h>

#include <string>

#include "tabula/pddl/lexer.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::pddl {
namespace {

struct Outcome {
  std::string what;  ///< "" when it parsed
  bool unsupported = false;
};

Outcome parse_domain_text(const std::string& text) {
  try {
    parse_domain(text, "domain.pddl");
  } catch (const ParseError& e) {
    return {e.what(), e.unsupported()};
  }
  return {};
}

const std::string kDomain =
    "(define (domain d) (:requirements :action-costs)\n"
    "  (:predicates (p) (q ?x)) (:functions (total-cost) (f ?x))\n"
    "  (:action a :parameters (?x) :effect (and (p) (increase (total-cost) (f ?x)))))\n";

Outcome parse_problem_text(const std::string& text) {
  const Domain domain = parse_domain(kDomain);
  try {
    parse_problem(text, domain, "problem.pddl");
  } catch (const ParseError& e) {
    return {e.what(), e.unsupported()};
  }
  return {};
}

/// A problem of kDomain with INIT, GOAL and METRIC.
std::string problem(const std::string& init, const std::string& goal = "(p)",
                    const std::string& metric = "(:metric minimize (total-cost))") {
  return "(define (problem x) (:domain d) (:objects o)\n  (:init " + init + ")\n  (:goal " + goal +
         ")\n  " + metric + ")";
}

TEST(ErrorKinds, ValidButUnsupportedConstructsAreUnsupported) {
  const Outcome maximize = parse_problem_text(problem("", "(p)", "(:metric maximize (total-cost))"));
  EXPECT_EQ(maximize.what,
            "problem.pddl:4:3: only the metric (minimize (total-cost)) is supported");
  EXPECT_TRUE(maximize.unsupported);
  const Outcome timed = parse_problem_text(problem("(at 10 (p))"));
  EXPECT_EQ(timed.what, "problem.pddl:2:10: timed initial literals are not supported");
  EXPECT_TRUE(timed.unsupported);
  EXPECT_TRUE(parse_problem_text(problem("(= (f o) 1.5)")).unsupported);
  EXPECT_TRUE(parse_problem_text(problem("", "(preference g (p))")).unsupported);
  EXPECT_TRUE(
      parse_problem_text("(define (problem x) (:domain d) (:goal (p)) (:constraints (p)))")
          .unsupported);

  for (const std::string& text : {
           std::string("(define (domain d) (:durative-action a))"),
           std::string("(define (domain d) (:predicates (p)) (:derived (p) (not (p))))"),
           std::string("(define (domain d) (:predicates (p)) (:constraints (p)))"),
           std::string("(define (domain d) (:types t) (:functions (f) - t))"),
           std::string("(define (domain d) (:types t - (either object)))"),
           std::string("(define (domain d) (:predicates (p)) (:functions (f))\n"
                       "  (:action a :parameters () :precondition (> (f) 1) :effect (p)))"),
           std::string("(define (domain d) (:predicates (p)) (:functions (f))\n"
                       "  (:action a :parameters () :effect (assign (f) 1)))"),
       }) {
    SCOPED_TRACE(text);
    const Outcome o = parse_domain_text(text);
    EXPECT_NE(o.what.find("not supported"), std::string::npos) << o.what;
    EXPECT_TRUE(o.unsupported);
  }
}

TEST(ErrorKinds, MalformedTextIsNotUnsupported) {
  for (const std::string& text : {std::string("(define (domain d) (:predicates (p))"),
                                  std::string("(define (domain d) (:predicates (p)) (:foo))"),
                                  std::string("(define (domain d) (:predicates 1e400))")}) {
    SCOPED_TRACE(text);
    const Outcome o = parse_domain_text(text);
    EXPECT_FALSE(o.what.empty());
    EXPECT_FALSE(o.unsupported);
  }
  EXPECT_FALSE(parse_problem_text(problem("(not (p))")).unsupported);
}

TEST(ErrorKinds, HugeNumbersAreCleanErrors) {
  const std::string forty_digits(40, '9');
  const Outcome o = parse_problem_text(problem("(= (f o) " + forty_digits + ")"));
  EXPECT_EQ(o.what, "problem.pddl:2:19: cost " + forty_digits +
                        " is beyond the 64-bit integer range (9.2e18)");
  EXPECT_TRUE(o.unsupported);
  // The largest int64 parses (the planner's own range is checked when grounding).
  EXPECT_EQ(parse_problem_text(problem("(= (f o) 9223372036854775807)")).what, "");
  EXPECT_TRUE(
      parse_problem_text(problem("(= (f o) 9223372036854775808)")).unsupported);
  const Outcome exponent = parse_problem_text(problem("(= (f o) 1e400)"));
  EXPECT_EQ(exponent.what, "problem.pddl:2:19: invalid number '1e400'");
  EXPECT_FALSE(exponent.unsupported);
}

TEST(ErrorKinds, QuotedNamesAreCutToFortyCharacters) {
  const std::string long_name(5'000'000, 'n');
  const std::string cut = std::string(40, 'n') + "\u2026";
  const Outcome predicate = parse_domain_text(
      "(define (domain d) (:action a :parameters () :effect (" + long_name + ")))");
  EXPECT_EQ(predicate.what, "domain.pddl:1:55: undeclared predicate " + cut);
  const Outcome requirement =
      parse_domain_text("(define (domain d) (:requirements :" + long_name + "))");
  EXPECT_EQ(requirement.what, "domain.pddl:1:35: unknown requirement :" + std::string(39, 'n') +
                                  "\u2026");
  const Outcome object = parse_problem_text(problem("(q " + long_name + ")"));
  EXPECT_EQ(object.what, "problem.pddl:2:13: undeclared object " + cut);
  const Outcome domain_name =
      parse_problem_text("(define (problem x) (:domain " + long_name + ") (:goal (p)))");
  EXPECT_EQ(domain_name.what, "problem.pddl:1:30: problem is for domain " + cut + ", not d");
  // A character of several bytes is never split (the plan reader quotes any bytes): 39 ASCII
  // bytes then "é" (2 bytes) is cut before the "é".
  EXPECT_EQ(detail::abbreviate(std::string(39, 'r') + "\u00e9\u00e9"),
            std::string(39, 'r') + "\u2026");
  EXPECT_EQ(detail::abbreviate(std::string(40, 'r')), std::string(40, 'r'));
}

}  // namespace
}  // namespace tabula::pddl

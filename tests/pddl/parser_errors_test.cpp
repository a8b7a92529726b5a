// Broken and unsupported PDDL: the exact message, file, line and column of each error.
#include <gtest/gtest.h>

#include <string>

#include "tabula/pddl/parser.hpp"

namespace tabula::pddl {
namespace {

std::string domain_error(const std::string& text) {
  try {
    parse_domain(text, "domain.pddl");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

/// A domain with one action; PRE is written on line 7 and EFF on line 9, both from column 7:
///   1 (define (domain d)
///   2   (:requirements :strips :action-costs)
///   3   (:constants home)
///   4   (:predicates (on ?x ?y) (clear ?x)) (:functions (total-cost) (dist ?a ?b))
///   5   (:action a :parameters (?x ?y)
///   6     :precondition
///   7       PRE
///   8     :effect
///   9       EFF))
std::string action_error(const std::string& pre, const std::string& eff = "(clear ?x)") {
  // clang-format off
  return domain_error(
      "(define (domain d)\n"
      "  (:requirements :strips :action-costs)\n"
      "  (:constants home)\n"
      "  (:predicates (on ?x ?y) (clear ?x)) (:functions (total-cost) (dist ?a ?b))\n"
      "  (:action a :parameters (?x ?y)\n"
      "    :precondition\n"
      "      " + pre + "\n"
      "    :effect\n"
      "      " + eff + "))\n");
  // clang-format on
}

std::string effect_error(const std::string& eff) { return action_error("(clear ?x)", eff); }

const std::string kDomain =
    "(define (domain d)\n"
    "  (:requirements :typing :action-costs)\n"
    "  (:types t)\n"
    "  (:constants home - t)\n"
    "  (:predicates (on ?x ?y - t) (clear ?x - t))\n"
    "  (:functions (total-cost) - number (dist ?a ?b - t) - number)\n"
    "  (:action a :parameters (?x ?y - t) :effect (increase (total-cost) (dist ?x ?y))))\n";

std::string problem_error(const std::string& text) {
  const Domain domain = parse_domain(kDomain);
  try {
    parse_problem(text, domain, "problem.pddl");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

/// A problem whose :init items (INIT) and goal (GOAL) start at column 10 of lines 4 and 5, and
/// whose line 6 holds EXTRA from column 3:
///   1 (define (problem p)
///   2   (:domain d)
///   3   (:objects a b - t)
///   4   (:init INIT)
///   5   (:goal GOAL)
///   6   EXTRA)
std::string problem_part_error(const std::string& init, const std::string& goal = "(clear a)",
                               const std::string& extra = "") {
  // clang-format off
  return problem_error(
      "(define (problem p)\n"
      "  (:domain d)\n"
      "  (:objects a b - t)\n"
      "  (:init " + init + ")\n"
      "  (:goal " + goal + ")\n"
      "  " + extra + ")\n");
  // clang-format on
}

// ---- lexical and structural errors ------------------------------------------------------------

TEST(ParserErrors, UnbalancedParenAtEndOfFile) {
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p))\n"),
            "domain.pddl:1:1: unclosed '('");
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p)\n  (:action a\n"),
            "domain.pddl:3:3: unclosed '('");
}

TEST(ParserErrors, UnexpectedCloseAndTrailingText) {
  EXPECT_EQ(domain_error(")"), "domain.pddl:1:1: unexpected ')'");
  EXPECT_EQ(domain_error("(define (domain d)))"),
            "domain.pddl:1:20: unexpected text after the definition");
  EXPECT_EQ(domain_error("(define (domain d))\n(define (domain e))"),
            "domain.pddl:2:1: unexpected text after the definition");
  EXPECT_EQ(domain_error("define"), "domain.pddl:1:1: expected '(', got 'define'");
}

TEST(ParserErrors, EmptyText) {
  EXPECT_EQ(domain_error(""), "domain.pddl:1:1: expected a definition, got end of file");
  EXPECT_EQ(domain_error("; nothing\n  "),
            "domain.pddl:2:3: expected a definition, got end of file");
}

TEST(ParserErrors, StrayCharacters) {
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p #x)))"),
            "domain.pddl:2:19: unexpected character '#'");
  EXPECT_EQ(domain_error("(define (domain d) \"x\")"),
            "domain.pddl:1:20: unexpected character '\"'");
  EXPECT_EQ(domain_error("(define (domain caf\xc3\xa9))"),
            "domain.pddl:1:20: unexpected character 0xc3");
  EXPECT_EQ(domain_error(std::string("(define\0", 8)),
            "domain.pddl:1:8: unexpected character 0x00");
}

TEST(ParserErrors, MalformedTokens) {
  EXPECT_EQ(domain_error("(define (domain 1abc))"), "domain.pddl:1:17: invalid number '1abc'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p ?)))"),
            "domain.pddl:1:36: invalid name '?'");
  EXPECT_EQ(domain_error("(define (domain a.b))"), "domain.pddl:1:17: invalid name 'a.b'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p ?x=y)))"),
            "domain.pddl:1:36: invalid name '?x=y'");
}

TEST(ParserErrors, NestingTooDeep) {
  // 1000 levels are allowed; the '(' opening level 1001 is at column 1001.
  EXPECT_EQ(domain_error(std::string(1001, '(')), "domain.pddl:1:1001: nesting too deep");
  EXPECT_EQ(domain_error(std::string(100000, '(')), "domain.pddl:1:1001: nesting too deep");
  EXPECT_EQ(domain_error(std::string(1000, '(')), "domain.pddl:1:1000: unclosed '('");
}

TEST(ParserErrors, BadDefineHeader) {
  EXPECT_EQ(domain_error("(domain d)"), "domain.pddl:1:1: expected (define (domain NAME) ...)");
  EXPECT_EQ(domain_error("(define (problem d))"), "domain.pddl:1:9: expected (domain NAME)");
  EXPECT_EQ(domain_error("(define (domain ?d))"),
            "domain.pddl:1:17: expected domain name, got '?d'");
  EXPECT_EQ(domain_error("(define (domain d) :types)"),
            "domain.pddl:1:20: expected a section (:keyword ...), got ':types'");
  EXPECT_EQ(domain_error("(define (domain d) (:axioms))"),
            "domain.pddl:1:20: unknown domain section :axioms");
  EXPECT_EQ(domain_error("(define (domain d) (:types a) (:types b))"),
            "domain.pddl:1:31: duplicate :types section");
}

// ---- name checks ------------------------------------------------------------------------------

TEST(ParserErrors, UndeclaredPredicate) {
  EXPECT_EQ(action_error("(onn ?x ?y)"), "domain.pddl:7:8: undeclared predicate onn");
  EXPECT_EQ(effect_error("(and (clear ?x) (clearr ?x))"),
            "domain.pddl:9:24: undeclared predicate clearr");
}

TEST(ParserErrors, WrongArity) {
  EXPECT_EQ(action_error("(on ?x)"), "domain.pddl:7:7: predicate on expects 2 arguments, got 1");
  EXPECT_EQ(effect_error("(not (clear ?x ?y))"),
            "domain.pddl:9:12: predicate clear expects 1 argument, got 2");
  EXPECT_EQ(effect_error("(increase (total-cost) (dist ?x))"),
            "domain.pddl:9:30: function dist expects 2 arguments, got 1");
  EXPECT_EQ(action_error("(not (on ?x ?y) (clear ?x))"),
            "domain.pddl:7:7: not expects 1 argument, got 2");
  EXPECT_EQ(action_error("(imply (clear ?x))"),
            "domain.pddl:7:7: imply expects 2 arguments, got 1");
  EXPECT_EQ(action_error("(= ?x)"), "domain.pddl:7:7: = expects 2 arguments, got 1");
}

TEST(ParserErrors, UnboundVariable) {
  EXPECT_EQ(action_error("(on ?x ?z)"), "domain.pddl:7:14: unbound variable ?z");
  EXPECT_EQ(action_error("(and (forall (?z) (clear ?z)) (clear ?z))"),
            "domain.pddl:7:44: unbound variable ?z");
  EXPECT_EQ(effect_error("(forall (?z) (when (on ?z ?w) (clear ?z)))"),
            "domain.pddl:9:33: unbound variable ?w");
}

TEST(ParserErrors, UndeclaredConstant) {
  EXPECT_EQ(action_error("(on ?x table)"), "domain.pddl:7:14: undeclared constant table");
  EXPECT_EQ(action_error("(on ?x home)"), "no error");
}

TEST(ParserErrors, UndeclaredFunction) {
  EXPECT_EQ(effect_error("(increase (total-cost) (length ?x ?y))"),
            "domain.pddl:9:31: undeclared function length");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p)) (:action a :effect "
                         "(increase (total-cost) 1)))"),
            "domain.pddl:1:67: undeclared function total-cost");
}

TEST(ParserErrors, UnknownTypes) {
  EXPECT_EQ(domain_error("(define (domain d)\n  (:types a - b))"),
            "domain.pddl:2:15: undeclared type b");
  EXPECT_EQ(domain_error("(define (domain d)\n  (:types a)\n  (:constants k - c))"),
            "domain.pddl:3:19: undeclared type c");
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p ?x - block)))"),
            "domain.pddl:2:24: undeclared type block");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n"
                         "  (:action a :parameters (?x - block) :effect (p)))"),
            "domain.pddl:2:32: undeclared type block");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n"
                         "  (:action a :precondition (exists (?x - block) (p)) :effect (p)))"),
            "domain.pddl:2:42: undeclared type block");
}

TEST(ParserErrors, BadTypedLists) {
  EXPECT_EQ(domain_error("(define (domain d) (:types a -))"),
            "domain.pddl:1:30: expected a type after '-'");
  EXPECT_EQ(domain_error("(define (domain d) (:types - a))"),
            "domain.pddl:1:28: expected a name before '-'");
  EXPECT_EQ(domain_error("(define (domain d) (:types a - b - c b c))"),
            "domain.pddl:1:34: expected a name before '-'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p x)))"),
            "domain.pddl:1:36: expected a variable, got 'x'");
  EXPECT_EQ(domain_error("(define (domain d) (:constants ?x))"),
            "domain.pddl:1:32: expected an object name, got '?x'");
}

TEST(ParserErrors, CyclicTypes) {
  EXPECT_EQ(domain_error("(define (domain d) (:types a - b b - a))"),
            "domain.pddl:1:28: cyclic type hierarchy at a");
  EXPECT_EQ(domain_error("(define (domain d) (:types a - a))"),
            "domain.pddl:1:28: cyclic type hierarchy at a");
}

TEST(ParserErrors, Duplicates) {
  EXPECT_EQ(domain_error("(define (domain d) (:types b c a - b a - c))"),
            "domain.pddl:1:42: type a declared with two parents, b and c (multiple inheritance is "
            "not supported)");
  EXPECT_EQ(domain_error("(define (domain d) (:constants k j k))"),
            "domain.pddl:1:36: duplicate constant k");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p) (q ?x) (p ?y)))"),
            "domain.pddl:1:45: duplicate predicate p");
  EXPECT_EQ(domain_error("(define (domain d) (:functions (f) (f)))"),
            "domain.pddl:1:37: duplicate function f");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n"
                         "  (:action a :effect (p))\n  (:action a :effect (p)))"),
            "domain.pddl:3:12: duplicate action a");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p ?x))\n"
                         "  (:action a :parameters (?x ?x) :effect (p ?x)))"),
            "domain.pddl:2:30: duplicate variable ?x");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n"
                         "  (:action a :effect (p) :effect (p)))"),
            "domain.pddl:2:26: duplicate :effect");
}

TEST(ParserErrors, BadActionFields) {
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p)) (:action a :duration 1))"),
            "domain.pddl:1:49: unknown action field :duration");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p)) (:action a :effect))"),
            "domain.pddl:1:49: missing value for :effect");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p)) (:action a :parameters ?x))"),
            "domain.pddl:1:61: expected a parameter list, got '?x'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p)) (:action a (p)))"),
            "domain.pddl:1:49: expected an action field (:parameters, :precondition, :effect), "
            "got a list");
}

TEST(ParserErrors, BadConditionsAndEffects) {
  EXPECT_EQ(action_error("clear"), "domain.pddl:7:7: expected a condition, got 'clear'");
  EXPECT_EQ(action_error("(?x)"), "domain.pddl:7:8: expected a condition, got '?x'");
  EXPECT_EQ(action_error("(on home (clear ?x))"),
            "domain.pddl:7:16: expected a variable or an object name, got a list");
  EXPECT_EQ(effect_error("(not (and (clear ?x)))"), "domain.pddl:9:12: expected an atom after not");
  EXPECT_EQ(effect_error("(= ?x ?y)"), "domain.pddl:9:7: equality cannot be an effect");
  EXPECT_EQ(effect_error("(not (= ?x ?y))"), "domain.pddl:9:12: equality cannot be an effect");
  EXPECT_EQ(effect_error("(when (clear ?x) (increase (total-cost) 1))"),
            "domain.pddl:9:24: cost effects inside forall or when are not supported");
  EXPECT_EQ(effect_error("(forall (?z) (increase (total-cost) 1))"),
            "domain.pddl:9:20: cost effects inside forall or when are not supported");
  EXPECT_EQ(effect_error("(and (increase (total-cost) 1) (increase (total-cost) 2))"),
            "domain.pddl:9:38: an action can increase total-cost only once");
}

// ---- unsupported constructs -------------------------------------------------------------------

TEST(ParserErrors, EitherTypes) {
  // Read in predicate and function declarations (fast_downward_reads_test.cpp), not elsewhere.
  EXPECT_EQ(domain_error("(define (domain d)\n  (:types t u)\n  (:constants k - (either t u)))"),
            "domain.pddl:3:19: either types are not supported outside predicate and function declarations");
  EXPECT_EQ(domain_error("(define (domain d) (:types t u) (:predicates (p ?x))\n"
                         "  (:action a :parameters (?x - (either t u)) :effect (p ?x)))"),
            "domain.pddl:2:32: either types are not supported outside predicate and function declarations");
}

TEST(ParserErrors, DerivedPredicatesThatAreNotStratified) {
  EXPECT_EQ(domain_error("(define (domain d)\n  (:requirements :derived-predicates)\n"
                         "  (:predicates (p) (q))\n  (:derived (p) (not (q)))\n  (:derived (q) (p)))"),
            "domain.pddl:4:3: derived predicate p depends on its own negation (the :derived rules "
            "are not stratified; not supported)");
}

TEST(ParserErrors, DurativeActions) {
  EXPECT_EQ(domain_error("(define (domain d) (:requirements :durative-actions)\n"
                         "   (:durative-action a :parameters () :duration (= ?duration 1)))"),
            "domain.pddl:2:4: durative actions are not supported");
}

const std::string kNumeric = "numeric fluents are not supported (only (increase (total-cost) ...))";

TEST(ParserErrors, NumericComparisons) {
  EXPECT_EQ(action_error("(and (clear ?x) (< (dist ?x ?y) 3))"), "domain.pddl:7:23: " + kNumeric);
  EXPECT_EQ(action_error("(> (dist ?x ?y) 3)"), "domain.pddl:7:7: " + kNumeric);
  EXPECT_EQ(action_error("(<= 1 2)"), "domain.pddl:7:7: " + kNumeric);
  EXPECT_EQ(action_error("(>= (dist ?x ?y) (dist ?y ?x))"), "domain.pddl:7:7: " + kNumeric);
  EXPECT_EQ(action_error("(= (dist ?x ?y) 3)"), "domain.pddl:7:7: " + kNumeric);
  EXPECT_EQ(action_error("(not (= ?x 3))"), "domain.pddl:7:12: " + kNumeric);
}

TEST(ParserErrors, NumericEffects) {
  EXPECT_EQ(effect_error("(assign (dist ?x ?y) 1)"), "domain.pddl:9:7: " + kNumeric);
  EXPECT_EQ(effect_error("(and (decrease (dist ?x ?y) 1))"), "domain.pddl:9:12: " + kNumeric);
  EXPECT_EQ(effect_error("(scale-up (dist ?x ?y) 2)"), "domain.pddl:9:7: " + kNumeric);
  EXPECT_EQ(effect_error("(scale-down (dist ?x ?y) 2)"), "domain.pddl:9:7: " + kNumeric);
  EXPECT_EQ(effect_error("(increase (dist ?x ?y) 1)"), "domain.pddl:9:7: " + kNumeric);
  EXPECT_EQ(effect_error("(increase (total-cost))"), "domain.pddl:9:7: " + kNumeric);
  EXPECT_EQ(effect_error("(increase (total-cost) (+ 1 2))"), "domain.pddl:9:30: " + kNumeric);
  EXPECT_EQ(effect_error("(increase (total-cost) ?x)"), "domain.pddl:9:30: " + kNumeric);
  EXPECT_EQ(effect_error("(increase (total-cost) (total-cost))"), "domain.pddl:9:30: " + kNumeric);
}

TEST(ParserErrors, Preferences) {
  EXPECT_EQ(action_error("(and (preference p1 (clear ?x)))"),
            "domain.pddl:7:12: preferences are not supported");
  EXPECT_EQ(problem_part_error("(clear a)", "(preference p (clear a))"),
            "problem.pddl:5:10: preferences are not supported");
}

TEST(ParserErrors, Constraints) {
  EXPECT_EQ(domain_error("(define (domain d)\n (:constraints (always (p))))"),
            "domain.pddl:2:2: constraints are not supported");
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:constraints (always (clear a)))"),
            "problem.pddl:6:3: constraints are not supported");
}

TEST(ParserErrors, Metric) {
  const std::string metric_error = "only the metric (minimize (total-cost)) is supported";
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:metric maximize (total-cost))"),
            "problem.pddl:6:3: " + metric_error);
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:metric minimize (dist a b))"),
            "problem.pddl:6:3: " + metric_error);
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:metric minimize (total-time))"),
            "problem.pddl:6:3: " + metric_error);
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:metric minimize (+ (total-cost) 1))"),
            "problem.pddl:6:3: " + metric_error);
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:metric minimize (total-cost))"),
            "no error");
}

TEST(ParserErrors, UnknownRequirement) {
  EXPECT_EQ(domain_error("(define (domain d)\n  (:requirements :strips :foo))"),
            "domain.pddl:2:26: unknown requirement :foo");
  EXPECT_EQ(domain_error("(define (domain d) (:requirements strips))"),
            "domain.pddl:1:35: expected a requirement flag, got 'strips'");
  EXPECT_EQ(problem_part_error("(clear a)", "(clear a)", "(:requirements :typing :bar)"),
            "problem.pddl:6:26: unknown requirement :bar");
}

TEST(ParserErrors, NonIntegerCosts) {
  const std::string cost_error = "action costs must be non-negative integers";
  EXPECT_EQ(effect_error("(increase (total-cost) 1.5)"),
            "domain.pddl:9:30: " + cost_error + ", got '1.5'");
  EXPECT_EQ(effect_error("(increase (total-cost) -1)"),
            "domain.pddl:9:30: " + cost_error + ", got '-1'");
  EXPECT_EQ(effect_error("(increase (total-cost) 99999999999999999999)"),
            "domain.pddl:9:30: cost 99999999999999999999 is beyond the 64-bit integer range "
            "(9.2e18)");
  EXPECT_EQ(problem_part_error("(= (dist a b) 2.5)"),
            "problem.pddl:4:24: " + cost_error + ", got '2.5'");
  EXPECT_EQ(problem_part_error("(clear a) (= (dist a b) -3)"),
            "problem.pddl:4:34: " + cost_error + ", got '-3'");
  EXPECT_EQ(problem_part_error("(= (dist a b) b)"),
            "problem.pddl:4:24: " + cost_error + ", got 'b'");
  EXPECT_EQ(problem_part_error("(= (dist a b) 2.0) (= (total-cost) 0)"), "no error");
}

// ---- problems ---------------------------------------------------------------------------------

TEST(ParserErrors, WrongDomainName) {
  EXPECT_EQ(problem_error("(define (problem p)\n  (:domain logistics) (:goal (clear home)))"),
            "problem.pddl:2:12: problem is for domain logistics, not d");
}

TEST(ParserErrors, MissingProblemSections) {
  EXPECT_EQ(problem_error("(define (problem p) (:goal (clear home)))"),
            "problem.pddl:1:1: missing (:domain NAME)");
  EXPECT_EQ(problem_error("(define (problem p) (:domain d))"),
            "problem.pddl:1:1: missing (:goal ...)");
  EXPECT_EQ(
      problem_error("(define (problem p) (:domain d) (:goal (clear home)) (:goal (clear home)))"),
      "problem.pddl:1:54: duplicate :goal section");
  EXPECT_EQ(problem_error("(define (problem p) (:domain d) (:goal (clear home)) (:length 3))"),
            "problem.pddl:1:54: unknown problem section :length");
  EXPECT_EQ(problem_error("(define (problem p) (:domain d) (:goal))"),
            "problem.pddl:1:33: expected (:goal CONDITION)");
}

TEST(ParserErrors, DuplicateObjects) {
  EXPECT_EQ(
      problem_error("(define (problem p) (:domain d)\n  (:objects a b a - t) (:goal (clear a)))"),
      "problem.pddl:2:17: duplicate object a");
  EXPECT_EQ(
      problem_error("(define (problem p) (:domain d)\n  (:objects home - t) (:goal (clear home)))"),
      "problem.pddl:2:13: duplicate object home");
}

TEST(ParserErrors, BadInit) {
  EXPECT_EQ(problem_part_error("(clear c)"), "problem.pddl:4:17: undeclared object c");
  EXPECT_EQ(problem_part_error("(clear ?x)"), "problem.pddl:4:17: unbound variable ?x");
  EXPECT_EQ(problem_part_error("(on a)"),
            "problem.pddl:4:10: predicate on expects 2 arguments, got 1");
  EXPECT_EQ(problem_part_error("(clear a) (blocked a)"),
            "problem.pddl:4:21: undeclared predicate blocked");
  EXPECT_EQ(problem_part_error("(not (clear a))"),
            "problem.pddl:4:10: negative literals are not allowed in :init");
  EXPECT_EQ(problem_part_error("(= (dist a c) 1)"), "problem.pddl:4:21: undeclared object c");
  EXPECT_EQ(problem_part_error("(= (len a b) 1)"), "problem.pddl:4:14: undeclared function len");
  EXPECT_EQ(problem_part_error("(= (dist a b) 1) (= (dist a b) 2)"),
            "problem.pddl:4:27: duplicate value for (dist a b)");
  EXPECT_EQ(problem_part_error("(= a b)"),
            "problem.pddl:4:10: expected (= (FUNCTION OBJECTS...) VALUE)");
  EXPECT_EQ(problem_part_error("clear"), "problem.pddl:4:10: expected a ground atom, got 'clear'");
}

TEST(ParserErrors, BadGoal) {
  EXPECT_EQ(problem_part_error("", "(clear c)"), "problem.pddl:5:17: undeclared object c");
  EXPECT_EQ(problem_part_error("", "(and (clear ?x))"), "problem.pddl:5:22: unbound variable ?x");
  EXPECT_EQ(problem_part_error("", "(forall (?x - u) (clear ?x))"),
            "problem.pddl:5:24: undeclared type u");
}

TEST(ParserErrors, ProblemObjectTypes) {
  EXPECT_EQ(problem_error("(define (problem p) (:domain d)\n  (:objects a - u) (:goal (clear a)))"),
            "problem.pddl:2:17: undeclared type u");
}

// ---- files ------------------------------------------------------------------------------------

TEST(ParserErrors, UnreadableFile) {
  try {
    read_domain_file("/nonexistent/domain.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/domain.pddl: cannot read: No such file or directory");
    EXPECT_EQ(e.location().file, "/nonexistent/domain.pddl");
    EXPECT_EQ(e.location().line, 0);
    EXPECT_EQ(e.location().column, 0);
    EXPECT_EQ(e.message(), "cannot read: No such file or directory");
    EXPECT_FALSE(e.unsupported());
  }
  const Domain domain = parse_domain(kDomain);
  try {
    read_problem_file(TABULA_TEST_DATA_DIR, domain);  // a directory
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.what(), std::string(TABULA_TEST_DATA_DIR) + ": cannot read: Is a directory");
  }
}

TEST(ParserErrors, ErrorsNameTheFileGiven) {
  try {
    parse_domain("(define (domain d) (:durative-action a))", "dir/my-domain.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.location().file, "dir/my-domain.pddl");
    EXPECT_EQ(e.location().line, 1);
    EXPECT_EQ(e.location().column, 20);
    EXPECT_EQ(e.message(), "durative actions are not supported");
    EXPECT_STREQ(e.what(), "dir/my-domain.pddl:1:20: durative actions are not supported");
    EXPECT_TRUE(e.unsupported());
  }
}

}  // namespace
}  // namespace tabula::pddl

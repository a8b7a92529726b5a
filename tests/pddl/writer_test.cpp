// The writer: exact output for small inputs, and parse(write(x)) == x for every benchmark.
#include "tabula/pddl/writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tabula/pddl/ast_equal.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::pddl {
namespace {

using testing::first_difference;

const std::filesystem::path kData = std::filesystem::path(TABULA_TEST_DATA_DIR) / "pddl";

/// Writes, re-parses and compares; returns the re-parsed domain for further checks.
Domain round_trip(const Domain& domain) {
  const std::string text = write_domain(domain);
  const Domain again = parse_domain(text, "written-domain.pddl");
  EXPECT_EQ(first_difference(domain, again), "") << text;
  EXPECT_EQ(write_domain(again), text);
  return again;
}

void round_trip(const Problem& problem, const Domain& domain) {
  const std::string text = write_problem(problem);
  const Problem again = parse_problem(text, domain, "written-problem.pddl");
  EXPECT_EQ(first_difference(problem, again), "") << text;
  EXPECT_EQ(write_problem(again), text);
}

TEST(WriterRoundTrip, EveryBenchmark) {
  std::vector<std::pair<std::filesystem::path, std::vector<std::filesystem::path>>> sets;
  for (const char* dir : {"blocks", "gripper", "miconic", "miconic-simpleadl",
                          "elevators-opt08-strips", "table-clearing/lifted"}) {
    std::vector<std::filesystem::path> problems;
    for (const auto& entry : std::filesystem::directory_iterator(kData / dir)) {
      if (entry.path().filename() != "domain.pddl") problems.push_back(entry.path());
    }
    sets.emplace_back(kData / dir / "domain.pddl", problems);
  }
  for (const auto& entry : std::filesystem::directory_iterator(kData / "table-clearing/grounded")) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "-domain.pddl";
    if (name.ends_with(suffix)) {
      const std::string problem = name.substr(0, name.size() - suffix.size()) + ".pddl";
      sets.emplace_back(entry.path(), std::vector{entry.path().parent_path() / problem});
    }
  }
  std::size_t problems = 0;
  for (const auto& [domain_path, problem_paths] : sets) {
    SCOPED_TRACE(domain_path.string());
    const Domain domain = read_domain_file(domain_path);
    const Domain written = round_trip(domain);
    for (const auto& problem_path : problem_paths) {
      SCOPED_TRACE(problem_path.string());
      // Against the re-parsed domain, as a planner reading both written files would.
      round_trip(read_problem_file(problem_path, domain), written);
      ++problems;
    }
  }
  EXPECT_EQ(sets.size(), 12u);
  EXPECT_EQ(problems, 38u);
}

TEST(WriterRoundTrip, EveryConstruct) {
  const Domain domain = parse_domain(R"(
    (define (domain all)
      (:requirements :adl :action-costs)
      (:types a b - t c - u t u)
      (:constants k1 k2 - a k3)
      (:predicates (p ?x) (q ?x ?y - t) (r))
      (:functions (total-cost) - number (f ?x - t) - number)
      (:action one :parameters (?x - object ?y - t ?z)
        :precondition (and (p ?x) (or (r) (not (q ?y k1))) (imply (p ?z) (and)) ()
                           (exists (?w - a ?v) (q ?w ?y)) (forall () (r)) (= ?x k3) (or))
        :effect (and (p ?x) (not (r)) (forall (?w - a) (when (q ?w ?y) (and (not (q ?w ?y)))))
                     (when (r) ()) (and) (increase (total-cost) (f ?y))))
      (:action two :effect (increase (total-cost) 0))
      (:action three :parameters ()))
  )");
  // The writer splices the nested effect conjunctions (the `(and)` in the effect, the `(and ...)`
  // in the when) into their parents, as the grammar wants: the first re-parse differs there,
  // and from then on the round trip is exact.
  const Domain flattened = parse_domain(write_domain(domain), "written-domain.pddl");
  EXPECT_EQ(first_difference(domain, flattened), "actions[0].effect.children.size: 6 vs 5");
  const Domain again = round_trip(flattened);
  EXPECT_EQ(again.actions.size(), 3u);
  const Problem problem = parse_problem(R"(
    (define (problem pr) (:domain all) (:requirements :typing)
      (:objects o1 - object o2 o3 - c o4)
      (:init (p o1) (q k1 o2) (= (f k1) 4) (r) (= (total-cost) 0))
      (:goal (and (forall (?x - t) (exists (?y) (q ?x ?y))) (not (r)) (imply (r) (p k3))))
      (:metric minimize (total-cost)))
  )",
      domain);
  round_trip(problem, again);
}

// ---- exact output -----------------------------------------------------------------------------

TEST(WriterOutput, Domain) {
  const Domain domain = parse_domain(R"(
    (define (domain Demo)
      (:requirements :typing :action-costs)
      (:types block - thing thing place)
      (:constants table - place)
      (:predicates (on ?b - block ?x - thing) (clear ?x - thing) (free))
      (:functions (total-cost) - number (weight ?b - block))
      (:action PUT :parameters (?b - block ?x - thing)
        :precondition (and (clear ?b) (clear ?x) (not (= ?b ?x)))
        :effect (and (on ?b ?x) (not (clear ?x)) (increase (total-cost) (weight ?b))))
      (:action rest :parameters () :effect (free)))
  )");
  EXPECT_EQ(write_domain(domain),
            "(define (domain demo)\n"
            "  (:requirements :typing :action-costs)\n"
            "  (:types block - thing thing place)\n"
            "  (:constants table - place)\n"
            "  (:predicates (on ?b - block ?x - thing) (clear ?x - thing) (free))\n"
            "  (:functions (total-cost) - number (weight ?b - block) - number)\n"
            "  (:action put\n"
            "    :parameters (?b - block ?x - thing)\n"
            "    :precondition (and (clear ?b) (clear ?x) (not (= ?b ?x)))\n"
            "    :effect (and (on ?b ?x) (not (clear ?x)) (increase (total-cost) (weight ?b))))\n"
            "  (:action rest\n"
            "    :parameters ()\n"
            "    :effect (free))\n"
            ")\n");
}

TEST(WriterOutput, Problem) {
  const Domain domain = parse_domain(
      "(define (domain d) (:predicates (p ?x) (q ?x ?y)) (:functions (total-cost) (c ?x)))");
  const Problem problem = parse_problem(
      "(define (problem P1) (:domain D) (:objects a b - object c)"
      " (:init (p a) (= (c a) 3) (q a b) (= (total-cost) 0)) (:goal (and (p b) (q b c)))"
      " (:metric minimize (total-cost)))",
      domain);
  // Atoms first, then function values; names of type object are written untyped.
  EXPECT_EQ(write_problem(problem),
            "(define (problem p1)\n"
            "  (:domain d)\n"
            "  (:objects a b c)\n"
            "  (:init (p a) (q a b) (= (c a) 3) (= (total-cost) 0))\n"
            "  (:goal (and (p b) (q b c)))\n"
            "  (:metric minimize (total-cost))\n"
            ")\n");
}

TEST(WriterOutput, EmptyGoalAndInit) {
  const Domain domain = parse_domain("(define (domain d) (:predicates (p)))");
  const Problem problem = parse_problem("(define (problem e) (:domain d) (:goal ()))", domain);
  EXPECT_EQ(write_problem(problem),
            "(define (problem e)\n"
            "  (:domain d)\n"
            "  (:init)\n"
            "  (:goal (and))\n"
            ")\n");
}

TEST(WriterOutput, LongFormulasBreakOneChildPerLine) {
  std::string atoms;
  for (int i = 0; i < 4; ++i) atoms += " (long-predicate-name ?x)";
  const Domain domain = parse_domain(
      "(define (domain d) (:predicates (long-predicate-name ?x))"
      " (:action a :parameters (?x) :precondition (and" + atoms + ")" +
      " :effect (forall (?y) (when (and" + atoms + ") (long-predicate-name ?y)))))");
  EXPECT_EQ(write_domain(domain),
            "(define (domain d)\n"
            "  (:predicates (long-predicate-name ?x))\n"
            "  (:action a\n"
            "    :parameters (?x)\n"
            "    :precondition (and\n"
            "      (long-predicate-name ?x)\n"
            "      (long-predicate-name ?x)\n"
            "      (long-predicate-name ?x)\n"
            "      (long-predicate-name ?x))\n"
            "    :effect (forall (?y)\n"
            "      (when\n"
            "        (and\n"
            "          (long-predicate-name ?x)\n"
            "          (long-predicate-name ?x)\n"
            "          (long-predicate-name ?x)\n"
            "          (long-predicate-name ?x))\n"
            "        (long-predicate-name ?y))))\n"
            ")\n");
}

TEST(WriterOutput, LongInitIsOneAtomPerLine) {
  const Domain domain = parse_domain("(define (domain d) (:predicates (visited-location ?x)))");
  std::string objects;
  std::string init;
  for (int i = 0; i < 6; ++i) {
    objects += " location" + std::to_string(i);
    init += " (visited-location location" + std::to_string(i) + ")";
  }
  const Problem problem =
      parse_problem("(define (problem p) (:domain d) (:objects" + objects + ") (:init" + init +
                        ") (:goal (visited-location location0)))",
                    domain);
  EXPECT_EQ(write_problem(problem),
            "(define (problem p)\n"
            "  (:domain d)\n"
            "  (:objects location0 location1 location2 location3 location4 location5)\n"
            "  (:init\n"
            "    (visited-location location0)\n"
            "    (visited-location location1)\n"
            "    (visited-location location2)\n"
            "    (visited-location location3)\n"
            "    (visited-location location4)\n"
            "    (visited-location location5))\n"
            "  (:goal (visited-location location0))\n"
            ")\n");
}

// ---- single formulas --------------------------------------------------------------------------

Condition atom_condition(const std::string& predicate, std::vector<std::string> args) {
  Condition c;
  c.kind = Condition::Kind::Atom;
  c.atom.predicate = predicate;
  c.atom.args = std::move(args);
  return c;
}

TEST(WriterFormulas, Atoms) {
  Atom atom;
  atom.predicate = "on";
  atom.args = {"?x", "table"};
  EXPECT_EQ(write_atom(atom), "(on ?x table)");
  atom.args.clear();
  EXPECT_EQ(write_atom(atom), "(on)");
}

TEST(WriterFormulas, EveryConditionKind) {
  Condition truth;
  EXPECT_EQ(write_condition(truth), "(and)");
  const Condition p = atom_condition("p", {"?x"});
  const Condition eq = atom_condition("=", {"?x", "c"});
  Condition negation;
  negation.kind = Condition::Kind::Not;
  negation.children = {eq};
  EXPECT_EQ(write_condition(negation), "(not (= ?x c))");
  Condition disjunction;
  disjunction.kind = Condition::Kind::Or;
  EXPECT_EQ(write_condition(disjunction), "(or)");
  disjunction.children = {p, negation};
  EXPECT_EQ(write_condition(disjunction), "(or (p ?x) (not (= ?x c)))");
  Condition implication;
  implication.kind = Condition::Kind::Imply;
  implication.children = {p, p};
  EXPECT_EQ(write_condition(implication), "(imply (p ?x) (p ?x))");
  Condition exists;
  exists.kind = Condition::Kind::Exists;
  exists.variables = {TypedName{"?x", "t", {}}, TypedName{"?y", "t", {}},
                      TypedName{"?z", "object", {}}};
  exists.children = {p};
  EXPECT_EQ(write_condition(exists), "(exists (?x ?y - t ?z) (p ?x))");
  Condition forall;
  forall.kind = Condition::Kind::Forall;
  forall.variables = {TypedName{"?z", "object", {}}, TypedName{"?x", "t", {}}};
  forall.children = {exists};
  EXPECT_EQ(write_condition(forall),
            "(forall (?z - object ?x - t) (exists (?x ?y - t ?z) (p ?x)))");
  Condition conjunction;
  conjunction.kind = Condition::Kind::And;
  conjunction.children = {p, forall};
  EXPECT_EQ(write_condition(conjunction),
            "(and (p ?x) (forall (?z - object ?x - t) (exists (?x ?y - t ?z) (p ?x))))");
}

TEST(WriterFormulas, EveryEffectKind) {
  Effect empty;
  EXPECT_EQ(write_effect(empty), "(and)");
  Effect add;
  add.kind = Effect::Kind::Add;
  add.atom.predicate = "p";
  add.atom.args = {"?x"};
  EXPECT_EQ(write_effect(add), "(p ?x)");
  Effect del = add;
  del.kind = Effect::Kind::Delete;
  EXPECT_EQ(write_effect(del), "(not (p ?x))");
  Effect when;
  when.kind = Effect::Kind::When;
  when.condition = atom_condition("q", {"?x"});
  when.children = {del};
  EXPECT_EQ(write_effect(when), "(when (q ?x) (not (p ?x)))");
  Effect forall;
  forall.kind = Effect::Kind::Forall;
  forall.variables = {TypedName{"?x", "t", {}}};
  forall.children = {when};
  EXPECT_EQ(write_effect(forall), "(forall (?x - t) (when (q ?x) (not (p ?x))))");
  Effect constant;
  constant.kind = Effect::Kind::IncreaseCost;
  constant.cost->value = 12;
  EXPECT_EQ(write_effect(constant), "(increase (total-cost) 12)");
  Effect function;
  function.kind = Effect::Kind::IncreaseCost;
  function.cost->kind = CostExpression::Kind::Function;
  function.cost->function.predicate = "dist";
  function.cost->function.args = {"?a", "home"};
  EXPECT_EQ(write_effect(function), "(increase (total-cost) (dist ?a home))");
  Effect conjunction;
  conjunction.children = {add, forall, function};
  EXPECT_EQ(write_effect(conjunction),
            "(and (p ?x) (forall (?x - t) (when (q ?x) (not (p ?x)))) "
            "(increase (total-cost) (dist ?a home)))");
}

TEST(WriterFormulas, DeepNestingStaysLinearInSize) {
  // 900 nested nots: broken over lines, but the indentation stops growing at column 60.
  constexpr int kDepth = 900;
  std::string pre;
  for (int i = 0; i < kDepth; ++i) pre += "(not ";
  pre += "(r)" + std::string(kDepth, ')');
  const Domain domain =
      parse_domain("(define (domain d) (:predicates (r)) (:action a :precondition " + pre + "))");
  const std::string text = write_domain(domain);
  EXPECT_LT(text.size(), 100000u);
  round_trip(domain);
}

// ---- the comparison helper itself -------------------------------------------------------------

TEST(AstEqual, ReportsTheFirstDifferenceWithItsPath) {
  const Domain domain = read_domain_file(kData / "miconic-simpleadl/domain.pddl");
  Domain other = domain;
  EXPECT_EQ(first_difference(domain, other), "");
  other.actions[0].effect.children[1].children[0].children[0].atom.args[0] = "?q";
  EXPECT_EQ(first_difference(domain, other),
            "actions[0].effect.children[1].children[0].children[0].atom.args[0]: '?p' vs '?q'");
  other = domain;
  other.actions[0].effect.children[0].children[0].condition->children.pop_back();
  EXPECT_EQ(first_difference(domain, other),
            "actions[0].effect.children[0].children[0].condition.children.size: 2 vs 1");
  other = domain;
  other.types[1].parent = "passenger";
  EXPECT_EQ(first_difference(domain, other), "types[1].parent: 'object' vs 'passenger'");
  other = domain;
  other.actions[1].precondition.kind = Condition::Kind::Or;
  EXPECT_EQ(first_difference(domain, other), "actions[1].precondition.kind: 3 vs 4");
  other = domain;
  other.actions[2].loc.line = 99;  // locations do not count
  other.file = "elsewhere.pddl";
  EXPECT_EQ(first_difference(domain, other), "");
}

TEST(AstEqual, ProblemsAndCosts) {
  const Domain domain = read_domain_file(kData / "elevators-opt08-strips/domain.pddl");
  Domain other = domain;
  other.actions[0].effect.children[2].cost->function.predicate = "travel-fast";
  EXPECT_EQ(
      first_difference(domain, other),
      "actions[0].effect.children[2].cost.function.predicate: 'travel-slow' vs 'travel-fast'");
  const Problem problem = read_problem_file(kData / "elevators-opt08-strips/p01.pddl", domain);
  Problem changed = problem;
  changed.function_values[3].value = 1;
  EXPECT_EQ(first_difference(problem, changed), "function_values[3].value: 9 vs 1");
  changed = problem;
  changed.metric_minimize_total_cost = false;
  EXPECT_EQ(first_difference(problem, changed), "metric_minimize_total_cost: 1 vs 0");
  changed = problem;
  changed.objects.pop_back();
  EXPECT_EQ(first_difference(problem, changed), "objects.size: 15 vs 14");
}

}  // namespace
}  // namespace tabula::pddl

// Parsing the bundled benchmarks and every supported construct.
#include "tabula/pddl/parser.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tabula::pddl {
namespace {

const std::filesystem::path kData = std::filesystem::path(TABULA_TEST_DATA_DIR) / "pddl";

using CK = Condition::Kind;
using EK = Effect::Kind;

const Action& action_named(const Domain& domain, const std::string& name) {
  for (const Action& a : domain.actions) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("no action " + name);
}

// ---- the benchmarks ---------------------------------------------------------------------------

TEST(ParserBenchmarks, BlocksDomainIsLowerCasedWithLocations) {
  const Domain d = read_domain_file(kData / "blocks/domain.pddl");
  EXPECT_EQ(d.name, "blocks");
  EXPECT_EQ(d.file, (kData / "blocks/domain.pddl").string());
  EXPECT_EQ(d.requirements, std::vector<std::string>{":strips"});
  EXPECT_TRUE(d.types.empty());
  ASSERT_EQ(d.predicates.size(), 5u);
  EXPECT_EQ(d.predicates[0].name, "on");
  ASSERT_EQ(d.predicates[0].parameters.size(), 2u);
  EXPECT_EQ(d.predicates[0].parameters[1].name, "?y");
  EXPECT_EQ(d.predicates[0].parameters[1].type, "object");
  EXPECT_EQ(d.predicates[3].name, "handempty");
  EXPECT_TRUE(d.predicates[3].parameters.empty());
  ASSERT_EQ(d.actions.size(), 4u);
  const Action& pick_up = d.actions[0];
  EXPECT_EQ(pick_up.name, "pick-up");
  EXPECT_EQ(pick_up.loc.line, 14);
  EXPECT_EQ(pick_up.loc.column, 3);
  EXPECT_EQ(pick_up.loc.file, d.file);
  ASSERT_EQ(pick_up.precondition.kind, CK::And);
  ASSERT_EQ(pick_up.precondition.children.size(), 3u);
  EXPECT_EQ(pick_up.precondition.children[0].atom.predicate, "clear");
  EXPECT_EQ(pick_up.precondition.children[0].atom.args, std::vector<std::string>{"?x"});
  EXPECT_EQ(pick_up.precondition.children[0].loc.line, 16);
  EXPECT_EQ(pick_up.precondition.children[0].loc.column, 26);  // a tab is one column
  ASSERT_EQ(pick_up.effect.kind, EK::And);
  ASSERT_EQ(pick_up.effect.children.size(), 4u);
  EXPECT_EQ(pick_up.effect.children[0].kind, EK::Delete);
  EXPECT_EQ(pick_up.effect.children[3].kind, EK::Add);
  EXPECT_EQ(pick_up.effect.children[3].atom.predicate, "holding");
  // put-down's precondition is a single atom, not a conjunction.
  EXPECT_EQ(d.actions[1].precondition.kind, CK::Atom);
}

TEST(ParserBenchmarks, BlocksProblem) {
  const Domain d = read_domain_file(kData / "blocks/domain.pddl");
  const Problem p = read_problem_file(kData / "blocks/probBLOCKS-4-0.pddl", d);
  EXPECT_EQ(p.name, "blocks-4-0");
  EXPECT_EQ(p.domain_name, "blocks");
  ASSERT_EQ(p.objects.size(), 4u);
  EXPECT_EQ(p.objects[0].name, "d");
  EXPECT_EQ(p.objects[3].name, "c");
  ASSERT_EQ(p.init.size(), 9u);
  EXPECT_EQ(p.init[8].predicate, "handempty");
  EXPECT_TRUE(p.init[8].args.empty());
  ASSERT_EQ(p.goal.kind, CK::And);
  ASSERT_EQ(p.goal.children.size(), 3u);
  EXPECT_EQ(p.goal.children[2].atom.args, (std::vector<std::string>{"b", "a"}));
  EXPECT_TRUE(p.function_values.empty());
  EXPECT_FALSE(p.metric_minimize_total_cost);
}

TEST(ParserBenchmarks, GripperUntypedWithoutRequirements) {
  const Domain d = read_domain_file(kData / "gripper/domain.pddl");
  EXPECT_TRUE(d.requirements.empty());
  EXPECT_EQ(d.predicates.size(), 7u);
  EXPECT_EQ(d.actions.size(), 3u);
  EXPECT_EQ(action_named(d, "pick").parameters.size(), 3u);
  const Problem p = read_problem_file(kData / "gripper/prob01.pddl", d);
  EXPECT_EQ(p.objects.size(), 8u);
  EXPECT_EQ(p.init.size(), 15u);
  EXPECT_EQ(p.goal.children.size(), 4u);
}

TEST(ParserBenchmarks, ElevatorsTypesAndCostFunctions) {
  const Domain d = read_domain_file(kData / "elevators-opt08-strips/domain.pddl");
  EXPECT_EQ(d.name, "elevators-sequencedstrips");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{":typing", ":action-costs"}));
  ASSERT_EQ(d.types.size(), 5u);
  EXPECT_EQ(d.types[0].name, "elevator");
  EXPECT_EQ(d.types[0].parent, "object");
  EXPECT_EQ(d.types[1].name, "slow-elevator");
  EXPECT_EQ(d.types[1].parent, "elevator");
  EXPECT_EQ(d.types[2].name, "fast-elevator");
  EXPECT_EQ(d.types[2].parent, "elevator");
  EXPECT_EQ(d.types[4].name, "count");
  ASSERT_EQ(d.functions.size(), 3u);
  EXPECT_EQ(d.functions[0].name, "total-cost");
  EXPECT_EQ(d.functions[1].name, "travel-slow");
  EXPECT_EQ(d.functions[1].parameters[1].type, "count");
  EXPECT_EQ(d.actions.size(), 6u);

  const Action& move = action_named(d, "move-up-slow");
  EXPECT_EQ(move.parameters[0].type, "slow-elevator");
  ASSERT_EQ(move.effect.children.size(), 3u);
  const Effect& cost = move.effect.children[2];
  ASSERT_EQ(cost.kind, EK::IncreaseCost);
  ASSERT_EQ(cost.cost->kind, CostExpression::Kind::Function);
  EXPECT_EQ(cost.cost->function.predicate, "travel-slow");
  EXPECT_EQ(cost.cost->function.args, (std::vector<std::string>{"?f1", "?f2"}));
  EXPECT_EQ(action_named(d, "move-down-fast").effect.children[2].cost->function.args,
            (std::vector<std::string>{"?f2", "?f1"}));
  // board has no cost effect.
  for (const Effect& e : action_named(d, "board").effect.children) {
    EXPECT_NE(e.kind, EK::IncreaseCost);
  }

  const Problem p = read_problem_file(kData / "elevators-opt08-strips/p01.pddl", d);
  EXPECT_EQ(p.objects.size(), 15u);
  EXPECT_EQ(p.objects[9].name, "p0");
  EXPECT_EQ(p.objects[9].type, "passenger");
  EXPECT_EQ(p.objects[12].type, "fast-elevator");
  EXPECT_EQ(p.init.size(), 75u);
  ASSERT_EQ(p.function_values.size(), 31u);
  EXPECT_EQ(p.function_values[0].term.predicate, "travel-slow");
  EXPECT_EQ(p.function_values[0].term.args, (std::vector<std::string>{"n0", "n1"}));
  EXPECT_EQ(p.function_values[0].value, 6);
  EXPECT_EQ(p.function_values[23].term.predicate, "travel-fast");
  EXPECT_EQ(p.function_values[23].value, 25);
  EXPECT_EQ(p.function_values[30].term.predicate, "total-cost");
  EXPECT_EQ(p.function_values[30].value, 0);
  EXPECT_TRUE(p.metric_minimize_total_cost);
}

TEST(ParserBenchmarks, MiconicSimpleAdlStopHasForallWhen) {
  const Domain d = read_domain_file(kData / "miconic-simpleadl/domain.pddl");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{":adl", ":typing"}));
  ASSERT_EQ(d.types.size(), 2u);
  EXPECT_EQ(d.types[0].name, "passenger");
  EXPECT_EQ(d.types[0].parent, "object");
  const Action& stop = action_named(d, "stop");
  ASSERT_EQ(stop.effect.kind, EK::And);
  ASSERT_EQ(stop.effect.children.size(), 2u);
  const Effect& forall = stop.effect.children[0];
  ASSERT_EQ(forall.kind, EK::Forall);
  ASSERT_EQ(forall.variables.size(), 1u);
  EXPECT_EQ(forall.variables[0].name, "?p");
  EXPECT_EQ(forall.variables[0].type, "passenger");
  ASSERT_EQ(forall.children.size(), 1u);
  const Effect& when = forall.children[0];
  ASSERT_EQ(when.kind, EK::When);
  ASSERT_EQ(when.condition->kind, CK::And);
  EXPECT_EQ(when.condition->children[1].atom.predicate, "destin");
  EXPECT_EQ(when.condition->children[1].atom.args, (std::vector<std::string>{"?p", "?f"}));
  ASSERT_EQ(when.children.size(), 1u);
  ASSERT_EQ(when.children[0].kind, EK::And);
  EXPECT_EQ(when.children[0].children[0].kind, EK::Delete);
  EXPECT_EQ(when.children[0].children[1].kind, EK::Add);
  // Second forall: condition with a negation, a single add as effect.
  const Effect& when2 = stop.effect.children[1].children[0];
  EXPECT_EQ(when2.condition->children[1].kind, CK::Not);
  EXPECT_EQ(when2.children[0].kind, EK::Add);
  EXPECT_EQ(when2.children[0].atom.predicate, "boarded");

  const Problem p = read_problem_file(kData / "miconic-simpleadl/s2-0.pddl", d);
  EXPECT_EQ(p.objects.size(), 6u);
  EXPECT_EQ(p.init.size(), 11u);
}

TEST(ParserBenchmarks, TableClearingLifted) {
  const Domain d = read_domain_file(kData / "table-clearing/lifted/domain.pddl");
  EXPECT_EQ(d.name, "table-clearing");
  EXPECT_EQ(d.predicates.size(), 6u);
  // (on ?a ?b - obj): both parameters typed by the one "- obj".
  EXPECT_EQ(d.predicates[1].parameters[0].type, "obj");
  EXPECT_EQ(d.predicates[3].parameters[2].type, "dir");
  const Action& grasp = action_named(d, "grasp");
  ASSERT_EQ(grasp.precondition.children.size(), 3u);
  const Condition& forall = grasp.precondition.children[2];
  ASSERT_EQ(forall.kind, CK::Forall);
  EXPECT_EQ(forall.variables[0].name, "?x");
  EXPECT_EQ(forall.children[0].kind, CK::And);
  const Effect& grasp_cost = grasp.effect.children.back();
  ASSERT_EQ(grasp_cost.kind, EK::IncreaseCost);
  EXPECT_EQ(grasp_cost.cost->kind, CostExpression::Kind::Constant);
  EXPECT_EQ(grasp_cost.cost->value, 1);
  const Effect& push_cost = action_named(d, "push").effect.children.back();
  EXPECT_EQ(push_cost.cost->function.predicate, "push-cost");
  EXPECT_EQ(push_cost.cost->function.args, (std::vector<std::string>{"?o", "?d"}));
  // forall (?x - obj ?e - dir) in an effect.
  const Effect& quantified = grasp.effect.children[2];
  ASSERT_EQ(quantified.kind, EK::Forall);
  ASSERT_EQ(quantified.variables.size(), 2u);
  EXPECT_EQ(quantified.variables[1].type, "dir");

  const Problem p = read_problem_file(kData / "table-clearing/lifted/n5-s1.pddl", d);
  EXPECT_EQ(p.objects.size(), 9u);
  EXPECT_EQ(p.init.size(), 17u);
  EXPECT_EQ(p.function_values.size(), 21u);
  EXPECT_EQ(p.function_values[1].value, 147);
  EXPECT_EQ(p.goal.kind, CK::Forall);
  EXPECT_TRUE(p.metric_minimize_total_cost);
}

TEST(ParserBenchmarks, TableClearingGroundedUsesConstants) {
  const Domain d = read_domain_file(kData / "table-clearing/grounded/n5-s1-domain.pddl");
  EXPECT_EQ(d.name, "table-clearing-grounded");
  ASSERT_EQ(d.constants.size(), 9u);
  EXPECT_EQ(d.constants[4].name, "o4");
  EXPECT_EQ(d.constants[4].type, "obj");
  EXPECT_EQ(d.constants[5].type, "dir");
  EXPECT_EQ(d.actions.size(), 25u);
  EXPECT_EQ(d.actions[0].name, "grasp-o0");
  EXPECT_TRUE(d.actions[0].parameters.empty());
  EXPECT_EQ(d.actions[0].precondition.children[1].children[0].atom.args,
            (std::vector<std::string>{"o1", "o0"}));
  EXPECT_EQ(d.actions[1].effect.children.back().cost->value, 77);
  const Problem p = read_problem_file(kData / "table-clearing/grounded/n5-s1.pddl", d);
  EXPECT_TRUE(p.objects.empty());  // every object is a constant of the domain
  EXPECT_EQ(p.init.size(), 17u);
  ASSERT_EQ(p.function_values.size(), 1u);
  EXPECT_EQ(p.function_values[0].term.predicate, "total-cost");
  EXPECT_EQ(p.goal.children.size(), 5u);
}

/// Every domain / problem pair under tests/data/pddl.
struct Benchmark {
  std::filesystem::path domain;
  std::vector<std::filesystem::path> problems;
};

std::vector<Benchmark> all_benchmarks() {
  std::vector<Benchmark> result;
  for (const char* dir : {"blocks", "gripper", "miconic", "miconic-simpleadl",
                          "elevators-opt08-strips", "table-clearing/lifted"}) {
    Benchmark b{kData / dir / "domain.pddl", {}};
    for (const auto& entry : std::filesystem::directory_iterator(kData / dir)) {
      if (entry.path().filename() != "domain.pddl") b.problems.push_back(entry.path());
    }
    std::sort(b.problems.begin(), b.problems.end());
    result.push_back(b);
  }
  for (const auto& entry : std::filesystem::directory_iterator(kData / "table-clearing/grounded")) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "-domain.pddl";
    if (name.size() > suffix.size() && name.ends_with(suffix)) {
      const std::string problem = name.substr(0, name.size() - suffix.size()) + ".pddl";
      result.push_back(Benchmark{entry.path(), {entry.path().parent_path() / problem}});
    }
  }
  std::sort(result.begin(), result.end(),
            [](const Benchmark& a, const Benchmark& b) { return a.domain < b.domain; });
  return result;
}

TEST(ParserBenchmarks, EveryBundledFileParses) {
  const std::vector<Benchmark> benchmarks = all_benchmarks();
  std::size_t problems = 0;
  for (const Benchmark& b : benchmarks) {
    SCOPED_TRACE(b.domain.string());
    Domain d;
    ASSERT_NO_THROW(d = read_domain_file(b.domain));
    EXPECT_FALSE(d.actions.empty());
    for (const auto& path : b.problems) {
      SCOPED_TRACE(path.string());
      Problem p;
      ASSERT_NO_THROW(p = read_problem_file(path, d));
      EXPECT_EQ(p.domain_name, d.name);
      EXPECT_NE(p.goal.kind, CK::True);
      ++problems;
    }
  }
  EXPECT_EQ(benchmarks.size(), 12u);  // 6 folders + 6 grounded domains
  EXPECT_EQ(problems, 38u);
}

// ---- constructs -------------------------------------------------------------------------------

Domain parse(const std::string& body, const std::string& header = "") {
  return parse_domain("(define (domain d) " + header + body + ")");
}

const std::string kPredicates = "(:predicates (p ?x) (q ?x ?y) (r))";

TEST(ParserConstructs, TypedListsAndHierarchy) {
  const Domain d = parse(
      "(:types a b - t c - u d t u)"
      "(:constants k1 k2 - a k3 - t k4)"
      "(:predicates (on ?x ?y - a ?z) (none))");
  ASSERT_EQ(d.types.size(), 6u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"a", "t"}, {"b", "t"}, {"c", "u"}, {"d", "object"}, {"t", "object"}, {"u", "object"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(d.types[i].name, expected[i].first);
    EXPECT_EQ(d.types[i].parent, expected[i].second);
  }
  ASSERT_EQ(d.constants.size(), 4u);
  EXPECT_EQ(d.constants[1].type, "a");
  EXPECT_EQ(d.constants[2].type, "t");
  EXPECT_EQ(d.constants[3].type, "object");
  ASSERT_EQ(d.predicates[0].parameters.size(), 3u);
  EXPECT_EQ(d.predicates[0].parameters[0].type, "a");
  EXPECT_EQ(d.predicates[0].parameters[1].type, "a");
  EXPECT_EQ(d.predicates[0].parameters[2].type, "object");
  EXPECT_TRUE(d.predicates[1].parameters.empty());
}

TEST(ParserConstructs, ParentTypeMayBeDeclaredLaterAndObjectIsImplicit) {
  const Domain d = parse("(:types truck - vehicle vehicle - object object)");
  ASSERT_EQ(d.types.size(), 2u);
  EXPECT_EQ(d.types[0].parent, "vehicle");
  EXPECT_EQ(d.types[1].name, "vehicle");
}

TEST(ParserConstructs, AllGoalDescriptions) {
  const Domain d = parse(
      "(:action a :parameters (?x ?y)"
      " :precondition (and (p ?x) (or (r) (not (q ?x ?y))) (imply (p ?y) (r))"
      "   (exists (?z) (q ?z ?x)) (forall (?z - object) (q ?x ?z)) (= ?x ?y) (not (= ?x c))))",
      "(:constants c)" + kPredicates);
  const Condition& pre = d.actions[0].precondition;
  ASSERT_EQ(pre.kind, CK::And);
  ASSERT_EQ(pre.children.size(), 7u);
  EXPECT_EQ(pre.children[0].kind, CK::Atom);
  ASSERT_EQ(pre.children[1].kind, CK::Or);
  EXPECT_EQ(pre.children[1].children[0].atom.predicate, "r");
  EXPECT_EQ(pre.children[1].children[1].kind, CK::Not);
  ASSERT_EQ(pre.children[2].kind, CK::Imply);
  EXPECT_EQ(pre.children[2].children.size(), 2u);
  ASSERT_EQ(pre.children[3].kind, CK::Exists);
  EXPECT_EQ(pre.children[3].variables[0].name, "?z");
  EXPECT_EQ(pre.children[3].children[0].atom.args, (std::vector<std::string>{"?z", "?x"}));
  EXPECT_EQ(pre.children[4].kind, CK::Forall);
  ASSERT_EQ(pre.children[5].kind, CK::Atom);
  EXPECT_EQ(pre.children[5].atom.predicate, "=");
  EXPECT_EQ(pre.children[5].atom.args, (std::vector<std::string>{"?x", "?y"}));
  EXPECT_EQ(pre.children[6].children[0].atom.args, (std::vector<std::string>{"?x", "c"}));
}

TEST(ParserConstructs, EmptyPreconditionIsTrue) {
  const Domain d = parse(
      "(:action a :parameters () :precondition () :effect (r))"
      "(:action b :parameters () :precondition (and) :effect (r))"
      "(:action c :effect (r))"
      "(:action e :parameters (?x) :precondition (or (and) (p ?x)) :effect ())",
      kPredicates);
  EXPECT_EQ(d.actions[0].precondition.kind, CK::True);
  EXPECT_EQ(d.actions[1].precondition.kind, CK::True);
  EXPECT_EQ(d.actions[2].precondition.kind, CK::True);
  EXPECT_TRUE(d.actions[2].parameters.empty());
  EXPECT_EQ(d.actions[3].precondition.children[0].kind, CK::True);
  EXPECT_EQ(d.actions[3].effect.kind, EK::And);
  EXPECT_TRUE(d.actions[3].effect.children.empty());
}

TEST(ParserConstructs, MissingEffectIsEmptyConjunction) {
  const Domain d = parse("(:action a :parameters (?x) :precondition (p ?x))", kPredicates);
  EXPECT_EQ(d.actions[0].effect.kind, EK::And);
  EXPECT_TRUE(d.actions[0].effect.children.empty());
}

TEST(ParserConstructs, AllEffects) {
  const Domain d = parse(
      "(:action a :parameters (?x)"
      " :effect (and (p ?x) (not (r)) (forall (?y) (when (q ?x ?y) (and (not (q ?x ?y)) (r))))"
      "  (forall (?y) (q ?y ?x)) (increase (total-cost) 3)))",
      kPredicates + "(:functions (total-cost))");
  const Effect& e = d.actions[0].effect;
  ASSERT_EQ(e.children.size(), 5u);
  EXPECT_EQ(e.children[0].kind, EK::Add);
  EXPECT_EQ(e.children[1].kind, EK::Delete);
  EXPECT_EQ(e.children[1].atom.predicate, "r");
  ASSERT_EQ(e.children[2].kind, EK::Forall);
  const Effect& when = e.children[2].children[0];
  ASSERT_EQ(when.kind, EK::When);
  EXPECT_EQ(when.condition->atom.args, (std::vector<std::string>{"?x", "?y"}));
  EXPECT_EQ(when.children[0].children.size(), 2u);
  EXPECT_EQ(e.children[3].children[0].kind, EK::Add);
  ASSERT_EQ(e.children[4].kind, EK::IncreaseCost);
  EXPECT_EQ(e.children[4].cost->kind, CostExpression::Kind::Constant);
  EXPECT_EQ(e.children[4].cost->value, 3);
}

TEST(ParserConstructs, CostByFunctionOfParametersAndConstants) {
  const Domain d =
      parse("(:action a :parameters (?x) :effect (increase (total-cost) (dist ?x home)))",
            "(:constants home)" + kPredicates +
                "(:functions (total-cost) - number (dist ?a ?b) - number)");
  const Effect& e = d.actions[0].effect;
  ASSERT_EQ(e.kind, EK::IncreaseCost);
  EXPECT_EQ(e.cost->function.predicate, "dist");
  EXPECT_EQ(e.cost->function.args, (std::vector<std::string>{"?x", "home"}));
  ASSERT_EQ(d.functions.size(), 2u);
  EXPECT_EQ(d.functions[1].parameters.size(), 2u);
}

TEST(ParserConstructs, ZeroAndIntegralDecimalCosts) {
  const Domain d = parse(
      "(:action a :effect (increase (total-cost) 0))"
      "(:action b :effect (increase (total-cost) 5.00))",
      kPredicates + "(:functions (total-cost))");
  EXPECT_EQ(d.actions[0].effect.cost->value, 0);
  EXPECT_EQ(d.actions[1].effect.cost->value, 5);
}

TEST(ParserConstructs, QuantifiersMayShadowParameters) {
  const Domain d =
      parse("(:action a :parameters (?x) :precondition (forall (?x) (p ?x)))", kPredicates);
  EXPECT_EQ(d.actions[0].precondition.kind, CK::Forall);
}

TEST(ParserConstructs, EveryRequirementFlagIsAccepted) {
  const std::string flags =
      ":strips :typing :negative-preconditions :disjunctive-preconditions :equality "
      ":existential-preconditions :universal-preconditions :quantified-preconditions "
      ":conditional-effects :adl :action-costs :fluents :numeric-fluents :durative-actions "
      ":derived-predicates :timed-initial-literals :preferences :constraints :object-fluents "
      ":duration-inequalities :continuous-effects";
  const Domain d = parse("", "(:requirements " + flags + ")");
  ASSERT_EQ(d.requirements.size(), 21u);
  EXPECT_EQ(d.requirements[0], ":strips");
  EXPECT_EQ(d.requirements[20], ":continuous-effects");
}

TEST(ParserConstructs, CaseInsensitiveWithCommentsAndCrlf) {
  const Domain d = parse_domain(
      "; header\r\n(DEFINE (Domain Mixed-Case) ; trailing comment\r\n"
      "  (:PREDICATES (Is-On ?X))\r\n"
      "  (:Action Go :Parameters (?A) :Precondition (IS-ON ?a) :Effect (NOT (is-on ?A))))\r\n");
  EXPECT_EQ(d.name, "mixed-case");
  EXPECT_EQ(d.predicates[0].name, "is-on");
  EXPECT_EQ(d.predicates[0].parameters[0].name, "?x");
  EXPECT_EQ(d.actions[0].name, "go");
  EXPECT_EQ(d.actions[0].precondition.atom.args, std::vector<std::string>{"?a"});
  EXPECT_EQ(d.actions[0].loc.line, 4);
  EXPECT_EQ(d.actions[0].loc.column, 3);
  EXPECT_EQ(d.actions[0].effect.loc.line, 4);
  EXPECT_EQ(d.actions[0].effect.loc.column, 65);
}

TEST(ParserConstructs, HeaderSectionsInAnyOrder) {
  const Domain d = parse(
      "(:action a :parameters (?x - t) :effect (p ?x))"
      "(:predicates (p ?x - t)) (:types t) (:requirements :typing)");
  EXPECT_EQ(d.types.size(), 1u);
  EXPECT_EQ(d.actions[0].parameters[0].type, "t");
}

const std::string kProblemDomain =
    "(define (domain d) (:requirements :typing :action-costs)"
    " (:types t) (:constants k - t)"
    " (:predicates (p ?x) (q ?x ?y - t))"
    " (:functions (total-cost) - number (f ?a ?b - t) - number)"
    " (:action a :parameters (?x ?y - t) :effect (and (p ?x) (increase (total-cost) (f ?x ?y)))))";

TEST(ParserConstructs, ProblemWithObjectsConstantsAndFunctionValues) {
  const Domain d = parse_domain(kProblemDomain);
  const Problem p = parse_problem(
      "(define (problem pr) (:domain d) (:requirements :typing)"
      " (:objects o1 o2 - t o3)"
      " (:init (p o1) (q o1 k) (= (f o1 k) 7) (p k) (= (total-cost) 0) (= (f k o1) 0))"
      " (:goal (and (p o2) (exists (?z - t) (q ?z o2))))"
      " (:metric minimize (total-cost)))",
      d, "pr.pddl");
  EXPECT_EQ(p.name, "pr");
  EXPECT_EQ(p.file, "pr.pddl");
  EXPECT_EQ(p.requirements, std::vector<std::string>{":typing"});
  ASSERT_EQ(p.objects.size(), 3u);  // the constant k belongs to the domain, not listed here
  EXPECT_EQ(p.objects[1].type, "t");
  EXPECT_EQ(p.objects[2].type, "object");
  ASSERT_EQ(p.init.size(), 3u);
  EXPECT_EQ(p.init[1].args, (std::vector<std::string>{"o1", "k"}));
  EXPECT_EQ(p.init[2].predicate, "p");
  ASSERT_EQ(p.function_values.size(), 3u);
  EXPECT_EQ(p.function_values[0].term.args, (std::vector<std::string>{"o1", "k"}));
  EXPECT_EQ(p.function_values[0].value, 7);
  EXPECT_EQ(p.function_values[0].loc.file, "pr.pddl");
  EXPECT_EQ(p.function_values[1].term.predicate, "total-cost");
  EXPECT_TRUE(p.function_values[1].term.args.empty());
  EXPECT_EQ(p.goal.children[1].kind, CK::Exists);
  EXPECT_TRUE(p.metric_minimize_total_cost);
}

TEST(ParserConstructs, ProblemWithoutObjectsOrInitAndEmptyGoal) {
  const Domain d = parse_domain(kProblemDomain);
  const Problem p = parse_problem("(define (problem pr) (:domain d) (:goal ()))", d);
  EXPECT_TRUE(p.objects.empty());
  EXPECT_TRUE(p.init.empty());
  EXPECT_EQ(p.goal.kind, CK::True);
  EXPECT_FALSE(p.metric_minimize_total_cost);
}

TEST(ParserConstructs, DefaultFileNames) {
  const Domain d = parse_domain(kProblemDomain);
  EXPECT_EQ(d.file, "domain.pddl");
  EXPECT_EQ(d.actions[0].loc.file, "domain.pddl");
  const Problem p = parse_problem("(define (problem pr) (:domain d) (:goal (p k)))", d);
  EXPECT_EQ(p.file, "problem.pddl");
  EXPECT_EQ(p.goal.loc.file, "problem.pddl");
}

TEST(ParserConstructs, NestingUpToTheLimitIsAccepted) {
  constexpr int kDepth = 990;  // define + action + the nots below stay within 1000 levels
  std::string pre;
  for (int i = 0; i < kDepth; ++i) pre += "(not ";
  pre += "(r)";
  for (int i = 0; i < kDepth; ++i) pre += ")";
  const Domain d = parse("(:action a :precondition " + pre + ")", kPredicates);
  const Condition* c = &d.actions[0].precondition;
  int depth = 0;
  while (c->kind == CK::Not) {
    c = &c->children[0];
    ++depth;
  }
  EXPECT_EQ(depth, kDepth);
  EXPECT_EQ(c->atom.predicate, "r");
}

}  // namespace
}  // namespace tabula::pddl

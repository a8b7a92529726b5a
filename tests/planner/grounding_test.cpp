// Grounding: relaxed reachability, static facts, complement facts, quantifiers, conditional
// effects, costs, goals.
#include "tabula/planner/grounding.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/pddl_files.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/planner/state.hpp"

namespace tabula::planner {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

Task ground_text(const std::string& domain_text, const std::string& problem_text) {
  const pddl::Domain domain = pddl::parse_domain(domain_text, "d.pddl");
  const pddl::Problem problem = pddl::parse_problem(problem_text, domain, "p.pddl");
  return ground(domain, problem);
}

std::vector<std::string> operator_names(const Task& task) {
  std::vector<std::string> names;
  for (const Operator& op : task.operators) names.push_back(op.name);
  return names;
}

std::vector<std::string> fact_names(const Task& task, const std::vector<FactId>& ids) {
  std::vector<std::string> names;
  for (FactId f : ids) names.push_back(task.facts[f].name);
  return names;
}

std::vector<std::string> all_fact_names(const Task& task) {
  std::vector<std::string> names;
  for (const Fact& f : task.facts) names.push_back(f.name);
  return names;
}

const Operator& find_operator(const Task& task, const std::string& name) {
  auto it = std::find_if(task.operators.begin(), task.operators.end(),
                         [&](const Operator& op) { return op.name == name; });
  if (it == task.operators.end()) throw std::runtime_error("no operator " + name);
  return *it;
}

TEST(Grounding, RelaxedReachabilityBuildsOnlyReachableOperators) {
  // c is never reachable, so (use-c) is never built; (b-from-a) needs a, which is reached.
  const Task task = ground_text(R"(
    (define (domain reach) (:predicates (a) (b) (c) (d))
      (:action make-a :parameters () :precondition (and) :effect (a))
      (:action b-from-a :parameters () :precondition (a) :effect (b))
      (:action use-c :parameters () :precondition (c) :effect (d)))
  )", "(define (problem p) (:domain reach) (:init) (:goal (b)))");
  EXPECT_THAT(operator_names(task), ElementsAre("make-a", "b-from-a"));
  EXPECT_THAT(all_fact_names(task), UnorderedElementsAre("(a)", "(b)"));
  EXPECT_THAT(fact_names(task, task.goal), ElementsAre("(b)"));
  EXPECT_THAT(task.initial, IsEmpty());
}

TEST(Grounding, StaticPredicatesAreCompiledAway) {
  const auto p = test::load("pddl/gripper/domain.pddl", "pddl/gripper/prob01.pddl");
  const Task task = ground(p.domain, p.problem);
  for (const Fact& f : task.facts) {
    EXPECT_EQ(f.name.find("(room"), std::string::npos) << f.name;
    EXPECT_EQ(f.name.find("(ball"), std::string::npos) << f.name;
    EXPECT_EQ(f.name.find("(gripper"), std::string::npos) << f.name;
  }
  // move: 2 rooms x 2 rooms; pick and drop: 4 balls x 2 rooms x 2 grippers each. Static type
  // predicates filter out every binding with a ball as a room and so on.
  EXPECT_EQ(task.operators.size(), 4u + 16u + 16u);
  EXPECT_FALSE(task.uses_action_costs);
  for (const Operator& op : task.operators) EXPECT_EQ(op.cost, 1);
  const Operator& pick = find_operator(task, "pick ball1 rooma left");
  EXPECT_THAT(fact_names(task, pick.pre),
              UnorderedElementsAre("(at-robby rooma)", "(at ball1 rooma)", "(free left)"));
  EXPECT_THAT(fact_names(task, pick.add), ElementsAre("(carry ball1 left)"));
  EXPECT_THAT(fact_names(task, pick.del), UnorderedElementsAre("(at ball1 rooma)", "(free left)"));
}

TEST(Grounding, BindingsFromAStaticAtomNamingEveryParameterComeInTheOrderOfEnumeration) {
  // (link ?c ?a ?b) names all of go's parameters: its atoms give the bindings. They come in the
  // order enumerating (?a ?b ?c) over the objects gives (ascending), whatever the :init order;
  // an atom with an object of another type (the crate) or failing another literal ((free ?b))
  // gives no operator; loop's repeated parameter must name one object twice.
  const Task task = ground_text(R"(
    (define (domain links) (:requirements :typing)
      (:types node crate)
      (:predicates (link ?x ?y ?z - object) (free ?n - node) (done ?n - node))
      (:action go :parameters (?a ?b ?c - node) :precondition (and (link ?c ?a ?b) (free ?b))
        :effect (done ?c))
      (:action loop :parameters (?a ?b - node) :precondition (link ?a ?a ?b) :effect (done ?b)))
  )", R"((define (problem p) (:domain links) (:objects n1 n2 n3 - node k - crate)
      (:init (free n1) (free n2) (link n3 n2 n1) (link n1 n3 n2) (link n2 n1 n1)
             (link k n1 n2) (link n1 n1 n3) (link n2 n1 n3) (link n3 n3 n3))
      (:goal (and (done n1) (done n2) (done n3)))))");
  EXPECT_THAT(operator_names(task),
              ElementsAre("go n1 n1 n2", "go n2 n1 n3", "go n3 n2 n1", "loop n1 n3",
                          "loop n3 n3"));
}

TEST(Grounding, AnAtomNoActionAddsIsFalseThroughoutUnlessInitial) {
  // (blocked ?x ?y) is only ever deleted: absent from :init it can never hold, so clear's
  // universal precondition keeps only (blocked b a); delete-all's quantified delete keeps only
  // the atoms that can hold.
  const Task task = ground_text(R"(
    (define (domain blocks) (:requirements :negative-preconditions :universal-preconditions)
      (:predicates (blocked ?x ?y) (gone ?x))
      (:action take :parameters (?x)
        :precondition (and (not (gone ?x)) (forall (?y) (not (blocked ?y ?x))))
        :effect (gone ?x))
      (:action free :parameters (?x) :precondition (not (gone ?x))
        :effect (forall (?y) (not (blocked ?x ?y)))))
  )", R"((define (problem p) (:domain blocks) (:objects a b c)
      (:init (blocked b a)) (:goal (and (gone a) (gone b) (gone c)))))");
  const Operator& take_a = find_operator(task, "take a");
  EXPECT_THAT(fact_names(task, take_a.pre), UnorderedElementsAre("(not (gone a))",
                                                                 "(not (blocked b a))"));
  EXPECT_THAT(fact_names(task, find_operator(task, "take c").pre),
              ElementsAre("(not (gone c))"));
  // (blocked b a) is read only negated: its complement fact is what free b makes true.
  EXPECT_THAT(fact_names(task, find_operator(task, "free b").add),
              ElementsAre("(not (blocked b a))"));
  // free a and free c delete nothing that can hold: they change nothing and are dropped.
  EXPECT_THROW(find_operator(task, "free a"), std::runtime_error);
  for (const Fact& f : task.facts) {
    EXPECT_TRUE(f.name.find("blocked") == std::string::npos || f.name.find("blocked b a") !=
                                                                    std::string::npos)
        << f.name;
  }
}

TEST(Grounding, NegativePreconditionsBecomeComplementFacts) {
  const Task task = ground_text(R"(
    (define (domain neg) (:requirements :negative-preconditions)
      (:predicates (p) (q))
      (:action set-p :parameters () :precondition (not (p)) :effect (p))
      (:action set-q :parameters () :precondition (p) :effect (and (q) (not (p)))))
  )", "(define (problem x) (:domain neg) (:init) (:goal (q)))");
  const Operator& set_p = find_operator(task, "set-p");
  EXPECT_THAT(fact_names(task, set_p.pre), ElementsAre("(not (p))"));
  EXPECT_THAT(fact_names(task, set_p.add), ElementsAre("(p)"));
  EXPECT_THAT(fact_names(task, set_p.del), ElementsAre("(not (p))"));
  const Operator& set_q = find_operator(task, "set-q");
  EXPECT_THAT(fact_names(task, set_q.add), UnorderedElementsAre("(q)", "(not (p))"));
  EXPECT_THAT(fact_names(task, set_q.del), ElementsAre("(p)"));
  // p is false initially, so its complement is true.
  EXPECT_THAT(fact_names(task, task.initial), ElementsAre("(not (p))"));
  EXPECT_TRUE(task.facts[set_p.pre[0]].complement);
}

TEST(Grounding, NegativeLiteralOfAnAtomThatIsNeverTrueIsDropped) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n5-s1.pddl");
  const Task task = ground(p.domain, p.problem);
  // In n5-s1, only (block_grasp o1 o4) and (block_grasp o0 o4) block o4's grasp and nothing is
  // on o4; every other (not (on ?x o4)) / (not (block_grasp ?x o4)) always holds.
  const Operator& grasp = find_operator(task, "grasp o4");
  EXPECT_THAT(fact_names(task, grasp.pre),
              UnorderedElementsAre("(not (removed o4))", "(not (block_grasp o0 o4))",
                                   "(not (block_grasp o1 o4))"));
  EXPECT_EQ(grasp.cost, 1);
  // o3 rests on o0: it can never be pushed (the on fact is never deleted while o3 is there),
  // but o0 can be grasped once o3 is gone.
  const Operator& grasp_o0 = find_operator(task, "grasp o0");
  EXPECT_THAT(fact_names(task, grasp_o0.pre),
              UnorderedElementsAre("(not (removed o0))", "(not (on o3 o0))"));
  EXPECT_TRUE(task.uses_action_costs);
  EXPECT_EQ(find_operator(task, "push o0 dir1").cost, 77);
  EXPECT_EQ(find_operator(task, "push o4 dir3").cost, 43);
  EXPECT_FALSE(task.has_conditional_effects);
  EXPECT_EQ(task.goal.size(), 5u);
}

TEST(Grounding, LiftedAndGroundedTableClearingGiveTheSameOperatorsAndCosts) {
  const auto lifted = test::load("pddl/table-clearing/lifted/domain.pddl",
                                 "pddl/table-clearing/lifted/n7-s1.pddl");
  const auto grounded = test::load("pddl/table-clearing/grounded/n7-s1-domain.pddl",
                                   "pddl/table-clearing/grounded/n7-s1.pddl");
  const Task a = ground(lifted.domain, lifted.problem);
  const Task b = ground(grounded.domain, grounded.problem);
  ASSERT_EQ(a.operators.size(), b.operators.size());
  // "push o1 dir2" in the lifted form is "push-o1-dir2" in the grounded one.
  for (const Operator& op : a.operators) {
    std::string name = op.name;
    std::replace(name.begin(), name.end(), ' ', '-');
    const Operator& twin = find_operator(b, name);
    EXPECT_EQ(op.cost, twin.cost) << name;
    EXPECT_EQ(fact_names(a, op.pre).size(), fact_names(b, twin.pre).size()) << name;
  }
  EXPECT_EQ(a.facts.size(), b.facts.size());
}

TEST(Grounding, ExistentialPreconditionSplitsIntoOneOperatorPerWitness) {
  const Task task = ground_text(R"(
    (define (domain ex) (:requirements :typing :existential-preconditions)
      (:types key)
      (:predicates (has ?k - key) (open))
      (:action unlock :parameters () :precondition (exists (?k - key) (has ?k)) :effect (open)))
  )", R"((define (problem x) (:domain ex) (:objects k1 k2 k3 - key)
          (:init (has k1) (has k3)) (:goal (open))))");
  // has is static: the disjunct with k2 is false and disappears; k1 and k3 each make the
  // precondition true, so one operator without preconditions remains per witness.
  EXPECT_THAT(operator_names(task), ElementsAre("unlock", "unlock"));
  for (const Operator& op : task.operators) EXPECT_THAT(op.pre, IsEmpty());
}

TEST(Grounding, UniversalPreconditionOverFluentsBecomesAConjunction) {
  const Task task = ground_text(R"(
    (define (domain all) (:requirements :typing :universal-preconditions)
      (:types item)
      (:predicates (done ?i - item) (finished))
      (:action do :parameters (?i - item) :precondition (and) :effect (done ?i))
      (:action finish :parameters () :precondition (forall (?i - item) (done ?i)) :effect (finished)))
  )", R"((define (problem x) (:domain all) (:objects a b - item) (:init) (:goal (finished))))");
  const Operator& finish = find_operator(task, "finish");
  EXPECT_THAT(fact_names(task, finish.pre), ElementsAre("(done a)", "(done b)"));
}

TEST(Grounding, EqualityAndTypeHierarchy) {
  const Task task = ground_text(R"(
    (define (domain eq) (:requirements :typing :equality :negative-preconditions)
      (:types vehicle - object truck car - vehicle place)
      (:predicates (at ?v - vehicle ?p - place))
      (:action drive :parameters (?v - vehicle ?from ?to - place)
        :precondition (and (at ?v ?from) (not (= ?from ?to)))
        :effect (and (at ?v ?to) (not (at ?v ?from)))))
  )", R"((define (problem x) (:domain eq) (:objects t - truck c - car p1 p2 - place)
          (:init (at t p1) (at c p2)) (:goal (and (at t p2) (at c p1)))))");
  EXPECT_THAT(operator_names(task), UnorderedElementsAre("drive t p1 p2", "drive t p2 p1",
                                                         "drive c p1 p2", "drive c p2 p1"));
}

TEST(Grounding, ConditionalEffectsAreKept) {
  const auto p = test::load("pddl/miconic-simpleadl/domain.pddl", "pddl/miconic-simpleadl/s1-0.pddl");
  const Task task = ground(p.domain, p.problem);
  EXPECT_TRUE(task.has_conditional_effects);
  const auto stop = std::find_if(task.operators.begin(), task.operators.end(), [](const Operator& op) {
    return op.name.rfind("stop ", 0) == 0 && !op.conditional.empty();
  });
  ASSERT_NE(stop, task.operators.end());
  for (const ConditionalEffect& e : stop->conditional) {
    EXPECT_FALSE(e.condition.empty());
    EXPECT_FALSE(e.add.empty() && e.del.empty());
  }
}

TEST(Grounding, FunctionCostsAreReadFromInit) {
  const auto p = test::load("pddl/elevators-opt08-strips/domain.pddl",
                            "pddl/elevators-opt08-strips/p01.pddl");
  const Task task = ground(p.domain, p.problem);
  EXPECT_TRUE(task.uses_action_costs);
  bool saw_move = false;
  for (const Operator& op : task.operators) {
    if (op.name.rfind("move-", 0) == 0) {
      saw_move = true;
      EXPECT_GT(op.cost, 0) << op.name;
    } else {
      EXPECT_EQ(op.cost, 0) << op.name;  // boarding and leaving are free in elevators
    }
  }
  EXPECT_TRUE(saw_move);
}

TEST(Grounding, MissingCostValueIsAnErrorNamingTheTermAndAction) {
  const std::string domain = R"(
    (define (domain c) (:requirements :typing :action-costs)
      (:types t) (:predicates (done ?x - t))
      (:functions (total-cost) - number (price ?x - t) - number)
      (:action buy :parameters (?x - t) :precondition (and)
        :effect (and (done ?x) (increase (total-cost) (price ?x)))))
  )";
  const std::string problem = R"((define (problem x) (:domain c) (:objects a b - t)
      (:init (= (price a) 3)) (:goal (and (done a) (done b))) (:metric minimize (total-cost))))";
  try {
    ground_text(domain, problem);
    FAIL() << "expected GroundingError";
  } catch (const GroundingError& e) {
    EXPECT_STREQ(e.what(), "p.pddl: no value for (price b) in :init, needed by (buy b)");
  }
}

TEST(Grounding, WithoutMetricEveryActionCostsOne) {
  const Task task = ground_text(R"(
    (define (domain c) (:requirements :action-costs) (:predicates (done))
      (:functions (total-cost) - number)
      (:action go :parameters () :precondition (and) :effect (and (done) (increase (total-cost) 5))))
  )", "(define (problem x) (:domain c) (:init) (:goal (done)))");
  ASSERT_EQ(task.operators.size(), 1u);
  EXPECT_EQ(task.operators[0].cost, 1);
  EXPECT_FALSE(task.uses_action_costs);
}

TEST(Grounding, DisjunctiveGoalGetsArtificialGoalOperators) {
  const Task task = ground_text(R"(
    (define (domain g) (:requirements :disjunctive-preconditions)
      (:predicates (a) (b))
      (:action make-a :parameters () :precondition (and) :effect (a))
      (:action make-b :parameters () :precondition (and) :effect (b)))
  )", "(define (problem x) (:domain g) (:init) (:goal (or (a) (b))))");
  EXPECT_THAT(fact_names(task, task.goal), ElementsAre("(goal-reached)"));
  int artificial = 0;
  for (const Operator& op : task.operators) {
    if (op.artificial) {
      ++artificial;
      EXPECT_EQ(op.cost, 0);
    }
  }
  EXPECT_EQ(artificial, 2);
}

TEST(Grounding, GoalThatRelaxedReachabilityExcludesIsUnreachableFact) {
  const Task task = ground_text(R"(
    (define (domain u) (:predicates (a) (b))
      (:action make-a :parameters () :precondition (and) :effect (a)))
  )", "(define (problem x) (:domain u) (:init) (:goal (and (a) (b))))");
  EXPECT_THAT(fact_names(task, task.goal), ElementsAre("(unreachable-goal)"));
  const PackedState s = initial_state(task);
  EXPECT_FALSE(is_goal(task, s));
}

TEST(Grounding, AddWinsOverDeleteOfTheSameAtom) {
  // move ?from ?to with from = to adds and deletes the same atom: add wins, as in PDDL.
  const Task task = ground_text(R"(
    (define (domain m) (:predicates (at ?x) (visited ?x) (place ?x))
      (:action move :parameters (?from ?to) :precondition (and (place ?from) (place ?to) (at ?from))
        :effect (and (at ?to) (visited ?to) (not (at ?from)))))
  )", R"((define (problem x) (:domain m) (:objects p q) (:init (place p) (place q) (at p))
          (:goal (and (visited q) (visited p)))))");
  const Operator& stay = find_operator(task, "move p p");
  EXPECT_THAT(fact_names(task, stay.add), UnorderedElementsAre("(at p)", "(visited p)"));
  EXPECT_THAT(stay.del, IsEmpty());
}

TEST(Grounding, GroundingIsDeterministic) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n10-s2.pddl");
  const Task a = ground(p.domain, p.problem);
  const Task b = ground(p.domain, p.problem);
  ASSERT_EQ(a.operators.size(), b.operators.size());
  for (std::size_t i = 0; i < a.operators.size(); ++i) {
    EXPECT_EQ(a.operators[i].name, b.operators[i].name);
    EXPECT_EQ(a.operators[i].pre, b.operators[i].pre);
    EXPECT_EQ(a.operators[i].add, b.operators[i].add);
  }
  EXPECT_EQ(all_fact_names(a), all_fact_names(b));
}

}  // namespace
}  // namespace tabula::planner

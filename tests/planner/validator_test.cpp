#include "tabula/planner/validator.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "tabula/pddl/ast.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::planner {
namespace {

using pddl::Condition;
using pddl::Effect;

// ---- a tiny AST builder for hand-made domains ------------------------------------------------

pddl::TypedName typed(std::string name, std::string type) {
  pddl::TypedName t;
  t.name = std::move(name);
  t.type = std::move(type);
  return t;
}

pddl::Atom atom(std::string predicate, std::vector<std::string> args) {
  pddl::Atom a;
  a.predicate = std::move(predicate);
  a.args = std::move(args);
  return a;
}

Condition lit(std::string predicate, std::vector<std::string> args) {
  Condition c;
  c.kind = Condition::Kind::Atom;
  c.atom = atom(std::move(predicate), std::move(args));
  return c;
}

Condition compound(Condition::Kind kind, std::vector<Condition> children) {
  Condition c;
  c.kind = kind;
  c.children = std::move(children);
  return c;
}

Condition neg(Condition child) { return compound(Condition::Kind::Not, {std::move(child)}); }
Condition all_of(std::vector<Condition> children) {
  return compound(Condition::Kind::And, std::move(children));
}
Condition any_of(std::vector<Condition> children) {
  return compound(Condition::Kind::Or, std::move(children));
}
Condition implies(Condition a, Condition b) {
  return compound(Condition::Kind::Imply, {std::move(a), std::move(b)});
}

Condition quantified(Condition::Kind kind, std::vector<pddl::TypedName> variables, Condition body) {
  Condition c = compound(kind, {std::move(body)});
  c.variables = std::move(variables);
  return c;
}

Effect add(std::string predicate, std::vector<std::string> args) {
  Effect e;
  e.kind = Effect::Kind::Add;
  e.atom = atom(std::move(predicate), std::move(args));
  return e;
}

Effect del(std::string predicate, std::vector<std::string> args) {
  Effect e = add(std::move(predicate), std::move(args));
  e.kind = Effect::Kind::Delete;
  return e;
}

Effect effects(std::vector<Effect> children) {
  Effect e;
  e.kind = Effect::Kind::And;
  e.children = std::move(children);
  return e;
}

Effect for_all(std::vector<pddl::TypedName> variables, Effect body) {
  Effect e;
  e.kind = Effect::Kind::Forall;
  e.variables = std::move(variables);
  e.children = {std::move(body)};
  return e;
}

Effect when(Condition condition, Effect body) {
  Effect e;
  e.kind = Effect::Kind::When;
  e.condition = std::move(condition);
  e.children = {std::move(body)};
  return e;
}

Effect cost_constant(std::int64_t value) {
  Effect e;
  e.kind = Effect::Kind::IncreaseCost;
  e.cost->kind = pddl::CostExpression::Kind::Constant;
  e.cost->value = value;
  return e;
}

Effect cost_function(std::string function, std::vector<std::string> args) {
  Effect e;
  e.kind = Effect::Kind::IncreaseCost;
  e.cost->kind = pddl::CostExpression::Kind::Function;
  e.cost->function = atom(std::move(function), std::move(args));
  return e;
}

pddl::Action action(std::string name, std::vector<pddl::TypedName> parameters, Condition pre,
                    Effect effect) {
  pddl::Action a;
  a.name = std::move(name);
  a.parameters = std::move(parameters);
  a.precondition = std::move(pre);
  a.effect = std::move(effect);
  return a;
}

/// A robot in rooms with balls: types place > room, ball; the constant hallway is a place.
pddl::Domain rooms_domain() {
  pddl::Domain d;
  d.name = "rooms";
  d.types = {{"place", "object", {}}, {"room", "place", {}}, {"ball", "object", {}}};
  d.constants = {typed("hallway", "place")};
  d.actions.push_back(
      action("move", {typed("?from", "place"), typed("?to", "place")},
             all_of({lit("at-robby", {"?from"}), neg(lit("=", {"?from", "?to"}))}),
             effects({add("at-robby", {"?to"}), del("at-robby", {"?from"}), cost_constant(2)})));
  // Painting needs the room free of balls.
  d.actions.push_back(action(
      "paint", {typed("?r", "room")},
      all_of({lit("at-robby", {"?r"}), quantified(Condition::Kind::Forall, {typed("?b", "ball")},
                                                  neg(lit("at", {"?b", "?r"})))}),
      effects({add("painted", {"?r"}), cost_function("paint-cost", {"?r"})})));
  // Sweeping a room that is dirty or has a ball in it pushes its balls into the hallway.
  d.actions.push_back(action(
      "sweep", {typed("?r", "room")},
      all_of(
          {lit("at-robby", {"?r"}),
           any_of({lit("dirty", {"?r"}), quantified(Condition::Kind::Exists, {typed("?b", "ball")},
                                                    lit("at", {"?b", "?r"}))})}),
      effects({for_all({typed("?b", "ball")},
                       when(lit("at", {"?b", "?r"}),
                            effects({del("at", {"?b", "?r"}), add("at", {"?b", "hallway"})}))),
               del("dirty", {"?r"})})));
  // Swaps the balls of two rooms: both conditions are read before either effect applies.
  d.actions.push_back(action(
      "swap", {typed("?x", "room"), typed("?y", "room")}, Condition{},
      for_all({typed("?b", "ball")},
              effects({when(lit("at", {"?b", "?x"}),
                            effects({del("at", {"?b", "?x"}), add("at", {"?b", "?y"})})),
                       when(lit("at", {"?b", "?y"}),
                            effects({del("at", {"?b", "?y"}), add("at", {"?b", "?x"})}))}))));
  // Deletes and adds the same atom: add wins.
  d.actions.push_back(action("refresh", {typed("?r", "room")}, Condition{},
                             effects({add("painted", {"?r"}), del("painted", {"?r"})})));
  // Only in rooms with a ball, the robot may leave a mark (an implication in the precondition).
  d.actions.push_back(action("mark", {typed("?r", "room")},
                             quantified(Condition::Kind::Forall, {typed("?b", "ball")},
                                        implies(lit("at", {"?b", "?r"}), lit("painted", {"?r"}))),
                             add("marked", {"?r"})));
  return d;
}

pddl::Problem rooms_problem(bool metric) {
  pddl::Problem p;
  p.name = "two-rooms";
  p.domain_name = "rooms";
  p.objects = {typed("r1", "room"), typed("r2", "room"), typed("b1", "ball"), typed("b2", "ball")};
  p.init = {atom("at-robby", {"r1"}), atom("at", {"b1", "r2"}), atom("dirty", {"r1"})};
  pddl::FunctionValue v;
  v.term = atom("paint-cost", {"r1"});
  v.value = 5;
  p.function_values = {v};
  p.goal = all_of({lit("painted", {"r1"}), lit("painted", {"r2"})});
  p.metric_minimize_total_cost = metric;
  return p;
}

ValidationResult validate_rooms(const std::vector<PlanStep>& plan, bool metric = false,
                                std::optional<Cost> claimed = std::nullopt) {
  return validate_plan(rooms_domain(), rooms_problem(metric), plan, claimed);
}

// ---- hand-made ASTs -------------------------------------------------------------------------

TEST(ValidatorAst, ValidPlanWithUnitCosts) {
  const std::vector<PlanStep> plan = {{"move", {"r1", "r2"}},
                                      {"sweep", {"r2"}},
                                      {"paint", {"r2"}},
                                      {"move", {"r2", "r1"}},
                                      {"paint", {"r1"}}};
  const ValidationResult r = validate_rooms(plan);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.cost, 5);
  EXPECT_EQ(r.failed_step, -1);
}

TEST(ValidatorAst, EmptyPlanFailsTheGoal) {
  const ValidationResult r = validate_rooms({});
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "goal not satisfied: (painted r1) is false");
  EXPECT_EQ(r.cost, 0);
  EXPECT_EQ(r.failed_step, -1);
}

TEST(ValidatorAst, ActionCostsFromConstantsAndFunctions) {
  // move costs 2, paint r1 costs (paint-cost r1) = 5, sweep has no cost effect: 0.
  const std::vector<PlanStep> plan = {{"paint", {"r1"}}, {"sweep", {"r1"}}, {"move", {"r1", "r2"}}};
  const ValidationResult r = validate_rooms(plan, /*metric=*/true);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.cost, 7);
  EXPECT_EQ(r.error, "goal not satisfied: (painted r2) is false");
}

TEST(ValidatorAst, MissingFunctionValue) {
  const std::vector<PlanStep> plan = {
      {"move", {"r1", "r2"}}, {"sweep", {"r2"}}, {"paint", {"r2"}}, {"move", {"r2", "r1"}}};
  const ValidationResult r = validate_rooms(plan, /*metric=*/true);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "step 3 (paint r2): no value for (paint-cost r2)");
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_EQ(r.cost, 2);  // the executed prefix: one move
  // Without the metric, costs are not looked up at all.
  EXPECT_EQ(validate_rooms(plan).error, "goal not satisfied: (painted r1) is false");
}

TEST(ValidatorAst, EqualityInPrecondition) {
  const ValidationResult r = validate_rooms({{"move", {"r1", "r2"}}, {"move", {"r2", "r2"}}});
  EXPECT_EQ(r.error, "step 2 (move r2 r2): precondition (not (= r2 r2)) is false");
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(r.cost, 1);
}

TEST(ValidatorAst, UniversalPreconditionNamesTheInstance) {
  const ValidationResult r = validate_rooms({{"move", {"r1", "r2"}}, {"paint", {"r2"}}});
  EXPECT_EQ(r.error, "step 2 (paint r2): precondition (not (at b1 r2)) is false");
  EXPECT_EQ(r.failed_step, 1);
}

TEST(ValidatorAst, DisjunctivePreconditionIsPrintedWhole) {
  const ValidationResult r = validate_rooms({{"sweep", {"r1"}}, {"sweep", {"r1"}}});
  EXPECT_EQ(r.error,
            "step 2 (sweep r1): precondition (or (dirty r1) (exists (?b - ball) (at ?b r1))) is "
            "false");
}

TEST(ValidatorAst, ImplicationIsPrintedWhole) {
  const ValidationResult r = validate_rooms({{"mark", {"r1"}}, {"mark", {"r2"}}});
  EXPECT_EQ(r.error, "step 2 (mark r2): precondition (imply (at b1 r2) (painted r2)) is false");
}

TEST(ValidatorAst, ConstantsAndSubtypesAreArguments) {
  // hallway is a domain constant of type place; r1 is a room, hence a place.
  const ValidationResult r =
      validate_rooms({{"move", {"r1", "hallway"}}, {"move", {"hallway", "r1"}}});
  EXPECT_EQ(r.error, "goal not satisfied: (painted r1) is false");
  EXPECT_EQ(r.cost, 2);
}

TEST(ValidatorAst, ArgumentErrors) {
  EXPECT_EQ(validate_rooms({{"paint", {"hallway"}}}).error,
            "step 1 (paint hallway): argument hallway of paint is not an object of type room");
  EXPECT_EQ(validate_rooms({{"move", {"r1", "b1"}}}).error,
            "step 1 (move r1 b1): argument b1 of move is not an object of type place");
  EXPECT_EQ(validate_rooms({{"move", {"r1", "r9"}}}).error,
            "step 1 (move r1 r9): argument r9 of move is not a declared object");
  // A predicate name is a symbol, but not an object.
  EXPECT_EQ(validate_rooms({{"move", {"r1", "dirty"}}}).error,
            "step 1 (move r1 dirty): argument dirty of move is not a declared object");
  EXPECT_EQ(validate_rooms({{"move", {"r1"}}}).error,
            "step 1 (move r1): move takes 2 arguments, got 1");
  EXPECT_EQ(validate_rooms({{"paint", {}}}).error, "step 1 (paint): paint takes 1 argument, got 0");
  const ValidationResult r = validate_rooms({{"move", {"r1", "r2"}}, {"fly", {"r2", "r1"}}});
  EXPECT_EQ(r.error, "step 2 (fly r2 r1): unknown action fly");
  EXPECT_EQ(r.failed_step, 1);
}

TEST(ValidatorAst, ConditionalEffectsReadThePreState) {
  // b1 is in r2; swapping r1 and r2 moves it to r1 (and not back again in the same step).
  const std::vector<PlanStep> plan = {{"swap", {"r1", "r2"}},
                                      {"move", {"r1", "r2"}},
                                      {"paint", {"r2"}},
                                      {"move", {"r2", "r1"}},
                                      {"paint", {"r1"}}};
  EXPECT_EQ(validate_rooms(plan).error,
            "step 5 (paint r1): precondition (not (at b1 r1)) is false");
  // The same with the rooms the other way round: an effect applied at once would let the second
  // "when" see b1 in r1 and move it back to r2.
  std::vector<PlanStep> reversed = plan;
  reversed[0] = {"swap", {"r2", "r1"}};
  EXPECT_EQ(validate_rooms(reversed).error,
            "step 5 (paint r1): precondition (not (at b1 r1)) is false");
  // A swap of a room with itself: the ball is deleted and added again; add wins.
  const std::vector<PlanStep> self_swap = {
      {"swap", {"r2", "r2"}}, {"move", {"r1", "r2"}}, {"paint", {"r2"}}};
  EXPECT_EQ(validate_rooms(self_swap).error,
            "step 3 (paint r2): precondition (not (at b1 r2)) is false");
}

TEST(ValidatorAst, ConditionalEffectThatDoesNotFire) {
  // r1 has no ball: sweeping it only cleans it; b1 stays in r2.
  const std::vector<PlanStep> plan = {{"sweep", {"r1"}}, {"move", {"r1", "r2"}}, {"paint", {"r2"}}};
  EXPECT_EQ(validate_rooms(plan).error,
            "step 3 (paint r2): precondition (not (at b1 r2)) is false");
}

TEST(ValidatorAst, AddWinsOverDelete) {
  const std::vector<PlanStep> plan = {{"refresh", {"r1"}}, {"refresh", {"r2"}}};
  const ValidationResult r = validate_rooms(plan);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, 2);
}

TEST(ValidatorAst, ClaimedCost) {
  const std::vector<PlanStep> plan = {{"refresh", {"r1"}}, {"refresh", {"r2"}}};
  EXPECT_TRUE(validate_rooms(plan, false, 2).valid);
  const ValidationResult r = validate_rooms(plan, false, 3);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "plan cost 2 differs from the stated cost 3");
  EXPECT_EQ(r.cost, 2);
  EXPECT_EQ(r.failed_step, -1);
}

TEST(ValidatorAst, QuantifiedGoal) {
  pddl::Problem p = rooms_problem(false);
  p.goal = quantified(Condition::Kind::Forall, {typed("?r", "room")},
                      all_of({neg(lit("dirty", {"?r"})), lit("painted", {"?r"})}));
  const ValidationResult r = validate_plan(rooms_domain(), p, {{"refresh", {"r1"}}});
  EXPECT_EQ(r.error, "goal not satisfied: (not (dirty r1)) is false");
  p.goal = quantified(Condition::Kind::Exists, {typed("?r", "room")}, lit("marked", {"?r"}));
  EXPECT_EQ(validate_plan(rooms_domain(), p, {}).error,
            "goal not satisfied: (exists (?r - room) (marked ?r)) is false");
  EXPECT_TRUE(validate_plan(rooms_domain(), p, {{"mark", {"r1"}}}).valid);
}

TEST(ValidatorAst, QuantifiedVariableShadowsParameterWhenPrinted) {
  pddl::Domain d = rooms_domain();
  // (forall (?r - room) (or (painted ?r) (dirty ?r))) inside an action with parameter ?r.
  d.actions.push_back(action(
      "check", {typed("?r", "room")},
      any_of({lit("marked", {"?r"}),
              quantified(Condition::Kind::Forall, {typed("?r", "room")}, lit("painted", {"?r"}))}),
      effects({})));
  const ValidationResult r = validate_plan(d, rooms_problem(false), {{"check", {"r2"}}});
  EXPECT_EQ(r.error,
            "step 1 (check r2): precondition (or (marked r2) (forall (?r - room) (painted ?r))) is "
            "false");
}

// ---- benchmark files and inline PDDL, through the parser ----------------------------------

const std::string kPddlDir = std::string(TABULA_TEST_DATA_DIR) + "/pddl/";

struct Benchmark {
  pddl::Domain domain;
  pddl::Problem problem;
};

Benchmark load(const std::string& domain_file, const std::string& problem_file) {
  Benchmark b;
  b.domain = pddl::read_domain_file(kPddlDir + domain_file);
  b.problem = pddl::read_problem_file(kPddlDir + problem_file, b.domain);
  return b;
}

ValidationResult validate(const Benchmark& b, std::string_view plan_text,
                          std::optional<Cost> claimed = std::nullopt) {
  return validate_plan(b.domain, b.problem, parse_ipc_plan(plan_text, "test_plan"), claimed);
}

/// Gripper prob01: four balls from rooma to roomb, two at a time (optimal: 11 steps).
constexpr std::string_view kGripperPlan = R"(
(pick ball1 rooma left)
(pick ball2 rooma right)
(move rooma roomb)
(drop ball1 roomb left)
(drop ball2 roomb right)
(move roomb rooma)
(pick ball3 rooma left)
(pick ball4 rooma right)
(move rooma roomb)
(drop ball3 roomb left)
(drop ball4 roomb right)
)";

TEST(ValidatorGripper, OptimalPlanIsValid) {
  const Benchmark b = load("gripper/domain.pddl", "gripper/prob01.pddl");
  const ValidationResult r = validate(b, kGripperPlan);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, 11);
  EXPECT_EQ(r.failed_step, -1);
  EXPECT_EQ(r.error, "");
}

TEST(ValidatorGripper, StatedCostFromThePlanFile) {
  const Benchmark b = load("gripper/domain.pddl", "gripper/prob01.pddl");
  const std::vector<PlanStep> steps = parse_ipc_plan(kGripperPlan, "test_plan");
  std::optional<Cost> stated;
  const std::vector<PlanStep> reread =
      parse_ipc_plan(format_ipc_plan(steps, 11, false), "sas_plan", &stated);
  EXPECT_TRUE(validate_plan(b.domain, b.problem, reread, stated).valid);
  const ValidationResult r = validate_plan(b.domain, b.problem, steps, 12);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "plan cost 11 differs from the stated cost 12");
  EXPECT_EQ(r.cost, 11);
  EXPECT_EQ(r.failed_step, -1);
}

TEST(ValidatorGripper, UnsatisfiedPrecondition) {
  const Benchmark b = load("gripper/domain.pddl", "gripper/prob01.pddl");
  // Dropping ball1 in roomb before moving there.
  const ValidationResult r = validate(b,
                                      "(pick ball1 rooma left)\n(pick ball2 rooma right)\n"
                                      "(drop ball1 roomb left)\n(move rooma roomb)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "step 3 (drop ball1 roomb left): precondition (at-robby roomb) is false");
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_EQ(r.cost, 2);
  // Untyped domain: a ball as a room is caught by the (room ?r) precondition.
  EXPECT_EQ(validate(b, "(move ball1 roomb)").error,
            "step 1 (move ball1 roomb): precondition (room ball1) is false");
  // A gripper that is already holding a ball.
  EXPECT_EQ(validate(b, "(pick ball1 rooma left)\n(pick ball2 rooma left)\n").error,
            "step 2 (pick ball2 rooma left): precondition (free left) is false");
}

TEST(ValidatorGripper, MissingLastStepFailsTheGoal) {
  const Benchmark b = load("gripper/domain.pddl", "gripper/prob01.pddl");
  std::vector<PlanStep> steps = parse_ipc_plan(kGripperPlan, "test_plan");
  steps.pop_back();
  const ValidationResult r = validate_plan(b.domain, b.problem, steps);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "goal not satisfied: (at ball4 roomb) is false");
  EXPECT_EQ(r.failed_step, -1);
  EXPECT_EQ(r.cost, 10);
}

TEST(ValidatorGripper, MalformedSteps) {
  const Benchmark b = load("gripper/domain.pddl", "gripper/prob01.pddl");
  EXPECT_EQ(validate(b, "(move rooma)").error,
            "step 1 (move rooma): move takes 2 arguments, got 1");
  EXPECT_EQ(validate(b, "(move rooma roomb)\n(MOVE roomb rooma extra)").error,
            "step 2 (move roomb rooma extra): move takes 2 arguments, got 3");
  EXPECT_EQ(validate(b, "(fly rooma roomb)").error, "step 1 (fly rooma roomb): unknown action fly");
  EXPECT_EQ(validate(b, "(move rooma roomc)").error,
            "step 1 (move rooma roomc): argument roomc of move is not a declared object");
  const ValidationResult r = validate(b, "(move rooma roomb)\n(move roomb rooma)\n(jump)\n");
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_EQ(r.cost, 2);
}

TEST(ValidatorElevators, ActionCostsFromStaticFunctions) {
  const Benchmark b = load("elevators-opt08-strips/domain.pddl", "elevators-opt08-strips/p01.pddl");
  // travel-slow n1 n2 = 6, n1 n3 = 7, n3 n4 = 6, n4 n6 = 7, n6 n8 = 7, n4 n8 = 9: 42, the optimum.
  const ValidationResult r = validate(b, R"(
(board p2 slow0-0 n2 n0 n1)
(move-down-slow slow0-0 n2 n1)
(leave p2 slow0-0 n1 n1 n0)
(move-up-slow slow0-0 n1 n3)
(board p1 slow0-0 n3 n0 n1)
(move-up-slow slow0-0 n3 n4)
(leave p1 slow0-0 n4 n1 n0)
(board p1 slow1-0 n4 n0 n1)
(move-up-slow slow1-0 n4 n6)
(leave p1 slow1-0 n6 n1 n0)
(move-up-slow slow1-0 n6 n8)
(board p0 slow1-0 n8 n0 n1)
(move-down-slow slow1-0 n8 n4)
(leave p0 slow1-0 n4 n1 n0)
; cost = 42 (general cost)
)",
                                      42);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, 42);
}

TEST(ValidatorElevators, TypedArguments) {
  const Benchmark b = load("elevators-opt08-strips/domain.pddl", "elevators-opt08-strips/p01.pddl");
  // fast0 is a fast-elevator, not a slow-elevator; both are elevators.
  EXPECT_EQ(validate(b, "(move-up-slow fast0 n0 n2)").error,
            "step 1 (move-up-slow fast0 n0 n2): argument fast0 of move-up-slow is not an object of "
            "type slow-elevator");
  EXPECT_EQ(validate(b, "(board p2 n2 n2 n0 n1)").error,
            "step 1 (board p2 n2 n2 n0 n1): argument n2 of board is not an object of type "
            "elevator");
  // Subtype objects are instances of the parameter's type (elevator); costs add up.
  const ValidationResult r = validate(b,
                                      "(move-up-fast fast0 n0 n4)\n(move-down-slow slow0-0 n2 n0)\n"
                                      "(board p2 fast0 n2 n0 n1)\n");
  EXPECT_EQ(r.error, "step 3 (board p2 fast0 n2 n0 n1): precondition (lift-at fast0 n2) is false");
  EXPECT_EQ(r.cost, 13 + 7);
  EXPECT_EQ(r.failed_step, 2);
}

constexpr std::string_view kLiftDomain = R"(
(define (domain lift)
 (:requirements :typing :negative-preconditions :equality :action-costs)
 (:types floor)
 (:predicates (at ?f - floor) (served ?f - floor))
 (:functions (total-cost) - number (travel ?a ?b - floor) - number)
 (:action drive :parameters (?a ?b - floor)
  :precondition (and (at ?a) (not (= ?a ?b)))
  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (travel ?a ?b))))
 (:action serve :parameters (?f - floor)
  :precondition (and (at ?f) (not (served ?f)))
  :effect (and (served ?f) (increase (total-cost) 3))))
)";

constexpr std::string_view kLiftProblem = R"(
(define (problem three-floors) (:domain lift)
 (:objects f1 f2 f3 - floor)
 (:init (at f1) (= (travel f1 f2) 4) (= (travel f2 f3) 10) (= (travel f1 f3) 20) (= (total-cost) 0))
 (:goal (and (served f3) (served f2)))
 (:metric minimize (total-cost)))
)";

TEST(ValidatorLift, FunctionCostsAndMissingValues) {
  Benchmark b;
  b.domain = pddl::parse_domain(kLiftDomain, "lift.pddl");
  b.problem = pddl::parse_problem(kLiftProblem, b.domain, "three-floors.pddl");
  const ValidationResult ok = validate(b, "(drive f1 f2)\n(serve f2)\n(drive f2 f3)\n(serve f3)\n");
  EXPECT_TRUE(ok.valid) << ok.error;
  EXPECT_EQ(ok.cost, 4 + 3 + 10 + 3);
  const ValidationResult missing =
      validate(b, "(drive f1 f2)\n(serve f2)\n(drive f2 f3)\n(serve f3)\n(drive f3 f1)\n");
  EXPECT_EQ(missing.error, "step 5 (drive f3 f1): no value for (travel f3 f1)");
  EXPECT_EQ(missing.failed_step, 4);
  EXPECT_EQ(missing.cost, 20);
  EXPECT_EQ(validate(b, "(drive f1 f1)").error,
            "step 1 (drive f1 f1): precondition (not (= f1 f1)) is false");
  EXPECT_EQ(validate(b, "(serve f1)\n(serve f1)").error,
            "step 2 (serve f1): precondition (not (served f1)) is false");
  // Without the metric the same plan costs one per step.
  b.problem.metric_minimize_total_cost = false;
  EXPECT_EQ(validate(b, "(drive f1 f2)\n(serve f2)\n(drive f2 f3)\n(serve f3)\n").cost, 4);
}

TEST(ValidatorMiconic, ConditionalEffectsBoardAndServe) {
  const Benchmark b = load("miconic-simpleadl/domain.pddl", "miconic-simpleadl/s1-0.pddl");
  // p0 waits at f1 and wants to go to f0; the lift starts at f0.
  const ValidationResult r = validate(b, "(up f0 f1)\n(stop f1)\n(down f1 f0)\n(stop f0)\n", 4);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, 4);
}

TEST(ValidatorMiconic, ConditionalEffectThatDoesNotFire) {
  const Benchmark b = load("miconic-simpleadl/domain.pddl", "miconic-simpleadl/s1-0.pddl");
  // Without stopping at f1, p0 never boards, so stopping at f0 serves nobody.
  const ValidationResult r = validate(b, "(up f0 f1)\n(down f1 f0)\n(stop f0)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "goal not satisfied: (served p0) is false");
  EXPECT_EQ(r.cost, 3);
  // Stopping at the origin twice: the second stop boards nobody new and serves nobody.
  EXPECT_EQ(validate(b, "(up f0 f1)\n(stop f1)\n(stop f1)\n").error,
            "goal not satisfied: (served p0) is false");
  EXPECT_EQ(validate(b, "(up f0 f1)\n(up f1 f0)\n").error,
            "step 2 (up f1 f0): precondition (above f1 f0) is false");
}

/// Miconic with two passengers at one floor whose destinations differ, checking that the
/// conditions of a stop are read before any of its effects (boarding and serving in one stop).
TEST(ValidatorMiconic, StopReadsConditionsBeforeEffects) {
  const Benchmark base = load("miconic-simpleadl/domain.pddl", "miconic-simpleadl/s1-0.pddl");
  const pddl::Problem problem = pddl::parse_problem(R"(
(define (problem two) (:domain miconic)
 (:objects p0 p1 - passenger f0 f1 - floor)
 (:init (above f0 f1) (origin p0 f0) (destin p0 f1) (origin p1 f1) (destin p1 f0) (lift-at f0))
 (:goal (forall (?p - passenger) (served ?p))))
)",
                                                    base.domain, "two.pddl");
  Benchmark b{base.domain, problem};
  // At f1, the stop serves p0 (boarded, destination f1) and boards p1 in the same step; p1 is
  // not served there, as its boarding is not yet visible to the serving effect.
  EXPECT_TRUE(validate(b, "(stop f0)\n(up f0 f1)\n(stop f1)\n(down f1 f0)\n(stop f0)\n").valid);
  EXPECT_EQ(validate(b, "(stop f0)\n(up f0 f1)\n(stop f1)\n").error,
            "goal not satisfied: (served p1) is false");
}

// ---- table clearing (quantified preconditions, function costs) ----------------------------

TEST(ValidatorTableClearing, HandMadePlanForN5) {
  const Benchmark b = load("table-clearing/lifted/domain.pddl", "table-clearing/lifted/n5-s1.pddl");
  // o3 sits on o0; o0 blocks grasping o1 and o4; o1 blocks grasping o4; nothing blocks o2.
  const ValidationResult r =
      validate(b, "(grasp o3)\n(grasp o0)\n(grasp o1)\n(grasp o4)\n(grasp o2)\n", 5);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, 5);
  // With a push first: (push-cost o4 dir4) = 1 and the push frees o4 of its grasp blockers.
  const ValidationResult pushed =
      validate(b, "(push o4 dir4)\n(grasp o4)\n(grasp o3)\n(grasp o0)\n(grasp o1)\n(grasp o2)\n");
  EXPECT_TRUE(pushed.valid) << pushed.error;
  EXPECT_EQ(pushed.cost, 6);
}

TEST(ValidatorTableClearing, WrongOrderNamesTheBlockingFact) {
  const Benchmark b = load("table-clearing/lifted/domain.pddl", "table-clearing/lifted/n5-s1.pddl");
  ValidationResult r = validate(b, "(grasp o0)\n");
  EXPECT_EQ(r.error, "step 1 (grasp o0): precondition (not (on o3 o0)) is false");
  EXPECT_EQ(r.failed_step, 0);
  r = validate(b, "(grasp o3)\n(grasp o1)\n");
  EXPECT_EQ(r.error, "step 2 (grasp o1): precondition (not (block_grasp o0 o1)) is false");
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(r.cost, 1);
  EXPECT_EQ(validate(b, "(push o2 dir2)").error,
            "step 1 (push o2 dir2): precondition (not (block_push o4 o2 dir2)) is false");
  EXPECT_EQ(validate(b, "(grasp o2)\n(grasp o2)").error,
            "step 2 (grasp o2): precondition (not (removed o2)) is false");
  EXPECT_EQ(validate(b, "(push o2 o3)").error,
            "step 1 (push o2 o3): argument o3 of push is not an object of type dir");
}

TEST(ValidatorTableClearing, QuantifiedGoalFailure) {
  const Benchmark b = load("table-clearing/lifted/domain.pddl", "table-clearing/lifted/n5-s1.pddl");
  const ValidationResult r = validate(b, "(grasp o3)\n(grasp o0)\n(grasp o1)\n(grasp o2)\n", 4);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "goal not satisfied: (removed o4) is false");
  EXPECT_EQ(r.cost, 4);
}

/// An independent simulation of the table-clearing domain written against its semantics:
/// greedily grasp the first graspable object, otherwise push the cheapest pushable one. Its plan
/// and cost are then checked by the validator.
struct TableClearingOracle {
  std::vector<std::string> objects, directions;
  std::set<std::string> removed;
  std::set<std::pair<std::string, std::string>> on, block_grasp;
  std::set<std::tuple<std::string, std::string, std::string>> block_push;
  std::map<std::pair<std::string, std::string>, Cost> push_cost;

  explicit TableClearingOracle(const pddl::Problem& p) {
    for (const pddl::TypedName& o : p.objects)
      (o.type == "obj" ? objects : directions).push_back(o.name);
    for (const pddl::Atom& a : p.init) {
      if (a.predicate == "on") on.emplace(a.args[0], a.args[1]);
      if (a.predicate == "block_grasp") block_grasp.emplace(a.args[0], a.args[1]);
      if (a.predicate == "block_push") block_push.emplace(a.args[0], a.args[1], a.args[2]);
      EXPECT_TRUE(a.predicate.rfind("ik_", 0) != 0) << "the oracle does not model " << a.predicate;
    }
    for (const pddl::FunctionValue& v : p.function_values) {
      if (v.term.predicate == "push-cost") push_cost[{v.term.args[0], v.term.args[1]}] = v.value;
    }
  }

  bool graspable(const std::string& o) const {
    if (removed.count(o) != 0) return false;
    for (const std::string& x : objects) {
      if (on.count({x, o}) != 0 || block_grasp.count({x, o}) != 0) return false;
    }
    return true;
  }

  bool pushable(const std::string& o, const std::string& d) const {
    if (removed.count(o) != 0) return false;
    for (const std::string& x : objects) {
      if (block_push.count({x, o, d}) != 0 || on.count({x, o}) != 0 || on.count({o, x}) != 0) {
        return false;
      }
    }
    return true;
  }

  void grasp(const std::string& o) {
    removed.insert(o);
    for (const std::string& x : objects) {
      on.erase({o, x});
      block_grasp.erase({o, x});
      for (const std::string& e : directions) block_push.erase({o, x, e});
    }
  }

  void push(const std::string& o) {
    for (const std::string& x : objects) {
      block_grasp.erase({o, x});
      block_grasp.erase({x, o});
      for (const std::string& e : directions) {
        block_push.erase({o, x, e});
        block_push.erase({x, o, e});
      }
    }
  }

  /// The greedy plan and its cost.
  std::pair<std::vector<PlanStep>, Cost> solve() {
    std::vector<PlanStep> plan;
    Cost cost = 0;
    while (removed.size() < objects.size()) {
      bool grasped = false;
      for (const std::string& o : objects) {
        if (graspable(o)) {
          grasp(o);
          plan.push_back({"grasp", {o}});
          cost += 1;
          grasped = true;
          break;
        }
      }
      if (grasped) continue;
      std::optional<PlanStep> best;
      Cost best_cost = 0;
      for (const std::string& o : objects) {
        for (const std::string& d : directions) {
          if (pushable(o, d) && (!best || push_cost.at({o, d}) < best_cost)) {
            best = PlanStep{"push", {o, d}};
            best_cost = push_cost.at({o, d});
          }
        }
      }
      if (!best) {
        ADD_FAILURE() << "the oracle is stuck";
        break;
      }
      push(best->args[0]);
      plan.push_back(*best);
      cost += best_cost;
    }
    return {plan, cost};
  }
};

class ValidatorTableClearingGreedy : public testing::TestWithParam<std::string> {};

TEST_P(ValidatorTableClearingGreedy, AgreesWithAnIndependentSimulation) {
  const Benchmark b =
      load("table-clearing/lifted/domain.pddl", "table-clearing/lifted/" + GetParam() + ".pddl");
  TableClearingOracle oracle(b.problem);
  const auto [plan, cost] = oracle.solve();
  ASSERT_FALSE(plan.empty());
  const ValidationResult r = validate_plan(b.domain, b.problem, plan, cost);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_EQ(r.cost, cost);
  // Dropping the first step breaks the plan: either a later step or the goal fails.
  const std::vector<PlanStep> tail(plan.begin() + 1, plan.end());
  EXPECT_FALSE(validate_plan(b.domain, b.problem, tail).valid);
}

INSTANTIATE_TEST_SUITE_P(LiftedProblems, ValidatorTableClearingGreedy,
                         testing::Values("n5-s1", "n5-s2", "n7-s1", "n7-s2", "n10-s1", "n10-s2",
                                         "n15-s1", "n15-s2", "n20-s1", "n20-s2", "n30-s1",
                                         "n30-s2"));

}  // namespace
}  // namespace tabula::planner

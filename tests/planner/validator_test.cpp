#include "tabula/planner/validator.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "tabula/pddl/ast.hpp"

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
  e.cost.kind = pddl::CostExpression::Kind::Constant;
  e.cost.value = value;
  return e;
}

Effect cost_function(std::string function, std::vector<std::string> args) {
  Effect e;
  e.kind = Effect::Kind::IncreaseCost;
  e.cost.kind = pddl::CostExpression::Kind::Function;
  e.cost.function = atom(std::move(function), std::move(args));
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

}  // namespace
}  // namespace tabula::planner

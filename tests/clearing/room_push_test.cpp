// Pushes that make room (ActionModel::room_pushes, predicates/room_push.hpp): two touching boxes
// that block each other's grasps in every candidate, on a table too narrow for the paper's push
// ("until graspable") along their long side, with nothing else around. Every push across them
// is blocked by the other box (the gripper would stand between them, or push into it), so the
// paper's model deadlocks; the extended model pushes one aside by the length that frees one
// candidate of the other, and clears both.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "predicates/scene_builders.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/removability.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/pddl/writer.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/predicates/push.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::ActionModel;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// The boxes: 7 cm across (they fit the gripper), 12 cm long, touching along their long faces;
// the table's 30 cm leaves 9 cm to its edges along the long side, less than the 11 cm the
// paper's push needs to make a box graspable, more than a push aside needs.
constexpr double kAcross = 0.07;
constexpr double kLong = 0.12;
constexpr double kHeight = 0.06;
constexpr double kNarrowTable = 0.30;

scene::Scene touching_pair() {
  scene::Scene scene = predicates::testing::with_wam(predicates::testing::empty_table());
  scene.table.size = {0.9, kNarrowTable};
  predicates::testing::add_box(scene, "a", {kAcross, kLong, kHeight}, 0.55, 0.0);
  predicates::testing::add_box(scene, "b", {kAcross, kLong, kHeight}, 0.55 + kAcross, 0.0);
  return scene;
}

ClearingResult clear(const ActionModel& actions) {
  const scene::Scene scene = touching_pair();
  sim::KinematicExecutor executor(scene, {});
  ClearingOptions options;
  options.actions = actions;
  return run_clearing(executor, options);
}

// The extended model without pulls until graspable (graspable_pull_test.cpp): a pull needs no
// room behind the box, so it frees the pair by itself.
ActionModel without_graspable_pulls() {
  ActionModel model = ActionModel::extended();
  model.graspable_pulls = false;
  return model;
}

TEST(RoomPush, TheBoxesBlockEachOtherInEveryCandidateAndEveryPush) {
  const predicates::SymbolicState state =
      predicates::compute_predicates(touching_pair(), without_graspable_pulls());
  for (int o = 0; o < 2; ++o) {
    for (int g = 0; g < state.grasp_candidates(o); ++g) {
      EXPECT_EQ(state.grasp_candidate(o, g).blockers, std::vector<int>{1 - o}) << o << " g" << g;
    }
    for (int k = 0; k < state.push_directions(); ++k) {
      const predicates::PushOption& push = state.pushes[o][k];
      EXPECT_TRUE(!push.offered || push.blockers == std::vector<int>{1 - o}) << o << " dir" << k;
    }
  }
}

TEST(RoomPush, PushesAsideAreOfferedOnlyInTheExtendedModel) {
  EXPECT_FALSE(ActionModel::paper().room_pushes);
  EXPECT_TRUE(ActionModel::extended().room_pushes);
  const scene::Scene scene = touching_pair();
  const predicates::SymbolicState state =
      predicates::compute_predicates(scene, ActionModel::extended());
  ASSERT_FALSE(state.aside_pushes.empty());
  for (const predicates::AsidePush& aside : state.aside_pushes) {
    EXPECT_EQ(aside.neighbour, 1 - aside.object);
    EXPECT_TRUE(aside.push.offered);
    EXPECT_TRUE(aside.push.blockers.empty());
    // On the scan grid, within the table edge and max_push.
    const double steps = (aside.push.length - scene.planning.min_push) / predicates::kPushScanStep;
    EXPECT_NEAR(steps, std::round(steps), 1e-6);
    // Across the narrow table (pushes; a pull may go along a diagonal, within max_push).
    EXPECT_LE(aside.push.length,
              aside.pull ? scene.planning.max_push : (kNarrowTable - kLong) / 2 + 1e-9);
    EXPECT_GE(aside.push.cost, 1);
  }
  ActionModel off = ActionModel::extended();
  off.room_pushes = false;
  EXPECT_TRUE(predicates::compute_predicates(scene, off).aside_pushes.empty());
  EXPECT_TRUE(predicates::compute_predicates(scene, ActionModel::paper()).aside_pushes.empty());

  const std::string text = pddl::write_problem(make_problem(state, {0, 1}, {0, 1}, {}));
  EXPECT_THAT(text, HasSubstr("(aside_offered o0 "));
  EXPECT_THAT(text, HasSubstr("(aside_offered o1 "));
  EXPECT_THAT(text, HasSubstr("(= (aside-cost o0 "));
}

TEST(RoomPush, ThePaperModelLeavesThePair) {
  const ClearingResult r = clear(ActionModel::paper());
  EXPECT_TRUE(r.steps.empty());
  ASSERT_EQ(r.left.size(), 2u);
  EXPECT_THAT(r.left[0].reason, HasSubstr("blocked by b"));
  EXPECT_THAT(r.left[1].reason, HasSubstr("blocked by a"));
  ActionModel off = without_graspable_pulls();
  off.room_pushes = false;
  EXPECT_EQ(clear(off).left.size(), 2u);
}

TEST(RoomPush, TheExtendedModelPushesOneAsideAndClearsBoth) {
  const ClearingResult r = clear(without_graspable_pulls());
  EXPECT_TRUE(r.left.empty());
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_THAT(r.steps[0].pddl, StartsWith("(push_aside o"));
  EXPECT_EQ(r.steps[0].action, "push");
  EXPECT_GT(r.steps[0].push_length, 0);
  EXPECT_LE(r.steps[0].push_length, (kNarrowTable - kLong) / 2 + 1e-9);
  EXPECT_EQ(r.steps[1].action, "grasp");
  EXPECT_EQ(r.steps[2].action, "grasp");
}

TEST(RoomPush, AnUnreachablePushAsideIsNotOfferedAgain) {
  // Pushes aside alone: pulls (dense_rows_test.cpp) add more of them.
  ActionModel pushes_only = without_graspable_pulls();
  pushes_only.pulls = false;
  const predicates::SymbolicState state =
      predicates::compute_predicates(touching_pair(), pushes_only);
  ReachabilityFacts facts;
  EXPECT_TRUE(removability(state, facts).removable[0]);
  for (int i = 0; i < static_cast<int>(state.aside_pushes.size()); ++i) facts.aside_unfeasible.insert(i);
  const Removability none = removability(state, facts);
  EXPECT_FALSE(none.removable[0]);
  EXPECT_FALSE(none.removable[1]);
  // Every push aside unreachable: the candidates they freed are dominated again, none offered.
  const std::string none_text = pddl::write_problem(make_problem(state, {0, 1}, {0, 1}, facts));
  EXPECT_THAT(none_text, Not(HasSubstr("aside_offered")));
  // One unreachable: the candidate it freed is dominated again (no aside can free it), the
  // other push aside is still offered.
  ASSERT_EQ(state.aside_pushes.size(), 2u);
  ReachabilityFacts one;
  one.aside_unfeasible.insert(0);
  const std::string text = pddl::write_problem(make_problem(state, {0, 1}, {0, 1}, one));
  EXPECT_THAT(text, Not(HasSubstr("(aside_offered " + aside_arguments(state.aside_pushes[0]))));
  EXPECT_THAT(text, HasSubstr("(aside_offered " + aside_arguments(state.aside_pushes[1]) + ")"));
  EXPECT_TRUE(removability(state, one).removable[0]);
}

}  // namespace
}  // namespace tabula::clearing

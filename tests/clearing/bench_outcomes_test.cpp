// What the loop keeps of a physical executor's outcomes and what the bench counts of them: a
// failed grasp is replanned from (the loop no longer stops), failures in a row stop it, the
// outcome per object and the simulated time are kept per step, and steps whose objects ended
// elsewhere than planned are told apart (outcome_differs, BenchRun::outcome_differed).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "support/bundled_scenes.hpp"
#include "tabula/clearing/bench.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

scene::Scene paper_fig1() {
  return scene::read_scene_file(test::bundled_scene_path("paper_fig1.json"));
}

/// Simulated seconds every action of the fake executors reports.
constexpr double kActionSeconds = 2.5;

/// The kinematic executor, but the first `failing` grasps fail as a physical grasp can: the
/// gripper closes and does not lift the object (GraspFailed, nothing changed); pushes too when
/// `pushes_fail` (Unmoved).
class FailingExecutor : public sim::Executor {
 public:
  FailingExecutor(scene::Scene world, int failing, bool pushes_fail)
      : kinematic_(std::move(world), {}), failing_(failing), pushes_fail_(pushes_fail) {}
  std::string name() const override { return "failing"; }
  scene::Scene observe() override { return kinematic_.observe(); }
  sim::ExecutionOutcome execute(const sim::ActionCommand& action) override {
    const bool grasp = action.kind == sim::ActionKind::Grasp;
    if ((grasp && failing_ > 0) || (!grasp && pushes_fail_)) {
      if (grasp) --failing_;
      sim::ExecutionOutcome failed;
      failed.objects.push_back({action.object_id,
                                grasp ? sim::ObjectResult::GraspFailed
                                      : sim::ObjectResult::Unmoved,
                                0, 0});
      failed.simulated_s = kActionSeconds;
      return failed;
    }
    sim::ExecutionOutcome outcome = kinematic_.execute(action);
    outcome.objects.push_back({action.object_id,
                               grasp ? sim::ObjectResult::Removed : sim::ObjectResult::Moved, 0,
                               0});
    outcome.simulated_s = kActionSeconds;
    return outcome;
  }

 private:
  sim::KinematicExecutor kinematic_;
  int failing_;
  bool pushes_fail_;
};

ClearingOptions quick() {
  ClearingOptions options;
  options.check_reachability = false;  // the geometry alone: fast, and enough here
  return options;
}

TEST(BenchOutcomes, AFailedGraspIsReplannedFromNotTheEnd) {
  FailingExecutor executor(paper_fig1(), 1, false);
  const ClearingResult r = run_clearing(executor, quick());
  ASSERT_GE(r.steps.size(), 2u);
  const StepRecord& failed = r.steps[0];
  EXPECT_EQ(failed.action, "grasp");
  EXPECT_TRUE(failed.failed);
  ASSERT_EQ(failed.outcome.size(), 1u);
  EXPECT_EQ(failed.outcome[0].result, sim::ObjectResult::GraspFailed);
  EXPECT_EQ(failed.simulated_s, kActionSeconds);
  // The plan said removed; it is still there.
  EXPECT_THAT(failed.outcome_differs, ::testing::ElementsAre(failed.object_id));
  // The next decision knows the grasp failed at this geometry and picks another action.
  const StepRecord& next = r.steps[1];
  EXPECT_NE(next.pddl, failed.pddl);
  ASSERT_FALSE(next.facts_added.empty());
  EXPECT_THAT(next.facts_added[0], StartsWith("ik_unfeasible_grasp "));
  EXPECT_THAT(next.facts_added[0], HasSubstr("(" + failed.object_id + "): failed here before"));
  EXPECT_NE(r.status, ClearingStatus::NoProgress) << r.stop_reason;
  EXPECT_EQ(r.simulated_s, kActionSeconds * static_cast<double>(r.steps.size()));

  const BenchRun run = summarize_run(r, {});
  EXPECT_EQ(run.failed_actions, 1);
  EXPECT_EQ(run.grasp_failures, 1);
  EXPECT_GE(run.outcome_differed, 1);
  EXPECT_EQ(run.simulated_s, r.simulated_s);
}

TEST(BenchOutcomes, FailuresInARowStopTheLoop) {
  FailingExecutor executor(paper_fig1(), 1000, true);
  const ClearingResult r = run_clearing(executor, quick());
  EXPECT_EQ(r.status, ClearingStatus::NoProgress);
  ASSERT_EQ(r.steps.size(), static_cast<std::size_t>(kMaxFailuresInARow));
  EXPECT_THAT(r.stop_reason, StartsWith(std::to_string(kMaxFailuresInARow) +
                                        " failed actions in a row (the last: the "));
  for (const StepRecord& s : r.steps) EXPECT_TRUE(s.failed) << s.pddl;
  EXPECT_EQ(r.left.size(), 7u);
}

TEST(BenchOutcomes, KinematicStepsAsPlannedDoNotDiffer) {
  sim::KinematicExecutor executor(paper_fig1(), {});
  const ClearingResult r = run_clearing(executor, quick());
  ASSERT_EQ(r.status, ClearingStatus::Cleared);
  int differed = 0;
  for (const StepRecord& s : r.steps) {
    EXPECT_TRUE(s.outcome.empty());  // the kinematic executor does not report per object
    EXPECT_FALSE(s.failed);
    // A push that slid its full length leaves everything where the plan put it.
    if (s.events.empty()) {
      EXPECT_TRUE(s.outcome_differs.empty()) << s.pddl;
    }
    differed += s.outcome_differs.empty() ? 0 : 1;
  }
  EXPECT_EQ(summarize_run(r, {}).outcome_differed, differed);
  EXPECT_EQ(summarize_run(r, {}).grasp_failures, 0);
}

TEST(BenchOutcomes, APushThatEndsShortDiffersFromThePlan) {
  // Pushes twice as noisy as a real arm's: some end centimetres from their planned place.
  sim::KinematicOptions noisy;
  noisy.push_noise = 0.5;
  noisy.seed = 3;
  sim::KinematicExecutor executor(paper_fig1(), noisy);
  const ClearingResult r = run_clearing(executor, quick());
  int pushes_differing = 0;
  for (const StepRecord& s : r.steps) {
    if (s.action == "push" && !s.outcome_differs.empty()) {
      ++pushes_differing;
      EXPECT_EQ(s.outcome_differs.front(), s.object_id) << s.pddl;
    }
  }
  EXPECT_GT(pushes_differing, 0);
}

TEST(BenchOutcomes, ThePushLineCheckedIsTheWholeTravel) {
  // The executor pushes L + push_gap from the start (it starts push_gap short of the object):
  // the checked line, and the joint path sent, go that far.
  const scene::Scene scene = paper_fig1();
  sim::KinematicExecutor executor(scene, {});
  const ClearingResult r = run_clearing(executor, {});
  int pushes = 0;
  for (const StepRecord& s : r.steps) {
    if (s.action != "push") continue;
    ++pushes;
    const auto at = [&s](const std::string& label) -> geometry::Vec3 {
      for (const reachability::Waypoint& w : s.waypoints) {
        if (w.label == label) return w.X_WG.translation();
      }
      ADD_FAILURE() << s.pddl << ": no waypoint " << label;
      return geometry::Vec3::Zero();
    };
    EXPECT_NEAR((at("push end") - at("push start")).norm(),
                s.push_length + scene.planning.push_gap, 1e-9)
        << s.pddl;
  }
  EXPECT_GT(pushes, 0);
}

}  // namespace
}  // namespace tabula::clearing

// PerceivingExecutor::execute (perceiving_executor.hpp): the outcome speaks of the acted-on
// object by its perceived id, so that the loop (whose StepRecord::failed looks for the
// action's object_id) replans a failed action. A world executor that reports a failure under
// its own id (as MuJoCo's by-geometry path does) stands in for the physics here.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "tabula/perception/perceiving_executor.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/executor.hpp"

namespace tabula::perception {
namespace {

constexpr const char* kWorld = R"({"format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}, "objects": [
  {"id": "world_box", "shape": "box", "size": [0.06, 0.06, 0.08],
   "pose": {"xyz": [0.6, 0.05, 0.78], "rpy": [0, 0, 0.3]}}]})";

/// The world: one box, which every action leaves where it is, reported as `result` under the
/// world's id (or, with `report` false, not reported per object at all: the kinematic
/// executor's way).
class StuckWorld : public sim::Executor {
 public:
  StuckWorld(sim::ObjectResult result, bool report)
      : world_(scene::parse_scene(kWorld, "world.json")), result_(result), report_(report) {}
  std::string name() const override { return "stuck"; }
  scene::Scene observe() override { return world_; }
  sim::ExecutionOutcome execute(const sim::ActionCommand& action) override {
    last_ = action;
    sim::ExecutionOutcome outcome;
    if (report_) outcome.objects.push_back({"world_box", result_, 0, 0});
    return outcome;
  }
  sim::ActionCommand last_;

 private:
  scene::Scene world_;
  sim::ObjectResult result_;
  bool report_;
};

/// The perceived object's id and a grasp of it at its centre, as the loop would send it.
std::pair<std::string, sim::ActionCommand> grasp_of_the_perceived_box(PerceivingExecutor& e) {
  const scene::Scene seen = e.observe();
  EXPECT_EQ(seen.objects.size(), 1u);
  sim::ActionCommand grasp;
  grasp.kind = sim::ActionKind::Grasp;
  grasp.object_id = seen.objects.at(0).id;
  grasp.X_WG_grasp = geometry::Pose::Identity();
  grasp.X_WG_grasp.translation() = seen.objects[0].X_WO.translation();
  return {seen.objects[0].id, grasp};
}

TEST(PerceivingExecutor, AFailedGraspIsReportedUnderThePerceivedId) {
  StuckWorld world(sim::ObjectResult::GraspFailed, /*report=*/true);
  PerceivingExecutor executor(world, {});
  const auto [id, grasp] = grasp_of_the_perceived_box(executor);
  ASSERT_NE(id, "world_box");
  const sim::ExecutionOutcome outcome = executor.execute(grasp);
  EXPECT_TRUE(world.last_.by_geometry);
  ASSERT_EQ(outcome.objects.size(), 1u);
  EXPECT_EQ(outcome.objects[0].id, id);
  EXPECT_EQ(outcome.objects[0].result, sim::ObjectResult::GraspFailed);
  // Not taken: still tracked under the same id.
  EXPECT_EQ(executor.observe().objects.at(0).id, id);
}

TEST(PerceivingExecutor, AnUnmovedPushIsReportedUnderThePerceivedId) {
  StuckWorld world(sim::ObjectResult::Unmoved, /*report=*/true);
  PerceivingExecutor executor(world, {});
  const scene::Scene seen = executor.observe();
  ASSERT_EQ(seen.objects.size(), 1u);
  sim::ActionCommand push;
  push.kind = sim::ActionKind::Push;
  push.object_id = seen.objects[0].id;
  push.push_direction_W = geometry::Vec3::UnitX();
  push.push_length = 0.05;
  push.push_travel = 0.15;
  // The closed gripper 8 cm before the box along the push, at mid-height.
  push.X_WG_push_start = geometry::Pose::Identity();
  push.X_WG_push_start.translation() = seen.objects[0].X_WO.translation() - geometry::Vec3(0.08, 0, 0);
  const sim::ExecutionOutcome outcome = executor.execute(push);
  ASSERT_EQ(outcome.objects.size(), 1u);
  EXPECT_EQ(outcome.objects[0].id, seen.objects[0].id);
  EXPECT_EQ(outcome.objects[0].result, sim::ObjectResult::Unmoved);
}

TEST(PerceivingExecutor, AnActionThatChangedNothingIsAFailureOfThePerceivedObject) {
  StuckWorld world(sim::ObjectResult::Moved, /*report=*/false);
  PerceivingExecutor executor(world, {});
  const auto [id, grasp] = grasp_of_the_perceived_box(executor);
  const sim::ExecutionOutcome outcome = executor.execute(grasp);
  EXPECT_FALSE(outcome.changed);
  ASSERT_EQ(outcome.objects.size(), 1u);
  EXPECT_EQ(outcome.objects[0].id, id);
  EXPECT_EQ(outcome.objects[0].result, sim::ObjectResult::GraspFailed);
}

}  // namespace
}  // namespace tabula::perception

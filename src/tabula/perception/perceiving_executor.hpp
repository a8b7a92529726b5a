// tabula::perception — the closed loop on what the camera sees (issue 9, item 6): an executor
// that wraps the world's executor (kinematic or MuJoCo) and shows the loop only what perception
// finds in a rendered, noisy cloud of that world, never the true scene.
//
// observe(): the world's executor observes (the truth, used only to render); the virtual depth
// camera (depth_camera.hpp: the scene's camera, or the default one) renders it with the noise
// model, seeded per observation (the seed and the observation's index); perceive() segments and
// models the objects; ObjectTracker gives them stable ids and keeps unchanged ones exactly as
// before; the world state perceived (the table as the setup knows it — its size is not
// observed whole by the camera — and the objects) is composed with the setup (robot, gripper,
// planning) and validated and settled as a scene file is (scene::validate_and_settle). When the
// tracked models together fail that check (jittered kept models meeting fresh ones), this
// observation's fresh models alone are used.
// execute(): the action goes to the world by its geometry (ActionCommand::by_geometry: the
// world does not know perceived ids); a grasp that took something removes the perceived object
// from the tracks, a push that moved something makes its object expected where the push sends
// it. The outcome speaks of the acted-on object by its perceived id (action.object_id): a
// GraspFailed or Unmoved entry the world reports under its own id for the object the action
// met (sim/action_target.hpp) is renamed, and an action that changed nothing without such an
// entry (a grasp closing on nothing, a push meeting nothing or moving nothing) gets one, so
// that the loop replans without the failed action rather than stopping.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tabula/perception/depth_camera.hpp"
#include "tabula/perception/object_tracker.hpp"
#include "tabula/perception/segmentation.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/executor.hpp"

namespace tabula::perception {

struct PerceivingOptions {
  std::optional<scene::SceneCamera> camera;  ///< the scene file's camera (default camera: none)
  NoiseModel noise = NoiseModel::Kinect;
  std::uint64_t seed = 0;
  SegmentationMethod method = SegmentationMethod::Euclidean;
};

class PerceivingExecutor : public sim::Executor {
 public:
  /// `world` must outlive this executor.
  PerceivingExecutor(sim::Executor& world, PerceivingOptions options);
  /// Owning the world's executor.
  PerceivingExecutor(std::unique_ptr<sim::Executor> world, PerceivingOptions options);
  std::string name() const override { return world_.name() + ", perceived"; }
  /// What perception finds in a cloud of the world (see the header). Throws CloudError when the
  /// cloud has no table plane.
  scene::Scene observe() override;
  sim::ExecutionOutcome execute(const sim::ActionCommand& action) override;
  /// The world's own observation (the truth).
  std::optional<scene::Scene> hidden_world() override { return world_.observe(); }

  /// The world's executor (what is really on the table: for reports and tests, never planning).
  sim::Executor& world() { return world_; }
  int observations() const { return observations_; }
  /// Perception's time over all observations (rendering not counted), ms.
  double perception_ms() const { return perception_ms_; }
  double render_ms() const { return render_ms_; }

 private:
  std::unique_ptr<sim::Executor> owned_;
  sim::Executor& world_;
  PerceivingOptions options_;
  ObjectTracker tracker_;
  int observations_ = 0;
  double perception_ms_ = 0;
  double render_ms_ = 0;
};

}  // namespace tabula::perception

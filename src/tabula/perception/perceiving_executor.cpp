#include "tabula/perception/perceiving_executor.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "tabula/perception/perceive.hpp"
#include "tabula/scene/world_state.hpp"
#include "tabula/sim/action_target.hpp"

namespace tabula::perception {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The golden ratio's 64-bit fraction (SplitMix64's increment): observation k's noise seed is
/// seed + k·this, so that runs of neighbouring seeds share no cloud.
constexpr std::uint64_t kSeedStride = 0x9E3779B97F4A7C15ULL;

/// The id of the world's object that `action` (by its geometry) acts on, or "" when none.
std::string world_target(const scene::Scene& world, const sim::ActionCommand& action) {
  int o = -1;
  if (action.kind == sim::ActionKind::Grasp) {
    o = sim::grasp_target(world, action.X_WG_grasp);
  } else if (action.pull) {
    o = sim::grasp_target(world, action.X_WG_push_start);  // the object under the gripper
  } else {
    o = sim::push_contact(world, action).object;
  }
  return o < 0 ? std::string() : world.objects[static_cast<std::size_t>(o)].id;
}

}  // namespace

PerceivingExecutor::PerceivingExecutor(sim::Executor& world, PerceivingOptions options)
    : world_(world), options_(std::move(options)) {}

PerceivingExecutor::PerceivingExecutor(std::unique_ptr<sim::Executor> world,
                                       PerceivingOptions options)
    : owned_(std::move(world)), world_(*owned_), options_(std::move(options)) {}

scene::Scene PerceivingExecutor::observe() {
  const scene::Scene truth = world_.observe();
  const std::string source = "observation " + std::to_string(observations_ + 1);
  RenderOptions render_options;
  render_options.noise = options_.noise;
  render_options.seed = options_.seed + static_cast<std::uint64_t>(observations_) * kSeedStride;
  ++observations_;
  const Clock::time_point start = Clock::now();
  const PointCloud cloud = render(truth, scene_camera(truth, options_.camera), render_options);
  render_ms_ += ms_since(start);

  const Clock::time_point perceive_start = Clock::now();
  PerceiveOptions perceive_options;
  perceive_options.method = options_.method;
  const PerceivedScene perceived = perceive(cloud, perceive_options, source);
  perception_ms_ += ms_since(perceive_start);

  // The setup is known, the world state observed (the table as the setup knows it).
  const scene::SceneSetup setup = scene::setup_of(truth);
  const ObjectTracker before = tracker_;
  scene::WorldState world{truth.table, tracker_.update(perceived.scene.objects)};
  try {
    return scene::validate_and_settle(scene::compose_scene(setup, world), source);
  } catch (const scene::SceneError&) {
    // Kept models and fresh ones do not fit together: this observation's models alone (they
    // passed the same checks in perceive()), with the ids the tracker gives them.
    tracker_ = before;
    world.objects = tracker_.update(perceived.scene.objects, /*keep_models=*/false);
    return scene::validate_and_settle(scene::compose_scene(setup, world), source);
  }
}

sim::ExecutionOutcome PerceivingExecutor::execute(const sim::ActionCommand& action) {
  sim::ActionCommand in_world = action;
  in_world.by_geometry = true;
  // The world's object the action meets (sim/action_target.hpp), whose outcome the world
  // reports under its own id.
  const std::string target = world_target(world_.observe(), action);
  sim::ExecutionOutcome outcome = world_.execute(in_world);
  // The loop knows the acted-on object by its perceived id (ClearingLoop's StepRecord::failed
  // looks for action.object_id): a failure reported under the world's id is renamed.
  bool failure_reported = false;
  for (sim::ObjectOutcome& o : outcome.objects) {
    const bool failure =
        o.result == sim::ObjectResult::GraspFailed || o.result == sim::ObjectResult::Unmoved;
    if (failure && !target.empty() && o.id == target) o.id = action.object_id;
    failure_reported = failure_reported || (failure && o.id == action.object_id);
  }
  // An action that changed nothing (a grasp closing on nothing, a push that met nothing or
  // could not move what it met) is a failed action of the perceived object, as a physical
  // executor reports it: the loop replans without it at this geometry instead of stopping.
  if (!outcome.changed && !failure_reported) {
    outcome.objects.push_back({action.object_id,
                               action.kind == sim::ActionKind::Grasp
                                   ? sim::ObjectResult::GraspFailed
                                   : sim::ObjectResult::Unmoved,
                               0, 0});
  }
  if (action.kind == sim::ActionKind::Grasp) {
    const bool took = std::any_of(outcome.objects.begin(), outcome.objects.end(),
                                  [](const sim::ObjectOutcome& o) {
                                    return o.result == sim::ObjectResult::Removed;
                                  });
    if (took || (outcome.changed && outcome.objects.empty())) tracker_.removed(action.object_id);
  } else if (outcome.changed) {
    tracker_.pushed(action.object_id, action.push_direction_W.normalized() * action.push_length);
  }
  return outcome;
}

}  // namespace tabula::perception

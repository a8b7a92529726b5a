#include "tabula/perception/perceiving_executor.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "tabula/perception/perceive.hpp"
#include "tabula/scene/world_state.hpp"

namespace tabula::perception {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The golden ratio's 64-bit fraction (SplitMix64's increment): observation k's noise seed is
/// seed + k·this, so that runs of neighbouring seeds share no cloud.
constexpr std::uint64_t kSeedStride = 0x9E3779B97F4A7C15ULL;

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
  const sim::ExecutionOutcome outcome = world_.execute(in_world);
  if (action.kind == sim::ActionKind::Grasp) {
    const bool took = std::any_of(outcome.objects.begin(), outcome.objects.end(),
                                  [](const sim::ObjectOutcome& o) {
                                    return o.result == sim::ObjectResult::Removed;
                                  });
    if (took || (outcome.changed && outcome.objects.empty())) tracker_.removed(action.object_id);
  } else {
    tracker_.pushed(action.object_id, action.push_direction_W.normalized() * action.push_length);
  }
  return outcome;
}

}  // namespace tabula::perception

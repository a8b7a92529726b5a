// The options of the closed loop that `tabula clear` and `tabula bench clear` share (--sim,
// --push-noise, --max-steps, --budget-ms, --no-ik, and the action model: action_options.hpp),
// registered in one place so that both commands offer the same ones with the same words,
// limits and defaults.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "action_options.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::cli {

struct ClearingArguments {
  std::string sim = "kinematic";  ///< the executor
  double push_noise = 0;          ///< relative σ, in [0, 1]
  int max_steps = 0;              ///< 0: the loop's default (4 × objects + 10)
  double budget_ms = 200;         ///< planning time per decision
  /// The budget of the decisions after one that ran out of it, as a fraction of budget_ms.
  double budget_after_timeout = 0.25;
  bool no_ik = false;
  ActionArguments actions;  ///< --actions, --push-directions, --grasp-poses
  /// --perceive: plan on what the virtual camera sees of the executor's world
  /// (perception/perceiving_executor.hpp), with --noise kinect|none.
  bool perceive = false;
  std::string noise = "kinect";
};

/// The executor of `args` on `world`: --sim's, seen through the camera with --perceive (the
/// scene's camera, or the default one; noise seeded with `perception_seed`). Throws as
/// sim::make_executor does.
std::unique_ptr<sim::Executor> make_loop_executor(const ClearingArguments& args,
                                                  const scene::Scene& world,
                                                  const std::optional<scene::SceneCamera>& camera,
                                                  const sim::KinematicOptions& kinematic,
                                                  std::uint64_t perception_seed);

/// Adds the shared options to `command`, writing into `args` (which must outlive the parse).
/// `after_push_noise`, if given, is called right after --push-noise is added, with its option,
/// so that a command can add options that go with it (clear's --seed `needs` it) at that place
/// of its --help.
void add_clearing_options(
    CLI::App& command, ClearingArguments& args,
    const std::function<void(CLI::Option* push_noise)>& after_push_noise = {});

/// What is wrong with a combination of the options (one line, naming the option), or empty:
/// --push-noise or --pulls on with a physical executor (--sim other than kinematic). Commands print it
/// prefixed with their name and exit kUsageError.
std::string clearing_arguments_problem(const ClearingArguments& args);

/// The loop's options for `args` (max steps, the decision budget, reachability checks, the
/// action model; pulls off with a physical executor unless --pulls says otherwise).
clearing::ClearingOptions clearing_options(const ClearingArguments& args);

}  // namespace tabula::cli

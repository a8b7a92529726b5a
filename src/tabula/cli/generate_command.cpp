// `tabula generate`: random cluttered scenes (deterministic for a seed).
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "reachable_region.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {
namespace {

/// Beyond these a value is a typing mistake: placing objects is quadratic in their number, and
/// a spread beyond a few metres leaves any table.
constexpr std::uint64_t kMaxGeneratedObjects = 100000;
constexpr double kMaxSpread_m = 10.0;

struct GenerateArguments {
  scene::GenerateOptions options;
  std::string region = "reachable";
  std::string output;
};

int run_generate(const GenerateArguments& args) {
  scene::Scene scene;
  try {
    scene = scene::generate_scene(args.region == "reachable"
                                      ? reachable_generate_options(args.options)
                                      : args.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "tabula generate: " << e.what() << "\n";
    return kUsageError;
  }
  const std::string text = scene::write_scene(scene);
  if (args.output.empty()) {
    std::cout << text;
    return kSolved;
  }
  try {
    common::write_file(args.output, text);
  } catch (const common::OutputError& e) {
    std::cerr << "tabula generate: " << e.what() << "\n";
    return kOutputError;
  }
  return kSolved;
}

}  // namespace

void register_generate_command(CLI::App& app, SelectedCommand& selected) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* sub = app.add_subcommand(
      "generate",
      "Write a random cluttered tabletop scene (boxes and cylinders, each graspable by the\n"
      "default gripper, no interpenetration, stacked objects supported) as a scene file.\n"
      "The same options give the same scene.");
  sub->add_option("--objects", args->options.objects,
                  "number of objects, at most " + std::to_string(kMaxGeneratedObjects))
      ->check(integer_in(1, kMaxGeneratedObjects))
      ->capture_default_str();
  sub->add_option("--seed", args->options.seed, "random seed, an integer in [0, 2^64 - 1]")
      ->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  sub->add_option("--spread", args->options.spread,
                  "half side of the square around the table centre (--region reachable: the "
                  "reachable region's centre) where objects are placed, m "
                  "(default: 0.06 * sqrt(objects), at least 0.15)")
      ->check(finite_positive(kMaxSpread_m, "m"));
  sub->add_option("--stack-prob", args->options.stack_probability,
                  "probability that an object is placed on top of another")
      ->check(finite_in(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--region", args->region,
                  "where objects go: reachable (only where the arm reaches a top-down grasp, from "
                  "the reachability map cached in ~/.cache/tabula) or table (anywhere on the "
                  "table, as before)")
      ->check(CLI::IsMember({"reachable", "table"}))
      ->capture_default_str();
  sub->add_option("-o,--output", args->output, "scene file to write (default: stdout)");
  sub->callback([args, &selected] {
    selected = {"generate", [args] { return run_generate(*args); }};
  });
}

}  // namespace tabula::cli

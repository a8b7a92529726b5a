// `tabula generate`: random cluttered scenes (deterministic for a seed).
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "finish.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {
namespace {

struct GenerateArguments {
  scene::GenerateOptions options;
  std::string output;
};

int run_generate(const GenerateArguments& args) {
  scene::Scene scene;
  try {
    scene = scene::generate_scene(args.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "tabula generate: " << e.what() << "\n";
    return kUsageError;
  }
  const std::string text = scene::write_scene(scene);
  if (args.output.empty()) {
    std::cout << text;
    return finish_command("generate", kSolved);
  }
  try {
    common::write_file(args.output, text);
  } catch (const common::OutputError& e) {
    std::cerr << "tabula generate: " << e.what() << "\n";
    return kOutputError;
  }
  return finish_command("generate", kSolved);
}

}  // namespace

void register_generate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* sub = app.add_subcommand(
      "generate",
      "Write a random cluttered tabletop scene (boxes and cylinders, each graspable by the\n"
      "default gripper, no interpenetration, stacked objects supported) as a scene file.\n"
      "The same options give the same scene.");
  sub->add_option("--objects", args->options.objects, "number of objects")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  sub->add_option("--spread", args->options.spread,
                  "half side of the square around the table centre where objects are placed, m "
                  "(default: 0.06 * sqrt(objects), at least 0.15)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--stack-prob", args->options.stack_probability,
                  "probability that an object is placed on top of another")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("-o,--output", args->output, "scene file to write (default: stdout)");
  sub->callback([args, &exit_code] { exit_code = run_generate(*args); });
}

}  // namespace tabula::cli

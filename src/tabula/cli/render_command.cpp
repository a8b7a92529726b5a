// `tabula render SCENE -o cloud.pcd`: the virtual depth camera (perception/depth_camera.hpp).
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/perception/depth_camera.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {
namespace {

struct RenderArguments {
  std::string scene_file;
  std::string output;
  std::uint64_t seed = 0;
  perception::NoiseModel noise = perception::NoiseModel::Kinect;
};

int run_render(const RenderArguments& args) {
  scene::Scene scene;
  std::optional<scene::SceneCamera> camera;
  try {
    scene = scene::read_scene_file(args.scene_file);
    camera = scene::read_scene_camera(args.scene_file);
  } catch (const scene::SceneError& e) {
    std::cerr << "tabula render: " << e.what() << "\n";
    return kInputError;
  }
  perception::RenderOptions options;
  options.noise = args.noise;
  options.seed = args.seed;
  const auto t = std::chrono::steady_clock::now();
  const perception::PointCloud cloud =
      perception::render(scene, perception::scene_camera(scene, camera), options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  try {
    perception::write_pcd(args.output, cloud, common::InputFiles{args.scene_file});
  } catch (const common::OutputError& e) {
    std::cerr << "tabula render: " << e.what() << "\n";
    return kOutputError;
  }
  std::cout << "rendered " << args.scene_file << ": " << cloud.width << "x" << cloud.height << ", "
            << perception::count_valid(cloud) << " valid points, " << readable(ms) << " ms -> "
            << args.output << "\n";
  return kSolved;
}

}  // namespace

void register_render_command(CLI::App& app, SelectedCommand& selected) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Write the organized point cloud a Kinect-like depth camera sees of a scene (binary PCD,\n"
      "points in the camera's optical frame, the camera pose in VIEWPOINT, label 1 table and\n"
      "2... per object). The camera is the scene file's \"camera\" field, else the default: on\n"
      "the robot's side, 0.6 m above the table, 35 degrees down. Exit codes: 0 written, 30 bad\n"
      "command line, 31 bad scene file, 33 cannot write the output.");
  sub->add_option("scene", args->scene_file, "scene file (JSON, format tabula-scene/1)")->required();
  sub->add_option("-o,--output", args->output, "cloud file to write (PCD)")->required();
  sub->add_option("--seed", args->seed, "noise seed, an integer in [0, 2^64 - 1]")
      ->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  const std::map<std::string, perception::NoiseModel> noises{
      {"kinect", perception::NoiseModel::Kinect}, {"none", perception::NoiseModel::None}};
  sub->add_option("--noise", args->noise,
                  "depth noise: kinect (Nguyen et al. 2012 axial noise, 1/8 px disparity steps) "
                  "or none")
      ->transform(CLI::CheckedTransformer(noises, CLI::ignore_case))
      ->default_str("kinect");
  sub->callback([args, &selected] {
    selected = {"render", [args] { return run_render(*args); }};
  });
}

}  // namespace tabula::cli

// `tabula perceive CLOUD`: the scene perception finds in a point cloud (perception/perceive.hpp).
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "json_values.hpp"
#include "perceived_input.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/perception/perceive.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {
namespace {

struct PerceiveArguments {
  std::string cloud_file;
  std::string setup_file;
  std::string output;
  std::string segments_out;
  bool json = false;
  perception::SegmentationMethod method = perception::SegmentationMethod::Euclidean;
};

int run_perceive(const PerceiveArguments& args) {
  common::InputFiles inputs{args.cloud_file};
  if (!args.setup_file.empty()) inputs.add(args.setup_file);
  PerceivedInput in;
  try {
    in = perceive_file(args.cloud_file, args.setup_file, args.method);
  } catch (const perception::CloudError& e) {
    std::cerr << "tabula perceive: " << e.what() << "\n";
    return kInputError;
  } catch (const scene::SceneError& e) {
    std::cerr << "tabula perceive: " << e.what() << "\n";
    return kInputError;
  }
  const perception::PerceivedScene& p = in.perceived;
  const std::string scene_text = scene::write_scene(p.scene);
  try {
    common::StagedOutputs outputs(inputs);
    if (!args.output.empty()) outputs.add_file(args.output, scene_text);
    if (!args.segments_out.empty()) {
      outputs.add_file(args.segments_out,
                       perception::pcd_text(perception::labelled_cloud(in.cloud, p.segmentation)));
    }
    outputs.commit();
  } catch (const common::OutputError& e) {
    std::cerr << "tabula perceive: " << e.what() << "\n";
    return kOutputError;
  }
  const perception::Segmentation& seg = p.segmentation;
  if (args.json) {
    nlohmann::json j;
    j["format"] = "tabula-perception/1";
    j["cloud"] = args.cloud_file;
    j["frame"] = p.frame_source;
    j["X_WC"] = pose_json(p.X_WC);
    j["plane_C"] = {seg.normal_C.x(), seg.normal_C.y(), seg.normal_C.z(), seg.offset};
    nlohmann::json objects = nlohmann::json::array();
    for (const scene::SceneObject& o : p.scene.objects) {
      objects.push_back({{"id", o.id}, {"pose", pose_json(o.X_WO)},
                         {"vertices", o.shape.vertices_O.size()}});
    }
    j["objects"] = objects;
    j["timings_ms"] = {{"read", in.read_ms}, {"plane", seg.plane_ms},
                       {"segmentation", seg.segmentation_ms}, {"models", p.model_ms}};
    if (args.output.empty()) j["scene"] = nlohmann::json::parse(scene_text);
    std::cout << json_text(j) << "\n";
    return kSolved;
  }
  if (args.output.empty()) {
    std::cout << scene_text;
    return kSolved;
  }
  std::cout << std::fixed << std::setprecision(3) << "perceived " << args.cloud_file << ": "
            << p.scene.objects.size() << " objects (world frame from the " << p.frame_source
            << ")\n";
  for (const scene::SceneObject& o : p.scene.objects) {
    const geometry::Vec3 c = o.X_WO.translation();
    std::cout << "  " << o.id << " at (" << c.x() << ", " << c.y() << ", " << c.z() << ")\n";
  }
  std::cout << std::setprecision(1) << "time: read " << in.read_ms << " ms, plane " << seg.plane_ms
            << " ms, segmentation " << seg.segmentation_ms << " ms, models " << p.model_ms
            << " ms\n";
  return kSolved;
}

}  // namespace

void add_segmentation_option(CLI::App* sub, perception::SegmentationMethod& method) {
  const std::map<std::string, perception::SegmentationMethod> methods{
      {"euclidean", perception::SegmentationMethod::Euclidean},
      {"lccp", perception::SegmentationMethod::Lccp}};
  sub->add_option("--segmentation", method,
                  "euclidean (fast, the default) or lccp (supervoxels + LCCP, as the paper)")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case))
      ->default_str("euclidean");
}

void register_perceive_command(CLI::App& app, SelectedCommand& selected) {
  auto args = std::make_shared<PerceiveArguments>();
  CLI::App* sub = app.add_subcommand(
      "perceive",
      "Find the table and the objects in a depth camera's point cloud (PCD or PLY, in the\n"
      "camera's optical frame) and write them as a scene file (stdout by default). The world\n"
      "frame is the setup file's camera pose, else the cloud's VIEWPOINT, else the table plane.\n"
      "Exit codes: 0 done, 30 bad command line, 31 bad cloud or setup file (no table plane\n"
      "included), 33 cannot write an output.");
  sub->add_option("cloud", args->cloud_file, "point cloud (.pcd or .ply)")->required();
  sub->add_option("--setup", args->setup_file,
                  "setup file (JSON, format tabula-setup/1: camera pose, robot, gripper, planning)");
  sub->add_option("-o,--output", args->output, "scene file to write");
  sub->add_option("--segments-out", args->segments_out,
                  "write the cloud with a label per point (0 none, 1 table, 2... objects) as PCD");
  sub->add_flag("--json", args->json, "print the perception result as JSON");
  add_segmentation_option(sub, args->method);
  sub->callback([args, &selected] {
    selected = {"perceive", [args] { return run_perceive(*args); }};
  });
}

}  // namespace tabula::cli

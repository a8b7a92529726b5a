// Reading a cloud and perceiving it, for the commands that accept a cloud where they accept a
// scene (`tabula perceive`, `tabula plan CLOUD`).
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <string>

#include "tabula/perception/perceive.hpp"

namespace tabula::cli {

struct PerceivedInput {
  perception::PointCloud cloud;
  perception::PerceivedScene perceived;
  double read_ms = 0;
};

/// Reads the cloud (and the setup file, when not empty) and perceives the scene. Throws
/// perception::CloudError and scene::SceneError (exit 31).
inline PerceivedInput perceive_file(const std::string& cloud_file, const std::string& setup_file,
                                    perception::SegmentationMethod method) {
  PerceivedInput in;
  perception::PerceiveOptions options;
  options.method = method;
  if (!setup_file.empty()) options.setup = perception::read_setup_file(setup_file);
  const auto t = std::chrono::steady_clock::now();
  in.cloud = perception::read_cloud(cloud_file);
  in.read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  in.perceived = perception::perceive(in.cloud, options, cloud_file);
  return in;
}

/// `--segmentation euclidean|lccp` on a command.
void add_segmentation_option(CLI::App* sub, perception::SegmentationMethod& method);

}  // namespace tabula::cli

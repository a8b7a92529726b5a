// tabula::perception — the PCL half of the stage, a module (tabula-pcl.so) loaded on first use.
//
// Why a module: PCL's libraries (with VTK, which pcl_io pulls in) cost a program ~100 ms of
// loading and symbol binding at start-up, which every command paid, `tabula plan scene.json`
// included, although only clouds need them. The four functions below are all the stage takes
// from PCL; the rest of perception (and every public header) uses our own types. The module
// links PCL and nothing of tabula's (it is built with -Wl,--no-undefined), so it cannot see two
// copies of our state. Internal to the perception stage.
//
// Where it is looked for (pcl_module.cpp): the file named by the environment variable
// TABULA_PCL_MODULE when set (a program of yours linking the installed library, with the
// module elsewhere than the configured prefix), else beside the running program, then in
// <libexec>/tabula/ relative to the program's directory (the installed layout, which the build
// tree mirrors: build/bin/* and build/libexec/tabula/), then in the configured install prefix.
// A candidate that does not load, or is another version, is passed over for the next.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception::pcl_module {

/// RANSAC on a plane (PCL's SACSegmentation, fixed seed: the same points give the same plane).
struct PlaneRequest {
  double distance_threshold_m = 0;
  int max_iterations = 0;
  /// When set, only planes whose normal is within max_tilt_rad of this axis (camera frame).
  std::optional<Eigen::Vector3f> axis;
  double max_tilt_rad = 0;
};

/// n·p + d = 0 as PCL gives it (n not necessarily unit), or nothing when no plane was found.
using PlaneCoefficients = std::optional<std::array<double, 4>>;

/// Index sets, each sorted, the sets ordered by their first index.
using Segments = std::vector<std::vector<std::size_t>>;

/// The module's entry points. Any change to them or to a type they pass raises kAbiVersion;
/// the sizes of the types passed are checked too, against a module built from other headers.
struct Functions {
  int abi_version;
  std::size_t point_cloud_bytes;    ///< sizeof(PointCloud) in the module
  std::size_t plane_request_bytes;  ///< sizeof(PlaneRequest)
  /// read_cloud (point_cloud.hpp): throws CloudError.
  PointCloud (*read_cloud)(const std::filesystem::path& path);
  PlaneCoefficients (*fit_plane)(const std::vector<Eigen::Vector3f>& points,
                                 const PlaneRequest& request);
  /// Euclidean clusters (k-d tree) linking points closer than tolerance_m: indices into points.
  Segments (*euclidean_clusters)(const std::vector<Eigen::Vector3f>& points, double tolerance_m);
  /// Supervoxels + LCCP on cloud.points[candidates] (segmentation.hpp gives the parameters):
  /// indices into cloud.points.
  Segments (*lccp_segments)(const PointCloud& cloud, const std::vector<std::size_t>& candidates);
};

inline constexpr int kAbiVersion = 1;
/// The symbol the module exports (extern "C"): const Functions* tabula_pcl_module().
inline constexpr const char* kEntryPoint = "tabula_pcl_module";

/// The module's functions, loading it on the first call (thread-safe). Throws PclModuleError
/// (point_cloud.hpp) naming the paths tried when it cannot be loaded.
const Functions& functions();

/// Whether the module is loaded in this process (for tests; does not load it).
bool loaded();

/// The file's extension, lower-cased (".pcd", ".ply", …): is_cloud_file and the module's reader.
inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace tabula::perception::pcl_module

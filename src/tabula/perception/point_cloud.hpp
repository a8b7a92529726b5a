// tabula::perception — point clouds as tabula sees them: our own small type (no PCL in any
// public header), read from PCD and PLY files (with PCL, in the PCL module: pcl/cloud_io.cpp)
// and written as PCD.
//
// Frames: the points are in the camera's optical frame C (x right, y down, z forward, metres),
// as OpenNI/Kinect drivers write them. X_WC is the sensor pose from the PCD's VIEWPOINT field
// (identity when the file has none or says "0 0 0 1 0 0 0", i.e. the pose is unknown):
// `tabula render` writes the camera's world pose there.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabula/common/output_file.hpp"
#include "tabula/geometry/pose.hpp"

namespace tabula::perception {

/// A cloud that cannot be used: unreadable, malformed, without x y z, empty, or with no valid
/// point. what() is one line naming the file ("cloud.pcd: no valid point (all 307200 are NaN)").
/// The CLI maps it to exit 31 (bad input file).
/// Visible from the PCL module too (built with hidden visibility), which throws it: one
/// typeinfo, so that a catch in the program matches under any C++ runtime.
class __attribute__((visibility("default"))) CloudError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reading or segmenting a cloud needs tabula's PCL module (tabula-pcl.so, loaded on first use):
/// thrown when it is missing or cannot be loaded, an incomplete installation. what() names the
/// paths tried. The CLI maps it to exit 35, as it does a missing full program.
class __attribute__((visibility("default"))) PclModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PointCloud {
  /// Organized clouds have height > 1 and points stored row-major (index = v * width + u);
  /// unorganized ones have height 1 and width = the number of points.
  int width = 0;
  int height = 1;
  /// x y z in the optical frame, metres; invalid points (no return) are NaN in all three.
  std::vector<Eigen::Vector3f> points;
  /// Optional colour, one per point or empty: 0xRRGGBB (alpha dropped).
  std::vector<std::uint32_t> rgb;
  /// Optional label, one per point or empty (PCD field "label").
  std::vector<std::uint32_t> label;
  /// The sensor pose (VIEWPOINT); identity when unknown.
  geometry::Pose X_WC = geometry::Pose::Identity();

  bool organized() const { return height > 1; }
  std::size_t size() const { return points.size(); }
  /// Whether the file gave a sensor pose (VIEWPOINT other than the identity).
  bool has_pose() const;
};

/// True when a point has finite x, y and z.
inline bool is_valid(const Eigen::Vector3f& p) { return p.allFinite(); }

/// The number of valid points.
std::size_t count_valid(const PointCloud& cloud);

/// Whether `path` names a cloud file by its extension (.pcd or .ply, any case).
bool is_cloud_file(const std::filesystem::path& path);

/// Reads a PCD (ascii, binary, binary_compressed) or PLY file (by extension). x y z may be
/// float or double; rgb (packed float or uint32), rgba (uint32) and label are read when present.
/// Throws CloudError: a missing or unreadable file (the OS's reason), a malformed file (PCL's
/// verdict), no x/y/z fields, no points, or no valid (finite) point.
PointCloud read_cloud(const std::filesystem::path& path);

/// The cloud as a binary PCD file (VERSION 0.7, fields x y z [rgba] [label], VIEWPOINT = X_WC).
std::string pcd_text(const PointCloud& cloud);

/// Writes pcd_text(cloud) atomically (common::write_file). Throws common::OutputError.
void write_pcd(const std::filesystem::path& path, const PointCloud& cloud,
               const common::InputFiles& inputs = {});

}  // namespace tabula::perception

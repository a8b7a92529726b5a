// Our cloud type and its PCD writer (no PCL: a binary PCD is a text header and the raw floats);
// reading goes through the PCL module (pcl_module.hpp, pcl/cloud_io.cpp).
#include <Eigen/Geometry>
#include <cstring>
#include <sstream>

#include "tabula/perception/pcl_module.hpp"
#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {

namespace {
/// A VIEWPOINT closer than this to the identity (metres, and quaternion components) is "none".
constexpr double kIdentityTolerance = 1e-9;
}  // namespace

bool PointCloud::has_pose() const {
  return (X_WC.matrix() - geometry::Pose::Identity().matrix()).cwiseAbs().maxCoeff() >
         kIdentityTolerance;
}

std::size_t count_valid(const PointCloud& cloud) {
  std::size_t n = 0;
  for (const Eigen::Vector3f& p : cloud.points) n += is_valid(p) ? 1 : 0;
  return n;
}

bool is_cloud_file(const std::filesystem::path& path) {
  const std::string ext = pcl_module::lower_extension(path);
  return ext == ".pcd" || ext == ".ply";
}

PointCloud read_cloud(const std::filesystem::path& path) {
  return pcl_module::functions().read_cloud(path);
}

std::string pcd_text(const PointCloud& cloud) {
  const bool rgb = !cloud.rgb.empty();
  const bool label = !cloud.label.empty();
  const Eigen::Quaterniond q(cloud.X_WC.linear());
  const Eigen::Vector3d t = cloud.X_WC.translation();
  std::ostringstream header;
  header.precision(9);
  header << "# .PCD v0.7 - Point Cloud Data file format (written by tabula)\n"
         << "VERSION 0.7\n"
         << "FIELDS x y z" << (rgb ? " rgba" : "") << (label ? " label" : "") << "\n"
         << "SIZE 4 4 4" << (rgb ? " 4" : "") << (label ? " 4" : "") << "\n"
         << "TYPE F F F" << (rgb ? " U" : "") << (label ? " U" : "") << "\n"
         << "COUNT 1 1 1" << (rgb ? " 1" : "") << (label ? " 1" : "") << "\n"
         << "WIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\n"
         << "VIEWPOINT " << t.x() << " " << t.y() << " " << t.z() << " " << q.w() << " " << q.x()
         << " " << q.y() << " " << q.z() << "\n"
         << "POINTS " << cloud.points.size() << "\nDATA binary\n";
  std::string text = header.str();
  const std::size_t step = 12 + (rgb ? 4 : 0) + (label ? 4 : 0);
  const std::size_t start = text.size();
  text.resize(start + step * cloud.points.size());
  char* out = text.data() + start;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    std::memcpy(out, cloud.points[i].data(), 12);
    out += 12;
    if (rgb) {
      const std::uint32_t c = cloud.rgb[i] | 0xFF000000u;  // opaque, as OpenNI writes valid points
      std::memcpy(out, &c, 4);
      out += 4;
    }
    if (label) {
      std::memcpy(out, &cloud.label[i], 4);
      out += 4;
    }
  }
  return text;
}

void write_pcd(const std::filesystem::path& path, const PointCloud& cloud,
               const common::InputFiles& inputs) {
  common::write_file(path, pcd_text(cloud), inputs);
}

}  // namespace tabula::perception

// The PCL module (perception/pcl_module.hpp): loaded on the first cloud read or segmentation,
// not before, and its functions do what segmentation.cpp relies on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "tabula/perception/pcl_module.hpp"
#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {
namespace {

namespace fs = std::filesystem;

// One test: the module is loaded once per process, so "not yet" can only be seen first.
TEST(PclModule, IsLoadedByTheFirstReadAndNotBefore) {
  EXPECT_FALSE(pcl_module::loaded());
  PointCloud cloud;
  cloud.width = 2;
  cloud.points = {Eigen::Vector3f(0.1f, 0.2f, 0.9f), Eigen::Vector3f(-0.5f, 0.0f, 1.25f)};
  const fs::path path =
      fs::temp_directory_path() / ("tabula_pcl_module_" + std::to_string(::getpid()) + ".pcd");
  write_pcd(path, cloud);  // our own writer: no PCL
  EXPECT_TRUE(is_cloud_file(path));
  EXPECT_FALSE(pcl_module::loaded());

  const PointCloud read = read_cloud(path);
  fs::remove(path);
  EXPECT_TRUE(pcl_module::loaded());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read.points[1], cloud.points[1]);
  EXPECT_EQ(pcl_module::functions().abi_version, pcl_module::kAbiVersion);

  // RANSAC finds z = 1 among points of that plane and a few off it; the axis rule refuses it
  // when the required normal is horizontal.
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) points.emplace_back(0.01f * i, 0.01f * j, 1.0f);
  }
  points.emplace_back(0.05f, 0.05f, 0.8f);
  pcl_module::PlaneRequest request;
  request.distance_threshold_m = 0.005;
  request.max_iterations = 100;
  const pcl_module::PlaneCoefficients plane = pcl_module::functions().fit_plane(points, request);
  ASSERT_TRUE(plane.has_value());
  const double norm = std::hypot((*plane)[0], (*plane)[1], (*plane)[2]);
  EXPECT_NEAR(std::abs((*plane)[2]) / norm, 1.0, 1e-6);
  EXPECT_NEAR(std::abs((*plane)[3]) / norm, 1.0, 1e-6);
  points.pop_back();  // the grid alone: no plane of it is within 0.1 rad of vertical
  request.axis = Eigen::Vector3f::UnitX();
  request.max_tilt_rad = 0.1;
  EXPECT_FALSE(pcl_module::functions().fit_plane(points, request).has_value());

  // Two groups 10 cm apart with a 2 cm tolerance: two clusters, by first index.
  const std::vector<Eigen::Vector3f> groups = {
      Eigen::Vector3f(0.10f, 0, 1), Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.11f, 0, 1),
      Eigen::Vector3f(0.01f, 0, 1)};
  const pcl_module::Segments clusters = pcl_module::functions().euclidean_clusters(groups, 0.02);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(clusters[1], (std::vector<std::size_t>{1, 3}));
}

}  // namespace
}  // namespace tabula::perception

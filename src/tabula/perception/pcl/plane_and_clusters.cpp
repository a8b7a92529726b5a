// RANSAC on the table plane and Euclidean clusters through a k-d tree, with PCL: the two PCL
// calls of segmentation.cpp, which prepares their points and uses what they find. Part of the
// PCL module (pcl_module.hpp).
#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <limits>

#include "tabula/perception/pcl/implementations.hpp"

namespace tabula::perception::pcl_module {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
  pc->reserve(points.size());
  for (const Eigen::Vector3f& p : points) pc->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return pc;
}

}  // namespace

PlaneCoefficients fit_plane(const std::vector<Eigen::Vector3f>& points,
                            const PlaneRequest& request) {
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(false);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(request.distance_threshold_m);
  sac.setMaxIterations(request.max_iterations);
  sac.setInputCloud(to_pcl(points));
  if (request.axis) {
    sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    sac.setAxis(*request.axis);
    sac.setEpsAngle(request.max_tilt_rad);
  } else {
    sac.setModelType(pcl::SACMODEL_PLANE);
  }
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3 || coefficients.values.size() != 4) return std::nullopt;
  return std::array<double, 4>{coefficients.values[0], coefficients.values[1],
                               coefficients.values[2], coefficients.values[3]};
}

Segments euclidean_clusters(const std::vector<Eigen::Vector3f>& points, double tolerance_m) {
  Segments clusters;
  if (points.empty()) return clusters;
  const pcl::PointCloud<pcl::PointXYZ>::Ptr pc = to_pcl(points);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(pc);
  std::vector<pcl::PointIndices> found;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance_m);
  ec.setMinClusterSize(1);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(pc);
  ec.extract(found);
  for (const pcl::PointIndices& c : found) {
    std::vector<std::size_t> cluster(c.indices.begin(), c.indices.end());
    std::sort(cluster.begin(), cluster.end());
    clusters.push_back(std::move(cluster));
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return clusters;
}

}  // namespace tabula::perception::pcl_module

// Supervoxels + LCCP (PCL), with the original system's parameters. Its own translation unit:
// these PCL headers are the heaviest of the stage. Part of the PCL module (pcl_module.hpp).

#include <pcl/point_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <algorithm>
#include <map>

#include "tabula/perception/pcl/implementations.hpp"

namespace tabula::perception::pcl_module {
namespace {

// The original implementation's parameters (../shared/original-implementation.md, Perception).
constexpr float kVoxelResolution_m = 0.005f;
constexpr float kSeedResolution_m = 0.02f;
constexpr float kColourImportance = 0.0f;
constexpr float kSpatialImportance = 1.0f;
constexpr float kNormalImportance = 4.0f;
constexpr float kConcavityTolerance_deg = 15.0f;
constexpr float kSmoothnessThreshold = 0.1f;
constexpr bool kSanityCheck = true;
constexpr std::uint32_t kExtendedConvexityK = 0;  // LCCP's default: plain convexity

using Point = pcl::PointXYZRGBA;

}  // namespace

Segments lccp_segments(const PointCloud& cloud, const std::vector<std::size_t>& candidates) {
  Segments segments;
  if (candidates.empty()) return segments;
  pcl::PointCloud<Point>::Ptr pc(new pcl::PointCloud<Point>);
  pc->reserve(candidates.size());
  for (std::size_t i : candidates) {
    Point p;
    p.x = cloud.points[i].x();
    p.y = cloud.points[i].y();
    p.z = cloud.points[i].z();
    p.rgba = cloud.rgb.empty() ? 0xFF808080u : (cloud.rgb[i] | 0xFF000000u);
    pc->push_back(p);
  }
  pcl::SupervoxelClustering<Point> super(kVoxelResolution_m, kSeedResolution_m);
  super.setInputCloud(pc);
  super.setColorImportance(kColourImportance);
  super.setSpatialImportance(kSpatialImportance);
  super.setNormalImportance(kNormalImportance);
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> supervoxels;
  super.extract(supervoxels);
  if (supervoxels.empty()) return segments;
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  super.getSupervoxelAdjacency(adjacency);

  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(kConcavityTolerance_deg);
  lccp.setSanityCheck(kSanityCheck);
  lccp.setSmoothnessCheck(true, kVoxelResolution_m, kSeedResolution_m, kSmoothnessThreshold);
  lccp.setKFactor(kExtendedConvexityK);
  lccp.setInputSupervoxels(supervoxels, adjacency);
  lccp.segment();
  pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = super.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  if (labelled->size() != candidates.size()) return segments;  // PCL's contract; never seen

  std::map<std::uint32_t, std::vector<std::size_t>> by_label;
  for (std::size_t j = 0; j < labelled->size(); ++j) {
    const std::uint32_t l = (*labelled)[j].label;
    if (l != 0) by_label[l].push_back(candidates[j]);
  }
  for (auto& [label, points] : by_label) segments.push_back(std::move(points));
  std::sort(segments.begin(), segments.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return segments;
}

}  // namespace tabula::perception::pcl_module

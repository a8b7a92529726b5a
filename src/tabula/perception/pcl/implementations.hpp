// The PCL module's functions (pcl_module.hpp documents them), each in the .cpp that needs its
// PCL headers; entry.cpp hands them out. Internal to the module.
#pragma once
#include "tabula/perception/pcl_module.hpp"

namespace tabula::perception::pcl_module {

// cloud_io.cpp
PointCloud read_cloud(const std::filesystem::path& path);
// plane_and_clusters.cpp
PlaneCoefficients fit_plane(const std::vector<Eigen::Vector3f>& points,
                            const PlaneRequest& request);
Segments euclidean_clusters(const std::vector<Eigen::Vector3f>& points, double tolerance_m);
// lccp.cpp
Segments lccp_segments(const PointCloud& cloud, const std::vector<std::size_t>& candidates);

}  // namespace tabula::perception::pcl_module

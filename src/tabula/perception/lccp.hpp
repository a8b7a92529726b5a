// tabula::perception — supervoxels + LCCP (PCL) on the candidate points of a tabletop cloud,
// with the original system's parameters (segmentation.hpp). Internal to the perception stage.
#pragma once

#include <cstddef>
#include <vector>

#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {

/// Segments of the candidates (indices into cloud.points), each sorted, ordered by first index.
std::vector<std::vector<std::size_t>> lccp_segments(const PointCloud& cloud,
                                                    const std::vector<std::size_t>& candidates);

}  // namespace tabula::perception

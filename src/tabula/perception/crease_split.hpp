// tabula::perception — splitting Euclidean clusters of an organized cloud along concave creases
// (touching objects and stacks, which Euclidean clustering joins). Internal to the stage.
//
// A surface is seen from the camera; where two objects meet (a box on another's top, a taller
// box beside a lower one) the visible surface folds away from the camera: a concave crease.
// One object's own visible surface is convex almost everywhere. So, per pixel of a cluster:
//   1. the point smoothed over its (2·kSmoothRadius_px+1)² window (cluster members within
//      kSmoothDepth_m only, so depth steps stay sharp): Kinect noise σ ≈ 1.5-4 mm is reduced
//      about fivefold;
//   2. its concavity in each of 4 grid directions: with a and b the smoothed points
//      kCreaseSpan_px before and after it, the depth of the point behind the chord ab along its
//      viewing ray, over the chord's length (0 on a plane, 0.5 at a right-angled crease seen
//      square on); a crease pixel exceeds kConcaveRatio (and kMinCreaseDepth_m) in some
//      direction;
//   3. the cluster's other pixels are joined through the grid (4-neighbourhood, the clustering's
//      link tolerance); pieces of kMinPiecePoints or more are the parts, and every other pixel
//      (the crease band, small pieces) goes to the part it is nearest to through the grid.
// A cluster with fewer than two parts stays as it was. Flush touching faces (two boxes of equal
// height side by side, their fronts aligned) form no crease and stay one segment.
#pragma once

#include <cstddef>
#include <vector>

#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {

/// The clusters (sorted indices into the organized cloud's points) split along concave
/// creases, each result sorted, ordered by first index. An unorganized cloud's are returned as
/// they are. link_tolerance_m: the clustering's neighbour distance.
std::vector<std::vector<std::size_t>> split_at_creases(const PointCloud& cloud,
                                                       const std::vector<std::vector<std::size_t>>& clusters,
                                                       double link_tolerance_m);

}  // namespace tabula::perception

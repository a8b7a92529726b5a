// Table plane (RANSAC, PCL), candidates above it, Euclidean clusters (organized grid or PCL's
// k-d tree); LCCP. What needs PCL is called through the PCL module (pcl_module.hpp).
#include "tabula/perception/segmentation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/perception/crease_split.hpp"
#include "tabula/perception/pcl_module.hpp"

namespace tabula::perception {
namespace {

constexpr double kPlaneThreshold_m = 0.01;     // the original's RANSAC distance threshold
constexpr int kPlaneSubsample = 4;             // every 4th pixel: 19,200 of 307,200
constexpr std::size_t kMaxPlaneSamples = 20000;
constexpr int kRansacIterations = 300;         // a table is > 20 % of the points: ample
constexpr double kMaxTableTilt_deg = 10.0;
constexpr double kMinHeight_m = 0.012;         // above noise (σ ≈ 2-4 mm) and disparity steps
constexpr double kMaxHeight_m = 2.0;           // the original's prism height
constexpr double kClusterTolerance_m = 0.008;  // objects 1 cm apart stay apart
constexpr std::size_t kMinClusterPoints = 200;  // the original's smallest segment
constexpr std::size_t kMinPartPoints = 20;    // smaller fragments are not compared (merge_parts)
constexpr double kMergeOverlap = 0.5;
constexpr double kPartFraction = 0.15;      // a part has under 15 % of its object's points
constexpr double kFloatingHeight_m = 0.02;  // lowest point this far above the table: floating
constexpr double kPartGap_m = 0.03;         // a part is within 3 cm of the rest of its object
constexpr double kStackGap_m = 0.02;        // a piece whose lowest point is this far above
                                            // another's, over it, may stand on it (perceive.hpp)
constexpr double kSupportBand_m = 0.015;    // a support's top band: the top 1.5 cm of its points
constexpr double kFaceTolerance_m = 0.006;  // a flat top's points lie within 6 mm of the top
constexpr double kFlatFraction = 0.65;      // a box top: 0.78-0.88 on mOSD; a bottle shoulder
                                            // or carton gable: 0.52-0.53 (the milk cloud)
constexpr double kTopQuantile = 0.98;       // the top, robust to a few outliers
constexpr double kFlatTop_m = 0.015;        // a floating piece this thin is the top of a hidden
                                            // object (seen over a nearer one), not a part
constexpr double kOccluderStep_m = 0.02;    // an occluder is at least 2 cm nearer
constexpr std::uint32_t kTableLabel = 1;
constexpr std::uint32_t kFirstObjectLabel = 2;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

/// Least-squares plane through points: (normal, offset), normal the smallest principal axis.
/// Least-squares plane fit by moments, accumulated point by point (no copy of the points): the
/// sums are taken relative to `origin` (a point near the plane), so that the covariance keeps
/// its precision however far the cloud lies from the camera.
struct PlaneMoments {
  explicit PlaneMoments(const Eigen::Vector3d& o) : origin(o) {}
  void add(const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - origin;
    sum += q;
    outer += q * q.transpose();
    ++count;
  }
  /// The plane n·p + d = 0 (n unit); needs count >= 3.
  std::pair<Eigen::Vector3d, double> fit() const {
    const Eigen::Vector3d mean = sum / static_cast<double>(count);
    const Eigen::Matrix3d cov = outer - static_cast<double>(count) * mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d n = eig.eigenvectors().col(0).normalized();
    return {n, -n.dot(mean + origin)};
  }
  Eigen::Vector3d origin;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
};

bool inside_convex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  const std::size_t n = hull.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % n];
    const Eigen::Vector2d e = b - a, w = q - a;
    if (e.x() * w.y() - e.y() * w.x() < 0) return false;
  }
  return true;
}

struct UnionFind {
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::size_t> parent;
};

/// Clusters (lists of point indices) of the candidates.
std::vector<std::vector<std::size_t>> euclidean_clusters(const PointCloud& cloud,
                                                         const std::vector<std::size_t>& candidates) {
  std::vector<std::vector<std::size_t>> clusters;
  const float tol2 = static_cast<float>(kClusterTolerance_m * kClusterTolerance_m);
  if (cloud.organized()) {
    std::vector<char> is_candidate(cloud.size(), 0);
    for (std::size_t i : candidates) is_candidate[i] = 1;
    UnionFind uf(cloud.size());
    const std::size_t w = static_cast<std::size_t>(cloud.width);
    for (std::size_t i : candidates) {
      const std::size_t u = i % w;
      const std::size_t right = i + 1, down = i + w;
      if (u + 1 < w && is_candidate[right] && (cloud.points[i] - cloud.points[right]).squaredNorm() < tol2) {
        uf.unite(i, right);
      }
      if (down < cloud.size() && is_candidate[down] &&
          (cloud.points[i] - cloud.points[down]).squaredNorm() < tol2) {
        uf.unite(i, down);
      }
    }
    std::vector<int> cluster_of(cloud.size(), -1);
    for (std::size_t i : candidates) {  // in index order: clusters ordered by their first point
      const std::size_t root = uf.find(i);
      if (cluster_of[root] < 0) {
        cluster_of[root] = static_cast<int>(clusters.size());
        clusters.emplace_back();
      }
      clusters[static_cast<std::size_t>(cluster_of[root])].push_back(i);
    }
    return clusters;
  }
  std::vector<Eigen::Vector3f> points;
  points.reserve(candidates.size());
  for (std::size_t i : candidates) points.push_back(cloud.points[i]);
  clusters = pcl_module::functions().euclidean_clusters(points, kClusterTolerance_m);
  for (std::vector<std::size_t>& cluster : clusters) {  // indices into `points`: into the cloud
    for (std::size_t& j : cluster) j = candidates[j];
  }
  return clusters;
}

/// Whether some point of a is within `gap` of some point of b (bounding boxes first).
bool near_each_other(const PointCloud& cloud, const std::vector<std::size_t>& a,
                     const std::vector<std::size_t>& b, double gap) {
  auto box = [&](const std::vector<std::size_t>& c) {
    Eigen::AlignedBox3f bounds;
    for (std::size_t i : c) bounds.extend(cloud.points[i]);
    return bounds;
  };
  const Eigen::AlignedBox3f ba = box(a), bb = box(b);
  if (ba.exteriorDistance(bb) > static_cast<float>(gap)) return false;
  const float gap2 = static_cast<float>(gap * gap);
  for (std::size_t i : a) {
    if (bb.squaredExteriorDistance(cloud.points[i]) > gap2) continue;
    for (std::size_t j : b) {
      if ((cloud.points[i] - cloud.points[j]).squaredNorm() < gap2) return true;
    }
  }
  return false;
}

/// Whether a segment's bottom edge in the image is mostly hidden by nearer surfaces: then it is
/// an object seen over another (its lower part occluded), not a part of one. For each pixel of
/// the segment whose pixel below is not in it, that pixel is checked: valid, more than
/// kOccluderStep_m nearer to the camera, and not of `other` (the segment it may be part of: a
/// handle is seen over its own bottle's shoulder).
bool occluded_from_below(const PointCloud& cloud, const std::vector<std::size_t>& segment,
                         const std::vector<std::size_t>& other) {
  const std::size_t w = static_cast<std::size_t>(cloud.width);
  std::vector<std::size_t> sorted = segment;  // sorted already; kept for binary search
  std::size_t edge = 0, hidden = 0;
  for (std::size_t i : segment) {
    const std::size_t below = i + w;
    if (below >= cloud.size() || std::binary_search(sorted.begin(), sorted.end(), below)) continue;
    ++edge;
    const Eigen::Vector3f& q = cloud.points[below];
    if (is_valid(q) && q.norm() < cloud.points[i].norm() - static_cast<float>(kOccluderStep_m) &&
        !std::binary_search(other.begin(), other.end(), below)) {
      ++hidden;
    }
  }
  return edge > 0 && 2 * hidden > edge;
}

/// Whether a piece whose lowest point is at height `at` rests on the top of a segment (its
/// points' heights, sorted) — the top (the kTopQuantile height) within kSupportBand_m of `at` —
/// and whether that top is flat: at least kFlatFraction of the points of its top kSupportBand_m
/// within kFaceTolerance_m of it.
struct TopContact {
  bool resting = false;
  bool flat = false;
};
TopContact top_contact(const std::vector<double>& heights, double at) {
  TopContact contact;
  if (heights.empty()) return contact;
  const double top = heights[static_cast<std::size_t>(kTopQuantile * static_cast<double>(heights.size() - 1))];
  contact.resting = std::abs(at - top) <= kSupportBand_m;
  const auto band = std::lower_bound(heights.begin(), heights.end(), top - kSupportBand_m);
  const auto face = std::lower_bound(heights.begin(), heights.end(), top - kFaceTolerance_m);
  const double in_band = static_cast<double>(heights.end() - band);
  const double on_face = static_cast<double>(heights.end() - face);
  contact.flat = on_face >= kFlatFraction * in_band;
  return contact;
}

/// Parts of one object that the clustering split (a bottle's handle seen apart from its body
/// behind a depth step): a segment whose footprint on the table lies mostly (kMergeOverlap of
/// the smaller one's area) in another's, at overlapping heights (kMergeOverlap of the shorter
/// one's height range), joins it. Side-by-side objects have disjoint footprints; a stacked one
/// sits above its support's height range; both stay apart.
std::vector<std::vector<std::size_t>> merge_parts(const PointCloud& cloud, const Segmentation& seg,
                                                  std::vector<std::vector<std::size_t>> clusters) {
  struct Extent {
    std::vector<Eigen::Vector2d> footprint;
    double area = 0, low = 0, high = 0;
    std::vector<double> heights;  // sorted
  };
  const auto [e1, e2] = plane_basis(seg.normal_C);
  std::vector<std::size_t> big;  // the clusters worth comparing
  std::vector<Extent> extents(clusters.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    if (clusters[k].size() < kMinPartPoints) continue;
    Extent& e = extents[k];
    std::vector<Eigen::Vector2d> flat;
    e.low = 1e300;
    e.high = -1e300;
    for (std::size_t i : clusters[k]) {
      const Eigen::Vector3d p = cloud.points[i].cast<double>();
      flat.emplace_back(e1.dot(p), e2.dot(p));
      const double h = seg.height(cloud.points[i]);
      e.low = std::min(e.low, h);
      e.high = std::max(e.high, h);
      e.heights.push_back(h);
    }
    std::sort(e.heights.begin(), e.heights.end());
    e.footprint = geometry::convex_hull_2d(flat);
    if (e.footprint.size() < 3) continue;
    e.area = geometry::polygon_area(e.footprint);
    big.push_back(k);
  }
  UnionFind uf(clusters.size());
  std::vector<char> joined_as_part(clusters.size(), 0);
  for (std::size_t a = 0; a < big.size(); ++a) {
    for (std::size_t b = a + 1; b < big.size(); ++b) {
      const Extent& x = extents[big[a]];
      const Extent& y = extents[big[b]];
      // A piece over another (its lowest point kStackGap_m above the other's, its footprint
      // mostly over the other's) stands on it only if the other has a flat top there: a box's
      // top face. Over a sloped or vertical top (a bottle's shoulder and cap, a carton's gable
      // over its sides) it is the upper part of the same object (crease_split.hpp cut it).
      {
        const bool x_higher = x.low > y.low;
        const Extent& upper = x_higher ? x : y;
        const Extent& lower = x_higher ? y : x;
        if (upper.low > lower.low + kStackGap_m &&
            geometry::convex_intersection_area(upper.footprint, lower.footprint) >= kMergeOverlap * upper.area &&
            [&] {
              const TopContact contact = top_contact(lower.heights, upper.low);
              return contact.resting && !contact.flat;
            }()) {
          uf.unite(big[a], big[b]);
          continue;
        }
      }
      const double shorter = std::min(x.high - x.low, y.high - y.low);
      const double common_height = std::min(x.high, y.high) - std::max(x.low, y.low);
      if (common_height < kMergeOverlap * shorter) continue;
      const double overlap = geometry::convex_intersection_area(x.footprint, y.footprint);
      if (overlap >= kMergeOverlap * std::min(x.area, y.area)) {
        uf.unite(big[a], big[b]);
        continue;
      }
      // A small floating piece (not reaching the table) within a larger segment's heights and
      // close to it: a part seen apart (a bottle's handle through its hole), not an object.
      const std::size_t small = clusters[big[a]].size() < clusters[big[b]].size() ? big[a] : big[b];
      const std::size_t large = small == big[a] ? big[b] : big[a];
      const Extent& s = extents[small];
      const Extent& l = extents[large];
      if (static_cast<double>(clusters[small].size()) > kPartFraction * static_cast<double>(clusters[large].size()) ||
          s.low < kFloatingHeight_m || s.low < l.low || s.high > l.high + kPlaneThreshold_m ||
          s.high - s.low < kFlatTop_m || joined_as_part[small]) {
        continue;
      }
      if (cloud.organized() && !occluded_from_below(cloud, clusters[small], clusters[large]) &&
          near_each_other(cloud, clusters[small], clusters[large], kPartGap_m)) {
        uf.unite(small, large);
        joined_as_part[small] = 1;  // to one object only: it must not join two through itself
      }
    }
  }
  std::vector<std::vector<std::size_t>> out;
  std::vector<int> index(clusters.size(), -1);
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const std::size_t root = uf.find(k);
    if (index[root] < 0) {
      index[root] = static_cast<int>(out.size());
      out.emplace_back();
    }
    auto& target = out[static_cast<std::size_t>(index[root])];
    target.insert(target.end(), clusters[k].begin(), clusters[k].end());
  }
  for (auto& c : out) std::sort(c.begin(), c.end());
  return out;
}

}  // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> plane_basis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (helper - helper.dot(n) * n).normalized();
  return {e1, n.cross(e1)};
}

Segmentation segment(const PointCloud& cloud, const SegmentationOptions& options,
                     const std::string& file) {
  auto t = std::chrono::steady_clock::now();
  Segmentation seg;
  seg.labels.assign(cloud.size(), 0);

  // 1. The plane, on a subsample.
  std::vector<Eigen::Vector3f> sample;
  auto add = [&](std::size_t i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (is_valid(p)) sample.push_back(p);
  };
  if (cloud.organized()) {
    for (int v = 0; v < cloud.height; v += kPlaneSubsample) {
      for (int u = 0; u < cloud.width; u += kPlaneSubsample) {
        add(static_cast<std::size_t>(v) * static_cast<std::size_t>(cloud.width) + static_cast<std::size_t>(u));
      }
    }
  } else {
    const std::size_t step = std::max<std::size_t>(1, cloud.size() / kMaxPlaneSamples);
    for (std::size_t i = 0; i < cloud.size(); i += step) add(i);
  }
  if (sample.size() < 3) throw CloudError(file + ": too few valid points to find a table plane");
  pcl_module::PlaneRequest request;
  request.distance_threshold_m = kPlaneThreshold_m;
  request.max_iterations = kRansacIterations;
  if (options.up_C) {
    request.axis = options.up_C->cast<float>();
    request.max_tilt_rad = kMaxTableTilt_deg * std::numbers::pi / 180.0;
  }
  const pcl_module::PlaneCoefficients coefficients =
      pcl_module::functions().fit_plane(sample, request);
  if (!coefficients) throw CloudError(file + ": no table plane found");
  Eigen::Vector3d n((*coefficients)[0], (*coefficients)[1], (*coefficients)[2]);
  double d = (*coefficients)[3];
  d /= n.norm();
  n.normalize();
  // Refine by least squares on the points near the plane, twice: first on the subsample (it
  // tightens the inlier set: RANSAC's plane is only within the threshold), then on every point.
  for (int pass = 0; pass < 2; ++pass) {
    PlaneMoments near(-d * n);  // the plane's point nearest the camera
    const auto consider = [&](const Eigen::Vector3f& p) {
      if (is_valid(p) && std::abs(n.dot(p.cast<double>()) + d) < kPlaneThreshold_m) {
        near.add(p.cast<double>());
      }
    };
    if (pass == 0) {
      for (const Eigen::Vector3f& p : sample) consider(p);
    } else {
      for (const Eigen::Vector3f& p : cloud.points) consider(p);
    }
    if (near.count < 3) continue;
    const Eigen::Vector3d old = n;
    std::tie(n, d) = near.fit();
    if (n.dot(old) < 0) {
      n = -n;
      d = -d;
    }
  }
  if (d < 0) {  // the camera (the origin) on the positive side
    n = -n;
    d = -d;
  }
  seg.normal_C = n;
  seg.offset = d;

  // The table's hull (in the plane's basis) from the subsample's inliers.
  const auto [e1, e2] = plane_basis(n);
  std::vector<Eigen::Vector2d> flat;
  for (const Eigen::Vector3f& q : sample) {
    const Eigen::Vector3d p = q.cast<double>();
    if (std::abs(n.dot(p) + d) < kPlaneThreshold_m) flat.emplace_back(e1.dot(p), e2.dot(p));
  }
  seg.table_hull = geometry::convex_hull_2d(flat);
  seg.plane_ms = ms_since(t);

  // 2. Table points and candidates.
  t = std::chrono::steady_clock::now();
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!is_valid(p)) continue;
    const double h = seg.height(p);
    if (std::abs(h) < kPlaneThreshold_m) {
      seg.labels[i] = kTableLabel;
      continue;
    }
    if (h < kMinHeight_m || h > kMaxHeight_m) continue;
    const Eigen::Vector3d q = p.cast<double>();
    if (!inside_convex(seg.table_hull, {e1.dot(q), e2.dot(q)})) continue;
    candidates.push_back(i);
  }

  // 3. Objects.
  const std::vector<std::vector<std::size_t>> clusters =
      options.method == SegmentationMethod::Lccp
          ? pcl_module::functions().lccp_segments(cloud, candidates)
          : split_at_creases(cloud, euclidean_clusters(cloud, candidates), kClusterTolerance_m);
  const std::vector<std::vector<std::size_t>> merged = merge_parts(cloud, seg, clusters);
  std::uint32_t next = kFirstObjectLabel;
  for (const std::vector<std::size_t>& c : merged) {
    if (c.size() < kMinClusterPoints) continue;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t i : c) centroid += cloud.points[i].cast<double>();
    centroid /= static_cast<double>(c.size());
    if (centroid.norm() > options.max_range_m) continue;
    for (std::size_t i : c) seg.labels[i] = next;
    ++next;
  }
  seg.object_count = static_cast<int>(next - kFirstObjectLabel);
  seg.segmentation_ms = ms_since(t);
  return seg;
}

}  // namespace tabula::perception

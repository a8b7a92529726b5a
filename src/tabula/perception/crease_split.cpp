// Splitting clusters along concave creases (crease_split.hpp).
#include "tabula/perception/crease_split.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <numeric>

namespace tabula::perception {
namespace {

constexpr int kSmoothRadius_px = 2;         // a 5×5 window: noise σ / 5
constexpr float kSmoothDepth_m = 0.01f;     // neighbours farther than this are another surface
constexpr int kCreaseSpan_px = 5;           // the chord's half length: 6-10 mm at 0.6-1 m
constexpr float kMaxArm_m = 0.03f;          // a longer arm crosses a depth step: no chord
constexpr float kConcaveRatio = 0.12f;      // normals ≥ ~27° apart, folding away from the camera
constexpr float kMinCreaseDepth_m = 0.002f;  // above the smoothed noise
constexpr std::size_t kMinPiecePoints = 200;  // the segmentation's smallest object

}  // namespace

std::vector<std::vector<std::size_t>> split_at_creases(const PointCloud& cloud,
                                                       const std::vector<std::vector<std::size_t>>& clusters,
                                                       double link_tolerance_m) {
  if (!cloud.organized()) return clusters;
  const int w = cloud.width, h = cloud.height;
  const std::size_t n = cloud.size();
  std::vector<int> cluster_of(n, -1);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (std::size_t i : clusters[c]) cluster_of[i] = static_cast<int>(c);
  }
  auto member = [&](int u, int v, int c) {
    return u >= 0 && v >= 0 && u < w && v < h &&
           cluster_of[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u)] == c;
  };
  auto index = [&](int u, int v) {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
  };

  std::vector<std::vector<std::size_t>> out;
  std::vector<Eigen::Vector3f> smooth(n);
  std::vector<int> part(n, -1);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::vector<std::size_t>& cluster = clusters[c];
    const int ci = static_cast<int>(c);
    if (cluster.size() < 2 * kMinPiecePoints) {
      out.push_back(cluster);
      continue;
    }
    // 1. Smoothing.
    for (std::size_t i : cluster) {
      const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
      const Eigen::Vector3f& p = cloud.points[i];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int count = 0;
      for (int dv = -kSmoothRadius_px; dv <= kSmoothRadius_px; ++dv) {
        for (int du = -kSmoothRadius_px; du <= kSmoothRadius_px; ++du) {
          if (!member(u + du, v + dv, ci)) continue;
          const Eigen::Vector3f& q = cloud.points[index(u + du, v + dv)];
          if ((q - p).squaredNorm() > kSmoothDepth_m * kSmoothDepth_m) continue;
          sum += q;
          ++count;
        }
      }
      smooth[i] = sum / static_cast<float>(count);
    }
    // 2. Crease pixels.
    static constexpr std::array<std::array<int, 2>, 4> kDirections{{{1, 0}, {0, 1}, {1, 1}, {1, -1}}};
    std::vector<char> crease(cluster.size(), 0);
    for (std::size_t k = 0; k < cluster.size(); ++k) {
      const std::size_t i = cluster[k];
      const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
      const Eigen::Vector3f& s = smooth[i];
      const Eigen::Vector3f ray = s.normalized();
      for (const auto& d : kDirections) {
        const int ua = u - d[0] * kCreaseSpan_px, va = v - d[1] * kCreaseSpan_px;
        const int ub = u + d[0] * kCreaseSpan_px, vb = v + d[1] * kCreaseSpan_px;
        if (!member(ua, va, ci) || !member(ub, vb, ci)) continue;
        const Eigen::Vector3f& a = smooth[index(ua, va)];
        const Eigen::Vector3f& b = smooth[index(ub, vb)];
        if ((a - s).norm() > kMaxArm_m || (b - s).norm() > kMaxArm_m) continue;
        const float depth = (s - (a + b) / 2).dot(ray);
        if (depth > kMinCreaseDepth_m && depth > kConcaveRatio * (b - a).norm()) {
          crease[k] = 1;
          break;
        }
      }
    }
    // 3. Parts: flood fill of the non-crease pixels.
    const float tol2 = static_cast<float>(link_tolerance_m * link_tolerance_m);
    for (std::size_t k = 0; k < cluster.size(); ++k) part[cluster[k]] = crease[k] ? -2 : -1;
    std::vector<std::vector<std::size_t>> pieces;
    for (std::size_t start : cluster) {
      if (part[start] != -1) continue;
      const int id = static_cast<int>(pieces.size());
      pieces.emplace_back();
      std::deque<std::size_t> queue{start};
      part[start] = id;
      while (!queue.empty()) {
        const std::size_t i = queue.front();
        queue.pop_front();
        pieces.back().push_back(i);
        const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
        for (const auto& d : std::array<std::array<int, 2>, 4>{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}}) {
          if (!member(u + d[0], v + d[1], ci)) continue;
          const std::size_t j = index(u + d[0], v + d[1]);
          if (part[j] != -1 || (cloud.points[i] - cloud.points[j]).squaredNorm() >= tol2) continue;
          part[j] = id;
          queue.push_back(j);
        }
      }
    }
    std::vector<int> final_id(pieces.size(), -1);
    int parts = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      if (pieces[p].size() >= kMinPiecePoints) final_id[p] = parts++;
    }
    if (parts < 2) {
      out.push_back(cluster);
      continue;
    }
    // Every other pixel to the nearest part through the grid (breadth first from all parts).
    std::deque<std::size_t> queue;
    for (std::size_t i : cluster) {
      const int p = part[i];
      part[i] = p >= 0 ? final_id[static_cast<std::size_t>(p)] : -1;
      if (part[i] >= 0) queue.push_back(i);
    }
    while (!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
      for (const auto& d : std::array<std::array<int, 2>, 4>{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}}) {
        if (!member(u + d[0], v + d[1], ci)) continue;
        const std::size_t j = index(u + d[0], v + d[1]);
        if (part[j] != -1) continue;
        part[j] = part[i];
        queue.push_back(j);
      }
    }
    // Pixels the grid walk does not reach (a cluster is linked in 3-D, not only through
    // 4-neighbours): to the part whose centroid is nearest, so that no point is lost.
    std::vector<Eigen::Vector3f> centroid(static_cast<std::size_t>(parts), Eigen::Vector3f::Zero());
    std::vector<std::size_t> count(static_cast<std::size_t>(parts), 0);
    for (std::size_t i : cluster) {
      if (part[i] < 0) continue;
      centroid[static_cast<std::size_t>(part[i])] += cloud.points[i];
      ++count[static_cast<std::size_t>(part[i])];
    }
    for (int p = 0; p < parts; ++p) {
      centroid[static_cast<std::size_t>(p)] /= static_cast<float>(count[static_cast<std::size_t>(p)]);
    }
    std::vector<std::vector<std::size_t>> split(static_cast<std::size_t>(parts));
    for (std::size_t i : cluster) {
      int p = part[i];
      if (p < 0) {
        float nearest = std::numeric_limits<float>::infinity();
        for (int q = 0; q < parts; ++q) {
          const float d2 = (cloud.points[i] - centroid[static_cast<std::size_t>(q)]).squaredNorm();
          if (d2 < nearest) {
            nearest = d2;
            p = q;
          }
        }
      }
      split[static_cast<std::size_t>(p)].push_back(i);
    }
    for (auto& s : split) out.push_back(std::move(s));
  }
  for (auto& c : out) std::sort(c.begin(), c.end());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

}  // namespace tabula::perception

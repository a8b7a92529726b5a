// Internal to tabula::predicates: a broadphase over the objects' bounds in x-y, so that a query
// (a grasp's blockers, a push's neighbours, what an object rests on) visits only the objects
// whose bounds come near it instead of all of them. It only ever narrows a loop: every object it
// leaves out is one whose exact answer the bounds tests already decide as "no" (see bounds.hpp),
// and the objects it returns are ascending, so loops over them see the same objects in the same
// order as loops over all indices, and compute the same facts bit for bit.
// (geometry/spatial_grid.hpp, when it lands, could take its place.)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "tabula/predicates/internal/bounds.hpp"

namespace tabula::predicates::internal {

class SpatialGrid {
 public:
  SpatialGrid() = default;

  /// A grid over the x-y extents of `boxes` (box i is item i).
  explicit SpatialGrid(const std::vector<Aabb>& boxes) : boxes_(boxes) {
    const std::size_t n = boxes_.size();
    if (n == 0) return;
    double min_x = kHuge, min_y = kHuge, max_x = -kHuge, max_y = -kHuge, extent_sum = 0;
    std::size_t finite = 0;
    for (const Aabb& box : boxes_) {
      if (!is_finite_xy(box)) continue;
      ++finite;
      min_x = std::min(min_x, box.min_W.x());
      min_y = std::min(min_y, box.min_W.y());
      max_x = std::max(max_x, box.max_W.x());
      max_y = std::max(max_y, box.max_W.y());
      extent_sum += std::max(box.max_W.x() - box.min_W.x(), box.max_W.y() - box.min_W.y());
    }
    if (finite == 0) {  // nothing to hash: every item is checked by every query
      for (std::size_t i = 0; i < n; ++i) large_.push_back(static_cast<int>(i));
      return;
    }
    origin_x_ = min_x;
    origin_y_ = min_y;
    // Cells about twice an item's mean extent: an item then covers a few cells, a query visits a
    // few cells around it. Bounded by kMaxCellsPerItem·n cells in all, so that a sparse scene
    // (a few objects metres apart) cannot ask for a giant grid.
    const double mean_extent = extent_sum / static_cast<double>(finite);
    const double width = std::max(max_x - min_x, 0.0), depth = std::max(max_y - min_y, 0.0);
    const double max_cells = kMaxCellsPerItem * static_cast<double>(n) + 1;
    double cell = std::max({kCellsPerExtent * mean_extent, kMinCellSize,
                            std::sqrt(width * depth / max_cells)});
    // Rounded-up cells along each axis, at most max_cells each, computed in double first.
    auto cells_along = [&](double length) {
      const double cells = std::floor(length / cell) + 1;
      if (!(cells > 1)) return 1;  // also NaN (an overflowed extent over an infinite cell)
      return static_cast<int>(std::min(cells, max_cells));
    };
    columns_ = cells_along(width);
    rows_ = cells_along(depth);
    while (static_cast<double>(columns_) * static_cast<double>(rows_) > max_cells) {
      cell *= 2;
      columns_ = cells_along(width);
      rows_ = cells_along(depth);
    }
    cell_ = cell;
    cells_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), {});
    for (std::size_t i = 0; i < n; ++i) {
      const Aabb& box = boxes_[i];
      if (!is_finite_xy(box)) {
        large_.push_back(static_cast<int>(i));
        continue;
      }
      const int x0 = column(box.min_W.x()), x1 = column(box.max_W.x());
      const int y0 = row(box.min_W.y()), y1 = row(box.max_W.y());
      // An item over many cells is kept apart (checked by every query) rather than copied
      // into all of them.
      if (static_cast<std::int64_t>(x1 - x0 + 1) * (y1 - y0 + 1) > kMaxCellsOfOneItem) {
        large_.push_back(static_cast<int>(i));
        continue;
      }
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) cells_[index(x, y)].push_back(static_cast<int>(i));
      }
    }
  }

  /// Every item whose x-y extent comes within `margin` (≥ 0, metres) of `box`'s in x and in y,
  /// ascending; it includes every item whose bounds are nearer than `margin` to `box` in 3D.
  /// (Compared with a slack far above rounding, so the set errs only on the inclusive side.)
  std::vector<int> near(const Aabb& box, double margin) const {
    std::vector<int> found;
    const double slack =
        kRelativeSlack * (1 + std::max({std::abs(box.min_W.x()), std::abs(box.max_W.x()),
                                        std::abs(box.min_W.y()), std::abs(box.max_W.y())}));
    const double reach = std::max(margin, 0.0) + slack;
    const double lo_x = box.min_W.x() - reach, hi_x = box.max_W.x() + reach;
    const double lo_y = box.min_W.y() - reach, hi_y = box.max_W.y() + reach;
    auto overlaps = [&](int i) {
      const Aabb& b = boxes_[static_cast<std::size_t>(i)];
      // Negated so that a NaN bound counts as near.
      return !(b.max_W.x() < lo_x || b.min_W.x() > hi_x || b.max_W.y() < lo_y ||
               b.min_W.y() > hi_y);
    };
    for (const int i : large_) {
      if (overlaps(i)) found.push_back(i);
    }
    if (!cells_.empty() && std::isfinite(lo_x) && std::isfinite(hi_x) && std::isfinite(lo_y) &&
        std::isfinite(hi_y)) {
      const int x0 = column(lo_x), x1 = column(hi_x), y0 = row(lo_y), y1 = row(hi_y);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          for (const int i : cells_[index(x, y)]) {
            if (overlaps(i)) found.push_back(i);
          }
        }
      }
    } else if (!cells_.empty()) {  // an unbounded query: every item
      for (std::size_t i = 0; i < boxes_.size(); ++i) found.push_back(static_cast<int>(i));
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  }

 private:
  static constexpr double kHuge = std::numeric_limits<double>::max();
  /// Cell edge in mean item extents.
  static constexpr double kCellsPerExtent = 2;
  /// Cells per item at most (the grid's memory is O(n)).
  static constexpr double kMaxCellsPerItem = 4;
  /// An item covering more cells than this is checked by every query instead.
  static constexpr std::int64_t kMaxCellsOfOneItem = 64;
  /// Smallest cell edge, metres: points and slivers still get a grid of sensible size.
  static constexpr double kMinCellSize = 1e-3;
  /// Slack of a query, relative to its coordinates' magnitude (rounding is ~1e-16 of them).
  static constexpr double kRelativeSlack = 1e-9;

  static bool is_finite_xy(const Aabb& box) {
    return std::isfinite(box.min_W.x()) && std::isfinite(box.min_W.y()) &&
           std::isfinite(box.max_W.x()) && std::isfinite(box.max_W.y());
  }
  // The cell of a coordinate, clamped to the grid (computed in double: no overflow).
  static int clamp_cell(double offset, double cell, int cells) {
    const double c = std::floor(offset / cell);
    if (!(c > 0)) return 0;  // also NaN
    return c >= cells - 1 ? cells - 1 : static_cast<int>(c);
  }
  int column(double x) const { return clamp_cell(x - origin_x_, cell_, columns_); }
  int row(double y) const { return clamp_cell(y - origin_y_, cell_, rows_); }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(x);
  }

  std::vector<Aabb> boxes_;
  std::vector<std::vector<int>> cells_;
  std::vector<int> large_;  ///< items not in the cells (huge or not finite)
  double origin_x_ = 0, origin_y_ = 0, cell_ = 1;
  int columns_ = 0, rows_ = 0;
};

}  // namespace tabula::predicates::internal

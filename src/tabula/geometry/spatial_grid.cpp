#include "tabula/geometry/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabula::geometry {
namespace {

/// Cell indices are clamped to ±2^30, so that a key packs two of them into 64 bits and index
/// arithmetic cannot overflow.
constexpr double kMaxCellIndex = 1073741824.0;

bool has_nan(const Rect2& rect) { return rect.min.hasNaN() || rect.max.hasNaN(); }

}  // namespace

Rect2 bounds_2d(const std::vector<Vec2>& points) {
  if (points.empty()) return {};
  Rect2 rect{points.front(), points.front()};
  for (const Vec2& p : points) {
    rect.min = rect.min.cwiseMin(p);
    rect.max = rect.max.cwiseMax(p);
  }
  return rect;
}

SpatialGrid::SpatialGrid(double cell_size) : cell_size_(cell_size) {
  if (!(cell_size > 0) || !std::isfinite(cell_size)) {
    throw std::invalid_argument("spatial grid: the cell size must be a positive number, got " +
                                std::to_string(cell_size));
  }
}

SpatialGrid::SpatialGrid(const std::vector<Rect2>& rects, double cell_scale)
    // Capped: a scaled side of ~1e308 would overflow to +inf (a bad scale still throws).
    : SpatialGrid(std::min(cell_scale * cell_size_for(rects), std::numeric_limits<double>::max())) {
  for (std::size_t i = 0; i < rects.size(); ++i) insert(static_cast<int>(i), rects[i]);
}

double SpatialGrid::cell_size_for(const std::vector<Rect2>& rects) {
  double sum = 0;
  double largest = 0;
  for (const Rect2& rect : rects) {
    const Vec2 extent = rect.max - rect.min;
    const double side = std::max(extent.x(), extent.y());
    if (!std::isfinite(side)) continue;
    sum += side;
    largest = std::max(largest, side);
  }
  if (!(largest > 0)) return 1.0;
  const double mean = sum / static_cast<double>(rects.size());
  return std::max(mean, largest / kMaxCellsPerSide);
}

std::int64_t SpatialGrid::cell_index(double coordinate) const {
  const double index = std::floor(coordinate / cell_size_);
  if (!(index > -kMaxCellIndex)) return static_cast<std::int64_t>(-kMaxCellIndex);  // also NaN
  if (index > kMaxCellIndex) return static_cast<std::int64_t>(kMaxCellIndex);
  return static_cast<std::int64_t>(index);
}

std::uint64_t SpatialGrid::key(std::int64_t ix, std::int64_t iy) {
  constexpr int kHalfBits = 32;
  return (static_cast<std::uint64_t>(ix) << kHalfBits) ^
         (static_cast<std::uint64_t>(iy) & 0xFFFFFFFFull);
}

void SpatialGrid::insert(int id, const Rect2& rect) {
  const std::int64_t x0 = cell_index(rect.min.x());
  const std::int64_t x1 = cell_index(rect.max.x());
  const std::int64_t y0 = cell_index(rect.min.y());
  const std::int64_t y1 = cell_index(rect.max.y());
  if (has_nan(rect) || (x1 - x0 + 1) * (y1 - y0 + 1) > kMaxCellsPerRect) {
    aside_.push_back({id, rect});
    return;
  }
  for (std::int64_t ix = x0; ix <= x1; ++ix) {
    for (std::int64_t iy = y0; iy <= y1; ++iy) cells_[key(ix, iy)].push_back({id, rect});
  }
}

std::vector<int> SpatialGrid::query(const Rect2& rect) const {
  std::vector<int> ids;
  const auto collect = [&](const std::vector<Entry>& entries) {
    for (const Entry& entry : entries) {
      if (entry.rect.overlaps(rect)) ids.push_back(entry.id);
    }
  };
  collect(aside_);
  const std::int64_t x0 = cell_index(rect.min.x());
  const std::int64_t x1 = cell_index(rect.max.x());
  const std::int64_t y0 = cell_index(rect.min.y());
  const std::int64_t y1 = cell_index(rect.max.y());
  if (has_nan(rect) || (x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<std::int64_t>(cells_.size())) {
    for (const auto& cell : cells_) collect(cell.second);  // fewer cells stored, or a NaN
  } else {
    for (std::int64_t ix = x0; ix <= x1; ++ix) {
      for (std::int64_t iy = y0; iy <= y1; ++iy) {
        const auto cell = cells_.find(key(ix, iy));
        if (cell != cells_.end()) collect(cell->second);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace tabula::geometry

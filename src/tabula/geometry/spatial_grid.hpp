// tabula::geometry — a uniform grid over axis-aligned rectangles in the plane (a spatial hash),
// to find the rectangles that may overlap a given one without testing every pair: n rectangles
// of about the cell's size cost O(n) to insert and O(1) per query on average, instead of O(n²)
// for all pairs. Used for the x-y bounds of objects' footprints (scene loading) and of what each
// object reaches (the predicates' broadphase).
//
// Boundary cases: rectangles are closed (touching ones overlap); a rectangle larger than a cell
// is stored in every cell it covers; coordinates far from the origin (±1e308, ±inf) are clamped
// into the grid's index range, and a rectangle covering more than kMaxCellsPerRect cells is kept
// aside and tested by every query, so any input works (only slower when cells are tiny against
// it). A NaN coordinate cannot be compared, so it never separates two rectangles (a broadphase
// errs on the inclusive side; see Rect2::overlaps): a stored rectangle with a NaN is kept aside
// and tested by every query, and a query with a NaN tests every stored rectangle (all NaN, it
// returns them all).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "tabula/geometry/pose.hpp"

namespace tabula::geometry {

/// An axis-aligned rectangle [min, max] in the plane.
struct Rect2 {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  /// Closed overlap; true when a NaN coordinate makes it undecidable (written as "not apart").
  bool overlaps(const Rect2& other) const {
    return !(max.x() < other.min.x() || other.max.x() < min.x() || max.y() < other.min.y() ||
             other.max.y() < min.y());
  }
};

/// The x-y bounds of a set of points (an empty set gives the zero rectangle).
Rect2 bounds_2d(const std::vector<Vec2>& points);

class SpatialGrid {
 public:
  /// Cells of this side (> 0 and finite; std::invalid_argument otherwise).
  explicit SpatialGrid(double cell_size);
  /// An empty grid of 1 m cells (to be assigned).
  SpatialGrid() : SpatialGrid(1.0) {}
  /// A grid holding rects[i] under id i, in cells of cell_scale · cell_size_for(rects) (scale > 0;
  /// > 1 suits queries much larger than the rectangles: they visit fewer cells).
  explicit SpatialGrid(const std::vector<Rect2>& rects, double cell_scale = 1);

  /// A cell side for these rectangles: their mean larger side, but at least 1/kMaxCellsPerSide
  /// of the largest one's (so no rectangle covers more than about kMaxCellsPerSide² cells), and
  /// 1 for no rectangles or only points.
  static double cell_size_for(const std::vector<Rect2>& rects);
  static constexpr double kMaxCellsPerSide = 64;
  /// Rectangles covering more cells than this are kept aside, not in cells (see the header).
  static constexpr std::int64_t kMaxCellsPerRect = 1 << 14;

  /// Stores the rectangle under this id (ids need not be dense nor distinct).
  void insert(int id, const Rect2& rect);

  /// The ids of the stored rectangles that overlap rect, ascending, each once.
  std::vector<int> query(const Rect2& rect) const;

  double cell_size() const { return cell_size_; }

 private:
  struct Entry {
    int id;
    Rect2 rect;
  };
  std::int64_t cell_index(double coordinate) const;
  static std::uint64_t key(std::int64_t ix, std::int64_t iy);

  double cell_size_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
  std::vector<Entry> aside_;  ///< tested by every query: too many cells, or a NaN
};

}  // namespace tabula::geometry

// The spatial grid: queries give exactly the overlapping rectangles (checked against all pairs),
// ascending and once each, whatever the cell size, for huge and far-away rectangles too; NaN,
// infinite and ±1e308 bounds do not crash, and such rectangles are still found by every query
// that may overlap them (a NaN by every query) — the predicates' broadphase relies on it.
#include "tabula/geometry/spatial_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace tabula::geometry {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

Rect2 rect(double x0, double y0, double x1, double y1) { return {Vec2(x0, y0), Vec2(x1, y1)}; }

TEST(SpatialGrid, FindsOverlappingAndTouchingRectanglesOnceEachInIdOrder) {
  SpatialGrid grid(1.0);
  grid.insert(7, rect(0, 0, 2.5, 2.5));   // spans 9 cells
  grid.insert(3, rect(2.5, 0, 3, 1));     // touches 7 along x = 2.5
  grid.insert(5, rect(10, 10, 11, 11));
  EXPECT_THAT(grid.query(rect(2, 0.5, 2.6, 0.6)), ElementsAre(3, 7));
  EXPECT_THAT(grid.query(rect(0.1, 0.1, 0.2, 0.2)), ElementsAre(7));
  EXPECT_THAT(grid.query(rect(5, 5, 6, 6)), IsEmpty());
  EXPECT_THAT(grid.query(rect(-100, -100, 100, 100)), ElementsAre(3, 5, 7));
}

TEST(SpatialGrid, MatchesAllPairsOnRandomRectangles) {
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> position(-5, 5);
  std::uniform_real_distribution<double> side(0, 0.8);
  std::vector<Rect2> rects;
  for (int i = 0; i < 300; ++i) {
    const Vec2 lo(position(engine), position(engine));
    rects.push_back({lo, lo + Vec2(side(engine), side(engine))});
  }
  for (const double cell : {0.05, SpatialGrid::cell_size_for(rects), 3.0}) {
    SpatialGrid grid(cell);
    for (int i = 0; i < static_cast<int>(rects.size()); ++i) grid.insert(i, rects[i]);
    for (const Rect2& query : rects) {
      std::vector<int> expected;
      for (int j = 0; j < static_cast<int>(rects.size()); ++j) {
        if (rects[j].overlaps(query)) expected.push_back(j);
      }
      EXPECT_EQ(grid.query(query), expected) << "cell " << cell;
    }
  }
}

TEST(SpatialGrid, HandlesHugeAndFarAwayRectangles) {
  SpatialGrid grid(1e-3);
  grid.insert(0, rect(-1e300, -1e300, 1e300, 1e300));  // kept aside: covers too many cells
  grid.insert(1, rect(1e20, 1e20, 1e20, 1e20));        // clamped into the index range
  grid.insert(2, rect(0, 0, 0.001, 0.001));
  EXPECT_THAT(grid.query(rect(0, 0, 0, 0)), ElementsAre(0, 2));
  EXPECT_THAT(grid.query(rect(1e20, 1e20, 1e20, 1e20)), ElementsAre(0, 1));
  EXPECT_THAT(grid.query(rect(-1e300, -1e300, 1e300, 1e300)), ElementsAre(0, 1, 2));
}

// A grid built from a vector (the predicates' way) equals one filled by insert; huge rectangles
// among small ones (kept aside when cells are tiny) and a point are found exactly.
TEST(SpatialGrid, MatchesAllPairsWithHugeRectanglesAndPoints) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> position(-5, 5), side(0.002, 0.4), big(1, 8);
  std::vector<Rect2> rects;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 lo(position(engine), position(engine));
    const bool huge = i % 50 == 0;
    rects.push_back({lo, lo + (huge ? Vec2(big(engine), big(engine))
                                    : Vec2(side(engine), side(engine)))});
  }
  rects.push_back(rect(0, 0, 0, 0));
  SpatialGrid tiny_cells(0.02);  // a big rectangle covers up to 400² cells: kept aside
  for (int i = 0; i < static_cast<int>(rects.size()); ++i) tiny_cells.insert(i, rects[i]);
  const SpatialGrid built(rects);
  EXPECT_EQ(built.cell_size(), SpatialGrid::cell_size_for(rects));
  const SpatialGrid coarse(rects, 2);
  EXPECT_EQ(coarse.cell_size(), 2 * SpatialGrid::cell_size_for(rects));
  for (int q = 0; q < 300; ++q) {
    const Vec2 lo(position(engine), position(engine));
    const Rect2 query{lo, lo + Vec2(side(engine), side(engine))};
    std::vector<int> expected;
    for (int j = 0; j < static_cast<int>(rects.size()); ++j) {
      if (rects[j].overlaps(query)) expected.push_back(j);
    }
    EXPECT_EQ(built.query(query), expected);
    EXPECT_EQ(tiny_cells.query(query), expected);
    EXPECT_EQ(coarse.query(query), expected);
  }
  EXPECT_THAT(built.query(rect(0, 0, 0, 0)), ::testing::Contains(2000));
}

TEST(SpatialGrid, NonFiniteAndExtremeBoundsAreStillFound) {
  EXPECT_THAT(SpatialGrid().query(rect(0, 0, 1, 1)), IsEmpty());
  EXPECT_THAT(SpatialGrid(std::vector<Rect2>{}).query(rect(0, 0, 1, 1)), IsEmpty());
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Spread over ±1e308 (the extent overflows), an infinite strip, a point at +∞ and two NaNs.
  const std::vector<Rect2> rects = {rect(-1e308, -1, -1e308, 1), rect(1e308, -1, 1e308, 1),
                                    rect(-inf, -1, inf, 1),      rect(inf, inf, inf, inf),
                                    rect(nan, nan, nan, nan),    rect(0, 0, nan, 1)};
  const SpatialGrid grid(rects);
  EXPECT_TRUE(std::isfinite(grid.cell_size()));
  EXPECT_THAT(grid.query(rect(1e308, 0, 1e308, 0)), ElementsAre(1, 2, 4, 5));
  // A NaN never separates, a comparable bound still does (5 lies at x ≥ 0, y in [0, 1]).
  EXPECT_THAT(grid.query(rect(-1e308, 0, -1e308, 0)), ElementsAre(0, 2, 4));
  EXPECT_THAT(grid.query(rect(1e308, 1e308, inf, inf)), ElementsAre(3, 4));
  EXPECT_THAT(grid.query(rect(0, 5, 1, 6)), ElementsAre(4));
  EXPECT_THAT(grid.query(rect(-inf, -inf, inf, inf)), ElementsAre(0, 1, 2, 3, 4, 5));
  // A query with NaNs tests every rectangle: all NaN, it returns everything.
  EXPECT_THAT(grid.query(rect(nan, nan, nan, nan)), ElementsAre(0, 1, 2, 3, 4, 5));
  EXPECT_THAT(grid.query(rect(nan, 0, 1, 1)), ElementsAre(0, 2, 4, 5));
  // A side of 1.5e308 scaled by 2 overflows: the cell is capped, the rectangle still found.
  const SpatialGrid scaled({rect(-0.75e308, 0, 0.75e308, 1)}, 2);
  EXPECT_TRUE(std::isfinite(scaled.cell_size()));
  EXPECT_THAT(scaled.query(rect(1e307, 0.5, 1e307, 0.5)), ElementsAre(0));
  // Inserted one by one into tiny cells, the same answers.
  SpatialGrid tiny_cells(1e-3);
  for (int i = 0; i < static_cast<int>(rects.size()); ++i) tiny_cells.insert(i, rects[i]);
  EXPECT_THAT(tiny_cells.query(rect(1e308, 0, 1e308, 0)), ElementsAre(1, 2, 4, 5));
  EXPECT_THAT(tiny_cells.query(rect(1e308, 1e308, inf, inf)), ElementsAre(3, 4));
  EXPECT_THAT(tiny_cells.query(rect(0, 0, nan, nan)), ElementsAre(1, 2, 3, 4, 5));
  EXPECT_THAT(tiny_cells.query(rect(nan, nan, nan, nan)), ElementsAre(0, 1, 2, 3, 4, 5));
}

TEST(SpatialGrid, ChoosesACellSizeFromTheRectangles) {
  EXPECT_EQ(SpatialGrid::cell_size_for({}), 1.0);
  EXPECT_EQ(SpatialGrid::cell_size_for({rect(0, 0, 0, 0)}), 1.0);
  EXPECT_DOUBLE_EQ(SpatialGrid::cell_size_for({rect(0, 0, 0.1, 0.05), rect(0, 0, 0.02, 0.3)}),
                   0.2);
  // One 64 m rectangle among small ones: cells of at least 1 m, so it covers at most 65².
  std::vector<Rect2> rects(1000, rect(0, 0, 0.01, 0.01));
  rects.push_back(rect(0, 0, 64, 1));
  EXPECT_DOUBLE_EQ(SpatialGrid::cell_size_for(rects), 1.0);
}

TEST(SpatialGrid, RejectsABadCellSize) {
  EXPECT_THROW(SpatialGrid(0.0), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(-1.0), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(std::nan("")), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(std::vector<Rect2>{}, 0.0), std::invalid_argument);
}

TEST(SpatialGrid, BoundsOfPoints) {
  const Rect2 bounds = bounds_2d({Vec2(1, -2), Vec2(-1, 3), Vec2(0, 0)});
  EXPECT_EQ(bounds.min, Vec2(-1, -2));
  EXPECT_EQ(bounds.max, Vec2(1, 3));
  EXPECT_EQ(bounds_2d({}).max, Vec2::Zero());
}

}  // namespace
}  // namespace tabula::geometry

// The spatial grid: queries give exactly the overlapping rectangles (checked against all pairs),
// ascending and once each, whatever the cell size, for huge and far-away rectangles too.
#include "tabula/geometry/spatial_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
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
}

TEST(SpatialGrid, BoundsOfPoints) {
  const Rect2 bounds = bounds_2d({Vec2(1, -2), Vec2(-1, 3), Vec2(0, 0)});
  EXPECT_EQ(bounds.min, Vec2(-1, -2));
  EXPECT_EQ(bounds.max, Vec2(1, 3));
  EXPECT_EQ(bounds_2d({}).max, Vec2::Zero());
}

}  // namespace
}  // namespace tabula::geometry

// Unit tests of the predicates' broadphase (internal/spatial_grid.hpp): near() returns, in
// ascending order, a superset of the items whose bounds come within the margin — checked
// against a pass over all items on random layouts, huge and degenerate items included.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tabula/predicates/internal/spatial_grid.hpp"

namespace {

using tabula::geometry::Vec3;
using tabula::predicates::internal::Aabb;
using tabula::predicates::internal::lower_bound_distance;
using tabula::predicates::internal::SpatialGrid;

Aabb box(double x, double y, double half_x, double half_y) {
  return {Vec3(x - half_x, y - half_y, 0), Vec3(x + half_x, y + half_y, 0.1)};
}

// Every item whose bounds are nearer than margin to query is in near(query, margin), and the
// answer is ascending without repeats.
void expect_complete(const std::vector<Aabb>& items, const SpatialGrid& grid, const Aabb& query,
                     double margin) {
  const std::vector<int> found = grid.near(query, margin);
  for (std::size_t k = 1; k < found.size(); ++k) ASSERT_LT(found[k - 1], found[k]);
  for (int i = 0; i < static_cast<int>(items.size()); ++i) {
    if (lower_bound_distance(items[i], query) < margin ||
        (margin == 0 && lower_bound_distance(items[i], query) == 0)) {
      EXPECT_TRUE(std::binary_search(found.begin(), found.end(), i)) << "item " << i;
    }
  }
}

TEST(SpatialGrid, NearIsASupersetOfTheItemsWithinTheMargin) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> position(-5, 5), half(0.001, 0.2), big(0.5, 4);
  std::vector<Aabb> items;
  for (int i = 0; i < 2000; ++i) {
    const double h = i % 50 == 0 ? big(random) : half(random);  // a few huge items
    items.push_back(box(position(random), position(random), h, half(random)));
  }
  items.push_back(box(0, 0, 0, 0));  // a point
  const SpatialGrid grid(items);
  for (int q = 0; q < 300; ++q) {
    const Aabb query = box(position(random), position(random), half(random), half(random));
    expect_complete(items, grid, query, q % 3 == 0 ? 0.0 : 0.05 * (q % 7));
  }
}

TEST(SpatialGrid, FarItemsAreLeftOut) {
  const std::vector<Aabb> items = {box(0, 0, 0.05, 0.05), box(10, 10, 0.05, 0.05),
                                   box(0.3, 0, 0.05, 0.05)};
  const SpatialGrid grid(items);
  EXPECT_EQ(grid.near(box(0, 0, 0.05, 0.05), 0.1), (std::vector<int>{0}));
  EXPECT_EQ(grid.near(box(0, 0, 0.05, 0.05), 0.25), (std::vector<int>{0, 2}));
  EXPECT_EQ(grid.near(box(10, 10, 0, 0), 0), (std::vector<int>{1}));
}

TEST(SpatialGrid, DegenerateInputsDoNotCrash) {
  EXPECT_TRUE(SpatialGrid(std::vector<Aabb>{}).near(box(0, 0, 1, 1), 1).empty());
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Spread over ±1e308 (the extent overflows), an infinite and a NaN item: still answered.
  const std::vector<Aabb> items = {box(-1e308, 0, 1, 1), box(1e308, 0, 1, 1), box(0, 0, inf, 1),
                                   {Vec3(nan, nan, nan), Vec3(nan, nan, nan)}};
  const SpatialGrid grid(items);
  const std::vector<int> found = grid.near(box(1e308, 0, 1, 1), 0);
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), 1));
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), 2));
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), 3));
  EXPECT_FALSE(std::binary_search(found.begin(), found.end(), 0));
  EXPECT_EQ(grid.near(box(0, 0, inf, inf), 0).size(), items.size());
}

}  // namespace

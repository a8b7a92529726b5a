// The generator limited to where the arm reaches (`tabula generate --region reachable`, the
// default, and `tabula bench clear`): scene::PlacementRegion from a reachability::WorkspaceMap.
// Header-only so that any command can use it without a change to the CLI's build.
#pragma once

#include <algorithm>
#include <memory>
#include <utility>

#include "tabula/reachability/workspace_map.hpp"
#include "tabula/scene/generate.hpp"

namespace tabula::cli {

/// The share of an object's footprint radius (about its centre) that must lie in the reachable
/// region, every 45° (WorkspaceMap::reachable_disc): the centre, where the paper's grasp holds
/// it, and the middle of the object, where grasps along its long side do; the whole radius
/// would cost the region's outer 5–7 cm for little more.
inline constexpr double kReachableShareOfRadius = 0.5;

/// Objects only where `map` says a top-down grasp reaches: the square centred on the centroid
/// of the reachable cells, clipped to their bounding box. A map without a reachable cell gives a
/// region that holds nothing (generate then says there is no room where the arm reaches).
inline scene::PlacementRegion reachable_region(std::shared_ptr<const reachability::WorkspaceMap> map) {
  geometry::Vec2 sum = geometry::Vec2::Zero();
  geometry::Vec2 lo = geometry::Vec2::Constant(1e300), hi = geometry::Vec2::Constant(-1e300);
  int count = 0;
  const double h = map->resolution();
  for (int j = 0; j < map->cells_y(); ++j) {
    for (int i = 0; i < map->cells_x(); ++i) {
      if (!map->cell(i, j)) continue;
      for (const auto& [di, dj] : {std::pair{0, 0}, std::pair{1, 1}}) {  // two opposite corners
        const geometry::Vec3 p_T(std::min((i + di) * h, map->table_size().x()) - map->table_size().x() / 2,
                                 std::min((j + dj) * h, map->table_size().y()) - map->table_size().y() / 2, 0);
        const geometry::Vec2 p_W = (map->X_WT() * p_T).head<2>();
        lo = lo.cwiseMin(p_W);
        hi = hi.cwiseMax(p_W);
        sum += p_W;
      }
      ++count;
    }
  }
  scene::PlacementRegion region;
  region.description = "where the arm reaches (--region table: anywhere on the table)";
  if (count == 0) {
    region.contains = [](double, double, double) { return false; };
    return region;
  }
  region.centre = sum / (2.0 * count);
  region.min = lo;
  region.max = hi;
  region.contains = [map](double x, double y, double radius) {
    return map->reachable_disc(x, y, kReachableShareOfRadius * radius);
  };
  return region;
}

/// Steps by which the automatic spread grows (m).
inline constexpr double kSpreadStep = 0.01;

/// The area (m²) of the reachable cells whose centres lie within `spread` of `centre` (max norm).
inline double reachable_area_within(const reachability::WorkspaceMap& map,
                                    const geometry::Vec2& centre, double spread) {
  const double h = map.resolution();
  int count = 0;
  for (int j = 0; j < map.cells_y(); ++j) {
    for (int i = 0; i < map.cells_x(); ++i) {
      if (!map.cell(i, j)) continue;
      const geometry::Vec3 p_T((i + 0.5) * h - map.table_size().x() / 2,
                               (j + 0.5) * h - map.table_size().y() / 2, 0);
      const geometry::Vec2 p_W = (map.X_WT() * p_T).head<2>();
      if ((p_W - centre).cwiseAbs().maxCoeff() <= spread) ++count;
    }
  }
  return count * h * h;
}

/// `options` with `region` set to where the generator's robot (scene::generate_scene's: the
/// WAM of the bundled scenes) reaches over the generator's table, from the cached map
/// (reachability::cached_workspace_map: built once, then read from ~/.cache/tabula). An
/// automatic spread (0) becomes the least (in kSpreadStep) whose square holds as much reachable
/// area as the automatic square holds table on the whole table, so that objects are as dense as
/// with --region table (at most the whole region: 50 objects fill it for the WAM). Throws
/// kinematics::RobotModelError when the robot model cannot be read.
inline scene::GenerateOptions reachable_generate_options(scene::GenerateOptions options) {
  scene::GenerateOptions empty;
  empty.objects = 0;
  const scene::Scene setup = scene::generate_scene(empty);
  const auto map =
      reachability::cached_workspace_map(setup.robot.model, setup.robot.X_WB, setup.table);
  options.region = reachable_region(map);
  if (options.spread == 0) {
    const double spread = scene::effective_spread(options);
    const geometry::Vec2 half = setup.table.size / 2;
    const double table_area = std::min(2 * spread, 2 * half.x()) * std::min(2 * spread, 2 * half.y());
    const geometry::Vec2 extent = (options.region->max - options.region->centre)
                                      .cwiseMax(options.region->centre - options.region->min);
    const double covering = std::max(extent.x(), extent.y());
    double grown = spread;
    while (grown < covering &&
           reachable_area_within(*map, options.region->centre, grown) < table_area) {
      grown += kSpreadStep;
    }
    options.spread = std::min(std::max(grown, spread), std::max(covering, spread));
  }
  return options;
}

}  // namespace tabula::cli

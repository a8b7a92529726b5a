#include "reachable_region.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/kinematics/robot_model.hpp"

namespace tabula::cli {

double reachable_area_within(const reachability::WorkspaceMap& map, const geometry::Vec2& centre,
                             double spread) {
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

scene::PlacementRegion reachable_region(std::shared_ptr<const reachability::WorkspaceMap> map) {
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
  // The centroid to the centimetre: readable spreads in messages ("0.5 m covers the whole
  // table"), not 0.500304 for a centroid 0.3 mm off the axis.
  constexpr double kCentreRounding = 0.01;
  const geometry::Vec2 centroid = sum / (2.0 * count);
  region.centre = (centroid / kCentreRounding).array().round() * kCentreRounding;
  region.min = lo;
  region.max = hi;
  region.contains = [map](double x, double y, double radius) {
    return map->reachable_disc(x, y, kReachableShareOfRadius * radius);
  };
  return region;
}

scene::GenerateOptions reachable_generate_options(scene::GenerateOptions options) {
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

std::string OutOfReach::note() const {
  char at[64];
  std::snprintf(at, sizeof at, " at (%.2f, %.2f)", x, y);
  return clearing::id_for_comment(id) + at + " is outside the arm's reach";
}

SceneReach scene_reach(const scene::Scene& scene) {
  SceneReach reach;
  try {
    reach.map = reachability::cached_workspace_map(scene.robot.model, scene.robot.X_WB, scene.table);
  } catch (const kinematics::RobotModelError&) {
    return reach;
  }
  for (const scene::SceneObject& object : scene.objects) {
    const geometry::Vec3& p = object.X_WO.translation();
    if (!reach.map->reachable(p.x(), p.y())) reach.objects.push_back({object.id, p.x(), p.y()});
  }
  return reach;
}

void print_reach_notes(std::ostream& err, const SceneReach& reach) {
  for (std::size_t k = 0; k < reach.objects.size() && k < kMaxReachNotes; ++k) {
    err << "note: " << reach.objects[k].note() << "\n";
  }
  if (reach.objects.size() > kMaxReachNotes) {
    err << "note: and " << reach.objects.size() - kMaxReachNotes
        << " more objects are outside the arm's reach\n";
  }
}

nlohmann::json out_of_reach_json(const SceneReach& reach) {
  nlohmann::json out = nlohmann::json::array();
  for (const OutOfReach& o : reach.objects) out.push_back({{"id", o.id}, {"xy", {o.x, o.y}}});
  return out;
}

}  // namespace tabula::cli

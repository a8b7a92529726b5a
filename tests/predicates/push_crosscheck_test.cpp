// The push scan skips work (bounds, lazily built sweeps, jumps over candidates an obstruction
// spoils); here it is checked against the plain definition, evaluated candidate by candidate
// with every query made, on random cluttered scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/predicates/push.hpp"

namespace tabula::predicates {
namespace {

using geometry::ConvexSolid;
using geometry::Vec2;
using geometry::Vec3;

struct Reference {
  bool offered = false;
  double length = 0;
  std::vector<int> blockers;
  double d_min = 0;
};

bool too_close(const ConvexSolid& a, const GripperSolids& gripper, double clearance) {
  return std::any_of(gripper.begin(), gripper.end(), [&](const ConvexSolid& part) {
    return geometry::distance(a, part) < clearance;
  });
}

// The definition in predicates.hpp, with no shortcut.
Reference reference_push(const scene::Scene& scene, const std::vector<ObjectModel>& models,
                         const std::vector<GraspOption>& grasps, int o, int k) {
  const scene::PlanningParameters& planning = scene.planning;
  const int n = static_cast<int>(models.size());
  const ObjectModel& object = models[o];
  const Vec3 d = object.push_directions_W[k];
  std::vector<char> excluded(n, 0);
  excluded[o] = 1;
  for (int b = 0; b < n; ++b) {
    if (b != o &&
        (rests_on(models[b], object, planning) || rests_on(object, models[b], planning))) {
      excluded[b] = 1;
    }
  }
  const double end =
      std::min(planning.max_push, table_edge_limit(object.footprint, d, scene.table));
  Reference result;
  if (end < planning.min_push) return result;
  std::vector<double> lengths;
  for (int j = 0; planning.min_push + j * kPushScanStep <= end + 1e-9; ++j) {
    lengths.push_back(planning.min_push + j * kPushScanStep);
  }
  if (end - lengths.back() > 1e-9) lengths.push_back(end);

  const GripperSolids closed =
      gripper_solids(scene.gripper, push_start_pose(object, d, scene.table.top_z(), planning),
                     scene.gripper.closed_opening);
  std::vector<GripperSolids> open;
  for (const GraspOption& grasp : grasps) {
    open.push_back(gripper_solids(scene.gripper, grasp.X_WG, scene.gripper.opening));
  }
  for (const double s : lengths) {
    const ConvexSolid object_sweep = object.solid.swept(s * d);
    const GripperSolids gripper_sweep = swept(closed, push_travel(s, planning) * d);
    std::vector<char> ignored = excluded;
    std::vector<int> blockers;
    for (int b = 0; b < n; ++b) {
      if (excluded[b]) continue;
      bool met =
          geometry::penetration_depth(models[b].solid, object_sweep) > planning.contact_tolerance;
      for (const ConvexSolid& part : gripper_sweep) {
        met =
            met || geometry::penetration_depth(models[b].solid, part) > planning.contact_tolerance;
      }
      if (met) {
        blockers.push_back(b);
        ignored[b] = 1;
      }
    }
    bool clear = true;
    const ConvexSolid moved = object.solid.translated(s * d);
    const GripperSolids moved_grasp = translated(open[o], s * d);
    for (int b = 0; b < n && clear; ++b) {
      if (ignored[b]) continue;
      if (grasps[o].graspable &&
          too_close(models[b].solid, moved_grasp, planning.grasp_clearance)) {
        clear = false;
      }
      if (grasps[b].graspable && too_close(moved, open[b], planning.grasp_clearance)) clear = false;
    }
    if (!clear) continue;
    result.offered = true;
    result.length = s;
    result.blockers = blockers;
    result.d_min = std::numeric_limits<double>::infinity();
    for (int b = 0; b < n; ++b) {
      if (ignored[b]) continue;
      for (const ConvexSolid& part : gripper_sweep) {
        result.d_min = std::min(result.d_min, geometry::distance(models[b].solid, part));
      }
    }
    return result;
  }
  return result;
}

// Boxes and cylinders dropped at random in a 0.25 m square, kept when they do not overlap.
scene::Scene random_clutter(unsigned seed, int objects) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  scene::Scene scene = testing::empty_table();
  constexpr double kSide = 0.25;
  int attempts = 0;
  while (static_cast<int>(scene.objects.size()) < objects && ++attempts < 1000) {
    scene::Scene trial = scene;
    const double x = 0.65 + kSide * unit(random), y = -kSide / 2 + kSide * unit(random);
    const double yaw = 3.2 * unit(random);
    const std::string id = "o" + std::to_string(scene.objects.size());
    if (unit(random) < 0.3) {
      testing::add_cylinder(trial, id, 0.02 + 0.02 * unit(random), 0.04 + 0.08 * unit(random), x, y,
                            yaw);
    } else {
      testing::add_box(
          trial, id,
          {0.03 + 0.09 * unit(random), 0.03 + 0.06 * unit(random), 0.03 + 0.08 * unit(random)}, x,
          y, yaw);
    }
    const std::vector<Vec2> footprint = geometry::footprint(scene::solid_of(trial.objects.back()));
    const bool overlaps = std::any_of(
        scene.objects.begin(), scene.objects.end(), [&](const scene::SceneObject& other) {
          return geometry::convex_intersection_area(
                     footprint, geometry::footprint(scene::solid_of(other))) > 0;
        });
    if (!overlaps) scene = trial;
  }
  return scene;
}

TEST(PushCrosscheck, ScanAgreesWithThePlainDefinition) {
  constexpr int kScenes = 8;
  constexpr int kObjects = 7;
  int offered = 0, with_blockers = 0, longer = 0, far = 0;
  for (unsigned seed = 1; seed <= kScenes; ++seed) {
    const scene::Scene scene = random_clutter(seed, kObjects);
    ASSERT_EQ(static_cast<int>(scene.objects.size()), kObjects);
    const SymbolicState state = compute_predicates(scene);
    for (int o = 0; o < kObjects; ++o) {
      for (int k = 0; k < kPushDirections; ++k) {
        SCOPED_TRACE(::testing::Message()
                     << "seed " << seed << " object " << o << " direction " << k);
        const Reference expected = reference_push(scene, state.objects, state.grasps, o, k);
        const PushOption& push = state.pushes[o][k];
        ASSERT_EQ(push.offered, expected.offered) << push.reason;
        if (!expected.offered) continue;
        EXPECT_DOUBLE_EQ(push.length, expected.length);
        EXPECT_EQ(push.blockers, expected.blockers);
        // d_min is the least clearance when below the safe distance, +∞ otherwise.
        if (expected.d_min < scene.planning.safe_distance) {
          EXPECT_NEAR(push.d_min, expected.d_min, 1e-9);
        } else {
          EXPECT_TRUE(std::isinf(push.d_min)) << push.d_min << " vs " << expected.d_min;
          far += 1;
        }
        ++offered;
        with_blockers += !push.blockers.empty();
        longer += push.length > scene.planning.min_push;
      }
    }
  }
  // The scenes exercise the interesting cases, not only isolated objects.
  EXPECT_GT(offered, 100);
  EXPECT_GT(with_blockers, 10);
  EXPECT_GT(longer, 10);
  EXPECT_GT(far, 10);
}

}  // namespace
}  // namespace tabula::predicates

// The reachable workspace map of the WAM over the generator's table: agreement with the grasp
// check (ReachabilityChecker::grasp) at random points, the outline, and the disk cache (reused,
// a corrupt file rebuilt, TABULA_NO_CACHE).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "tabula/predicates/gripper.hpp"
#include "tabula/reachability/action_reachability.hpp"
#include "tabula/reachability/workspace_map.hpp"
#include "tabula/scene/generate.hpp"

namespace tabula::reachability {
namespace {

using geometry::Vec2;
using geometry::Vec3;

/// The generator's table and robot (the table of the bundled scenes, the WAM at x = 0.1).
scene::Scene generated_setup() {
  scene::GenerateOptions options;
  options.objects = 0;
  return scene::generate_scene(options);
}

/// A fresh, empty cache directory for one test; the environment restored afterwards.
class TemporaryCache {
 public:
  TemporaryCache() {
    directory_ = std::filesystem::temp_directory_path() /
                 ("tabula-wm-test-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
    ::setenv("XDG_CACHE_HOME", directory_.c_str(), 1);
    ::unsetenv("TABULA_NO_CACHE");
    clear_workspace_memory_cache();
  }
  ~TemporaryCache() {
    std::filesystem::remove_all(directory_);
    ::setenv("TABULA_NO_CACHE", "1", 1);
    clear_workspace_memory_cache();
  }
  std::filesystem::path tabula_dir() const { return directory_ / "tabula"; }

 private:
  std::filesystem::path directory_;
};

/// A grasp at (x, y), fingertips at the map's grasp height, closing axis along `axis_W`, as
/// the predicates give it to the grasp check.
predicates::SymbolicState one_grasp(const scene::Scene& setup, double x, double y,
                                    const Vec3& axis_W, double height) {
  predicates::SymbolicState state;
  state.objects.resize(1);
  state.objects[0].id = "probe";
  state.grasps.resize(1);
  state.grasps[0].graspable = true;
  state.grasps[0].X_WG =
      predicates::pointing_down_pose(Vec3(x, y, setup.table.top_z() + height), axis_W);
  state.pushes.resize(1);
  return state;
}

TEST(WorkspaceMap, AgreesWithTheGraspCheckOnRandomTablePoints) {
  ::setenv("TABULA_NO_CACHE", "1", 1);
  const scene::Scene setup = generated_setup();
  const kinematics::RobotModel robot = kinematics::load_robot("wam");
  const WorkspaceMap map = WorkspaceMap::build(robot, setup.robot.X_WB, setup.table);
  std::printf("workspace map: %d x %d cells, %.1f %% reachable, %d points, %llu IK solves, "
              "%.0f ms\n",
              map.cells_x(), map.cells_y(), 100 * map.reachable_fraction(),
              map.info().points_checked, static_cast<unsigned long long>(map.info().ik_solves),
              map.info().build_ms);
  // The arm reaches part of the table, not all of it (the far half is beyond a top-down grasp).
  EXPECT_GT(map.reachable_fraction(), 0.2);
  EXPECT_LT(map.reachable_fraction(), 0.9);

  ReachabilityChecker checker(robot, setup.robot.X_WB);
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  constexpr int kPoints = 300;
  int agree = 0, reachable = 0;
  const Vec3 centre = setup.table.X_WT.translation();
  for (int k = 0; k < kPoints; ++k) {
    const double x = centre.x() + u(random) * setup.table.size.x();
    const double y = centre.y() + u(random) * setup.table.size.y();
    bool direct = false;
    for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY())}) {
      const predicates::SymbolicState state =
          one_grasp(setup, x, y, axis, map.parameters().grasp_height);
      if (checker.grasp(state, 0).reachable) {
        direct = true;
        break;
      }
    }
    reachable += direct ? 1 : 0;
    if (direct == map.reachable(x, y)) {
      ++agree;
    } else {
      std::printf("disagree at (%.3f, %.3f): grasp check %d\n", x, y, direct ? 1 : 0);
    }
  }
  std::printf("agreement %d of %d (%d reachable by the grasp check)\n", agree, kPoints, reachable);
  EXPECT_GE(agree, kPoints * 99 / 100);
  EXPECT_GT(reachable, kPoints / 5);  // both sides are sampled
  EXPECT_LT(reachable, kPoints * 9 / 10);
}

/// A small table (0.3 m square in reach of the WAM) so that the cache tests build quickly.
scene::Table small_table(const scene::Scene& setup) {
  scene::Table table = setup.table;
  table.X_WT.translation().x() = 0.6;
  table.size = Vec2(0.3, 0.3);
  return table;
}

TEST(WorkspaceMap, OutlineEnclosesTheReachableCells) {
  ::setenv("TABULA_NO_CACHE", "1", 1);
  const scene::Scene setup = generated_setup();
  const WorkspaceMap map =
      WorkspaceMap::build(kinematics::load_robot("wam"), setup.robot.X_WB, setup.table);
  const auto polygons = map.outline();
  ASSERT_FALSE(polygons.empty());
  // Outer boundaries counter-clockwise, holes clockwise: the signed areas add up to the
  // reachable cells' area (the table's sides are whole multiples of the cell side).
  double area = 0;
  for (const auto& polygon : polygons) {
    ASSERT_GE(polygon.size(), 4u);
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec2& a = polygon[k];
      const Vec2& b = polygon[(k + 1) % polygon.size()];
      area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
  }
  EXPECT_NEAR(area, map.reachable_fraction() * setup.table.size.prod(), 1e-9);
  // Off the table nothing is reachable; the base's side of the table is, the far edge is not.
  EXPECT_FALSE(map.reachable(0.2, 0.0));
  EXPECT_TRUE(map.reachable(0.6, 0.0));
  EXPECT_FALSE(map.reachable(1.2, 0.0));
  EXPECT_TRUE(map.reachable_disc(0.6, 0.0, 0.05));
  EXPECT_FALSE(map.reachable_disc(0.6, 0.0, 0.5));
}

bool same_cells(const WorkspaceMap& a, const WorkspaceMap& b) {
  if (a.cells_x() != b.cells_x() || a.cells_y() != b.cells_y()) return false;
  for (int j = 0; j < a.cells_y(); ++j) {
    for (int i = 0; i < a.cells_x(); ++i) {
      if (a.cell(i, j) != b.cell(i, j)) return false;
    }
  }
  return true;
}

TEST(WorkspaceMap, TheDiskCacheIsReusedAndACorruptFileRebuilt) {
  const TemporaryCache cache;
  const scene::Scene setup = generated_setup();
  const scene::Table table = small_table(setup);
  const std::uint64_t built = workspace_maps_built();
  const auto first = cached_workspace_map("wam", setup.robot.X_WB, table);
  EXPECT_EQ(workspace_maps_built(), built + 1);
  EXPECT_EQ(first->info().source, WorkspaceMapInfo::Source::Built);
  const std::filesystem::path file = first->info().cache_file;
  ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
  EXPECT_EQ(file.parent_path(), cache.tabula_dir());
  EXPECT_GT(first->reachable_fraction(), 0.5);

  // Same process: the memory cache; a new process (memory cleared): the file.
  EXPECT_EQ(cached_workspace_map("wam", setup.robot.X_WB, table)->info().source,
            WorkspaceMapInfo::Source::MemoryCache);
  clear_workspace_memory_cache();
  const auto second = cached_workspace_map("wam", setup.robot.X_WB, table);
  EXPECT_EQ(workspace_maps_built(), built + 1);
  EXPECT_EQ(second->info().source, WorkspaceMapInfo::Source::DiskCache);
  EXPECT_TRUE(second->serialize() == first->serialize());  // byte for byte

  // A corrupt file (one byte changed), a truncated one and garbage: rebuilt, never an error.
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string flipped = bytes;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 1);
  int rebuilds = 0;
  for (const std::string& bad : {flipped, bytes.substr(0, bytes.size() / 2), std::string("x")}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bad;
    clear_workspace_memory_cache();
    const auto again = cached_workspace_map("wam", setup.robot.X_WB, table);
    ++rebuilds;
    EXPECT_EQ(workspace_maps_built(), built + 1 + rebuilds);
    EXPECT_EQ(again->info().source, WorkspaceMapInfo::Source::Built);
    EXPECT_TRUE(same_cells(*again, *first));  // deterministic
  }
  // The rebuilt file is whole again.
  clear_workspace_memory_cache();
  EXPECT_EQ(cached_workspace_map("wam", setup.robot.X_WB, table)->info().source,
            WorkspaceMapInfo::Source::DiskCache);
  // Another base pose is another key, another file.
  geometry::Pose moved = setup.robot.X_WB;
  moved.translation().y() += 0.05;
  EXPECT_NE(cached_workspace_map("wam", moved, table)->info().cache_file, file);
}

TEST(WorkspaceMap, NoCacheWritesNothing) {
  const TemporaryCache cache;
  ::setenv("TABULA_NO_CACHE", "1", 1);
  const scene::Scene setup = generated_setup();
  const auto map = cached_workspace_map("wam", setup.robot.X_WB, small_table(setup));
  EXPECT_TRUE(map->info().cache_file.empty());
  EXPECT_FALSE(std::filesystem::exists(cache.tabula_dir()));
}

}  // namespace
}  // namespace tabula::reachability

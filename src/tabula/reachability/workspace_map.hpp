// tabula::reachability — the reachable workspace: where on the table top the arm can do a
// top-down grasp.
//
// A grid over the table top in the table frame T (cells of side `resolution`, the first cell's
// corner at the table's −x −y corner). A cell is reachable when a top-down grasp at its centre,
// fingertips `grasp_height` above the table top, is: for some gripper orientation — closing axis
// along T's x or y, each also turned by π — the approach, grasp and lift poses (as
// ReachabilityChecker::grasp checks them: grasp_approach back along the gripper's z, grasp_lift
// straight up) have IK solutions, each seeded from the one before. So "reachable" in the map means
// what the grasp check means for an object grasped at that height.
//
// Built adaptively: a flood over blocks of `coarse_cell`, checked at their centres, from a
// reachable block found near a circle around the base (searched in full, as the grasp check
// does), each further block seeded from its checked neighbours' joint solutions (the seed alone:
// a pose whose neighbour's solution does not converge counts as unreachable); blocks the flood
// does not reach are unreachable. A block with a neighbour of the other value is split into
// four, down to `resolution`, so that only the boundary is checked finely. So the map is the
// reachable region connected to the start; a reachable island apart from it, or a region
// narrower than a coarse block inside blocks of the other value, can be missed (none seen for the WAM
// and the Panda over the bundled tables). Lookups are nearest-cell (no interpolation): reachable(x, y)
// is the value of the cell containing (x, y), false off the table.
//
// Maps are cached per robot (a hash of its URDF text), base pose, table and parameters: in memory
// for the process and on disk in $XDG_CACHE_HOME/tabula/ (or ~/.cache/tabula/), one file per key,
// written atomically; a file that cannot be read or does not match is ignored and rebuilt (never
// an error). TABULA_NO_CACHE=1 disables the disk cache (the memory cache stays).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tabula/geometry/pose.hpp"
#include "tabula/kinematics/inverse_kinematics.hpp"
#include "tabula/reachability/action_reachability.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::reachability {

struct WorkspaceMapParameters {
  /// m: the map's cell side (coarser for a table of more than 10^6 cells, e.g. 10 cm for a
  /// 100 m table). 1 cm: a nearest-cell lookup is then within 5 mm of the arm's
  /// boundary (agreement with the grasp check on ≥ 99 % of table points; 5 mm costs twice the
  /// build time for little more).
  double resolution = 0.01;
  /// m: the side of the blocks first checked; a power-of-two multiple of `resolution` (rounded
  /// down to one). 4 cm blocks (575 over the default table): the flood crosses the reachable
  /// region in few checks, only the boundary is refined (about 870 points for the WAM), and the
  /// small unreachable notch at the table's edge next to the WAM's base is still found (8 cm
  /// blocks miss it: 297 of 300 points agree instead of 299).
  double coarse_cell = 0.04;
  /// m, fingertips above the table top: the grasp height of a typical generated object (heights
  /// 0.04–0.15 m, fingertips grasp_depth = 0.0225 m below the top).
  double grasp_height = 0.05;
  ReachabilityParameters reach;  ///< approach and lift distances, as the grasp check uses
};

/// Bumped whenever the build or the file layout changes: older cache files are then rebuilt.
inline constexpr std::uint32_t kWorkspaceMapFormatVersion = 1;

class WorkspaceMap;
struct WorkspaceMapParameters;
std::shared_ptr<const WorkspaceMap> cached_workspace_map(const std::string& urdf_text,
                                                         const std::string& source_name,
                                                         const geometry::Pose& X_WB,
                                                         const scene::Table& table,
                                                         const WorkspaceMapParameters& parameters);

/// How a map came to be.
struct WorkspaceMapInfo {
  enum class Source { Built, MemoryCache, DiskCache };
  Source source = Source::Built;
  double build_ms = 0;          ///< wall time of the build (when built; else of the original build)
  double load_ms = 0;           ///< wall time of this lookup (reading the cache, or building)
  std::uint64_t ik_solves = 0;  ///< IK calls the build made
  int points_checked = 0;       ///< block centres checked
  std::string robot;            ///< the URDF's robot name
  std::uint64_t key = 0;        ///< the cache key (hash)
  std::filesystem::path cache_file;  ///< empty when the disk cache is off
};

class WorkspaceMap {
 public:
  /// Builds the map of `table` for `robot` at X_WB (no caching). IK options as the grasp check's.
  static WorkspaceMap build(const kinematics::RobotModel& robot, const geometry::Pose& X_WB,
                            const scene::Table& table, const WorkspaceMapParameters& parameters = {},
                            const kinematics::IkOptions& ik = {});

  /// Nearest cell: the value of the cell containing world (x, y); false off the table.
  bool reachable(double x, double y) const;
  /// (x, y) and the 8 points at `radius` around it (every 45°) are all reachable: an object of
  /// that footprint radius centred there is reachable wherever along it it is grasped.
  bool reachable_disc(double x, double y, double radius) const;

  /// The grid: cells along T's x and y, cell side, the table frame. Cell (i, j) spans
  /// T x ∈ [−size_x/2 + i·resolution, … + resolution) (likewise y); the last row and column may
  /// reach beyond the table.
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  double resolution() const { return resolution_; }
  const geometry::Pose& X_WT() const { return X_WT_; }
  const geometry::Vec2& table_size() const { return table_size_; }
  bool cell(int i, int j) const { return cells_[static_cast<std::size_t>(j) * nx_ + i] != 0; }
  /// The fraction of the table's cells that are reachable, in [0, 1].
  double reachable_fraction() const;
  /// World xy of the base (for drawing).
  const geometry::Vec2& base_xy() const { return base_xy_; }

  /// The reachable region's outline: closed polygons in world xy (the cells' edges between
  /// reachable and unreachable cells or the table edge, collinear points merged), outer
  /// boundaries counter-clockwise, holes clockwise. For drawing.
  std::vector<std::vector<geometry::Vec2>> outline() const;

  const WorkspaceMapInfo& info() const { return info_; }
  const WorkspaceMapParameters& parameters() const { return parameters_; }

  /// The cache file's bytes and back (nullptr when the text is not a map of this format).
  std::string serialize() const;
  static std::unique_ptr<WorkspaceMap> deserialize(const std::string& bytes, std::uint64_t key);

 private:
  friend std::shared_ptr<const WorkspaceMap> cached_workspace_map(
      const std::string& urdf_text, const std::string& source_name, const geometry::Pose& X_WB,
      const scene::Table& table, const WorkspaceMapParameters& parameters);
  WorkspaceMap() = default;
  int nx_ = 0, ny_ = 0;
  double resolution_ = 0;
  geometry::Pose X_WT_ = geometry::Pose::Identity();
  geometry::Vec2 table_size_ = geometry::Vec2::Zero();
  geometry::Vec2 base_xy_ = geometry::Vec2::Zero();
  std::vector<unsigned char> cells_;  ///< row-major, j * nx + i
  WorkspaceMapParameters parameters_;
  WorkspaceMapInfo info_;
};

/// The cache key: FNV-1a of the URDF text, the tool link, base pose, table pose and size, the
/// parameters and kWorkspaceMapFormatVersion.
std::uint64_t workspace_map_key(const std::string& urdf_text, const std::string& tool_link,
                                const geometry::Pose& X_WB, const scene::Table& table,
                                const WorkspaceMapParameters& parameters);

/// The disk cache directory: $XDG_CACHE_HOME/tabula, else $HOME/.cache/tabula; empty when
/// TABULA_NO_CACHE=1 or neither variable is set.
std::filesystem::path workspace_cache_directory();

/// The map for a bundled robot model (kinematics::robot_file) at X_WB over `table`, from the
/// memory cache, the disk cache or built (then stored in both). Thread-safe. Throws
/// kinematics::RobotModelError for an unknown model; a cache that cannot be read or written is
/// ignored.
std::shared_ptr<const WorkspaceMap> cached_workspace_map(const std::string& model,
                                                         const geometry::Pose& X_WB,
                                                         const scene::Table& table,
                                                         const WorkspaceMapParameters& parameters = {});
/// Same for a model read from URDF text.
std::shared_ptr<const WorkspaceMap> cached_workspace_map(const std::string& urdf_text,
                                                         const std::string& source_name,
                                                         const geometry::Pose& X_WB,
                                                         const scene::Table& table,
                                                         const WorkspaceMapParameters& parameters);

/// Maps built (not read from a cache) in this process; for tests of the cache.
std::uint64_t workspace_maps_built();
/// Forgets the memory cache (the disk cache stays); for tests.
void clear_workspace_memory_cache();

}  // namespace tabula::reachability

#include "tabula/reachability/workspace_map.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "tabula/common/output_file.hpp"
#include "tabula/predicates/gripper.hpp"

namespace tabula::reachability {
namespace {

using geometry::Pose;
using geometry::Vec2;
using geometry::Vec3;

/// The orientations tried at every point: closing axis along T's x, then y, each as it is and
/// turned by π about the gripper's z (as the grasp check tries both twins).
constexpr int kOrientations = 4;

/// IK solutions (of the approach pose) at one checked point, per orientation: seeds for the
/// points checked next to it.
struct Solution {
  bool reachable = false;
  std::array<std::optional<kinematics::JointVector>, kOrientations> q;
};

/// The grasp check's pose: pointing down, closing axis along axis_W, turned by π about the
/// gripper's z when `flip` (as ReachabilityChecker tries the parallel gripper's twin).
Pose pointing_down(const Vec3& p_W, const Vec3& axis_W, bool flip) {
  Pose X = predicates::pointing_down_pose(p_W, axis_W);
  if (flip) X.linear() = X.linear() * Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix();
  return X;
}

/// m: neighbours at most this far apart seed each other alone (see Builder::seeded_options).
constexpr double kCloseSeedStep = 0.05;
constexpr int kFarSeedAttempts = 4;

/// The turn about the gripper's z from orientation 0 to orientation o (rad).
constexpr std::array<double, kOrientations> kTurn = {0, M_PI, M_PI / 2, 3 * M_PI / 2};

class Builder {
 public:
  Builder(const kinematics::RobotModel& robot, const Pose& X_WB, const scene::Table& table,
          const WorkspaceMapParameters& parameters, const kinematics::IkOptions& ik, double step)
      : full_(robot, ik), seeded_(robot, seeded_options(ik, step)), X_BW_(X_WB.inverse()),
        table_(table), parameters_(parameters) {}

  /// Whether a top-down grasp at T-frame point p_T is reachable. `seeds`: a neighbour's
  /// solution per orientation (or nullptr); a point without any is not checked (unreachable:
  /// the map is the region connected to its start). Seeded orientations are tried first, each
  /// from its seed alone (a neighbour's solution converges at once where the pose is reachable;
  /// a full search of an unreachable pose would cost some 24 LMA runs); when they fail, the
  /// other orientations from a neighbour's solution with the last joint turned by the
  /// orientations' difference. `full`: every orientation searched as the grasp check does
  /// (the flood's start). Stops at the first orientation that reaches.
  Solution check(const Vec2& p_T,
                 const std::array<const kinematics::JointVector*, kOrientations>& seeds,
                 bool full) {
    Solution solution;
    std::vector<std::pair<int, kinematics::JointVector>> tries;
    for (int o = 0; o < kOrientations; ++o) {
      if (full) tries.emplace_back(o, full_.robot().home());
      else if (seeds[static_cast<std::size_t>(o)] != nullptr) tries.emplace_back(o, *seeds[static_cast<std::size_t>(o)]);
    }
    if (!full) {
      for (int o = 0; o < kOrientations; ++o) {
        if (seeds[static_cast<std::size_t>(o)] != nullptr) continue;
        for (int from = 0; from < kOrientations; ++from) {
          if (seeds[static_cast<std::size_t>(from)] == nullptr) continue;
          tries.emplace_back(o, turned(*seeds[static_cast<std::size_t>(from)],
                                       kTurn[static_cast<std::size_t>(o)] -
                                           kTurn[static_cast<std::size_t>(from)]));
          break;
        }
      }
    }
    if (tries.empty()) return solution;
    ++points_checked_;
    const Vec3 p_W = table_.X_WT * Vec3(p_T.x(), p_T.y(), parameters_.grasp_height);
    const Vec3 axis_x_W = table_.X_WT.linear().col(0);
    const Vec3 axis_y_W = table_.X_WT.linear().col(1);
    kinematics::IkSolver& solver = full ? full_ : seeded_;
    for (const auto& [o, seed] : tries) {
      const Pose X_WG = pointing_down(p_W, o < 2 ? axis_x_W : axis_y_W, o % 2 == 1);
      Pose approach = X_WG;
      approach.translate(Vec3(0, 0, -parameters_.reach.grasp_approach));
      Pose lift = X_WG;
      lift.pretranslate(Vec3(0, 0, parameters_.reach.grasp_lift));
      kinematics::JointVector q = seed;
      std::optional<kinematics::JointVector> first;
      bool ok = true;
      for (const Pose* pose : std::array<const Pose*, 3>{&approach, &X_WG, &lift}) {
        const kinematics::IkResult result = solver.solve(X_BW_ * *pose, q);
        ++ik_solves_;
        if (!result.found()) {
          ok = false;
          break;
        }
        q = result.q;
        if (!first) first = q;
      }
      if (ok) {
        solution.reachable = true;
        solution.q[static_cast<std::size_t>(o)] = std::move(first);
        return solution;
      }
    }
    return solution;
  }

  std::uint64_t ik_solves() const { return ik_solves_; }
  int points_checked() const { return points_checked_; }

 private:
  /// A seeded check tries the seed only where neighbours are close (4 cm blocks: where a
  /// neighbour's solution does not converge, the pose is taken as unreachable; 299 of 300 random
  /// points agree with the full check); the coarse cells of a huge table (10 cm and more) are
  /// far apart for a seed alone, so a few restarts are added.
  static kinematics::IkOptions seeded_options(kinematics::IkOptions ik, double step) {
    ik.max_attempts = step <= kCloseSeedStep ? 1 : kFarSeedAttempts;
    return ik;
  }

  /// q with the last joint turned by `angle`, wrapped by ±2π into its limits where possible.
  kinematics::JointVector turned(kinematics::JointVector q, double angle) const {
    const Eigen::Index last = q.size() - 1;
    const kinematics::JointLimits& limits = full_.robot().limits().back();
    double value = q[last] + angle;
    for (const double wrap : {0.0, -2 * M_PI, 2 * M_PI, -4 * M_PI, 4 * M_PI}) {
      if (value + wrap >= limits.lower && value + wrap <= limits.upper) {
        value += wrap;
        break;
      }
    }
    q[last] = value;
    return q;
  }

  kinematics::IkSolver full_;
  kinematics::IkSolver seeded_;
  Pose X_BW_;
  const scene::Table& table_;
  WorkspaceMapParameters parameters_;
  std::uint64_t ik_solves_ = 0;
  int points_checked_ = 0;
};

// FNV-1a, 64 bits: a stable hash (std::hash is not specified across builds).
constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

void hash_bytes(std::uint64_t& h, const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
}
void hash_double(std::uint64_t& h, double x) { hash_bytes(h, &x, sizeof x); }
void hash_string(std::uint64_t& h, const std::string& s) {
  const std::uint64_t size = s.size();
  hash_bytes(h, &size, sizeof size);
  hash_bytes(h, s.data(), s.size());
}
void hash_pose(std::uint64_t& h, const Pose& X) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) hash_double(h, X.matrix()(r, c));
  }
}

// The cache file: a magic line, then fixed-size fields in the machine's byte order (a file from
// another machine fails the checksum or the key and is rebuilt), then the cells, then the FNV-1a
// of everything before it.
constexpr char kMagic[] = "tabula-workspace-map\n";

class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    text_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put_bytes(const std::string& s) {
    put<std::uint64_t>(s.size());
    text_ += s;
  }
  std::string& text() { return text_; }

 private:
  std::string text_;
};

class Reader {
 public:
  explicit Reader(const std::string& text, std::size_t offset) : text_(text), at_(offset) {}
  template <typename T>
  bool get(T& value) {
    if (text_.size() - at_ < sizeof value) return false;
    std::memcpy(&value, text_.data() + at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  bool get_bytes(std::string& s, std::size_t limit) {
    std::uint64_t size = 0;
    if (!get(size) || size > limit || text_.size() - at_ < size) return false;
    s.assign(text_, at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
    return true;
  }
  std::size_t at() const { return at_; }

 private:
  const std::string& text_;
  std::size_t at_;
};

/// Larger than any table's grid (100 m / 1 mm each way): a corrupt size is refused, not allocated.
constexpr std::int32_t kMaxCellsPerSide = 100000;
constexpr std::uint64_t kMaxCells = 1ULL << 28;
constexpr std::size_t kMaxRobotName = 1000;
/// The most cells a map has (a 1 cm grid of 10 m × 10 m): some 10 MB while it is built.
constexpr double kMaxBuildCells = 1e6;
/// Blocks searched in full for the flood's start, those nearest a circle around the base of
/// kStartReachShare of the arm's reach bound (the sum of its links): nearer the base the arm
/// cannot bend down to the table (the WAM and the Panda), farther it cannot stretch. The WAM
/// (bound 1.2 m) and the Panda (1.2 m) reach the table top 0.3–0.85 m from their bases.
constexpr std::size_t kMaxStarts = 16;
constexpr double kStartReachShare = 0.45;

std::atomic<std::uint64_t> maps_built{0};

}  // namespace

WorkspaceMap WorkspaceMap::build(const kinematics::RobotModel& robot, const Pose& X_WB,
                                 const scene::Table& table,
                                 const WorkspaceMapParameters& parameters,
                                 const kinematics::IkOptions& ik) {
  const auto start = std::chrono::steady_clock::now();
  WorkspaceMap map;
  map.parameters_ = parameters;
  // A table far larger than an arm's reach (scenes allow 100 m sides) gets coarser cells, so
  // that the grid stays within kMaxBuildCells.
  const double least = std::sqrt(table.size.x() * table.size.y() / kMaxBuildCells);
  map.resolution_ = std::max(parameters.resolution, least);
  map.X_WT_ = table.X_WT;
  map.table_size_ = table.size;
  map.base_xy_ = X_WB.translation().head<2>();
  const double h = map.resolution_;
  map.nx_ = std::max(1, static_cast<int>(std::ceil(table.size.x() / h - 1e-9)));
  map.ny_ = std::max(1, static_cast<int>(std::ceil(table.size.y() / h - 1e-9)));
  const int nx = map.nx_;
  const int ny = map.ny_;
  const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  map.cells_.assign(cells, 0);
  int levels = 0;  // coarse blocks are 2^levels cells wide
  while ((2 << levels) * h <= parameters.coarse_cell * (1 + 1e-9)) ++levels;

  Builder builder(robot, X_WB, table, parameters, ik, (1 << levels) * h);
  std::vector<Solution> solutions;
  std::vector<int> solution_of(cells, -1);  // per cell: the check that set it
  std::vector<int> level_of(cells, -1);     // per cell: the block level that set it
  const auto index = [nx](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  // Block (bi, bj) of level l covers cells [bi·s, min(bi·s + s, n)) with s = 2^l.
  const auto check_block = [&](int level, int bi, int bj, bool full) {
    const int s = 1 << level;
    const int i0 = bi * s, j0 = bj * s;
    const int i1 = std::min(i0 + s, nx), j1 = std::min(j0 + s, ny);
    const Vec2 p_T(std::min(0.5 * (i0 + i1) * h, table.size.x()) - table.size.x() / 2,
                   std::min(0.5 * (j0 + j1) * h, table.size.y()) - table.size.y() / 2);
    // Seeds: the solution that covered the block's centre before, then the cells just outside
    // its four sides.
    std::array<const kinematics::JointVector*, kOrientations> seeds{};
    const auto offer = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= nx || j >= ny) return;
      const int id = solution_of[index(i, j)];
      if (id < 0) return;
      for (std::size_t o = 0; o < kOrientations; ++o) {
        if (seeds[o] == nullptr && solutions[static_cast<std::size_t>(id)].q[o]) {
          seeds[o] = &*solutions[static_cast<std::size_t>(id)].q[o];
        }
      }
    };
    const int ci = (i0 + i1 - 1) / 2, cj = (j0 + j1 - 1) / 2;
    offer(ci, cj);
    offer(i0 - 1, cj);
    offer(i1, cj);
    offer(ci, j0 - 1);
    offer(ci, j1);
    Solution solution = builder.check(p_T, seeds, full);
    const bool reached = solution.reachable;
    const int id = static_cast<int>(solutions.size());
    const unsigned char value = solution.reachable ? 1 : 0;
    solutions.push_back(std::move(solution));
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        map.cells_[index(i, j)] = value;
        solution_of[index(i, j)] = id;
        level_of[index(i, j)] = level;
      }
    }
    return reached;
  };

  // Coarse blocks: a flood from the first block found reachable (blocks nearest the circle of
  // kStartReachShare of the arm's reach bound around the base, searched in full, at most
  // kMaxStarts), each block checked from its checked
  // neighbours' solutions; blocks the flood does not reach are unreachable.
  {
    const int s = 1 << levels;
    const int bx = (nx + s - 1) / s, by = (ny + s - 1) / s;
    const auto centre_W = [&](int bi, int bj) {
      const Vec3 p_T((std::min((bi + 0.5) * s * h, table.size.x())) - table.size.x() / 2,
                     (std::min((bj + 0.5) * s * h, table.size.y())) - table.size.y() / 2, 0);
      return Vec2((table.X_WT * p_T).head<2>());
    };
    std::vector<std::pair<double, int>> by_distance;
    for (int bj = 0; bj < by; ++bj) {
      for (int bi = 0; bi < bx; ++bi) {
        by_distance.emplace_back(
            std::abs((centre_W(bi, bj) - map.base_xy_).norm() - kStartReachShare * robot.reach_bound()),
            bj * bx + bi);
      }
    }
    std::sort(by_distance.begin(), by_distance.end());
    std::vector<char> visited(static_cast<std::size_t>(bx) * static_cast<std::size_t>(by), 0);
    std::vector<int> queue;
    for (std::size_t k = 0; k < by_distance.size() && k < kMaxStarts && queue.empty(); ++k) {
      const int b = by_distance[k].second;
      visited[static_cast<std::size_t>(b)] = 1;
      if (check_block(levels, b % bx, b / bx, true)) queue.push_back(b);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int b = queue[head];
      const int bi = b % bx, bj = b / bx;
      for (const auto& [di, dj] : std::array<std::pair<int, int>, 4>{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}}) {
        const int ni = bi + di, nj = bj + dj;
        if (ni < 0 || nj < 0 || ni >= bx || nj >= by) continue;
        const int n = nj * bx + ni;
        if (visited[static_cast<std::size_t>(n)] != 0) continue;
        visited[static_cast<std::size_t>(n)] = 1;
        if (check_block(levels, ni, nj, false)) queue.push_back(n);
      }
    }
    for (int bj = 0; bj < by; ++bj) {  // the rest: unreachable, of the coarse level
      for (int bi = 0; bi < bx; ++bi) {
        if (visited[static_cast<std::size_t>(bj * bx + bi)] != 0) continue;
        for (int j = bj * s; j < std::min(bj * s + s, ny); ++j) {
          for (int i = bi * s; i < std::min(bi * s + s, nx); ++i) level_of[index(i, j)] = levels;
        }
      }
    }
  }
  // Split blocks on the boundary, level by level, until no block of the level borders a cell
  // of the other value.
  for (int level = levels; level >= 1; --level) {
    const int s = 1 << level;
    const int bx = (nx + s - 1) / s, by = (ny + s - 1) / s;
    bool split = true;
    while (split) {
      split = false;
      for (int bj = 0; bj < by; ++bj) {
        for (int bi = 0; bi < bx; ++bi) {
          const int i0 = bi * s, j0 = bj * s;
          const int i1 = std::min(i0 + s, nx), j1 = std::min(j0 + s, ny);
          if (level_of[index(i0, j0)] < level) continue;  // already split
          const unsigned char value = map.cells_[index(i0, j0)];
          bool border = false;
          for (int i = i0; i < i1 && !border; ++i) {
            border = (j0 > 0 && map.cells_[index(i, j0 - 1)] != value) ||
                     (j1 < ny && map.cells_[index(i, j1)] != value);
          }
          for (int j = j0; j < j1 && !border; ++j) {
            border = (i0 > 0 && map.cells_[index(i0 - 1, j)] != value) ||
                     (i1 < nx && map.cells_[index(i1, j)] != value);
          }
          if (!border) continue;
          split = true;
          for (int cj = 0; cj < 2; ++cj) {
            for (int ci = 0; ci < 2; ++ci) {
              const int ki = 2 * bi + ci, kj = 2 * bj + cj;
              if (ki * (s / 2) < nx && kj * (s / 2) < ny) check_block(level - 1, ki, kj, false);
            }
          }
        }
      }
    }
  }

  map.info_.source = WorkspaceMapInfo::Source::Built;
  map.info_.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  map.info_.load_ms = map.info_.build_ms;
  map.info_.ik_solves = builder.ik_solves();
  map.info_.points_checked = builder.points_checked();
  map.info_.robot = robot.name();
  maps_built.fetch_add(1);
  return map;
}

bool WorkspaceMap::reachable(double x, double y) const {
  const Vec3 p_T = X_WT_.inverse() * Vec3(x, y, X_WT_.translation().z());
  const double u = p_T.x() + table_size_.x() / 2, v = p_T.y() + table_size_.y() / 2;
  if (!(u >= 0 && v >= 0 && u <= table_size_.x() && v <= table_size_.y())) return false;
  const int i = std::min(nx_ - 1, static_cast<int>(u / resolution_));
  const int j = std::min(ny_ - 1, static_cast<int>(v / resolution_));
  return cell(i, j);
}

bool WorkspaceMap::reachable_disc(double x, double y, double radius) const {
  constexpr int kDirections = 8;  // every 45°
  if (!reachable(x, y)) return false;
  for (int k = 0; k < kDirections; ++k) {
    const double angle = 2 * M_PI * k / kDirections;
    if (!reachable(x + radius * std::cos(angle), y + radius * std::sin(angle))) return false;
  }
  return true;
}

double WorkspaceMap::reachable_fraction() const {
  if (cells_.empty()) return 0;
  return static_cast<double>(std::count(cells_.begin(), cells_.end(), 1)) /
         static_cast<double>(cells_.size());
}

std::vector<std::vector<Vec2>> WorkspaceMap::outline() const {
  // Directed edges of the grid's vertices (i, j), counter-clockwise around reachable cells.
  using Vertex = std::pair<int, int>;
  std::multimap<Vertex, Vertex> edges;
  const auto inside = [this](int i, int j) {
    return i >= 0 && j >= 0 && i < nx_ && j < ny_ && cell(i, j);
  };
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      if (!cell(i, j)) continue;
      if (!inside(i, j - 1)) edges.emplace(Vertex{i, j}, Vertex{i + 1, j});
      if (!inside(i + 1, j)) edges.emplace(Vertex{i + 1, j}, Vertex{i + 1, j + 1});
      if (!inside(i, j + 1)) edges.emplace(Vertex{i + 1, j + 1}, Vertex{i, j + 1});
      if (!inside(i - 1, j)) edges.emplace(Vertex{i, j + 1}, Vertex{i, j});
    }
  }
  const auto to_world = [this](const Vertex& v) {
    const double x = std::min(v.first * resolution_, table_size_.x()) - table_size_.x() / 2;
    const double y = std::min(v.second * resolution_, table_size_.y()) - table_size_.y() / 2;
    const Vec3 p_W = X_WT_ * Vec3(x, y, 0);
    return Vec2(p_W.x(), p_W.y());
  };
  std::vector<std::vector<Vec2>> polygons;
  while (!edges.empty()) {
    auto it = edges.begin();
    const Vertex first = it->first;
    std::vector<Vertex> loop = {first};
    Vertex at = it->second;
    edges.erase(it);
    while (at != first) {
      loop.push_back(at);
      auto next = edges.find(at);
      if (next == edges.end()) break;  // cannot happen: every vertex has as many in as out
      at = next->second;
      edges.erase(next);
    }
    // Merge collinear vertices (the staircase's straight runs).
    std::vector<Vec2> polygon;
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vertex& a = loop[(k + n - 1) % n];
      const Vertex& b = loop[k];
      const Vertex& c = loop[(k + 1) % n];
      const long cross = static_cast<long>(b.first - a.first) * (c.second - b.second) -
                         static_cast<long>(b.second - a.second) * (c.first - b.first);
      if (cross != 0) polygon.push_back(to_world(b));
    }
    if (polygon.size() >= 3) polygons.push_back(std::move(polygon));
  }
  return polygons;
}

std::string WorkspaceMap::serialize() const {
  Writer w;
  w.text() = kMagic;
  w.put(kWorkspaceMapFormatVersion);
  w.put(info_.key);
  w.put<std::int32_t>(nx_);
  w.put<std::int32_t>(ny_);
  w.put(resolution_);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) w.put(X_WT_.matrix()(r, c));
  }
  w.put(table_size_.x());
  w.put(table_size_.y());
  w.put(base_xy_.x());
  w.put(base_xy_.y());
  w.put(parameters_.resolution);
  w.put(parameters_.coarse_cell);
  w.put(parameters_.grasp_height);
  w.put(parameters_.reach.grasp_approach);
  w.put(parameters_.reach.grasp_lift);
  w.put(info_.build_ms);
  w.put(info_.ik_solves);
  w.put<std::int32_t>(info_.points_checked);
  w.put_bytes(info_.robot);
  w.put_bytes(std::string(cells_.begin(), cells_.end()));
  std::uint64_t h = kFnvOffset;
  hash_bytes(h, w.text().data(), w.text().size());
  w.put(h);
  return std::move(w.text());
}

std::unique_ptr<WorkspaceMap> WorkspaceMap::deserialize(const std::string& bytes,
                                                        std::uint64_t key) {
  const std::size_t magic = std::strlen(kMagic);
  if (bytes.size() < magic + sizeof(std::uint64_t) || bytes.compare(0, magic, kMagic) != 0) {
    return nullptr;
  }
  std::uint64_t stored_hash = 0;
  std::memcpy(&stored_hash, bytes.data() + bytes.size() - sizeof stored_hash, sizeof stored_hash);
  std::uint64_t h = kFnvOffset;
  hash_bytes(h, bytes.data(), bytes.size() - sizeof stored_hash);
  if (h != stored_hash) return nullptr;
  Reader r(bytes, magic);
  std::unique_ptr<WorkspaceMap> map(new WorkspaceMap());
  std::uint32_t version = 0;
  std::int32_t nx = 0, ny = 0, points = 0;
  if (!r.get(version) || version != kWorkspaceMapFormatVersion) return nullptr;
  if (!r.get(map->info_.key) || map->info_.key != key) return nullptr;
  if (!r.get(nx) || !r.get(ny) || nx <= 0 || ny <= 0 || nx > kMaxCellsPerSide ||
      ny > kMaxCellsPerSide) {
    return nullptr;
  }
  map->nx_ = nx;
  map->ny_ = ny;
  bool ok = r.get(map->resolution_);
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 4; ++c) ok = ok && r.get(map->X_WT_.matrix()(row, c));
  }
  ok = ok && r.get(map->table_size_.x()) && r.get(map->table_size_.y()) &&
       r.get(map->base_xy_.x()) && r.get(map->base_xy_.y()) &&
       r.get(map->parameters_.resolution) && r.get(map->parameters_.coarse_cell) &&
       r.get(map->parameters_.grasp_height) && r.get(map->parameters_.reach.grasp_approach) &&
       r.get(map->parameters_.reach.grasp_lift) && r.get(map->info_.build_ms) &&
       r.get(map->info_.ik_solves) && r.get(points);
  std::string cells;
  ok = ok && r.get_bytes(map->info_.robot, kMaxRobotName) && r.get_bytes(cells, kMaxCells);
  const std::size_t expected = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  if (!ok || cells.size() != expected || r.at() + sizeof stored_hash != bytes.size() ||
      !(map->resolution_ > 0)) {
    return nullptr;
  }
  map->info_.points_checked = points;
  map->cells_.assign(cells.begin(), cells.end());
  for (unsigned char& c : map->cells_) c = c != 0 ? 1 : 0;
  map->info_.source = WorkspaceMapInfo::Source::DiskCache;
  return map;
}

std::uint64_t workspace_map_key(const std::string& urdf_text, const std::string& tool_link,
                                const Pose& X_WB, const scene::Table& table,
                                const WorkspaceMapParameters& parameters) {
  std::uint64_t h = kFnvOffset;
  const std::uint32_t version = kWorkspaceMapFormatVersion;
  hash_bytes(h, &version, sizeof version);
  hash_string(h, urdf_text);
  hash_string(h, tool_link);
  hash_pose(h, X_WB);
  hash_pose(h, table.X_WT);
  hash_double(h, table.size.x());
  hash_double(h, table.size.y());
  hash_double(h, parameters.resolution);
  hash_double(h, parameters.coarse_cell);
  hash_double(h, parameters.grasp_height);
  hash_double(h, parameters.reach.grasp_approach);
  hash_double(h, parameters.reach.grasp_lift);
  return h;
}

std::filesystem::path workspace_cache_directory() {
  const char* off = std::getenv("TABULA_NO_CACHE");
  if (off != nullptr && std::string(off) == "1") return {};
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  // The XDG spec: a relative path is invalid and is ignored.
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "tabula";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::filesystem::path(home) / ".cache" / "tabula";
  return {};
}

namespace {

std::mutex cache_mutex;
std::map<std::uint64_t, std::shared_ptr<const WorkspaceMap>>& memory_cache() {
  static std::map<std::uint64_t, std::shared_ptr<const WorkspaceMap>> cache;
  return cache;
}

std::string key_text(std::uint64_t key) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key));
  return text;
}

std::optional<std::string> read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(text).str();
}

}  // namespace

std::shared_ptr<const WorkspaceMap> cached_workspace_map(const std::string& urdf_text,
                                                         const std::string& source_name,
                                                         const Pose& X_WB,
                                                         const scene::Table& table,
                                                         const WorkspaceMapParameters& parameters) {
  const auto start = std::chrono::steady_clock::now();
  const std::string tool = "tool";
  const std::uint64_t key = workspace_map_key(urdf_text, tool, X_WB, table, parameters);
  const auto elapsed = [&start] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  std::lock_guard<std::mutex> lock(cache_mutex);
  auto& cache = memory_cache();
  if (auto it = cache.find(key); it != cache.end()) {
    auto copy = std::make_shared<WorkspaceMap>(*it->second);
    copy->info_.source = WorkspaceMapInfo::Source::MemoryCache;
    copy->info_.load_ms = elapsed();
    return copy;
  }
  const std::filesystem::path directory = workspace_cache_directory();
  const std::filesystem::path file =
      directory.empty() ? std::filesystem::path()
                        : directory / ("workspace-" + key_text(key) + ".map");
  std::shared_ptr<WorkspaceMap> map;
  if (!file.empty()) {
    if (const std::optional<std::string> bytes = read_whole(file)) {
      map = WorkspaceMap::deserialize(*bytes, key);
    }
  }
  if (!map) {
    const kinematics::RobotModel robot =
        kinematics::RobotModel::from_urdf_string(urdf_text, source_name, tool);
    map = std::make_shared<WorkspaceMap>(WorkspaceMap::build(robot, X_WB, table, parameters));
    map->info_.key = key;
    if (!file.empty()) {
      std::error_code error;
      std::filesystem::create_directories(directory, error);
      try {
        if (!error) common::write_file(file, map->serialize());
      } catch (const common::OutputError&) {
        // A cache that cannot be written is no error: the next run builds the map again.
      }
    }
  }
  map->info_.cache_file = file;
  map->info_.load_ms = elapsed();
  cache[key] = map;
  return map;
}

std::shared_ptr<const WorkspaceMap> cached_workspace_map(const std::string& model,
                                                         const Pose& X_WB,
                                                         const scene::Table& table,
                                                         const WorkspaceMapParameters& parameters) {
  const std::filesystem::path path = kinematics::robot_file(model);
  const std::optional<std::string> text = read_whole(path);
  if (!text) throw kinematics::RobotModelError(path.string() + ": cannot read the robot model");
  return cached_workspace_map(*text, path.filename().string(), X_WB, table, parameters);
}

std::uint64_t workspace_maps_built() { return maps_built.load(); }

void clear_workspace_memory_cache() {
  std::lock_guard<std::mutex> lock(cache_mutex);
  memory_cache().clear();
}

}  // namespace tabula::reachability

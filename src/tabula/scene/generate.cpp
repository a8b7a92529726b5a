#include "tabula/scene/generate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabula::scene {
namespace {

using geometry::Vec2;
using geometry::Vec3;

// The table and robot of the bundled scenes (data/scenes/original).
const Vec3 kTableCentre_W(0.8, 0.0, 0.74);
const Vec2 kTableSize(0.9, 1.0);
const Vec3 kRobotBase_W(0.1, 0.0, 1.071);

// Tabletop object sizes (metres). Every object fits the default gripper across its narrow side:
// 0.08 ≤ opening − 2·width_margin = 0.10 − 2·0.005.
constexpr double kBoxMinSide = 0.04;
constexpr double kBoxMaxSide = 0.12;
constexpr double kBoxMaxNarrowSide = 0.08;
constexpr double kBoxMinHeight = 0.04;
constexpr double kBoxMaxHeight = 0.15;
constexpr double kCylinderMinRadius = 0.02;
constexpr double kCylinderMaxRadius = 0.04;
constexpr double kCylinderMinHeight = 0.05;
constexpr double kCylinderMaxHeight = 0.15;
constexpr double kCylinderProbability = 0.3;

/// Least clearance between objects that do not rest on each other.
constexpr double kMinClearance = 0.002;
/// Added to the clearance so that the solids' distance, computed by another method, is surely
/// at least kMinClearance.
constexpr double kClearanceSlack = 1e-6;
/// Random placements tried per object (on the table, or on one supporter) before giving up.
constexpr int kAttemptsPerObject = 20000;
/// A stacked object's centre is at most this far from its supporter's along x and y.
constexpr double kStackMaxOffset = 0.01;

/// Uniform numbers from std::mt19937_64, whose output sequence the standard fixes (unlike the
/// standard distributions), so a seed gives the same scene everywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one output.
  double uniform() {
    constexpr int kUnusedBits = 11;
    constexpr double kTwoToMinus53 = 0x1.0p-53;
    return static_cast<double>(engine_() >> kUnusedBits) * kTwoToMinus53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool chance(double p) { return uniform() < p; }
  std::size_t index(std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(uniform() * static_cast<double>(n)));
  }

 private:
  std::mt19937_64 engine_;
};

/// Every generated object is upright (rotated about z only), so its solid is exactly its
/// footprint extruded from bottom to top, and distances need no general collision query.
struct Prism {
  std::vector<Vec2> footprint;  ///< counter-clockwise, world xy
  Vec2 centre = Vec2::Zero();
  double radius_xy = 0;  ///< of the footprint around the centre
  double bottom = 0;
  double top = 0;
};

struct Placed {
  Prism prism;
  bool on_table = true;
  bool supports = false;  ///< something rests on it
};

Shape random_shape(Random& random, bool cylinder) {
  Shape shape;
  if (cylinder) {
    shape.kind = ShapeKind::Cylinder;
    shape.radius = random.uniform(kCylinderMinRadius, kCylinderMaxRadius);
    shape.height = random.uniform(kCylinderMinHeight, kCylinderMaxHeight);
  } else {
    shape.kind = ShapeKind::Box;
    const double narrow = random.uniform(kBoxMinSide, kBoxMaxNarrowSide);
    const double wide = random.uniform(narrow, kBoxMaxSide);
    shape.size = Vec3(narrow, wide, random.uniform(kBoxMinHeight, kBoxMaxHeight));
  }
  return shape;
}

double shape_height(const Shape& shape) {
  return shape.kind == ShapeKind::Cylinder ? shape.height : shape.size.z();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// p inside (or on) the counter-clockwise convex polygon.
bool inside_convex(const std::vector<Vec2>& polygon, const Vec2& p) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (cross(polygon[(i + 1) % polygon.size()] - polygon[i], p - polygon[i]) < 0) return false;
  }
  return true;
}

bool all_inside(const std::vector<Vec2>& polygon, const std::vector<Vec2>& points) {
  return std::all_of(points.begin(), points.end(),
                     [&](const Vec2& p) { return inside_convex(polygon, p); });
}

/// Some edge normal of a or b separates the two convex polygons.
bool separated(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const auto has_separating_edge = [](const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 edge = p[(i + 1) % p.size()] - p[i];
      // p lies left of its own (counter-clockwise) edges: q wholly right of one is apart.
      if (std::all_of(q.begin(), q.end(),
                      [&](const Vec2& v) { return cross(edge, v - p[i]) < 0; })) {
        return true;
      }
    }
    return false;
  };
  return has_separating_edge(a, b) || has_separating_edge(b, a);
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/// Euclidean distance between convex polygons (0 when they overlap or touch).
double polygon_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (!separated(a, b)) return 0;
  double least = std::numeric_limits<double>::infinity();
  const auto vertices_to_edges = [&](const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    for (const Vec2& v : p) {
      for (std::size_t i = 0; i < q.size(); ++i) {
        least = std::min(least, point_segment_distance(v, q[i], q[(i + 1) % q.size()]));
      }
    }
  };
  vertices_to_edges(a, b);
  vertices_to_edges(b, a);
  return least;
}

/// Distance between two upright prisms: footprint distance and vertical gap combined.
double prism_distance(const Prism& a, const Prism& b) {
  const double gap_z = std::max(0.0, std::max(a.bottom, b.bottom) - std::min(a.top, b.top));
  return std::hypot(polygon_distance(a.footprint, b.footprint), gap_z);
}

class Generator {
 public:
  explicit Generator(const GenerateOptions& options) : options_(options), random_(options.seed) {
    scene_.table.X_WT = geometry::pose_from_xyz_rpy(kTableCentre_W, Vec3::Zero());
    scene_.table.size = kTableSize;
    scene_.robot.model = "wam";
    scene_.robot.X_WB = geometry::pose_from_xyz_rpy(kRobotBase_W, Vec3::Zero());
    const Vec2 half = kTableSize / 2;
    const Vec2 centre = kTableCentre_W.head<2>();
    table_outline_ = {centre + Vec2(-half.x(), -half.y()), centre + Vec2(half.x(), -half.y()),
                      centre + Vec2(half.x(), half.y()), centre + Vec2(-half.x(), half.y())};
    table_min_ = centre - half;
    table_max_ = centre + half;
  }

  Scene run() {
    for (int i = 0; i < options_.objects; ++i) place(i);
    return scene_;
  }

 private:
  void place(int index) {
    const bool cylinder = random_.chance(kCylinderProbability);
    SceneObject object;
    object.id = (cylinder ? "cyl" : "box") + std::to_string(index);
    object.shape = random_shape(random_, cylinder);
    // The footprint of the solid at the origin, turned and moved for each candidate pose.
    object.X_WO = geometry::Pose::Identity();
    const std::vector<Vec2> local_footprint = geometry::footprint(solid_of(object));
    if (random_.chance(options_.stack_probability) && try_stack(object, local_footprint)) return;
    if (try_on_table(object, local_footprint)) return;
    throw std::invalid_argument(no_room_message(index));
  }

  /// Why object `placed` (0-based) found no room, and what to change: the table (fixed here)
  /// or the spread square, whichever is smaller, limits where objects go.
  std::string no_room_message(int placed) const {
    const auto text = [](double x) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%g", x);
      return std::string(buffer);
    };
    // The square then holds the table (or the region's box).
    double covering_spread = kTableSize.maxCoeff() / 2;
    if (options_.region) {
      const Vec2 lo = options_.region->min.cwiseMax(table_min_) - options_.region->centre;
      const Vec2 hi = options_.region->max.cwiseMin(table_max_) - options_.region->centre;
      covering_spread = std::max({-lo.x(), -lo.y(), hi.x(), hi.y(), 0.0});
    }
    const std::string table = text(kTableSize.x()) + " × " + text(kTableSize.y()) + " m table";
    const std::string head = std::to_string(options_.objects) + " objects do not fit ";
    const std::string tail =
        "; placed " + std::to_string(placed) + ", no room found for the next in " +
        std::to_string(kAttemptsPerObject) + " tries" +
        (options_.region ? " " + options_.region->description : std::string());
    if (options_.spread >= covering_spread) {
      return head + "on the " + table + " (the spread " + text(options_.spread) +
             " m already covers the whole table" + tail +
             "): use fewer --objects or a higher --stack-prob (the generator's table is fixed)";
    }
    return head + "within the spread " + text(options_.spread) + " m on the " + table + tail +
           ": use a larger --spread (" + text(covering_spread) +
           " m covers the whole table), fewer --objects or a higher --stack-prob";
  }

  /// On the table: centre uniform in the spread square (with a region: around its centre,
  /// clipped to its box), yaw uniform, footprint on the table (and in the region).
  bool try_on_table(SceneObject& object, const std::vector<Vec2>& local_footprint) {
    const double half_height = shape_height(object.shape) / 2;
    Vec2 lo = kTableCentre_W.head<2>() - Vec2::Constant(options_.spread);
    Vec2 hi = kTableCentre_W.head<2>() + Vec2::Constant(options_.spread);
    if (options_.region) {
      lo = (options_.region->centre - Vec2::Constant(options_.spread)).cwiseMax(options_.region->min);
      hi = (options_.region->centre + Vec2::Constant(options_.spread)).cwiseMin(options_.region->max);
      if (!(lo.x() <= hi.x() && lo.y() <= hi.y())) return false;
    }
    for (int attempt = 0; attempt < kAttemptsPerObject; ++attempt) {
      const Vec3 xyz(options_.region ? random_.uniform(lo.x(), hi.x())
                                     : kTableCentre_W.x() + random_.uniform(-options_.spread, options_.spread),
                     options_.region ? random_.uniform(lo.y(), hi.y())
                                     : kTableCentre_W.y() + random_.uniform(-options_.spread, options_.spread),
                     kTableCentre_W.z() + half_height);
      const double yaw = random_.uniform(-std::numbers::pi, std::numbers::pi);
      const Prism prism = make_prism(local_footprint, xyz, yaw, half_height);
      if (!all_inside(table_outline_, prism.footprint)) continue;
      if (!clear_of_others(prism, std::nullopt)) continue;
      if (!in_region(prism)) continue;
      object.X_WO = geometry::pose_from_xyz_rpy(xyz, Vec3(0, 0, yaw));
      add(std::move(object), Placed{prism, true, false});
      return true;
    }
    return false;
  }

  /// On a random free top of an object on the table, whose footprint holds this one's.
  bool try_stack(SceneObject& object, const std::vector<Vec2>& local_footprint) {
    std::vector<std::size_t> candidates;
    const double area = geometry::polygon_area(local_footprint);
    for (std::size_t j = 0; j < placed_.size(); ++j) {
      if (placed_[j].on_table && !placed_[j].supports &&
          geometry::polygon_area(placed_[j].prism.footprint) > area) {
        candidates.push_back(j);
      }
    }
    if (candidates.empty()) return false;
    const std::size_t supporter = candidates[random_.index(candidates.size())];
    const Prism& base = placed_[supporter].prism;
    const double half_height = shape_height(object.shape) / 2;
    for (int attempt = 0; attempt < kAttemptsPerObject; ++attempt) {
      const Vec3 xyz(scene_.objects[supporter].X_WO.translation().x() +
                         random_.uniform(-kStackMaxOffset, kStackMaxOffset),
                     scene_.objects[supporter].X_WO.translation().y() +
                         random_.uniform(-kStackMaxOffset, kStackMaxOffset),
                     base.top + half_height);
      const double yaw = random_.uniform(-std::numbers::pi, std::numbers::pi);
      const Prism prism = make_prism(local_footprint, xyz, yaw, half_height);
      if (!all_inside(base.footprint, prism.footprint)) continue;
      if (!clear_of_others(prism, supporter)) continue;
      if (!in_region(prism)) continue;
      object.X_WO = geometry::pose_from_xyz_rpy(xyz, Vec3(0, 0, yaw));
      placed_[supporter].supports = true;
      add(std::move(object), Placed{prism, false, false});
      return true;
    }
    return false;
  }

  bool in_region(const Prism& prism) const {
    return !options_.region ||
           options_.region->contains(prism.centre.x(), prism.centre.y(), prism.radius_xy);
  }

  static Prism make_prism(const std::vector<Vec2>& local_footprint, const Vec3& xyz, double yaw,
                          double half_height) {
    Prism prism;
    const Eigen::Rotation2Dd rotation(yaw);
    prism.centre = xyz.head<2>();
    for (const Vec2& p : local_footprint) {
      prism.footprint.push_back(prism.centre + rotation * p);
      prism.radius_xy = std::max(prism.radius_xy, p.norm());
    }
    prism.bottom = xyz.z() - half_height;
    prism.top = xyz.z() + half_height;
    return prism;
  }

  /// At least kMinClearance (plus slack for rounding) from every placed object but the supporter.
  bool clear_of_others(const Prism& candidate, std::optional<std::size_t> supporter) const {
    for (std::size_t j = 0; j < placed_.size(); ++j) {
      if (supporter && j == *supporter) continue;
      const Prism& other = placed_[j].prism;
      const double reach = candidate.radius_xy + other.radius_xy + kMinClearance + kClearanceSlack;
      if ((candidate.centre - other.centre).squaredNorm() > reach * reach) continue;
      if (prism_distance(candidate, other) < kMinClearance + kClearanceSlack) return false;
    }
    return true;
  }

  void add(SceneObject object, Placed placed) {
    scene_.objects.push_back(std::move(object));
    placed_.push_back(std::move(placed));
  }

  GenerateOptions options_;
  Random random_;
  Scene scene_;
  std::vector<Placed> placed_;
  std::vector<Vec2> table_outline_;
  Vec2 table_min_ = Vec2::Zero(), table_max_ = Vec2::Zero();
};

}  // namespace

double effective_spread(const GenerateOptions& options) {
  if (options.spread != 0) return options.spread;
  return std::max(kMinAutoSpread,
                  kAutoSpreadPerSqrtObject * std::sqrt(static_cast<double>(std::max(options.objects, 0))));
}

Scene generate_scene(const GenerateOptions& requested) {
  GenerateOptions options = requested;
  if (options.objects < 0) throw std::invalid_argument("the number of objects must be >= 0");
  options.spread = effective_spread(requested);
  if (!(options.spread > 0)) throw std::invalid_argument("the spread must be positive");
  if (!(options.stack_probability >= 0 && options.stack_probability <= 1)) {
    throw std::invalid_argument("the stack probability must be in [0, 1]");
  }
  if (options.region && !options.region->contains) {
    throw std::invalid_argument("the placement region has no test");
  }
  return Generator(options).run();
}

}  // namespace tabula::scene

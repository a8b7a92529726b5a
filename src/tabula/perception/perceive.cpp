// From segments to a scene: the world frame, the table, the object models (perceive.hpp).
#include "tabula/perception/perceive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "tabula/common/input_file.hpp"
#include "tabula/geometry/convex_solid.hpp"

namespace tabula::perception {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using Json = nlohmann::ordered_json;

/// The robot relative to the table edge nearest the camera, as in data/scenes/paper_fig1.json
/// (table centre x 0.8, half length 0.45, base at x 0.1 and 0.331 m above the 0.74 m top).
constexpr double kRobotBehindEdge_m = 0.25;
constexpr double kRobotAboveTable_m = 0.331;
/// An object whose lowest visible point is this far above the table may stand on another.
constexpr double kStackGap_m = 0.02;
/// A supporting object's top may be this far above the supported one's lowest point (noise).
constexpr double kStackTolerance_m = 0.01;
/// The robust lowest and top points of a segment leave out this fraction at each end.
constexpr double kRobustQuantile = 0.02;
/// The hull's input is thinned to one point per cell of this size (the hull is the same to
/// within it, and 10^4 points become 10^2: fewer hull vertices keep the predicates fast).
constexpr double kHullCell_m = 0.01;
/// Objects' lowest extent: the hull needs thickness; anything flatter than this is dropped.
constexpr double kMinObjectHeight_m = 0.005;
/// Two segments' models that interpenetrate with footprints overlapping by at most this much
/// (along the axis where they overlap least) are touching objects: noise and the crease band's
/// split (crease_split.hpp) leave a few millimetres of overlap. They are cut apart at the
/// middle of the overlap. Deeper overlaps are one object in two segments: merged.
constexpr double kMaxTouchOverlap_m = 0.015;
/// Footprint edges shorter than this give no direction for the bounding rectangle (noise).
constexpr double kMinEdge_m = 1e-6;
/// A box-like footprint fills at least this fraction of its smallest bounding rectangle (a
/// noisy box's hull: 0.95 and more; a cylinder's disc: pi/4 = 0.79).
constexpr double kBoxFill = 0.9;
/// A flat top (as segmentation.cpp's rule for what rests on a top): of the points within
/// kTopBand_m of the top, at least kFlatTopFraction lie within kTopFaceTolerance_m of it (box
/// tops 0.78-0.88 on mOSD; a carton's gable or a bottle's shoulder about 0.5).
constexpr double kTopBand_m = 0.015;
constexpr double kTopFaceTolerance_m = 0.006;
constexpr double kFlatTopFraction = 0.65;
/// Enough rounds of trimming and merging for any table (each one resolves a pair).
constexpr std::size_t kMaxResolveRoundsPerSegment = 4;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

[[noreturn]] void fail(const std::string& file, const std::string& problem) {
  throw CloudError(file + ": " + problem);
}

/// One point per cell (the first in order), deterministic.
std::vector<Vec3> thinned(const std::vector<Vec3>& points) {
  std::unordered_set<std::int64_t> seen;
  std::vector<Vec3> out;
  constexpr std::int64_t kSpan = 1 << 20;
  for (const Vec3& p : points) {
    const std::int64_t ix = static_cast<std::int64_t>(std::floor(p.x() / kHullCell_m)) + kSpan;
    const std::int64_t iy = static_cast<std::int64_t>(std::floor(p.y() / kHullCell_m)) + kSpan;
    const std::int64_t iz = static_cast<std::int64_t>(std::floor(p.z() / kHullCell_m)) + kSpan;
    if (seen.insert((ix * 2 * kSpan + iy) * 2 * kSpan + iz).second) out.push_back(p);
  }
  return out;
}

/// Grid (metres) the hull's input is snapped to when the exact hull fails numerically (noisy
/// points a hair off one plane): far below the sensor's noise, and coarse enough that nearly
/// coplanar points become exactly coplanar.
constexpr double kHullSnap_m = 0.001;

/// `points` snapped to the kHullSnap_m grid, duplicates removed (first kept), deterministic.
std::vector<Vec3> snapped(const std::vector<Vec3>& points) {
  std::vector<Vec3> out;
  std::unordered_set<std::int64_t> seen;
  constexpr std::int64_t kSpan = 1 << 20;
  for (const Vec3& p : points) {
    const Vec3 q = (p / kHullSnap_m).array().round() * kHullSnap_m;
    const std::int64_t ix = std::llround(q.x() / kHullSnap_m) + kSpan;
    const std::int64_t iy = std::llround(q.y() / kHullSnap_m) + kSpan;
    const std::int64_t iz = std::llround(q.z() / kHullSnap_m) + kSpan;
    if (seen.insert((ix * 2 * kSpan + iy) * 2 * kSpan + iz).second) out.push_back(q);
  }
  return out;
}

/// The convex hull of `points`; when the exact hull fails numerically (ConvexSolid::hull_of's
/// runtime_error on nearly degenerate noisy input), the hull of the points snapped to a 1 mm
/// grid, and failing that the prism of `footprint` (a convex polygon, world xy) from `bottom`
/// to `top`. Throws std::invalid_argument for a flat sliver (as hull_of).
geometry::ConvexSolid robust_hull(const std::vector<Vec3>& points, const std::vector<Vec2>& footprint,
                                  double bottom, double top) {
  try {
    return geometry::ConvexSolid::hull_of(points);
  } catch (const std::runtime_error&) {
  }
  try {
    return geometry::ConvexSolid::hull_of(snapped(points));
  } catch (const std::runtime_error&) {
  }
  std::vector<Vec3> prism;
  for (const Vec2& q : footprint) {
    prism.emplace_back(q.x(), q.y(), bottom);
    prism.emplace_back(q.x(), q.y(), top);
  }
  return geometry::ConvexSolid::hull_of(snapped(prism));
}

struct Segment {
  std::vector<Vec3> points_W;
  std::vector<Vec2> footprint;  ///< 2-D hull of the points' xy
  double lowest = 0;
  double top = 0;
  /// Robust extremes (kRobustQuantile and 1 − it of the heights) for stacking decisions: the
  /// crease band's split (crease_split.hpp) gives a support a few points of what stands on it.
  double robust_lowest = 0;
  double robust_top = 0;
};

/// The height of the support segments[k] stands on: the table, or for a segment whose (robust)
/// lowest point is kStackGap_m above the table, the highest robust top of the segments under
/// its footprint that are not above its lowest point (by kStackTolerance_m); `support` is set
/// to the index of that segment (or stays −1).
double support_height(const std::vector<Segment>& segments, std::size_t k, double table_top, int& support) {
  const Segment& g = segments[k];
  double bottom = table_top;
  support = -1;
  if (g.robust_lowest - table_top <= kStackGap_m || g.footprint.size() < 3) return bottom;
  for (std::size_t j = 0; j < segments.size(); ++j) {
    const Segment& below = segments[j];
    if (j == k || below.footprint.size() < 3 || below.robust_top > g.robust_lowest + kStackTolerance_m) continue;
    if (below.robust_top > bottom && geometry::convex_intersection_area(g.footprint, below.footprint) > 0) {
      bottom = below.robust_top;
      support = static_cast<int>(j);
    }
  }
  return bottom;
}

/// The axis (unit, in xy) along which two convex polygons overlap least, oriented from p to q,
/// and the overlap's two ends along it: p's far end and q's near end.
struct OverlapAxis {
  Vec2 axis = Vec2::UnitX();
  double p_end = 0, q_start = 0;
  double overlap() const { return p_end - q_start; }
};
OverlapAxis least_overlap_axis(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  OverlapAxis best;
  double best_overlap = 1e300;
  for (const std::vector<Vec2>* polygon : {&p, &q}) {
    const std::size_t n = polygon->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = (*polygon)[(i + 1) % n] - (*polygon)[i];
      if (e.norm() < 1e-9) continue;
      Vec2 axis = Vec2(-e.y(), e.x()).normalized();
      double plo = 1e300, phi = -1e300, qlo = 1e300, qhi = -1e300;
      for (const Vec2& v : p) {
        plo = std::min(plo, axis.dot(v));
        phi = std::max(phi, axis.dot(v));
      }
      for (const Vec2& v : q) {
        qlo = std::min(qlo, axis.dot(v));
        qhi = std::max(qhi, axis.dot(v));
      }
      if (plo + phi > qlo + qhi) {  // orient from p to q
        axis = -axis;
        std::swap(plo, phi);
        plo = -plo;
        phi = -phi;
        std::swap(qlo, qhi);
        qlo = -qlo;
        qhi = -qhi;
      }
      const double overlap = phi - qlo;
      if (overlap < best_overlap) {
        best_overlap = overlap;
        best.axis = axis;
        best.p_end = phi;
        best.q_start = qlo;
      }
    }
  }
  return best;
}

/// The axes (unit, counter-clockwise pair) of the smallest-area rectangle around `footprint`
/// (a convex polygon, at least 3 vertices): one side lies along a hull edge (rotating calipers),
/// the first axis along the rectangle's longer side. The footprint's points' principal axis
/// (PCA) is no orientation for a square or a round footprint (both eigenvalues equal: any
/// axis, often the diagonal, 41 % wider than the side, which then fails the grasp's width);
/// the rectangle is a box's own axes whatever its aspect.
std::pair<Vec2, Vec2> footprint_axes(const std::vector<Vec2>& footprint) {
  double best_area = std::numeric_limits<double>::infinity();
  Vec2 major = Vec2::UnitX();
  const std::size_t n = footprint.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = footprint[(i + 1) % n] - footprint[i];
    if (e.norm() < kMinEdge_m) continue;
    const Vec2 a = e.normalized();
    const Vec2 b(-a.y(), a.x());
    double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
    for (const Vec2& q : footprint) {
      alo = std::min(alo, a.dot(q));
      ahi = std::max(ahi, a.dot(q));
      blo = std::min(blo, b.dot(q));
      bhi = std::max(bhi, b.dot(q));
    }
    const double area = (ahi - alo) * (bhi - blo);
    if (area < best_area) {
      best_area = area;
      major = ahi - alo >= bhi - blo ? a : b;
    }
  }
  // One of the two opposite directions, chosen by the sign of the larger coordinate (so that
  // jitter of the footprint does not turn the pose by half a turn).
  if ((std::abs(major.x()) >= std::abs(major.y()) ? major.x() : major.y()) < 0) major = -major;
  return {major, Vec2(-major.y(), major.x())};
}

/// Whether segments[g]'s model is a box: its footprint fills its smallest bounding rectangle
/// (area `rectangle_area`) and its top (ending at `top`) is flat. Then the box of that rectangle
/// from the support to the top is the model: the hull of noisy points is a box with rounded,
/// jittering corners, whose outline the predicates' axes (predicates/object_model.hpp: the
/// footprint's principal axis) follow no better than PCA does a square's; and a box has 8
/// vertices, not ~50 (the predicates' time grows with them).
bool box_like(const Segment& g, double top, double rectangle_area) {
  if (!(rectangle_area > 0) || geometry::polygon_area(g.footprint) < kBoxFill * rectangle_area) {
    return false;
  }
  std::size_t in_band = 0, on_face = 0;
  for (const Vec3& p : g.points_W) {
    if (p.z() < top - kTopBand_m) continue;
    ++in_band;
    if (p.z() >= top - kTopFaceTolerance_m) ++on_face;
  }
  return in_band > 0 && static_cast<double>(on_face) >= kFlatTopFraction * static_cast<double>(in_band);
}

/// The model of segments[k] (perceive.hpp), or nothing for a flat sliver; with `allow_box`, a
/// box when the segment is box-like (box_like()), else the hull.
std::optional<scene::SceneObject> model_of(const std::vector<Segment>& segments, std::size_t k,
                                           double table_top, bool allow_box) {
  const Segment& g = segments[k];
  int support = -1;
  const double bottom = support_height(segments, k, table_top, support);  // points below: clamped up
  // A support's top is its robust top (what stands on it starts there).
  double top = g.top;
  for (std::size_t j = 0; j < segments.size(); ++j) {
    int under = -1;
    if (j != k) (void)support_height(segments, j, table_top, under);
    if (under == static_cast<int>(k)) top = std::min(top, g.robust_top);
  }
  if (top - bottom < kMinObjectHeight_m || g.footprint.size() < 3) return std::nullopt;
  // The axes on the table plane: those of the footprint's smallest bounding rectangle, the
  // longer side as x (footprint_axes()).
  const auto [major, minor] = footprint_axes(g.footprint);
  const double yaw = std::atan2(major.y(), major.x());
  double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
  for (const Vec2& q : g.footprint) {
    alo = std::min(alo, major.dot(q));
    ahi = std::max(ahi, major.dot(q));
    blo = std::min(blo, minor.dot(q));
    bhi = std::max(bhi, minor.dot(q));
  }
  const Vec2 c = major * (alo + ahi) / 2 + minor * (blo + bhi) / 2;
  scene::SceneObject object;
  object.X_WO = geometry::pose_from_xyz_rpy(Vec3(c.x(), c.y(), (top + bottom) / 2), Vec3(0, 0, yaw));
  if (allow_box && box_like(g, top, (ahi - alo) * (bhi - blo))) {
    object.shape.kind = scene::ShapeKind::Box;
    object.shape.size = Vec3(ahi - alo, bhi - blo, top - bottom);
    return object;
  }
  std::vector<Vec3> hull_input = thinned(g.points_W);
  const std::size_t visible = hull_input.size();
  for (std::size_t i = 0; i < visible; ++i) hull_input.emplace_back(hull_input[i].x(), hull_input[i].y(), bottom);
  for (Vec3& p : hull_input) p.z() = std::clamp(p.z(), bottom, top);  // nothing below the support
  geometry::ConvexSolid solid;
  try {
    solid = robust_hull(hull_input, g.footprint, bottom, top);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a flat sliver: not an object
  }
  object.shape.kind = scene::ShapeKind::Convex;
  const geometry::Pose X_OW = object.X_WO.inverse();
  for (const Vec3& v : solid.vertices()) object.shape.vertices_O.push_back(X_OW * v);
  return object;
}

}  // namespace

Setup read_setup_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = common::read_text_file(path);
  } catch (const common::FileReadError& e) {
    throw scene::SceneError(e.what());
  }
  Setup setup;
  setup.file = path.string();
  // The camera field with the scene files' checks (and their JSON checks: duplicates, UTF-8).
  setup.camera = scene::parse_scene_camera(text, setup.file);
  const Json root = Json::parse(text);  // parse_scene_camera has accepted it as JSON
  if (!root.is_object()) throw scene::SceneError(setup.file + ": expected a JSON object");
  if (!root.contains("format") || root.at("format") != kSetupFormat) {
    throw scene::SceneError(setup.file + ": format: expected \"" + kSetupFormat + "\"");
  }
  for (const auto& [key, value] : root.items()) {
    if (key == "robot") setup.robot_json = value.dump();
    else if (key == "gripper") setup.gripper_json = value.dump();
    else if (key == "planning") setup.planning_json = value.dump();
    else if (key != "format" && key != "camera") {
      throw scene::SceneError(setup.file + ": " + key.substr(0, 40) + ": unknown field");
    }
  }
  // Robot, gripper and planning checked now, as a scene file would have them (naming this file).
  Json probe = {{"format", scene::kSceneFormat},
                {"table", {{"pose", {{"xyz", {0, 0, 0}}, {"rpy", {0, 0, 0}}}}, {"size", {1, 1}}}},
                {"objects", Json::array()},
                {"robot", {{"model", "wam"}, {"base", {{"xyz", {0, 0, 0}}, {"rpy", {0, 0, 0}}}}}}};
  if (!setup.robot_json.empty()) probe["robot"] = Json::parse(setup.robot_json);
  if (!setup.gripper_json.empty()) probe["gripper"] = Json::parse(setup.gripper_json);
  if (!setup.planning_json.empty()) probe["planning"] = Json::parse(setup.planning_json);
  (void)scene::parse_scene(probe.dump(), setup.file);
  return setup;
}

PointCloud labelled_cloud(const PointCloud& cloud, const Segmentation& segmentation) {
  PointCloud out = cloud;
  out.label = segmentation.labels;
  return out;
}

PerceivedScene perceive(const PointCloud& cloud, const PerceiveOptions& options, const std::string& file) {
  PerceivedScene result;
  std::optional<geometry::Pose> X_WC;
  if (options.setup && options.setup->camera && options.setup->camera->X_WC) {
    X_WC = *options.setup->camera->X_WC;
    result.frame_source = "setup";
  } else if (cloud.has_pose()) {
    X_WC = cloud.X_WC;
    result.frame_source = "viewpoint";
  } else {
    result.frame_source = "table plane";
  }
  SegmentationOptions seg_options;
  seg_options.method = options.method;
  if (X_WC) seg_options.up_C = X_WC->linear().transpose() * Vec3::UnitZ();
  result.segmentation = segment(cloud, seg_options, file);
  const Segmentation& seg = result.segmentation;
  const auto t = std::chrono::steady_clock::now();

  // The table's hull on the plane, in the camera frame.
  const auto [e1, e2] = plane_basis(seg.normal_C);
  std::vector<Vec3> hull_C;
  for (const Vec2& q : seg.table_hull) hull_C.push_back(q.x() * e1 + q.y() * e2 - seg.offset * seg.normal_C);
  if (hull_C.size() < 3) fail(file, "the table plane has no extent");

  if (!X_WC) {
    // World from the plane: z = normal, x from the camera's foot towards the table, origin at
    // the centre of the table's extent in those axes.
    const Vec3 z = seg.normal_C;
    const Vec3 foot = -seg.offset * seg.normal_C;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : hull_C) centre += p;
    centre /= static_cast<double>(hull_C.size());
    Vec3 x = centre - foot;
    x -= x.dot(z) * z;
    if (x.norm() < 1e-6) x = e1;
    x.normalize();
    const Vec3 y = z.cross(x);
    Eigen::Matrix3d R_CW;
    R_CW << x, y, z;
    double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
    for (const Vec3& p : hull_C) {
      xlo = std::min(xlo, x.dot(p - centre));
      xhi = std::max(xhi, x.dot(p - centre));
      ylo = std::min(ylo, y.dot(p - centre));
      yhi = std::max(yhi, y.dot(p - centre));
    }
    geometry::Pose X_CW = geometry::Pose::Identity();
    X_CW.linear() = R_CW;
    X_CW.translation() = centre + x * (xlo + xhi) / 2 + y * (ylo + yhi) / 2;
    X_WC = X_CW.inverse();
  }
  result.X_WC = *X_WC;

  scene::Scene& s = result.scene;
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300, top = 0;
  for (const Vec3& p_C : hull_C) {
    const Vec3 p = *X_WC * p_C;
    xlo = std::min(xlo, p.x());
    xhi = std::max(xhi, p.x());
    ylo = std::min(ylo, p.y());
    yhi = std::max(yhi, p.y());
    top += p.z();
  }
  top /= static_cast<double>(hull_C.size());
  s.table.X_WT = geometry::Pose::Identity();
  s.table.X_WT.translation() = Vec3((xlo + xhi) / 2, (ylo + yhi) / 2, top);
  s.table.size = Vec2(std::max(xhi - xlo, scene::kMinTableSide), std::max(yhi - ylo, scene::kMinTableSide));

  // The robot behind the table edge nearest the camera, facing the table.
  Vec2 towards_camera = X_WC->translation().head<2>() - s.table.X_WT.translation().head<2>();
  if (towards_camera.norm() < 1e-6) towards_camera = Vec2(-1, 0);
  towards_camera.normalize();
  const double reach = std::abs(towards_camera.x()) * s.table.size.x() / 2 +
                       std::abs(towards_camera.y()) * s.table.size.y() / 2 + kRobotBehindEdge_m;
  const Vec2 base = s.table.X_WT.translation().head<2>() + towards_camera * reach;
  s.robot.X_WB = geometry::pose_from_xyz_rpy(
      Vec3(base.x(), base.y(), top + kRobotAboveTable_m),
      Vec3(0, 0, std::atan2(-towards_camera.y(), -towards_camera.x())));

  // Segments in the world.
  std::vector<Segment> segments(static_cast<std::size_t>(seg.object_count));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (seg.labels[i] < 2) continue;
    segments[seg.labels[i] - 2].points_W.push_back(*X_WC * cloud.points[i].cast<double>());
  }
  auto summarize = [](Segment& g) {
    std::vector<Vec2> xy;
    g.lowest = 1e300;
    g.top = -1e300;
    for (const Vec3& p : g.points_W) {
      xy.push_back(p.head<2>());
      g.lowest = std::min(g.lowest, p.z());
      g.top = std::max(g.top, p.z());
    }
    g.footprint = geometry::convex_hull_2d(xy);
    std::vector<double> z;
    for (const Vec3& p : g.points_W) z.push_back(p.z());
    std::sort(z.begin(), z.end());
    const auto at = [&](double q) { return z.empty() ? 0.0 : z[static_cast<std::size_t>(q * static_cast<double>(z.size() - 1))]; };
    g.robust_lowest = at(kRobustQuantile);
    g.robust_top = at(1 - kRobustQuantile);
  };
  for (Segment& g : segments) summarize(g);

  // Models; two whose solids interpenetrate are either touching objects (footprints
  // overlapping by at most kMaxTouchOverlap_m: cut apart at the overlap's middle) or one object
  // in two segments (merged), until none do.
  std::vector<std::optional<scene::SceneObject>> models;
  const std::size_t max_rounds = kMaxResolveRoundsPerSegment * (segments.size() + 1);
  std::size_t rounds = 0;
  for (;;) {
    models.clear();
    for (std::size_t k = 0; k < segments.size(); ++k) {
      models.push_back(model_of(segments, k, top, /*allow_box=*/false));
    }
    bool changed = false;
    ++rounds;
    for (std::size_t a = 0; a < models.size() && !changed; ++a) {
      for (std::size_t b = a + 1; b < models.size() && !changed; ++b) {
        if (!models[a] || !models[b]) continue;
        if (geometry::penetrates(scene::solid_of(*models[a]), scene::solid_of(*models[b]),
                                 s.planning.contact_tolerance)) {
          const OverlapAxis cut = least_overlap_axis(segments[a].footprint, segments[b].footprint);
          if (cut.overlap() <= kMaxTouchOverlap_m && rounds <= max_rounds) {
            // Touching: each side's points beyond the middle of the overlap moved onto it.
            const double middle = (cut.p_end + cut.q_start) / 2;
            for (Vec3& p : segments[a].points_W) {
              const double excess = cut.axis.dot(p.head<2>()) - middle;
              if (excess > 0) p.head<2>() -= excess * cut.axis;
            }
            for (Vec3& p : segments[b].points_W) {
              const double excess = middle - cut.axis.dot(p.head<2>());
              if (excess > 0) p.head<2>() += excess * cut.axis;
            }
            summarize(segments[a]);
            summarize(segments[b]);
            changed = true;
            continue;
          }
          segments[a].points_W.insert(segments[a].points_W.end(), segments[b].points_W.begin(),
                                      segments[b].points_W.end());
          segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(b));
          summarize(segments[a]);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  // Box-like segments as boxes, unless the box (which fills the corners the hull cuts) would
  // meet another model: touching objects cut apart above keep their hulls.
  for (std::size_t k = 0; k < models.size(); ++k) {
    if (!models[k]) continue;
    std::optional<scene::SceneObject> box = model_of(segments, k, top, /*allow_box=*/true);
    if (!box || box->shape.kind != scene::ShapeKind::Box) continue;
    const geometry::ConvexSolid solid = scene::solid_of(*box);
    bool meets = false;
    for (std::size_t j = 0; j < models.size() && !meets; ++j) {
      meets = j != k && models[j] &&
              geometry::penetrates(solid, scene::solid_of(*models[j]), s.planning.contact_tolerance);
    }
    if (!meets) models[k] = std::move(box);
  }
  for (std::optional<scene::SceneObject>& m : models) {
    if (!m) continue;
    m->id = "obj" + std::to_string(s.objects.size());
    s.objects.push_back(std::move(*m));
  }

  // Through the scene files' checks and settling, with the setup's robot, gripper and planning.
  Json j = Json::parse(scene::write_scene(s));
  if (options.setup) {
    if (!options.setup->robot_json.empty()) j["robot"] = Json::parse(options.setup->robot_json);
    if (!options.setup->gripper_json.empty()) j["gripper"] = Json::parse(options.setup->gripper_json);
    if (!options.setup->planning_json.empty()) j["planning"] = Json::parse(options.setup->planning_json);
  }
  s = scene::parse_scene(j.dump(), file);
  result.model_ms = ms_since(t);
  return result;
}

}  // namespace tabula::perception

// Convex solids: boxes and prisms built face by face, a quickhull for any other point set, the
// swept solid built directly as the Minkowski sum with the segment; FCL's GJK for distances
// (certified, with fallbacks) and an exact separating-axis test for penetration depths. See
// convex_solid.hpp for the contract; tests/geometry/ for the cases checked.
//
// Why the penetration depth is not FCL's: fcl::collide with the libccd solver computes contact
// depths with MPR, which measures the overlap along the ray between the shapes' interior points,
// not the least separating translation (wrong for a small box off-centre inside a big one), and
// with its own solver (GST_INDEP, EPA) FCL 0.7 returned −0.0058 for two cubes overlapping by
// 0.01; signed distances with GST_INDEP trip an assertion inside libfcl for touching pairs. For
// two convex polytopes the separating-axis theorem gives the exact minimum: the least
// translation separating A and B is along a facet normal of the Minkowski difference A − B, and
// every facet normal of A − B is a face normal of A, of B, or the cross product of an edge of A
// with an edge of B. Overlap along any other axis only overestimates, so the minimum over these
// candidate axes is exact.
#include "tabula/geometry/convex_solid.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/distance.h>

#include "tabula/geometry/convex_solid_impl.hpp"
#include "tabula/geometry/polygon_internal.hpp"

namespace tabula::geometry {

namespace {

constexpr const char* kDegenerateHullMessage = "convex hull: points are coplanar or too few";

/// Hull tolerance relative to the points' extent (bounding-box diagonal): points closer than
/// this are merged, points this close to a face's plane are on it, faces whose vertices are this
/// close to one plane are one polygon. 1 nm for a 1 m solid: far above rounding, far below
/// anything physical.
constexpr double kHullRelativeTolerance = 1e-9;
/// Two unit directions are parallel (one separating axis) when the sine between them is below this.
constexpr double kParallelSine = 1e-9;
/// GJK stops when an iteration improves the distance by less than this (metres); libccd only
/// (FCL's own GJK uses its default, about 2e-14).
constexpr double kGjkDistanceTolerance = 1e-9;
/// A GJK distance is accepted when its closest points lie on the solids and the gap between the
/// solids' projections onto the line through them matches their distance, both to this (metres):
/// then the true distance is known to this accuracy. Far below anything the predicates resolve
/// (their contact tolerance is 2 mm), far above rounding on table-sized coordinates.
constexpr double kDistanceCertificate = 1e-9;

// ---- quickhull --------------------------------------------------------------------------------

struct HullFace {
  std::array<int, 3> v{};
  Vec3 normal = Vec3::Zero();  ///< unit, outward
  double offset = 0.0;         ///< normal · x for x on the plane
  std::vector<int> outside;    ///< points above this face, not yet in the hull
  int mark = 0;                ///< visibility mark of the current iteration
  bool alive = true;

  double height(const Vec3& p) const { return normal.dot(p) - offset; }
};

/// The result before it becomes a ConvexSolid: vertices (extreme points only, in input order),
/// faces as convex polygons counter-clockwise seen from outside, and their unit normals.
struct Polytope {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<Vec3> face_normals;
};

std::uint64_t edge_key(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

class Quickhull {
 public:
  Quickhull(std::vector<Vec3> points, double tolerance)
      : points_(std::move(points)), tolerance_(tolerance) {}

  Polytope run() {
    build_initial_simplex();
    // Faces are appended as the hull grows and never revived, so one forward scan visits every
    // face that ever gets outside points (new faces come after the face being processed).
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (faces_[f].alive && !faces_[f].outside.empty()) add_farthest_point_of(static_cast<int>(f));
    }
    return merge_coplanar_faces();
  }

 private:
  HullFace make_face(int a, int b, int c) const {
    HullFace face;
    face.v = {a, b, c};
    const Vec3& pa = points_[static_cast<std::size_t>(a)];
    face.normal = (points_[static_cast<std::size_t>(b)] - pa)
                      .cross(points_[static_cast<std::size_t>(c)] - pa)
                      .normalized();
    face.offset = face.normal.dot(pa);
    return face;
  }

  void add_face(HullFace face) {
    const int id = static_cast<int>(faces_.size());
    for (int e = 0; e < 3; ++e) {
      const auto inserted = edge_face_.emplace(edge_key(face.v[e], face.v[(e + 1) % 3]), id);
      if (!inserted.second) throw std::runtime_error("convex hull: numerical failure (edge reused)");
    }
    faces_.push_back(std::move(face));
  }

  int neighbour(int face, int e) const {
    const HullFace& f = faces_[static_cast<std::size_t>(face)];
    return edge_face_.at(edge_key(f.v[(e + 1) % 3], f.v[e]));
  }

  const Vec3& point(int i) const { return points_[static_cast<std::size_t>(i)]; }

  void build_initial_simplex() {
    const int n = static_cast<int>(points_.size());
    if (n < 4) throw std::invalid_argument(kDegenerateHullMessage);
    // The two farthest apart of the axis-extreme points.
    std::array<int, 6> extremes{};
    for (int axis = 0; axis < 3; ++axis) {
      for (int i = 0; i < n; ++i) {
        if (point(i)[axis] < point(extremes[2 * axis])[axis]) extremes[2 * axis] = i;
        if (point(i)[axis] > point(extremes[2 * axis + 1])[axis]) extremes[2 * axis + 1] = i;
      }
    }
    int i0 = 0;
    int i1 = 0;
    double best = -1.0;
    for (int a : extremes) {
      for (int b : extremes) {
        const double d = (point(a) - point(b)).squaredNorm();
        if (d > best) {
          best = d;
          i0 = a;
          i1 = b;
        }
      }
    }
    // The farthest from their line, then the farthest from the plane of the three.
    const Vec3 direction = (point(i1) - point(i0)).normalized();
    int i2 = -1;
    best = tolerance_;
    for (int i = 0; i < n; ++i) {
      const Vec3 offset = point(i) - point(i0);
      const double d = (offset - direction * direction.dot(offset)).norm();
      if (d > best) {
        best = d;
        i2 = i;
      }
    }
    if (i2 < 0) throw std::invalid_argument(kDegenerateHullMessage);
    const Vec3 normal = (point(i1) - point(i0)).cross(point(i2) - point(i0)).normalized();
    int i3 = -1;
    best = tolerance_;
    for (int i = 0; i < n; ++i) {
      const double d = std::abs(normal.dot(point(i) - point(i0)));
      if (d > best) {
        best = d;
        i3 = i;
      }
    }
    if (i3 < 0) throw std::invalid_argument(kDegenerateHullMessage);

    const std::array<int, 4> simplex = {i0, i1, i2, i3};
    const Vec3 inside = 0.25 * (point(i0) + point(i1) + point(i2) + point(i3));
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> v{};
      int k = 0;
      for (int j = 0; j < 4; ++j) {
        if (j != skip) v[static_cast<std::size_t>(k++)] = simplex[static_cast<std::size_t>(j)];
      }
      HullFace face = make_face(v[0], v[1], v[2]);
      if (face.height(inside) > 0.0) face = make_face(v[0], v[2], v[1]);
      add_face(std::move(face));
    }
    std::vector<int> candidates;
    for (int i = 0; i < n; ++i) {
      if (std::find(simplex.begin(), simplex.end(), i) == simplex.end()) candidates.push_back(i);
    }
    assign_outside(candidates, 0);
  }

  /// Gives each candidate to the face from first_face on that it is highest above (if above
  /// any by more than the tolerance; otherwise it is inside the hull and dropped).
  void assign_outside(const std::vector<int>& candidates, std::size_t first_face) {
    for (int i : candidates) {
      int best_face = -1;
      double best_height = tolerance_;
      for (std::size_t f = first_face; f < faces_.size(); ++f) {
        if (!faces_[f].alive) continue;
        const double h = faces_[f].height(point(i));
        if (h > best_height) {
          best_height = h;
          best_face = static_cast<int>(f);
        }
      }
      if (best_face >= 0) faces_[static_cast<std::size_t>(best_face)].outside.push_back(i);
    }
  }

  void add_farthest_point_of(int start) {
    const int visible_mark = ++iteration_ * 2;
    const int hidden_mark = visible_mark + 1;
    int apex = -1;
    double apex_height = -std::numeric_limits<double>::infinity();
    for (int i : faces_[static_cast<std::size_t>(start)].outside) {
      const double h = faces_[static_cast<std::size_t>(start)].height(point(i));
      if (h > apex_height) {
        apex_height = h;
        apex = i;
      }
    }
    // The faces the apex sees, as a connected region grown from the start face.
    std::vector<int> visible;
    std::vector<int> stack = {start};
    faces_[static_cast<std::size_t>(start)].mark = visible_mark;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      visible.push_back(f);
      for (int e = 0; e < 3; ++e) {
        const int g = neighbour(f, e);
        HullFace& face = faces_[static_cast<std::size_t>(g)];
        if (face.mark == visible_mark || face.mark == hidden_mark) continue;
        if (face.height(point(apex)) > tolerance_) {
          face.mark = visible_mark;
          stack.push_back(g);
        } else {
          face.mark = hidden_mark;
        }
      }
    }
    std::vector<std::pair<int, int>> horizon;
    std::vector<int> orphans;
    for (int f : visible) {
      for (int e = 0; e < 3; ++e) {
        if (faces_[static_cast<std::size_t>(neighbour(f, e))].mark != visible_mark) {
          const HullFace& face = faces_[static_cast<std::size_t>(f)];
          horizon.emplace_back(face.v[e], face.v[(e + 1) % 3]);
        }
      }
    }
    for (int f : visible) {
      HullFace& face = faces_[static_cast<std::size_t>(f)];
      face.alive = false;
      for (int e = 0; e < 3; ++e) edge_face_.erase(edge_key(face.v[e], face.v[(e + 1) % 3]));
      for (int i : face.outside) {
        if (i != apex) orphans.push_back(i);
      }
      face.outside.clear();
      face.outside.shrink_to_fit();
    }
    const std::size_t first_new = faces_.size();
    for (const auto& [a, b] : horizon) add_face(make_face(a, b, apex));
    std::sort(orphans.begin(), orphans.end());  // input order, whatever order faces died in
    assign_outside(orphans, first_new);
  }

  /// Turns the triangles into polygons (maximal groups of coplanar neighbours), keeps only their
  /// corners as vertices (points inside a face or an edge are not vertices).
  Polytope merge_coplanar_faces() const {
    std::vector<int> alive;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (faces_[f].alive) alive.push_back(static_cast<int>(f));
    }
    // Seeds by decreasing area: a large triangle's plane is the best defined one.
    auto area = [&](int f) {
      const HullFace& face = faces_[static_cast<std::size_t>(f)];
      return (point(face.v[1]) - point(face.v[0])).cross(point(face.v[2]) - point(face.v[0])).norm();
    };
    std::vector<double> areas(faces_.size(), 0.0);
    for (int f : alive) areas[static_cast<std::size_t>(f)] = area(f);
    std::stable_sort(alive.begin(), alive.end(), [&](int f, int g) {
      return areas[static_cast<std::size_t>(f)] > areas[static_cast<std::size_t>(g)];
    });

    std::vector<int> group_of(faces_.size(), -1);
    std::vector<std::vector<int>> polygons;  // point indices
    std::vector<Vec3> normals;
    for (int seed : alive) {
      if (group_of[static_cast<std::size_t>(seed)] >= 0) continue;
      const int group = static_cast<int>(polygons.size());
      const HullFace& plane = faces_[static_cast<std::size_t>(seed)];
      std::vector<int> members = {seed};
      group_of[static_cast<std::size_t>(seed)] = group;
      for (std::size_t k = 0; k < members.size(); ++k) {
        for (int e = 0; e < 3; ++e) {
          const int g = neighbour(members[k], e);
          if (group_of[static_cast<std::size_t>(g)] >= 0) continue;
          const HullFace& face = faces_[static_cast<std::size_t>(g)];
          const bool coplanar = face.normal.dot(plane.normal) > 0.0 &&
                                std::all_of(face.v.begin(), face.v.end(), [&](int i) {
                                  return std::abs(plane.height(point(i))) <= tolerance_;
                                });
          if (coplanar) {
            group_of[static_cast<std::size_t>(g)] = group;
            members.push_back(g);
          }
        }
      }
      // The polygon: 2-D hull of the members' vertices in the plane's coordinates (u, w, normal).
      std::vector<int> corners;
      for (int f : members) {
        for (int i : faces_[static_cast<std::size_t>(f)].v) corners.push_back(i);
      }
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
      const Vec3 u = (point(plane.v[1]) - point(plane.v[0])).normalized();
      const Vec3 w = plane.normal.cross(u);
      std::vector<Vec2> projected;
      projected.reserve(corners.size());
      for (int i : corners) projected.emplace_back(u.dot(point(i)), w.dot(point(i)));
      const std::vector<int> ring = internal::convex_hull_2d_indices(projected, tolerance_);
      if (ring.size() < 3) continue;  // a sliver: its area belongs to its neighbours' polygons
      std::vector<int> polygon;
      polygon.reserve(ring.size());
      for (int r : ring) polygon.push_back(corners[static_cast<std::size_t>(r)]);
      // Newell's normal of the polygon: exact for planar polygons, robust for nearly planar ones.
      Vec3 normal = Vec3::Zero();
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        normal += point(polygon[k]).cross(point(polygon[(k + 1) % polygon.size()]));
      }
      polygons.push_back(std::move(polygon));
      normals.push_back(normal.normalized());
    }

    // Vertices: the polygons' corners, in input order.
    std::vector<int> new_index(points_.size(), -1);
    for (const auto& polygon : polygons) {
      for (int i : polygon) new_index[static_cast<std::size_t>(i)] = 0;
    }
    Polytope result;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (new_index[i] < 0) continue;
      new_index[i] = static_cast<int>(result.vertices.size());
      result.vertices.push_back(points_[i]);
    }
    for (auto& polygon : polygons) {
      for (int& i : polygon) i = new_index[static_cast<std::size_t>(i)];
    }
    result.faces = std::move(polygons);
    result.face_normals = std::move(normals);
    return result;
  }

  std::vector<Vec3> points_;
  double tolerance_;
  std::vector<HullFace> faces_;
  std::unordered_map<std::uint64_t, int> edge_face_;  // directed edge → face; lookups only
  int iteration_ = 0;
};

/// Adds direction (unit) to directions unless it is parallel or antiparallel to one of them.
void add_axis(std::vector<Vec3>& directions, const Vec3& direction) {
  for (const Vec3& d : directions) {
    if (d.cross(direction).squaredNorm() < kParallelSine * kParallelSine) return;
  }
  directions.push_back(direction);
}

/// Sets what follows from the vertices: bounds and the coordinate columns.
void set_bounds(ConvexSolid::Impl& impl) {
  impl.coordinates.resize(static_cast<Eigen::Index>(impl.vertices.size()), 3);
  for (std::size_t i = 0; i < impl.vertices.size(); ++i) {
    impl.coordinates.row(static_cast<Eigen::Index>(i)) = impl.vertices[i].transpose().array();
  }
  impl.min_W = impl.vertices.front();
  impl.max_W = impl.vertices.front();
  for (const Vec3& p : impl.vertices) {
    impl.min_W = impl.min_W.cwiseMin(p);
    impl.max_W = impl.max_W.cwiseMax(p);
  }
}


/// Fills a solid from a polytope: only the polygons' corners become vertices (in point order);
/// triangles fan out from each polygon's first corner.
void fill_from_polytope(ConvexSolid::Impl& impl, Polytope polytope) {
  std::vector<int> new_index(polytope.vertices.size(), -1);
  for (const auto& polygon : polytope.faces) {
    for (int i : polygon) new_index[static_cast<std::size_t>(i)] = 0;
  }
  int used = 0;
  for (std::size_t i = 0; i < polytope.vertices.size(); ++i) {
    if (new_index[i] < 0) continue;
    new_index[i] = used;
    polytope.vertices[static_cast<std::size_t>(used++)] = polytope.vertices[i];
  }
  polytope.vertices.resize(static_cast<std::size_t>(used));
  for (auto& polygon : polytope.faces) {
    for (int& i : polygon) i = new_index[static_cast<std::size_t>(i)];
  }
  impl.vertices = std::move(polytope.vertices);
  for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
    const std::vector<int>& polygon = polytope.faces[f];
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      impl.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
    }
    const Vec3& normal = polytope.face_normals[f];
    add_axis(impl.face_normals, normal);
    double offset = -std::numeric_limits<double>::infinity();  // the outermost corner's
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int from = polygon[k];
      const int to = polygon[(k + 1) % polygon.size()];
      const Vec3& p = impl.vertices[static_cast<std::size_t>(from)];
      offset = std::max(offset, normal.dot(p));
      impl.edges.push_back({std::min(from, to), std::max(from, to)});
    }
    impl.face_planes.emplace_back(normal, offset);
    impl.polygons.push_back(static_cast<int>(polygon.size()));
    impl.polygons.insert(impl.polygons.end(), polygon.begin(), polygon.end());
  }
  std::sort(impl.edges.begin(), impl.edges.end());
  impl.edges.erase(std::unique(impl.edges.begin(), impl.edges.end()), impl.edges.end());
  for (const auto& [from, to] : impl.edges) {
    add_axis(impl.edge_directions,
             (impl.vertices[static_cast<std::size_t>(to)] - impl.vertices[static_cast<std::size_t>(from)])
                 .normalized());
  }
  set_bounds(impl);
}

const ConvexSolid::Impl& checked(const ConvexSolid& solid, const char* what) {
  if (solid.impl().vertices.empty()) {
    throw std::invalid_argument(std::string(what) + ": the solid is empty (default-constructed)");
  }
  return solid.impl();
}

/// Interval of the solid's vertices' projections onto axis.
std::pair<double, double> project(const ConvexSolid::Impl& solid, const Vec3& axis) {
  thread_local Eigen::ArrayXd scratch;  // no allocation per query
  const Eigen::Index n = solid.coordinates.rows();
  if (scratch.size() < n) scratch.resize(n);
  auto projections = scratch.head(n);
  projections = axis.x() * solid.coordinates.col(0) + axis.y() * solid.coordinates.col(1) +
                axis.z() * solid.coordinates.col(2);
  return {projections.minCoeff(), projections.maxCoeff()};
}

void check_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " must be a positive number, got " +
                                std::to_string(value));
  }
}


// ---- distance: certification of GJK answers and the exact fallback ---------------------------

struct DistanceCounters {
  std::atomic<long> own_gjk{0};
  std::atomic<long> fcl_indep{0};
  std::atomic<long> fcl_libccd{0};
  std::atomic<long> touching{0};
  std::atomic<long> exact{0};
};
DistanceCounters& distance_counters() {
  static DistanceCounters counters;
  return counters;
}

bool contains(const ConvexSolid::Impl& solid, const Vec3& p) {
  const std::vector<std::pair<Vec3, double>>& planes = solid.faces().face_planes;
  return std::all_of(planes.begin(), planes.end(), [&](const auto& plane) {
    return plane.first.dot(p) - plane.second <= kDistanceCertificate;
  });
}

/// The distance between the solids from candidate closest points p_a (of a) and p_b (of b), if
/// they certify it: both lie in their solids, and the gap between the solids' projections onto
/// the line through them matches |p_b − p_a| to kDistanceCertificate.
/// With `known_inside`, p_a and p_b are known to lie in their solids (convex combinations of
/// their vertices): then the faces are not consulted.
std::optional<double> certified_distance(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b,
                                         const Vec3& p_a, const Vec3& p_b,
                                         bool known_inside = false) {
  if (!known_inside && (!contains(a, p_a) || !contains(b, p_b))) return std::nullopt;
  const double upper = (p_b - p_a).norm();  // distance ≤ |p_b − p_a|: points of the solids
  if (upper <= kDistanceCertificate) return upper;
  const Vec3 axis = (p_b - p_a) / upper;
  const double lower = project(b, axis).first - project(a, axis).second;
  if (upper - lower > kDistanceCertificate) return std::nullopt;  // not the closest points
  return lower;  // distance ≥ the gap along any axis
}

/// FCL's GJK distance between the solids, if it can be certified (see kDistanceCertificate).
std::optional<double> certified_fcl_distance(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b,
                                             fcl::GJKSolverType solver) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.gjk_solver_type = solver;
  request.distance_tolerance = kGjkDistanceTolerance;
  fcl::DistanceResultd result;
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  fcl::distance(&a.fcl_geometry(), identity, &b.fcl_geometry(), identity, request, result);
  if (!(result.min_distance >= 0.0)) return std::nullopt;  // FCL reports a collision (-1)
  return certified_distance(a, b, result.nearest_points[0], result.nearest_points[1]);
}

// ---- GJK on the vertices ----------------------------------------------------------------------
//
// Gilbert–Johnson–Keerthi on the Minkowski difference A − B, with the support points found by a
// scan of the vertices: it needs neither faces nor FCL's fcl::Convex, whose construction (vertex
// neighbour tables and a topology check: ~47,000 instructions) was two thirds of a distance
// query between a swept solid, made for one query, and an object. Its answer is only a
// candidate: certified_distance decides, and the FCL chain answers when it cannot.

/// At most this many iterations (a polytope's GJK ends after finitely many; a dozen is typical).
constexpr int kGjkMaxIterations = 64;
/// Stop once the bound |v| is within this of the lower bound v·w/|v| (metres): a quarter of
/// the certificate, so that the answer certifies.
constexpr double kGjkStop = 0.25 * kDistanceCertificate;
/// Closer than this to the origin (metres², ~1e-12 m), the solids touch or overlap: for the FCL
/// chain, which tells those apart.
constexpr double kGjkTouchingSquared = 1e-24;

/// A point of A − B with the vertices of A and B it is the difference of.
struct SupportPoint {
  Vec3 w;
  Vec3 a;
  Vec3 b;
};

/// The vertex farthest along d (the first of equals).
const Vec3& extreme_vertex(const ConvexSolid::Impl& solid, const Vec3& d) {
  std::size_t best = 0;
  double best_dot = solid.vertices[0].dot(d);
  for (std::size_t i = 1; i < solid.vertices.size(); ++i) {
    const double dot = solid.vertices[i].dot(d);
    if (dot > best_dot) {
      best = i;
      best_dot = dot;
    }
  }
  return solid.vertices[best];
}

/// The simplex of a GJK iteration: its points and the barycentric weights of its point closest to
/// the origin (all positive after reduce()).
struct Simplex {
  std::array<SupportPoint, 4> points;
  std::array<double, 4> weights{};
  int size = 0;

  Vec3 closest() const {
    Vec3 v = Vec3::Zero();
    for (int i = 0; i < size; ++i) v += weights[i] * points[i].w;
    return v;
  }
  /// Keeps the points `keep` (indices, in order) with their weights.
  void keep(std::initializer_list<std::pair<int, double>> kept) {
    std::array<SupportPoint, 4> p;
    int n = 0;
    for (const auto& [i, weight] : kept) {
      p[n] = points[i];
      weights[n] = weight;
      ++n;
    }
    points = p;
    size = n;
  }
};

/// Where the point of triangle abc closest to p lies (Ericson, Real-Time Collision Detection,
/// 5.1.5): a vertex, an edge at parameter t from its first end, or the face at barycentric
/// weights (u, v, w) of a, b and c.
struct TriangleFeature {
  enum class Kind { A, B, C, AB, AC, BC, Face };
  Kind kind = Kind::Face;
  double t = 0.0;  ///< AB, AC: from a; BC: from b
  double u = 0.0;  ///< Face: weight of a
  double v = 0.0;  ///< Face: weight of b
  double w = 0.0;  ///< Face: weight of c
};

TriangleFeature closest_triangle_feature(const Vec3& p, const Vec3& a, const Vec3& b,
                                         const Vec3& c) {
  using Kind = TriangleFeature::Kind;
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {Kind::A};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {Kind::B};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {Kind::AB, d1 / (d1 - d3)};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {Kind::C};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {Kind::AC, d2 / (d2 - d6)};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return {Kind::BC, (d4 - d3) / ((d4 - d3) + (d5 - d6))};
  }
  const double scale = 1.0 / (va + vb + vc);
  return {Kind::Face, 0.0, va * scale, vb * scale, vc * scale};
}

/// Closest point to p on triangle abc.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  using Kind = TriangleFeature::Kind;
  const TriangleFeature f = closest_triangle_feature(p, a, b, c);
  switch (f.kind) {
    case Kind::A: return a;
    case Kind::B: return b;
    case Kind::C: return c;
    case Kind::AB: return a + f.t * (b - a);
    case Kind::AC: return a + f.t * (c - a);
    case Kind::BC: return b + f.t * (c - b);
    case Kind::Face: break;
  }
  return a + (b - a) * f.v + (c - a) * f.w;
}

/// Reduces a triangle simplex (points 0, 1, 2 = a, b, c) to the face, edge or vertex that holds
/// its point closest to the origin, with the weights.
void reduce_triangle(Simplex& s) {
  using Kind = TriangleFeature::Kind;
  const TriangleFeature f =
      closest_triangle_feature(Vec3::Zero(), s.points[0].w, s.points[1].w, s.points[2].w);
  switch (f.kind) {
    case Kind::A: return s.keep({{0, 1.0}});
    case Kind::B: return s.keep({{1, 1.0}});
    case Kind::C: return s.keep({{2, 1.0}});
    case Kind::AB: return s.keep({{0, 1.0 - f.t}, {1, f.t}});
    case Kind::AC: return s.keep({{0, 1.0 - f.t}, {2, f.t}});
    case Kind::BC: return s.keep({{1, 1.0 - f.t}, {2, f.t}});
    case Kind::Face: break;
  }
  s.keep({{0, f.u}, {1, f.v}, {2, f.w}});
}

/// Reduces the simplex to the sub-simplex holding its point closest to the origin. False when the
/// origin lies inside a tetrahedron (the solids overlap: not GJK's answer to give here).
bool reduce(Simplex& s) {
  if (s.size == 1) {
    s.weights[0] = 1.0;
    return true;
  }
  if (s.size == 2) {
    const Vec3& a = s.points[0].w;
    const Vec3 ab = s.points[1].w - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp(-a.dot(ab) / length2, 0.0, 1.0) : 0.0;
    if (t <= 0.0) {
      s.keep({{0, 1.0}});
    } else if (t >= 1.0) {
      s.keep({{1, 1.0}});
    } else {
      s.keep({{0, 1.0 - t}, {1, t}});
    }
    return true;
  }
  if (s.size == 3) {
    reduce_triangle(s);
    return true;
  }
  // A tetrahedron: the closest of the faces the origin lies outside of (seen from the opposite
  // vertex); none such: the origin is inside.
  static constexpr std::array<std::array<int, 4>, 4> kFaces = {
      {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}}};  // three points, the opposite
  const Simplex tetrahedron = s;
  double best = std::numeric_limits<double>::infinity();
  bool outside_any = false;
  for (const auto& f : kFaces) {
    const Vec3& p0 = tetrahedron.points[f[0]].w;
    const Vec3 normal = (tetrahedron.points[f[1]].w - p0).cross(tetrahedron.points[f[2]].w - p0);
    const double origin_side = -p0.dot(normal);
    const double opposite_side = (tetrahedron.points[f[3]].w - p0).dot(normal);
    if (origin_side * opposite_side > 0.0) continue;  // the origin is on the tetrahedron's side
    outside_any = true;
    Simplex face;
    face.points = {tetrahedron.points[f[0]], tetrahedron.points[f[1]], tetrahedron.points[f[2]],
                   tetrahedron.points[f[3]]};
    face.size = 3;
    reduce_triangle(face);
    const double d2 = face.closest().squaredNorm();
    if (d2 < best) {
      best = d2;
      s = face;
    }
  }
  return outside_any;
}

/// What GJK found: candidate closest points, the solids touching or overlapping (the origin in
/// or within kGjkTouchingSquared of A − B), or neither (it did not converge).
struct GjkResult {
  enum class Kind { Points, Touching, Undecided };
  Kind kind = Kind::Undecided;
  Vec3 p_a = Vec3::Zero();  ///< Kind::Points: of a
  Vec3 p_b = Vec3::Zero();  ///< Kind::Points: of b
  /// Kind::Points: p_a and p_b are convex combinations of vertices (weights ≥ 0 summing to 1,
  /// to kWeightTolerance), so they lie in the solids up to rounding.
  bool convex_combination = false;
};

/// How far a GJK simplex's weights may fall below 0, and their sum off 1, for its points to be
/// taken as convex combinations (rounding; the point then lies in the solid to ~1e-12 of its
/// coordinates, far inside kDistanceCertificate).
constexpr double kWeightTolerance = 1e-12;

GjkResult gjk_closest_points(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b) {
  using Kind = GjkResult::Kind;
  Simplex s;
  s.points[0] = {a.vertices[0] - b.vertices[0], a.vertices[0], b.vertices[0]};
  s.size = 1;
  s.weights[0] = 1.0;
  Vec3 v = s.points[0].w;
  bool converged = false;
  for (int iteration = 0; iteration < kGjkMaxIterations; ++iteration) {
    const double vv = v.squaredNorm();
    if (!std::isfinite(vv)) return {Kind::Undecided};  // a degenerate simplex (0/0)
    if (vv <= kGjkTouchingSquared) return {Kind::Touching};
    const Vec3& support_a = extreme_vertex(a, -v);
    const Vec3& support_b = extreme_vertex(b, v);
    const Vec3 w = support_a - support_b;
    // |v| bounds the distance from above, v·w/|v| from below.
    if (vv - v.dot(w) <= kGjkStop * std::sqrt(vv)) {
      converged = true;
      break;
    }
    s.points[s.size++] = {w, support_a, support_b};
    if (!reduce(s)) return {Kind::Touching};  // the origin is inside: they overlap
    if (s.size == 4) return {Kind::Undecided};  // no face was closer: NaN distances
    const Vec3 next = s.closest();
    if (next.squaredNorm() >= vv) {  // no progress: rounding; v is as good as it gets
      converged = true;
      break;
    }
    v = next;
  }
  if (!converged) return {Kind::Undecided};
  GjkResult result{Kind::Points};
  double sum = 0.0;
  bool nonnegative = true;
  for (int i = 0; i < s.size; ++i) {
    result.p_a += s.weights[i] * s.points[i].a;
    result.p_b += s.weights[i] * s.points[i].b;
    sum += s.weights[i];
    nonnegative = nonnegative && s.weights[i] >= -kWeightTolerance;
  }
  result.convex_combination = nonnegative && std::abs(sum - 1.0) <= kWeightTolerance;
  return result;
}

/// Distance between segments p1q1 and p2q2 (Ericson 5.1.9; segments of hull edges: not points).
double segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1;
  const Vec3 d2 = q2 - p2;
  const Vec3 r = p1 - p2;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  const double c = d1.dot(r);
  const double b = d1.dot(d2);
  const double denominator = a * e - b * b;  // ≥ 0, 0 for parallel segments
  double s = denominator > 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}

double vertex_triangle_distance(const ConvexSolid::Impl& points, const ConvexSolid::Impl& faces) {
  const ConvexSolid::Impl& solid = faces.faces();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : solid.triangles) {
    const Vec3& a = solid.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = solid.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = solid.vertices[static_cast<std::size_t>(t[2])];
    for (const Vec3& p : points.vertices) {
      best = std::min(best, (p - closest_on_triangle(p, a, b, c)).norm());
    }
  }
  return best;
}

}  // namespace

/// What sweeping a solid reads of it, built once per solid (FclGeometryCache::sweep) and shared
/// by its sweeps (DeferredFaces): its vertices, its faces as ranges of its flat polygon list
/// with their planes, and for each corner slot of that list the face on the other side of the
/// edge from that corner to the next (the silhouette test), −1 where no face has the reverse
/// edge (not a closed manifold: swept() then takes the general hull).
struct SweepSource {
  std::vector<Vec3> vertices;
  std::vector<int> polygons;
  std::vector<std::pair<Vec3, double>> face_planes;
  std::vector<std::pair<std::size_t, int>> face_range;  ///< (first corner slot, corner count)
  std::vector<int> twin_face;                           ///< per corner slot of polygons
  bool manifold = true;
};

/// A swept solid's faces, built on first use (ConvexSolid::Impl::faces).
struct DeferredFaces {
  std::shared_ptr<const SweepSource> source;
  Vec3 v = Vec3::Zero();
  double tolerance = 0.0;
  std::once_flag built;
  ConvexSolid::Impl full;
};

namespace {

std::shared_ptr<const SweepSource> make_sweep_source(const ConvexSolid::Impl& solid) {
  auto source = std::make_shared<SweepSource>();
  source->vertices = solid.vertices;
  source->polygons = solid.polygons;
  source->face_planes = solid.face_planes;
  const std::vector<int>& polygons = source->polygons;
  for (std::size_t k = 0; k < polygons.size(); k += static_cast<std::size_t>(polygons[k]) + 1) {
    source->face_range.emplace_back(k + 1, polygons[k]);
  }
  std::vector<std::pair<std::uint64_t, int>> edge_face;  // directed edge → face
  for (std::size_t f = 0; f < source->face_range.size(); ++f) {
    const auto [first, count] = source->face_range[f];
    for (int k = 0; k < count; ++k) {
      const int from = polygons[first + static_cast<std::size_t>(k)];
      const int to = polygons[first + static_cast<std::size_t>((k + 1) % count)];
      edge_face.emplace_back(edge_key(from, to), static_cast<int>(f));
    }
  }
  std::sort(edge_face.begin(), edge_face.end());
  source->twin_face.assign(polygons.size(), -1);
  for (const auto& [first, count] : source->face_range) {
    for (int k = 0; k < count; ++k) {
      const int a = polygons[first + static_cast<std::size_t>(k)];
      const int b = polygons[first + static_cast<std::size_t>((k + 1) % count)];
      const auto twin = std::lower_bound(
          edge_face.begin(), edge_face.end(),
          std::make_pair(edge_key(b, a), std::numeric_limits<int>::min()));
      if (twin == edge_face.end() || twin->first != edge_key(b, a)) {
        source->manifold = false;
        continue;
      }
      source->twin_face[first + static_cast<std::size_t>(k)] = twin->second;
    }
  }
  return source;
}

/// The solid's SweepSource (of its faces), built on first use.
const SweepSource& sweep_source(const ConvexSolid::Impl& solid) {
  const ConvexSolid::Impl& full = solid.faces();
  std::call_once(full.fcl->sweep_built, [&full] { full.fcl->sweep = make_sweep_source(full); });
  return *full.fcl->sweep;
}

enum class Facing { kAway, kParallel, kToward };

/// How each face of `source` faces v: its normal · v below −tolerance, within it, above it.
std::vector<Facing> facings(const SweepSource& source, const Vec3& v, double tolerance) {
  std::vector<Facing> facing(source.face_range.size());
  for (std::size_t f = 0; f < facing.size(); ++f) {
    const double s = source.face_planes[f].first.dot(v);
    facing[f] = s < -tolerance ? Facing::kAway
                : s > tolerance  ? Facing::kToward
                                 : Facing::kParallel;
  }
  return facing;
}

/// Calls visit(a, b) for each edge a → b of face f (facing v) whose other face looks away from
/// v: the silhouette edges that sweep a parallelogram.
template <class Visit>
void for_each_silhouette_edge(const SweepSource& solid, const std::vector<Facing>& facing,
                              std::size_t f, Visit&& visit) {
  const auto [first, count] = solid.face_range[f];
  for (int k = 0; k < count; ++k) {
    const int twin = solid.twin_face[first + static_cast<std::size_t>(k)];
    if (facing[static_cast<std::size_t>(twin)] != Facing::kAway) continue;
    visit(solid.polygons[first + static_cast<std::size_t>(k)],
          solid.polygons[first + static_cast<std::size_t>((k + 1) % count)]);
  }
}

/// The polytope swept by translating a solid by v (its Minkowski sum with the segment [0, v]),
/// built directly from the solid's faces: faces facing away from v stay at the start, faces
/// facing v move to the end, faces parallel to v (within tolerance) stretch to the hull of their
/// start and end corners, and each edge between a face facing v and one facing away (the
/// silhouette) sweeps a parallelogram. Vertices: the start points, then the end points (the
/// order of hull_of(vertices ∪ vertices + v)). Empty if the faces do not pair up their edges
/// (then the caller takes the general hull).
std::optional<Polytope> sweep_polytope(const SweepSource& solid, const Vec3& v, double tolerance) {
  if (!solid.manifold) return std::nullopt;
  const int n = static_cast<int>(solid.vertices.size());
  Polytope result;
  result.vertices.reserve(2 * solid.vertices.size());
  result.vertices = solid.vertices;
  for (const Vec3& p : solid.vertices) result.vertices.push_back(p + v);
  const std::vector<Facing> facing = facings(solid, v, tolerance);
  for (std::size_t f = 0; f < solid.face_range.size(); ++f) {
    const auto [first, count] = solid.face_range[f];
    const Vec3& normal = solid.face_planes[f].first;
    std::vector<int> polygon(solid.polygons.begin() + static_cast<std::ptrdiff_t>(first),
                             solid.polygons.begin() + static_cast<std::ptrdiff_t>(first) + count);
    if (facing[f] == Facing::kToward) {
      for (int& i : polygon) i += n;
    } else if (facing[f] == Facing::kParallel) {
      // The hull of the start and end corners in the face's plane (u, w, normal).
      const Vec3 u = (solid.vertices[static_cast<std::size_t>(polygon[1])] -
                      solid.vertices[static_cast<std::size_t>(polygon[0])])
                         .normalized();
      const Vec3 w = normal.cross(u);
      std::vector<int> corners = polygon;
      for (int i : polygon) corners.push_back(i + n);
      std::vector<Vec2> projected;
      projected.reserve(corners.size());
      for (int i : corners) {
        const Vec3& p = result.vertices[static_cast<std::size_t>(i)];
        projected.emplace_back(u.dot(p), w.dot(p));
      }
      polygon.clear();
      for (int r : internal::convex_hull_2d_indices(projected, tolerance)) {
        polygon.push_back(corners[static_cast<std::size_t>(r)]);
      }
      if (polygon.size() < 3) return std::nullopt;
    }
    result.faces.push_back(std::move(polygon));
    result.face_normals.push_back(normal);
    if (facing[f] != Facing::kToward) continue;
    for_each_silhouette_edge(solid, facing, f, [&](int a, int b) {
      // Counter-clockwise from outside: a → b is shared with the face left at the start (which
      // has b → a), b + v → a + v with this face moved to the end (which has a + v → b + v).
      result.faces.push_back({a, b, b + n, a + n});
      const Vec3& pa = solid.vertices[static_cast<std::size_t>(a)];
      const Vec3& pb = solid.vertices[static_cast<std::size_t>(b)];
      result.face_normals.push_back((pb - pa).cross(v).normalized());
    });
  }
  return result;
}

/// What the queries other than the face-based ones read of the solid sweep_polytope builds,
/// without building its faces: a start corner is a vertex of the sweep when one of its faces
/// looks away from v (so some direction in its normal cone has it alone farthest), an end
/// corner when one looks towards v; parallel faces alone make neither (their corners lie on the
/// stretched faces' sides). The face normals are those of sweep_polytope's faces, in its order
/// (the solid's, each silhouette edge's after its face); the edge directions the solid's and v.
void fill_swept_without_faces(ConvexSolid::Impl& impl, const SweepSource& solid, const Vec3& v,
                              double tolerance, const std::vector<Vec3>& edge_directions) {
  const std::size_t n = solid.vertices.size();
  const std::vector<Facing> facing = facings(solid, v, tolerance);
  std::vector<char> at_start(n, 0), at_end(n, 0);
  for (std::size_t f = 0; f < solid.face_range.size(); ++f) {
    if (facing[f] == Facing::kParallel) continue;
    std::vector<char>& keep = facing[f] == Facing::kAway ? at_start : at_end;
    const auto [first, count] = solid.face_range[f];
    for (int k = 0; k < count; ++k) {
      keep[static_cast<std::size_t>(solid.polygons[first + static_cast<std::size_t>(k)])] = 1;
    }
  }
  impl.vertices.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    if (at_start[i] != 0) impl.vertices.push_back(solid.vertices[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (at_end[i] != 0) impl.vertices.push_back(solid.vertices[i] + v);
  }
  for (std::size_t f = 0; f < solid.face_range.size(); ++f) {
    add_axis(impl.face_normals, solid.face_planes[f].first);
    if (facing[f] != Facing::kToward) continue;
    for_each_silhouette_edge(solid, facing, f, [&](int a, int b) {
      const Vec3& pa = solid.vertices[static_cast<std::size_t>(a)];
      const Vec3& pb = solid.vertices[static_cast<std::size_t>(b)];
      add_axis(impl.face_normals, (pb - pa).cross(v).normalized());
    });
  }
  impl.edge_directions = edge_directions;
  add_axis(impl.edge_directions, v.normalized());
  set_bounds(impl);
}

/// Candidate separating axes without repeats, for one query at a time: a direction and its
/// opposite are one axis, and so are directions within kAxisQuantum of each other in every
/// component (skipping such a near-twin changes an overlap by at most kAxisQuantum times the
/// solids' size: nanometres). Two upright prisms, for instance, have 300 edge-pair axes, all
/// of them repeats of their face normals.
class AxisSet {
 public:
  void reset(std::size_t expected) {
    std::size_t size = kMinimumSize;
    while (size < 2 * expected) size *= 2;
    if (keys_.size() < size) {
      keys_.resize(size);
      stamps_.assign(size, 0);
      stamp_ = 0;
    }
    mask_ = size - 1;
    if (++stamp_ == 0) {  // wrapped: forget every old stamp
      std::fill(stamps_.begin(), stamps_.end(), 0);
      stamp_ = 1;
    }
  }

  /// True if unit_axis is not (nearly) one of the axes inserted since reset().
  bool insert(const Vec3& unit_axis) {
    // The sign is fixed by the largest component (at least 1/√3 in size, never near 0).
    Eigen::Index largest = 0;
    unit_axis.cwiseAbs().maxCoeff(&largest);
    const double sign = unit_axis[largest] < 0.0 ? -1.0 : 1.0;
    std::array<std::int64_t, 3> key{};
    std::uint64_t hash = 0;
    for (int k = 0; k < 3; ++k) {
      key[static_cast<std::size_t>(k)] = std::llround(sign * unit_axis[k] / kAxisQuantum);
      hash = hash * kHashMultiplier + static_cast<std::uint64_t>(key[static_cast<std::size_t>(k)]);
    }
    std::size_t slot = static_cast<std::size_t>(hash ^ (hash >> 29)) & mask_;
    while (stamps_[slot] == stamp_) {
      if (keys_[slot] == key) return false;
      slot = (slot + 1) & mask_;
    }
    stamps_[slot] = stamp_;
    keys_[slot] = key;
    return true;
  }

 private:
  static constexpr std::size_t kMinimumSize = 64;
  static constexpr double kAxisQuantum = 1e-10;
  static constexpr std::uint64_t kHashMultiplier = 0x9E3779B97F4A7C15ull;
  std::vector<std::array<std::int64_t, 3>> keys_;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t stamp_ = 0;
  std::size_t mask_ = 0;
};

/// An axis along which two solids overlap by at most some amount: unit, pointing from a to b
/// (a's projections end where b's begin, −overlap apart).
struct SeparatingAxis {
  Vec3 axis = Vec3::UnitX();
  double overlap = 0.0;
};

/// The penetration depth by the separating-axis theorem (exact for convex polytopes, see the top
/// of this file), or 0 as soon as one axis shows an overlap of at most stop_at (apart, touching,
/// or — for stop_at > 0 — not deeper than stop_at); that axis goes to *separation if given.
double separating_axis_depth(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b, double stop_at,
                             SeparatingAxis* separation = nullptr) {
  const Vec3 a_below = b.min_W - a.max_W;  // per coordinate axis: how far b lies beyond a
  const Vec3 b_below = a.min_W - b.max_W;
  const Vec3 gap = a_below.cwiseMax(b_below);
  Eigen::Index widest = 0;
  if (gap.maxCoeff(&widest) >= -stop_at) {  // the bounding boxes already tell
    if (separation != nullptr) {
      const double sign = a_below[widest] >= b_below[widest] ? 1.0 : -1.0;
      *separation = {sign * Vec3::Unit(widest), -gap[widest]};
    }
    return 0.0;
  }
  thread_local AxisSet axes;
  axes.reset(a.face_normals.size() + b.face_normals.size() +
             a.edge_directions.size() * b.edge_directions.size());
  double depth = std::numeric_limits<double>::infinity();
  // Overlap of the projections on a new axis; false when it is at most stop_at.
  auto overlaps_along = [&](const Vec3& axis) {
    if (!axes.insert(axis)) return true;
    const auto [a_lo, a_hi] = project(a, axis);
    const auto [b_lo, b_hi] = project(b, axis);
    const double overlap = std::min(a_hi - b_lo, b_hi - a_lo);
    if (overlap <= stop_at) {
      if (separation != nullptr) *separation = {a_hi - b_lo <= b_hi - a_lo ? axis : Vec3(-axis), overlap};
      return false;
    }
    depth = std::min(depth, overlap);
    return true;
  };
  for (const Vec3& n : a.face_normals) {
    if (!overlaps_along(n)) return 0.0;
  }
  for (const Vec3& n : b.face_normals) {
    if (!overlaps_along(n)) return 0.0;
  }
  for (const Vec3& ea : a.edge_directions) {
    for (const Vec3& eb : b.edge_directions) {
      const Vec3 axis = ea.cross(eb);
      const double length = axis.norm();
      if (length < kParallelSine) continue;  // parallel edges: covered by the face normals
      if (!overlaps_along(axis / length)) return 0.0;
    }
  }
  return depth;
}

// ---- distance of touching solids --------------------------------------------------------------

/// Slab thickness of a contact patch (metres): see touching_distance.
constexpr double kContactSlab = 0.25 * kDistanceCertificate;

double point_segment_distance_2d(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t = length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double cross_2d(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Distance between two convex sets of the plane, each the hull of its corners (1 point, a
/// segment, or a counter-clockwise polygon).
double convex_distance_2d(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  auto inside = [](const Vec2& point, const std::vector<Vec2>& polygon) {
    if (polygon.size() < 3) return false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (cross_2d(polygon[i], polygon[(i + 1) % polygon.size()], point) < 0.0) return false;
    }
    return true;
  };
  for (const Vec2& point : p) {
    if (inside(point, q)) return 0.0;
  }
  for (const Vec2& point : q) {
    if (inside(point, p)) return 0.0;
  }
  // Edges (a single point is an edge of length 0, a segment has one edge).
  auto edge_count = [](const std::vector<Vec2>& corners) { return corners.size() < 3 ? 1 : corners.size(); };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < edge_count(p); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    for (std::size_t j = 0; j < edge_count(q); ++j) {
      const Vec2& c = q[j];
      const Vec2& d = q[(j + 1) % q.size()];
      const double c_side = cross_2d(a, b, c);
      const double d_side = cross_2d(a, b, d);
      const double a_side = cross_2d(c, d, a);
      const double b_side = cross_2d(c, d, b);
      if (((c_side < 0.0 && d_side > 0.0) || (c_side > 0.0 && d_side < 0.0)) &&
          ((a_side < 0.0 && b_side > 0.0) || (a_side > 0.0 && b_side < 0.0))) {
        return 0.0;  // the edges cross
      }
      best = std::min({best, point_segment_distance_2d(a, c, d), point_segment_distance_2d(b, c, d),
                       point_segment_distance_2d(c, a, b), point_segment_distance_2d(d, a, b)});
    }
  }
  return best;
}

/// The distance of solids that a separating axis shows at most kContactSlab apart, if they touch:
/// the contact patches (the hulls of each solid's vertices within kContactSlab of its support
/// plane facing the other) come within kContactSlab of each other across the axis. Then the
/// distance is at least the gap along the axis and at most √(slab² + (gap + 2 slab)²) <
/// kDistanceCertificate: the gap is returned. Empty when the patches do not meet (the solids
/// may still touch elsewhere, through an edge crossing the slab: the caller falls back).
std::optional<double> touching_distance(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b,
                                        const SeparatingAxis& separation) {
  const double gap = std::max(0.0, -separation.overlap);
  if (gap > kContactSlab) return std::nullopt;
  const Vec3& n = separation.axis;
  const Vec3 u = n.unitOrthogonal();
  const Vec3 w = n.cross(u);
  auto patch = [&](const ConvexSolid::Impl& solid, double sign) {
    const auto [lo, hi] = project(solid, n);
    const double top = sign > 0.0 ? hi : -lo;  // the support value along sign · n
    std::vector<Vec2> projected;
    for (const Vec3& p : solid.vertices) {
      if (sign * n.dot(p) >= top - kContactSlab) projected.emplace_back(u.dot(p), w.dot(p));
    }
    return convex_hull_2d(std::move(projected));
  };
  const std::vector<Vec2> patch_a = patch(a, 1.0);   // a's side facing b (towards +n)
  const std::vector<Vec2> patch_b = patch(b, -1.0);  // b's side facing a
  if (convex_distance_2d(patch_a, patch_b) > kContactSlab) return std::nullopt;
  return gap;
}

/// A solid's Impl for the functions here that build one (they are not members). The Impl
/// object is never const (ConvexSolid allocates it), so writing through it is defined.
ConvexSolid::Impl& mutable_impl(ConvexSolid& solid) {
  return const_cast<ConvexSolid::Impl&>(solid.impl());
}

/// Whether a box or prism with this pose and these dimensions can be built face by face: a
/// proper rotation (a reflection would turn its faces inside out) and no dimension so thin that
/// hull_of would call it flat (then hull_of decides, and throws).
bool is_proper_and_thick(const Pose& X, double thinnest, double diagonal) {
  return X.linear().determinant() > 0.0 && thinnest > kHullRelativeTolerance * diagonal;
}

}  // namespace

namespace internal {

DistanceStatistics distance_statistics() {
  const DistanceCounters& counters = distance_counters();
  return {counters.own_gjk.load(), counters.fcl_indep.load(), counters.fcl_libccd.load(),
          counters.touching.load(), counters.exact.load()};
}

double exact_disjoint_distance(const ConvexSolid::Impl& a_solid, const ConvexSolid::Impl& b_solid) {
  // The closest points of disjoint convex polytopes are a vertex and a face or two edges.
  const ConvexSolid::Impl& a = a_solid.faces();
  const ConvexSolid::Impl& b = b_solid.faces();
  double best = std::min(vertex_triangle_distance(a, b), vertex_triangle_distance(b, a));
  for (const auto& ea : a.edges) {
    const Vec3& p1 = a.vertices[static_cast<std::size_t>(ea[0])];
    const Vec3& q1 = a.vertices[static_cast<std::size_t>(ea[1])];
    for (const auto& eb : b.edges) {
      best = std::min(best, segment_distance(p1, q1, b.vertices[static_cast<std::size_t>(eb[0])],
                                             b.vertices[static_cast<std::size_t>(eb[1])]));
    }
  }
  return best;
}

}  // namespace internal

// ---- ConvexSolid ------------------------------------------------------------------------------

const ConvexSolid::Impl& ConvexSolid::Impl::faces() const {
  if (!deferred) return *this;
  DeferredFaces& d = *deferred;
  std::call_once(d.built, [&d] {
    if (std::optional<Polytope> polytope = sweep_polytope(*d.source, d.v, d.tolerance)) {
      fill_from_polytope(d.full, std::move(*polytope));
      return;
    }
    std::vector<Vec3> points = d.source->vertices;
    points.reserve(2 * points.size());
    for (const Vec3& p : d.source->vertices) points.push_back(p + d.v);
    d.full = ConvexSolid::hull_of(points).impl();
  });
  return d.full;
}

const fcl::CollisionGeometryd& ConvexSolid::Impl::fcl_geometry() const {
  if (deferred) return faces().fcl_geometry();
  std::call_once(fcl->built, [this] {
    auto points = std::make_shared<std::vector<fcl::Vector3d>>(vertices.begin(), vertices.end());
    auto polygon_list = std::make_shared<const std::vector<int>>(polygons);
    auto convex =
        std::make_shared<fcl::Convexd>(points, static_cast<int>(face_planes.size()), polygon_list);
    convex->computeLocalAABB();
    fcl->geometry = std::move(convex);
  });
  return *fcl->geometry;
}

ConvexSolid::ConvexSolid() : impl_(std::make_unique<Impl>()) {}
ConvexSolid::~ConvexSolid() = default;
ConvexSolid::ConvexSolid(const ConvexSolid& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
ConvexSolid& ConvexSolid::operator=(const ConvexSolid& other) {
  if (this != &other) *impl_ = *other.impl_;
  return *this;
}
// Moved-from solids stay valid (empty): the source gets a fresh empty Impl.
ConvexSolid::ConvexSolid(ConvexSolid&& other) noexcept : impl_(std::make_unique<Impl>()) {
  impl_.swap(other.impl_);
}
ConvexSolid& ConvexSolid::operator=(ConvexSolid&& other) noexcept {
  impl_.swap(other.impl_);
  return *this;
}

ConvexSolid ConvexSolid::hull_of(const std::vector<Vec3>& points) {
  if (points.size() < 4) throw std::invalid_argument(kDegenerateHullMessage);
  Vec3 lo = points.front();
  Vec3 hi = points.front();
  for (const Vec3& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("convex hull: a point is not finite");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double tolerance = kHullRelativeTolerance * (hi - lo).norm();
  if (!std::isfinite(tolerance)) {  // the extent's square overflows: coordinates beyond ~1e154
    throw std::invalid_argument(
        "convex hull: the points are too far apart (their extent overflows)");
  }
  if (!(tolerance > 0.0)) throw std::invalid_argument(kDegenerateHullMessage);

  // Merge near-duplicates (the first in input order stays), keeping input order. Sorted by x, a
  // point's duplicates are within tolerance of it in x: a short scan back finds them.
  std::vector<int> by_x(points.size());
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](int i, int j) {
    const double xi = points[static_cast<std::size_t>(i)].x();
    const double xj = points[static_cast<std::size_t>(j)].x();
    return xi < xj || (xi == xj && i < j);
  });
  std::vector<bool> duplicate(points.size(), false);
  const double tolerance_squared = tolerance * tolerance;
  for (std::size_t k = 0; k < by_x.size(); ++k) {
    const Vec3& p = points[static_cast<std::size_t>(by_x[k])];
    for (std::size_t j = k; j-- > 0;) {
      const Vec3& q = points[static_cast<std::size_t>(by_x[j])];
      if (p.x() - q.x() > tolerance) break;
      if (duplicate[static_cast<std::size_t>(by_x[j])] || (p - q).squaredNorm() > tolerance_squared) continue;
      // Of the two, the later in input order is the duplicate.
      duplicate[static_cast<std::size_t>(std::max(by_x[j], by_x[k]))] = true;
      break;
    }
  }
  std::vector<Vec3> distinct;
  distinct.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!duplicate[i]) distinct.push_back(points[i]);
  }

  Polytope polytope = Quickhull(std::move(distinct), tolerance).run();
  ConvexSolid solid;
  fill_from_polytope(*solid.impl_, std::move(polytope));
  return solid;
}

// Of faces(): a swept solid's vertices and triangles as one consistent solid.
const std::vector<Vec3>& ConvexSolid::vertices() const { return impl_->faces().vertices; }
const std::vector<std::array<int, 3>>& ConvexSolid::triangles() const {
  return impl_->faces().triangles;
}

ConvexSolid ConvexSolid::translated(const Vec3& v_W) const {
  const Impl& source = checked(*this, "translated").faces();
  ConvexSolid moved;
  Impl& impl = *moved.impl_;
  impl.vertices = source.vertices;
  for (Vec3& p : impl.vertices) p += v_W;
  impl.triangles = source.triangles;
  impl.face_normals = source.face_normals;
  impl.edge_directions = source.edge_directions;
  impl.edges = source.edges;
  impl.polygons = source.polygons;
  impl.face_planes = source.face_planes;
  for (auto& [normal, offset] : impl.face_planes) offset += normal.dot(v_W);
  set_bounds(impl);
  return moved;  // with a fresh FCL cache: the vertices moved
}

ConvexSolid ConvexSolid::swept(const Vec3& v_W) const {
  checked(*this, "swept");
  if (v_W.isZero(0.0)) return *this;
  const Vec3 lo = impl_->min_W.cwiseMin(impl_->min_W + v_W);
  const Vec3 hi = impl_->max_W.cwiseMax(impl_->max_W + v_W);
  const double tolerance = kHullRelativeTolerance * (hi - lo).norm();
  if (v_W.norm() <= tolerance) return *this;  // hull_of would merge the ends: the same solid
  const SweepSource& source = sweep_source(*impl_);
  if (!source.manifold) {
    std::vector<Vec3> points = source.vertices;
    points.reserve(2 * points.size());
    for (const Vec3& p : source.vertices) points.push_back(p + v_W);
    return hull_of(points);
  }
  // The faces (hulls of the faces parallel to v_W, the polygon lists, FCL's geometry: most of
  // the cost) wait until a query needs them: most sweeps only meet separating-axis tests.
  ConvexSolid solid;
  fill_swept_without_faces(*solid.impl_, source, v_W, tolerance, impl_->edge_directions);
  auto deferred = std::make_shared<DeferredFaces>();
  deferred->source = impl_->faces().fcl->sweep;
  deferred->v = v_W;
  deferred->tolerance = tolerance;
  solid.impl_->deferred = std::move(deferred);
  return solid;
}

double ConvexSolid::min_z() const { return checked(*this, "min_z").min_W.z(); }
double ConvexSolid::max_z() const { return checked(*this, "max_z").max_W.z(); }

Vec3 ConvexSolid::centroid() const {
  const Impl& impl = checked(*this, "centroid").faces();
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : impl.vertices) sum += p;
  return sum / static_cast<double>(impl.vertices.size());
}

// ---- shapes -----------------------------------------------------------------------------------

ConvexSolid make_box(const Vec3& size, const Pose& X_WB) {
  for (int axis = 0; axis < 3; ++axis) check_positive(size[axis], "box: size");
  Polytope box;
  box.vertices.reserve(8);
  for (int i = 0; i < 8; ++i) {  // corner i: bit 0 → +x, bit 1 → +y, bit 2 → +z
    const Vec3 p_B(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                   ((i & 4) ? 0.5 : -0.5) * size.z());
    box.vertices.push_back(X_WB * p_B);
  }
  if (!is_proper_and_thick(X_WB, size.minCoeff(), size.norm())) return ConvexSolid::hull_of(box.vertices);
  // Counter-clockwise seen from outside: −x, +x, −y, +y, −z, +z.
  box.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int axis = 0; axis < 3; ++axis) {
    box.face_normals.push_back(-X_WB.linear().col(axis));
    box.face_normals.push_back(X_WB.linear().col(axis));
  }
  ConvexSolid solid;
  fill_from_polytope(mutable_impl(solid), std::move(box));
  return solid;
}

ConvexSolid make_cylinder(double radius, double height, const Pose& X_WC, int sides) {
  check_positive(radius, "cylinder: radius");
  check_positive(height, "cylinder: height");
  constexpr int kMinSides = 3;
  if (sides < kMinSides) {
    throw std::invalid_argument("cylinder: sides must be at least 3, got " + std::to_string(sides));
  }
  Polytope prism;
  prism.vertices.reserve(2 * static_cast<std::size_t>(sides));
  for (double z : {-0.5 * height, 0.5 * height}) {  // bottom cap 0 … n−1, top cap n … 2n−1
    for (int i = 0; i < sides; ++i) {
      const double angle = 2.0 * M_PI * i / sides;
      prism.vertices.push_back(X_WC * Vec3(radius * std::cos(angle), radius * std::sin(angle), z));
    }
  }
  const double side_length = 2.0 * radius * std::sin(M_PI / sides);
  if (!is_proper_and_thick(X_WC, std::min(side_length, height), std::hypot(2.0 * radius, height))) {
    return ConvexSolid::hull_of(prism.vertices);
  }
  // Sides (counter-clockwise seen from outside: bottom i, bottom i+1, top i+1, top i), then the
  // bottom cap (clockwise seen from above) and the top cap.
  for (int i = 0; i < sides; ++i) {
    const int next = (i + 1) % sides;
    prism.faces.push_back({i, next, sides + next, sides + i});
    const double angle = 2.0 * M_PI * (i + 0.5) / sides;
    prism.face_normals.push_back(X_WC.linear() * Vec3(std::cos(angle), std::sin(angle), 0.0));
  }
  std::vector<int> bottom = {0};
  for (int i = sides - 1; i > 0; --i) bottom.push_back(i);
  std::vector<int> top;
  for (int i = 0; i < sides; ++i) top.push_back(sides + i);
  prism.faces.push_back(std::move(bottom));
  prism.face_normals.push_back(-X_WC.linear().col(2));
  prism.faces.push_back(std::move(top));
  prism.face_normals.push_back(X_WC.linear().col(2));
  ConvexSolid solid;
  fill_from_polytope(mutable_impl(solid), std::move(prism));
  return solid;
}

ConvexSolid make_aabb(const Vec3& min_W, const Vec3& max_W) {
  for (int axis = 0; axis < 3; ++axis) check_positive(max_W[axis] - min_W[axis], "aabb: max - min");
  Pose X_WB = Pose::Identity();
  X_WB.translation() = 0.5 * (min_W + max_W);
  return make_box(max_W - min_W, X_WB);
}

// ---- queries ----------------------------------------------------------------------------------

// FCL 0.7 distances between fcl::Convex are not always right: libccd's GJK is off by millimetres
// for a cube turned 45° with its corner facing another cube's face (it stops early on the tie),
// FCL's own GJK on a few random rotated pairs, and both report touching solids as colliding
// (−1, no closest points). So an answer is only taken when certified (certified_distance):
// tabula's GJK on the vertices first (no fcl::Convex to build; see gjk_closest_points), then
// FCL's own GJK (right on the symmetric cases the scenes are full of) unless the first found
// the solids touching; if FCL reports a collision, the exact separating-axis test decides
// overlap (0); solids it shows touching get their distance from the contact patches
// (touching_distance); then libccd's GJK, and last the exact feature-pair distance.
double distance(const ConvexSolid& a, const ConvexSolid& b) {
  const ConvexSolid::Impl& ia = checked(a, "distance");
  const ConvexSolid::Impl& ib = checked(b, "distance");
  DistanceCounters& counters = distance_counters();
  const GjkResult gjk = gjk_closest_points(ia, ib);
  if (gjk.kind == GjkResult::Kind::Points) {
    if (const auto d = certified_distance(ia, ib, gjk.p_a, gjk.p_b, gjk.convex_combination)) {
      counters.own_gjk.fetch_add(1, std::memory_order_relaxed);
      return *d;
    }
  }
  // FCL's GJK reports touching solids as colliding: for those, straight to the separating axes.
  if (gjk.kind != GjkResult::Kind::Touching) {
    if (const auto d = certified_fcl_distance(ia, ib, fcl::GST_INDEP)) {
      counters.fcl_indep.fetch_add(1, std::memory_order_relaxed);
      return *d;
    }
  }
  SeparatingAxis separation;
  if (separating_axis_depth(ia, ib, 0.0, &separation) > 0.0) return 0.0;
  if (const auto d = touching_distance(ia, ib, separation)) {
    counters.touching.fetch_add(1, std::memory_order_relaxed);
    return *d;
  }
  if (const auto d = certified_fcl_distance(ia, ib, fcl::GST_LIBCCD)) {
    counters.fcl_libccd.fetch_add(1, std::memory_order_relaxed);
    return *d;
  }
  counters.exact.fetch_add(1, std::memory_order_relaxed);
  return internal::exact_disjoint_distance(ia, ib);
}

// distance() is within a few kDistanceCertificate (and rounding) of the true distance: above it
// by at most that (a certified lower bound, or the gap along an axis) and below it by at most that
// (closest points within the certificate of the solids). A bound this much beyond `limit` decides
// closer_than as distance() would: far above that error, far below what the predicates resolve.
constexpr double kDecidedMargin = 1e-6;

bool closer_than(const ConvexSolid& a, const ConvexSolid& b, double limit) {
  const ConvexSolid::Impl& ia = checked(a, "closer_than");
  const ConvexSolid::Impl& ib = checked(b, "closer_than");
  if (limit > 2 * kDecidedMargin) {  // not NaN, and limit − margin above the certificate
    // A lower bound: the gap along a face normal (the solids lie on either side of it).
    double gap = -std::numeric_limits<double>::infinity();
    auto widen = [&](const Vec3& n) {
      const auto [a_lo, a_hi] = project(ia, n);
      const auto [b_lo, b_hi] = project(ib, n);
      gap = std::max({gap, b_lo - a_hi, a_lo - b_hi});
    };
    for (const Vec3& n : ia.face_normals) widen(n);
    for (const Vec3& n : ib.face_normals) widen(n);
    if (gap >= limit + kDecidedMargin) return false;
    // An upper bound: the nearest two vertices.
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : ia.vertices) {
      for (const Vec3& q : ib.vertices) nearest = std::min(nearest, (p - q).squaredNorm());
    }
    if (std::sqrt(nearest) < limit - kDecidedMargin) return true;
  }
  return distance(a, b) < limit;
}

double penetration_depth(const ConvexSolid& a, const ConvexSolid& b) {
  return separating_axis_depth(checked(a, "penetration_depth"), checked(b, "penetration_depth"), 0.0);
}

bool penetrates(const ConvexSolid& a, const ConvexSolid& b, double tolerance) {
  const ConvexSolid::Impl& ia = checked(a, "penetrates");
  const ConvexSolid::Impl& ib = checked(b, "penetrates");
  return separating_axis_depth(ia, ib, std::max(tolerance, 0.0)) > tolerance;
}

}  // namespace tabula::geometry

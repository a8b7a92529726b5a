// Internal to tabula::geometry: what a ConvexSolid holds. Not installed with the public headers'
// promises: FCL types appear here only.
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fcl/geometry/collision_geometry.h>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::geometry {

/// The FCL geometry of a solid, built on first use and then immutable; shared by copies.
struct FclGeometryCache {
  std::once_flag built;
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
};

struct ConvexSolid::Impl {
  std::vector<Vec3> vertices;                  ///< hull vertices (extreme points only), world
  std::vector<std::array<int, 3>> triangles;   ///< outward (counter-clockwise seen from outside)
  /// Separating-axis data (translation invariant): unit normals of the (merged, polygonal) faces
  /// and unit directions of the edges between non-coplanar faces, each up to sign, no repeats.
  std::vector<Vec3> face_normals;
  std::vector<Vec3> edge_directions;
  /// Every face's plane (unit outward normal, offset normal · x on the face) and every edge
  /// (vertex index pairs, each once): for containment tests and the exact distance fallback.
  std::vector<std::pair<Vec3, double>> face_planes;
  std::vector<std::array<int, 2>> edges;
  /// The faces as polygons, flat as FCL wants them: [n, i1 … in, n, …], counter-clockwise.
  std::vector<int> polygons;
  /// The vertices again, one column per coordinate: projections onto an axis vectorise.
  Eigen::Array<double, Eigen::Dynamic, 3> coordinates;
  Vec3 min_W = Vec3::Zero();  ///< axis-aligned bounds of the vertices
  Vec3 max_W = Vec3::Zero();
  std::shared_ptr<FclGeometryCache> fcl = std::make_shared<FclGeometryCache>();

  /// The fcl::Convexd of the vertices and polygons (identity transform: vertices are in world).
  /// Polygons rather than triangles: the same solid, and FCL builds it faster from fewer faces.
  const fcl::CollisionGeometryd& fcl_geometry() const;
};

namespace internal {

/// How distance() got its answers (since program start; for tests and benchmarks): a certified
/// answer of tabula's GJK on the vertices, of FCL's own GJK (GST_INDEP), the contact patches of
/// touching solids, a certified answer of libccd's GJK, or the exact feature-pair fallback.
struct DistanceStatistics {
  long own_gjk = 0;
  long fcl_indep = 0;
  long fcl_libccd = 0;
  long touching = 0;
  long exact = 0;
};
DistanceStatistics distance_statistics();

/// Exact distance between disjoint or touching solids by brute force over feature pairs
/// (vertex–triangle both ways, edge–edge). O(V·T + E²): the fallback when GJK cannot be certified.
double exact_disjoint_distance(const ConvexSolid::Impl& a, const ConvexSolid::Impl& b);

}  // namespace internal

}  // namespace tabula::geometry

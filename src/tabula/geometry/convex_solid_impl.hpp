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

struct SweepSource;    ///< what sweeping a solid reads of it (convex_solid.cpp)
struct DeferredFaces;  ///< a swept solid's faces, built on first use (convex_solid.cpp)

/// What is derived from a solid on first use and then immutable, shared by copies: its FCL
/// geometry, and what sweeping it reads (built once for the many sweeps of one solid).
struct FclGeometryCache {
  std::once_flag built;
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
  std::once_flag sweep_built;
  std::shared_ptr<const SweepSource> sweep;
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
  /// Set on a solid made by swept(), whose faces are built only when a query needs them: then
  /// vertices, coordinates, bounds, face_normals and edge_directions are set (what the
  /// separating-axis tests, projections and GJK read; edge_directions may hold a few more
  /// directions than the faces' edges have, which only adds candidate axes), and triangles,
  /// face_planes, edges and polygons are empty: faces() has them.
  std::shared_ptr<DeferredFaces> deferred;

  /// This solid; for a swept one with deferred faces, the same solid with its faces (built on
  /// the first call, as swept() built every solid before: its vertices are the same points).
  /// Everything that reads triangles, face_planes, edges, polygons or FCL goes through it.
  const Impl& faces() const;

  /// The fcl::Convexd of the vertices and polygons (identity transform: vertices are in world).
  /// Polygons rather than triangles: the same solid, and FCL builds it faster from fewer faces.
  /// Of faces().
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

// tabula::predicates — an object's model (solid, footprint, top and bottom, push directions) and
// the footprint measures the grasp and push computations use. World frame W, metres.
//
// Push directions: a = the footprint's principal axis (the eigenvector of the larger eigenvalue
// of its area second moments, i.e. along the long side), sign fixed so that a points towards
// +x (towards +y when a is along y); d1 = a, d2 = −a, d3 = z × a, d4 = −d3 (then, for more than
// four, the others of push_directions_for, action_model.hpp). When the two
// eigenvalues are within kIsotropyTolerance of each other (squares, circles, regular polygons)
// the principal axis is ill-defined and a is the footprint edge direction closest to world +x,
// folded into [−45°, 45°] (ties at ±45° go to +45°).
#pragma once

#include <vector>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/predicates/action_model.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/parameters.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates {

/// Relative eigenvalue difference below which the principal axis is ill-defined.
inline constexpr double kIsotropyTolerance = 0.01;
/// on(a, b) needs footprints overlapping by more than this area (m²): touching sides do not count.
inline constexpr double kMinSupportOverlapArea = 1e-6;

/// The model with `push_directions` directions (ActionModel::push_directions; 4: the paper's).
ObjectModel make_object_model(const scene::SceneObject& object,
                              int push_directions = kPaperPushDirections);

/// The area centroid of a counter-clockwise convex polygon (its vertex mean if it has no area).
geometry::Vec2 footprint_centroid(const std::vector<geometry::Vec2>& footprint);
/// The unit push axis a of the rule above.
geometry::Vec2 footprint_principal_axis(const std::vector<geometry::Vec2>& footprint);
/// max over the footprint of p · u (the support function).
double support(const std::vector<geometry::Vec2>& footprint, const geometry::Vec2& u);
/// The footprint's extent along the unit vector u: support(u) + support(−u).
double extent_along(const std::vector<geometry::Vec2>& footprint, const geometry::Vec2& u);

/// on(a, b): a's bottom within planning.contact_tolerance of b's top and footprints overlapping
/// by more than kMinSupportOverlapArea.
bool rests_on(const ObjectModel& a, const ObjectModel& b,
              const scene::PlanningParameters& planning);

}  // namespace tabula::predicates

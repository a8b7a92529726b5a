#include "tabula/perception/object_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::perception {

namespace {

using geometry::Vec2;
using geometry::Vec3;

/// Footprints of no area overlap nothing (m²).
constexpr double kMinArea = 1e-9;

struct Footprint {
  std::vector<Vec2> polygon;
  double area = 0;
  Vec2 centroid = Vec2::Zero();
  double top = 0;
};

Footprint footprint_of(const scene::SceneObject& object, const Vec3& shift_W = Vec3::Zero()) {
  scene::SceneObject moved = object;
  moved.X_WO.pretranslate(shift_W);
  const geometry::ConvexSolid solid = scene::solid_of(moved);
  Footprint f;
  f.polygon = geometry::footprint(solid);
  f.area = std::abs(geometry::polygon_area(f.polygon));
  f.top = solid.max_z();
  // Area centroid (the vertex mean depends on how many hull vertices each side has).
  double twice_area = 0;
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0; i < f.polygon.size(); ++i) {
    const Vec2& a = f.polygon[i];
    const Vec2& b = f.polygon[(i + 1) % f.polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    sum += cross * (a + b);
  }
  if (std::abs(twice_area) > kMinArea) {
    f.centroid = sum / (3 * twice_area);
  } else {
    for (const Vec2& p : f.polygon) f.centroid += p;
    if (!f.polygon.empty()) f.centroid /= static_cast<double>(f.polygon.size());
  }
  return f;
}

double iou(const Footprint& a, const Footprint& b) {
  if (a.area <= kMinArea || b.area <= kMinArea) return 0;
  const double inter = geometry::convex_intersection_area(a.polygon, b.polygon);
  const double uni = a.area + b.area - inter;
  return uni > kMinArea ? inter / uni : 0;
}

}  // namespace

std::vector<scene::SceneObject> ObjectTracker::update(
    const std::vector<scene::SceneObject>& perceived, bool keep_models) {
  std::vector<Footprint> seen;
  seen.reserve(perceived.size());
  for (const scene::SceneObject& object : perceived) seen.push_back(footprint_of(object));
  // Where each tracked object should be, and where it was (a push may have met something else).
  std::vector<Footprint> tracked;
  std::vector<Footprint> was;
  tracked.reserve(tracks_.size());
  was.reserve(tracks_.size());
  for (const Track& track : tracks_) {
    tracked.push_back(footprint_of(track.object, track.expected_shift_W));
    was.push_back(footprint_of(track.object));
  }
  // Every pair that overlaps enough, the largest overlap first (ties: track, then segment order).
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t s = 0; s < perceived.size(); ++s) {
      const double overlap = std::max(iou(tracked[t], seen[s]), iou(was[t], seen[s]));
      if (overlap >= kMinAssociationIoU) pairs.emplace_back(overlap, t, s);
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<int> track_of(perceived.size(), -1);
  std::vector<bool> matched(tracks_.size(), false);
  for (const auto& [overlap, t, s] : pairs) {
    if (matched[t] || track_of[s] >= 0) continue;
    matched[t] = true;
    track_of[s] = static_cast<int>(t);
  }

  std::vector<scene::SceneObject> out;
  std::vector<Track> next;
  for (std::size_t s = 0; s < perceived.size(); ++s) {
    Track track;
    if (track_of[s] >= 0) {
      track = tracks_[static_cast<std::size_t>(track_of[s])];
      const Footprint& before = was[static_cast<std::size_t>(track_of[s])];
      const bool unchanged = keep_models && (before.centroid - seen[s].centroid).norm() < kUnchangedShift_m &&
                             std::abs(before.top - seen[s].top) < kUnchangedTop_m &&
                             iou(before, seen[s]) >= kUnchangedIoU;
      if (!unchanged) {
        const std::string id = track.object.id;
        track.object = perceived[s];
        track.object.id = id;
      }
    } else {
      track.object = perceived[s];
      track.serial = next_id_++;
      track.object.id = "obj" + std::to_string(track.serial);
    }
    track.unseen = 0;
    track.expected_shift_W = Vec3::Zero();
    next.push_back(track);
  }
  // Tracked objects not seen now: kept for a while, where nothing seen now stands.
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (matched[t] || !keep_models) continue;
    Track track = tracks_[t];
    if (++track.unseen > kMaxUnseenObservations) continue;
    if (!track.expected_shift_W.isZero()) continue;  // pushed and not found where it went
    const Footprint& f = was[t];
    const bool covered = std::any_of(seen.begin(), seen.end(), [&](const Footprint& s) {
      return geometry::convex_intersection_area(f.polygon, s.polygon) > kMinArea;
    });
    if (covered) continue;
    next.push_back(track);
  }
  std::stable_sort(next.begin(), next.end(),
                   [](const Track& a, const Track& b) { return a.serial < b.serial; });
  tracks_ = std::move(next);
  out.reserve(tracks_.size());
  for (const Track& track : tracks_) out.push_back(track.object);
  return out;
}

void ObjectTracker::removed(const std::string& id) {
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return t.object.id == id; }),
                tracks_.end());
}

void ObjectTracker::pushed(const std::string& id, const Vec3& moved_W) {
  for (Track& track : tracks_) {
    if (track.object.id == id) track.expected_shift_W += moved_W;
  }
}

}  // namespace tabula::perception

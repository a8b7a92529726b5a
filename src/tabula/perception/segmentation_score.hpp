// tabula::perception — scoring a segmentation against ground-truth labels (per point), as
// `tabula bench perception` reports it on the labelled mOSD scenes (issue 9).
//
// Both labellings give each point an object number, 0 for "no object" (invalid, table,
// background). Each ground-truth object g is scored against the predicted segments:
//   - best IoU: max over segments s of |g ∩ s| / |g ∪ s| (points); found when ≥ kFoundIoU (0.5);
//   - over-segmented: two or more segments each have at least kPieceFraction of g's points and
//     lie mostly (more than half of their points) in g;
//   - under-segmented: g's best-overlapping segment (most points in common) also holds at least
//     kPieceFraction of another ground-truth object's points.
// Points of g that no segment holds (dropped as background) lower its IoU only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tabula::perception {

inline constexpr double kFoundIoU = 0.5;
inline constexpr double kPieceFraction = 0.1;

struct ObjectScore {
  std::uint32_t object = 0;   ///< ground-truth object number
  std::size_t points = 0;     ///< its points
  double best_iou = 0;
  bool found = false;
  bool over_segmented = false;
  bool under_segmented = false;
};

struct SegmentationScore {
  std::vector<ObjectScore> objects;  ///< ascending by object number
  int segments = 0;                  ///< predicted segments (distinct non-zero numbers)
  int found = 0, over_segmented = 0, under_segmented = 0;
};

/// truth[i], predicted[i]: point i's object (0: none). Throws std::invalid_argument when the
/// sizes differ.
SegmentationScore score_segmentation(const std::vector<std::uint32_t>& truth,
                                     const std::vector<std::uint32_t>& predicted);

/// mOSD's labels (0 invalid, 1–9 table, 10·k … 10·k + 9 the parts of object k − 1, k ≥ 2) as
/// object numbers: label / 10 − 1 for labels ≥ 20, else 0.
std::vector<std::uint32_t> mosd_objects(const std::vector<std::uint32_t>& labels);

/// A Segmentation's labels (0 none, 1 table, 2… objects) as object numbers (label − 1, table 0).
std::vector<std::uint32_t> segment_objects(const std::vector<std::uint32_t>& labels);

}  // namespace tabula::perception

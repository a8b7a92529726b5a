// Scoring a segmentation against ground truth (segmentation_score.hpp).
#include "tabula/perception/segmentation_score.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace tabula::perception {
namespace {

constexpr std::uint32_t kMosdFirstObjectLabel = 20;  // 20–29 the first object
constexpr std::uint32_t kMosdDecade = 10;
constexpr std::uint32_t kFirstSegmentLabel = 2;       // segmentation.hpp: 0 none, 1 table

}  // namespace

SegmentationScore score_segmentation(const std::vector<std::uint32_t>& truth,
                                     const std::vector<std::uint32_t>& predicted) {
  if (truth.size() != predicted.size()) {
    throw std::invalid_argument("score_segmentation: " + std::to_string(truth.size()) +
                                " ground-truth labels for " + std::to_string(predicted.size()) +
                                " predicted ones");
  }
  std::map<std::uint32_t, std::size_t> truth_size, segment_size;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> common;  // (g, s)
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] != 0) ++truth_size[truth[i]];
    if (predicted[i] != 0) ++segment_size[predicted[i]];
    if (truth[i] != 0 && predicted[i] != 0) ++common[{truth[i], predicted[i]}];
  }
  SegmentationScore score;
  score.segments = static_cast<int>(segment_size.size());
  // Per segment: its points in each object.
  std::map<std::uint32_t, std::map<std::uint32_t, std::size_t>> by_segment;
  for (const auto& [key, n] : common) by_segment[key.second][key.first] = n;
  for (const auto& [g, g_points] : truth_size) {
    ObjectScore o;
    o.object = g;
    o.points = g_points;
    std::uint32_t most_common_segment = 0;
    std::size_t most_common = 0;
    int pieces = 0;
    for (const auto& [s, s_points] : segment_size) {
      const auto it = common.find({g, s});
      if (it == common.end()) continue;
      const double n = static_cast<double>(it->second);
      o.best_iou = std::max(o.best_iou, n / static_cast<double>(g_points + s_points - it->second));
      if (it->second > most_common) {
        most_common = it->second;
        most_common_segment = s;
      }
      if (n >= kPieceFraction * static_cast<double>(g_points) && 2 * it->second > s_points) ++pieces;
    }
    o.found = o.best_iou >= kFoundIoU;
    o.over_segmented = pieces >= 2;
    if (most_common_segment != 0) {
      for (const auto& [other, n] : by_segment[most_common_segment]) {
        if (other != g && static_cast<double>(n) >= kPieceFraction * static_cast<double>(truth_size[other])) {
          o.under_segmented = true;
        }
      }
    }
    score.found += o.found ? 1 : 0;
    score.over_segmented += o.over_segmented ? 1 : 0;
    score.under_segmented += o.under_segmented ? 1 : 0;
    score.objects.push_back(o);
  }
  return score;
}

std::vector<std::uint32_t> mosd_objects(const std::vector<std::uint32_t>& labels) {
  std::vector<std::uint32_t> out(labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= kMosdFirstObjectLabel) out[i] = labels[i] / kMosdDecade - 1;
  }
  return out;
}

std::vector<std::uint32_t> segment_objects(const std::vector<std::uint32_t>& labels) {
  std::vector<std::uint32_t> out(labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= kFirstSegmentLabel) out[i] = labels[i] - 1;
  }
  return out;
}

}  // namespace tabula::perception

// `tabula bench perception`: how well perception does (issue 9, "What it must show").
//   - Labelled clouds (mOSD: a `label` field per point, perception/segmentation_score.hpp):
//     each segmentation (Euclidean, the default, and LCCP) scored against the ground truth:
//     objects found (best point IoU ≥ 0.5), over- and under-segmented, per-object IoU.
//   - Rendered scenes (scene files, and --generated N tables as `tabula generate` makes them):
//     rendered with Kinect noise (seeded), perceived, and compared with the true scene: objects
//     matched by an optimal assignment (Hungarian) on footprint IoU, centroid error, footprint
//     IoU, table plane error, the facts of the perceived scene against the true scene's (per
//     predicate: |agree| / |either|, over the matched objects), and the plans' costs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "json_text.hpp"
#include "option_checks.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/geometry/convex_solid.hpp"
#include "tabula/perception/depth_camera.hpp"
#include "tabula/perception/perceive.hpp"
#include "tabula/perception/segmentation_score.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {
namespace {

constexpr const char* kBenchPerceptionFormat = "tabula-bench-perception/1";
constexpr std::uint64_t kMaxGenerated = 10000;
constexpr std::uint64_t kMaxObjects = 50;
constexpr int kDefaultObjects = 6;
constexpr std::uint64_t kDefaultSeed = 1;
/// A perceived object matches a true one only if their footprints overlap at all; the
/// assignment maximises the total footprint IoU.
constexpr double kMinMatchIoU = 1e-6;
/// Each plan's search time (seconds); past it the greedy fallback (ScenePlan::optimal false).
constexpr double kPlanBudget_s = 10.0;

using perception::SegmentationMethod;

struct BenchPerceptionArguments {
  std::vector<std::string> inputs;  ///< labelled clouds or directories of them; scene files
  int generated = 0;
  int objects = kDefaultObjects;
  std::uint64_t seed = kDefaultSeed;
  bool json = false;
};

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

const char* method_name(SegmentationMethod m) { return m == SegmentationMethod::Lccp ? "lccp" : "euclidean"; }
constexpr SegmentationMethod kMethods[] = {SegmentationMethod::Euclidean, SegmentationMethod::Lccp};

/// Maximum-weight assignment of rows to columns (Hungarian algorithm, O(n³)): result[r] is the
/// column of row r or −1. Weights below kMinMatchIoU leave the row unmatched.
std::vector<int> best_assignment(const std::vector<std::vector<double>>& weight) {
  const std::size_t rows = weight.size();
  const std::size_t cols = rows == 0 ? 0 : weight[0].size();
  const std::size_t n = std::max(rows, cols);
  std::vector<int> result(rows, -1);
  if (n == 0) return result;
  // Minimise cost = −weight on an n×n matrix (padding 0), 1-based arrays as in the classic form.
  auto cost = [&](std::size_t i, std::size_t j) {
    return i < rows && j < cols ? -weight[i][j] : 0.0;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (std::size_t j = 1; j <= n; ++j) {
    const std::size_t r = p[j] - 1, c = j - 1;
    if (p[j] != 0 && r < rows && c < cols && weight[r][c] >= kMinMatchIoU) result[r] = static_cast<int>(c);
  }
  return result;
}

// ---- Labelled clouds ----

struct LabelledRun {
  std::string cloud;
  int truth_objects = 0;
  perception::SegmentationScore score[2];
  double ms[2] = {0, 0};
};

nlohmann::json score_json(const perception::SegmentationScore& s, double ms) {
  nlohmann::json objects = nlohmann::json::array();
  for (const perception::ObjectScore& o : s.objects) {
    objects.push_back({{"object", o.object}, {"points", o.points}, {"iou", o.best_iou},
                       {"found", o.found}, {"over_segmented", o.over_segmented},
                       {"under_segmented", o.under_segmented}});
  }
  return {{"segments", s.segments}, {"found", s.found}, {"over_segmented", s.over_segmented},
          {"under_segmented", s.under_segmented}, {"segmentation_ms", ms}, {"objects", objects}};
}

LabelledRun run_labelled(const std::string& file) {
  LabelledRun run;
  run.cloud = file;
  const perception::PointCloud cloud = perception::read_cloud(file);
  if (cloud.label.empty()) throw perception::CloudError(file + ": no label field (ground truth)");
  const std::vector<std::uint32_t> truth = perception::mosd_objects(cloud.label);
  run.truth_objects = static_cast<int>(std::set<std::uint32_t>(truth.begin(), truth.end()).size()) -
                      (std::find(truth.begin(), truth.end(), 0u) != truth.end() ? 1 : 0);
  for (int m = 0; m < 2; ++m) {
    perception::SegmentationOptions options;
    options.method = kMethods[m];
    const auto t = std::chrono::steady_clock::now();
    const perception::Segmentation seg = perception::segment(cloud, options, file);
    run.ms[m] = ms_since(t);
    run.score[m] = perception::score_segmentation(truth, perception::segment_objects(seg.labels));
  }
  return run;
}

// ---- Rendered scenes ----

struct Matched {
  double centroid_error_m = 0;
  double footprint_iou = 0;
  bool hidden = false;  ///< others hide more than kHiddenFraction of its pixels
};

/// An object is hidden by others when they hide more than this fraction of the pixels it has
/// when rendered alone: the centroid and footprint targets are for the others.
constexpr double kHiddenFraction = 0.1;
/// The renderer's labels (depth_camera.cpp): object i is label kRenderedFirstObject + i.
constexpr std::uint32_t kRenderedFirstObject = 2;

/// Per object of the scene, whether others hide it from the camera (noise-free renders).
std::vector<bool> hidden_objects(const scene::Scene& truth, const perception::DepthCamera& camera) {
  perception::RenderOptions exact;
  exact.noise = perception::NoiseModel::None;
  const perception::PointCloud all = perception::render(truth, camera, exact);
  std::vector<bool> hidden(truth.objects.size(), false);
  for (std::size_t i = 0; i < truth.objects.size(); ++i) {
    scene::Scene alone = truth;
    alone.objects = {truth.objects[i]};
    const perception::PointCloud one = perception::render(alone, camera, exact);
    const auto label = kRenderedFirstObject + static_cast<std::uint32_t>(i);
    const auto seen = std::count(all.label.begin(), all.label.end(), label);
    const auto unoccluded = std::count(one.label.begin(), one.label.end(), kRenderedFirstObject);
    hidden[i] = static_cast<double>(seen) < (1 - kHiddenFraction) * static_cast<double>(unoccluded);
  }
  return hidden;
}

struct RenderedRun {
  std::string name;
  int true_objects = 0;
  int hidden = 0;  ///< of the true objects
  int perceived[2] = {0, 0};
  std::vector<Matched> matched[2];
  double plane_angle_deg[2] = {0, 0};
  double plane_offset_m[2] = {0, 0};
  std::map<std::string, std::pair<int, int>> facts[2];  ///< predicate → (agree, either)
  double true_cost = 0;
  double perceived_cost[2] = {0, 0};
  bool true_solved = false;
  bool perceived_solved[2] = {false, false};
  /// The perceived plan's steps are the true plan's (actions on the matched objects, in order;
  /// push directions not compared).
  bool same_steps[2] = {false, false};
  double perceive_ms[2] = {0, 0};
  std::string error[2];
};

geometry::Vec2 polygon_centroid(const std::vector<geometry::Vec2>& poly) {
  geometry::Vec2 c = geometry::Vec2::Zero();
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const geometry::Vec2& a = poly[i];
    const geometry::Vec2& b = poly[(i + 1) % poly.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area += cross;
    c += (a + b) * cross;
  }
  if (std::abs(area) < 1e-12) {
    for (const geometry::Vec2& q : poly) c += q;
    return poly.empty() ? c : c / static_cast<double>(poly.size());
  }
  return c / (3 * area);
}

double footprint_iou(const predicates::ObjectModel& a, const predicates::ObjectModel& b) {
  const double common = geometry::convex_intersection_area(a.footprint, b.footprint);
  const double either = geometry::polygon_area(a.footprint) + geometry::polygon_area(b.footprint) - common;
  return either > 0 ? common / either : 0;
}

/// The direction of `perceived` object nearest in angle to true direction d (pushes compared by
/// direction in the world, as the objects' frames differ).
int nearest_direction(const predicates::ObjectModel& perceived, const geometry::Vec3& d) {
  int best = 0;
  double best_dot = -2;
  for (std::size_t k = 0; k < perceived.push_directions_W.size(); ++k) {
    const double dot = perceived.push_directions_W[k].dot(d);
    if (dot > best_dot) {
      best_dot = dot;
      best = static_cast<int>(k);
    }
  }
  return best;
}

/// The facts of both states over the matched objects, per predicate: (agree, in either).
std::map<std::string, std::pair<int, int>> compare_facts(const predicates::SymbolicState& truth,
                                                          const predicates::SymbolicState& seen,
                                                          const std::vector<int>& seen_of_true) {
  std::map<std::string, std::set<std::vector<int>>> t, s;
  const int n = static_cast<int>(truth.objects.size());
  auto mapped = [&](int o) { return seen_of_true[static_cast<std::size_t>(o)]; };
  std::vector<int> true_of_seen(seen.objects.size(), -1);
  for (int o = 0; o < n; ++o) {
    if (mapped(o) >= 0) true_of_seen[static_cast<std::size_t>(mapped(o))] = o;
  }
  for (int o = 0; o < n; ++o) {
    const int q = mapped(o);
    if (q < 0) continue;
    const auto oi = static_cast<std::size_t>(o), qi = static_cast<std::size_t>(q);
    if (truth.grasps[oi].graspable) t["graspable"].insert({o});
    if (seen.grasps[qi].graspable) s["graspable"].insert({o});
    for (int b : truth.grasps[oi].blockers) {
      if (mapped(b) >= 0) t["block_grasp"].insert({b, o});
    }
    for (int b : seen.grasps[qi].blockers) {
      if (true_of_seen[static_cast<std::size_t>(b)] >= 0) s["block_grasp"].insert({true_of_seen[static_cast<std::size_t>(b)], o});
    }
    for (std::size_t d = 0; d < truth.pushes[oi].size(); ++d) {
      const predicates::PushOption& tp = truth.pushes[oi][d];
      const int sd = nearest_direction(seen.objects[qi], truth.objects[oi].push_directions_W[d]);
      const predicates::PushOption& sp = seen.pushes[qi][static_cast<std::size_t>(sd)];
      const int di = static_cast<int>(d);
      if (tp.offered) t["push_offered"].insert({o, di});
      if (sp.offered) s["push_offered"].insert({o, di});
      for (int b : tp.blockers) {
        if (mapped(b) >= 0) t["block_push"].insert({b, o, di});
      }
      for (int b : sp.blockers) {
        const int tb = true_of_seen[static_cast<std::size_t>(b)];
        if (tb >= 0) s["block_push"].insert({tb, o, di});
      }
    }
  }
  for (const auto& [a, b] : truth.on) {
    if (mapped(a) >= 0 && mapped(b) >= 0) t["on"].insert({a, b});
  }
  for (const auto& [a, b] : seen.on) {
    const int ta = true_of_seen[static_cast<std::size_t>(a)], tb = true_of_seen[static_cast<std::size_t>(b)];
    if (ta >= 0 && tb >= 0) s["on"].insert({ta, tb});
  }
  std::map<std::string, std::pair<int, int>> out;
  for (const char* p : {"graspable", "block_grasp", "push_offered", "block_push", "on"}) {
    const auto& tp = t[p];
    const auto& sp = s[p];
    int agree = 0;
    for (const auto& f : tp) agree += sp.count(f) ? 1 : 0;
    const int either = static_cast<int>(tp.size() + sp.size()) - agree;
    out[p] = {agree, either};
  }
  return out;
}

clearing::ScenePlan plan_of(const predicates::SymbolicState& state) {
  clearing::ScenePlanOptions options;
  options.time_budget_s = kPlanBudget_s;
  options.fallback = clearing::greedy_fallback(kPlanBudget_s);
  return clearing::plan_scene(state, options);
}

RenderedRun run_rendered(const std::string& name, const scene::Scene& truth_scene,
                         const perception::DepthCamera& camera, std::uint64_t seed) {
  RenderedRun run;
  run.name = name;
  run.true_objects = static_cast<int>(truth_scene.objects.size());
  perception::RenderOptions render_options;
  render_options.seed = seed;
  const perception::PointCloud cloud = perception::render(truth_scene, camera, render_options);
  const predicates::SymbolicState truth = predicates::compute_predicates(truth_scene);
  const std::vector<bool> hidden = hidden_objects(truth_scene, camera);
  run.hidden = static_cast<int>(std::count(hidden.begin(), hidden.end(), true));
  const clearing::ScenePlan true_plan = plan_of(truth);
  run.true_solved = true_plan.status == planner::SearchStatus::Solved;
  run.true_cost = static_cast<double>(true_plan.cost);
  std::vector<std::pair<std::string, int>> true_steps;
  for (const clearing::PlannedStep& step : true_plan.steps) true_steps.emplace_back(step.action, step.object);
  for (int m = 0; m < 2; ++m) {
    perception::PerceiveOptions options;
    options.method = kMethods[m];
    perception::PerceivedScene seen_scene;
    const auto t = std::chrono::steady_clock::now();
    try {
      seen_scene = perception::perceive(cloud, options, name);
    } catch (const perception::PclModuleError&) {
      throw;  // an incomplete installation, not a result of this cloud
    } catch (const std::exception& e) {
      run.error[m] = e.what();
      continue;
    }
    run.perceive_ms[m] = ms_since(t);
    run.perceived[m] = static_cast<int>(seen_scene.scene.objects.size());
    // The table plane in the world (the cloud's VIEWPOINT is the true camera pose).
    const perception::Segmentation& seg = seen_scene.segmentation;
    const geometry::Vec3 n_W = camera.X_WC.linear() * seg.normal_C;
    const geometry::Vec3 p_W = camera.X_WC * (-seg.offset * seg.normal_C);
    run.plane_angle_deg[m] = std::acos(std::clamp(n_W.z(), -1.0, 1.0)) * 180 / std::numbers::pi;
    const geometry::Vec3 c = truth_scene.table.X_WT.translation();
    const double z_at_centre = p_W.z() - (n_W.x() * (c.x() - p_W.x()) + n_W.y() * (c.y() - p_W.y())) / n_W.z();
    run.plane_offset_m[m] = z_at_centre - c.z();
    const predicates::SymbolicState seen = predicates::compute_predicates(seen_scene.scene);
    std::vector<std::vector<double>> weight(truth.objects.size(), std::vector<double>(seen.objects.size()));
    for (std::size_t i = 0; i < truth.objects.size(); ++i) {
      for (std::size_t j = 0; j < seen.objects.size(); ++j) weight[i][j] = footprint_iou(truth.objects[i], seen.objects[j]);
    }
    const std::vector<int> match = best_assignment(weight);
    for (std::size_t i = 0; i < match.size(); ++i) {
      if (match[i] < 0) continue;
      const predicates::ObjectModel& a = truth.objects[i];
      const predicates::ObjectModel& b = seen.objects[static_cast<std::size_t>(match[i])];
      const geometry::Vec2 ca = polygon_centroid(a.footprint), cb = polygon_centroid(b.footprint);
      const double dz = (a.top_z + a.bottom_z) / 2 - (b.top_z + b.bottom_z) / 2;
      run.matched[m].push_back({std::hypot((ca - cb).norm(), dz), weight[i][static_cast<std::size_t>(match[i])], hidden[i]});
    }
    run.facts[m] = compare_facts(truth, seen, match);
    const clearing::ScenePlan plan = plan_of(seen);
    run.perceived_solved[m] = plan.status == planner::SearchStatus::Solved;
    run.perceived_cost[m] = static_cast<double>(plan.cost);
    std::vector<int> true_of_seen(seen.objects.size(), -1);
    for (std::size_t i = 0; i < match.size(); ++i) {
      if (match[i] >= 0) true_of_seen[static_cast<std::size_t>(match[i])] = static_cast<int>(i);
    }
    std::vector<std::pair<std::string, int>> seen_steps;
    for (const clearing::PlannedStep& step : plan.steps) {
      seen_steps.emplace_back(step.action, step.object < 0 ? -1 : true_of_seen[static_cast<std::size_t>(step.object)]);
    }
    run.same_steps[m] = run.true_solved && run.perceived_solved[m] && seen_steps == true_steps;
  }
  return run;
}

/// Directories' .pcd files (sorted) and clouds given as files; scene files apart.
void sort_inputs(const std::vector<std::string>& inputs, std::vector<std::string>& clouds,
                 std::vector<std::string>& scenes) {
  for (const std::string& in : inputs) {
    const std::filesystem::path p(in);
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : std::filesystem::directory_iterator(p, ec)) {
        if (entry.is_regular_file(ec) && perception::is_cloud_file(entry.path())) found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      clouds.insert(clouds.end(), found.begin(), found.end());
    } else if (perception::is_cloud_file(p)) {
      clouds.push_back(in);
    } else {
      scenes.push_back(in);
    }
  }
}

double percent(int part, int whole) { return whole > 0 ? 100.0 * part / whole : 100.0; }

int run_bench_perception(const BenchPerceptionArguments& args) {
  std::vector<std::string> clouds, scene_files;
  sort_inputs(args.inputs, clouds, scene_files);
  std::vector<LabelledRun> labelled;
  std::vector<RenderedRun> rendered;
  try {
    for (const std::string& c : clouds) labelled.push_back(run_labelled(c));
    for (std::size_t k = 0; k < scene_files.size(); ++k) {
      const scene::Scene s = scene::read_scene_file(scene_files[k]);
      const perception::DepthCamera camera = perception::scene_camera(s, scene::read_scene_camera(scene_files[k]));
      rendered.push_back(run_rendered(scene_files[k], s, camera, args.seed + k));
    }
  } catch (const perception::CloudError& e) {
    std::cerr << "tabula bench perception: " << e.what() << "\n";
    return kInputError;
  } catch (const scene::SceneError& e) {
    std::cerr << "tabula bench perception: " << e.what() << "\n";
    return kInputError;
  }
  for (int k = 0; k < args.generated; ++k) {
    scene::GenerateOptions g;
    g.objects = args.objects;
    g.seed = args.seed + static_cast<std::uint64_t>(k);
    scene::Scene s;
    try {
      s = scene::generate_scene(g);
    } catch (const std::invalid_argument& e) {
      std::cerr << "tabula bench perception: --objects " << args.objects << ": " << e.what() << "\n";
      return kUsageError;
    }
    rendered.push_back(run_rendered("generated seed " + std::to_string(g.seed), s,
                                    perception::default_camera(s), g.seed));
  }

  // Totals.
  struct Totals {
    int truth = 0, found = 0, over = 0, under = 0;
    double ms = 0;
    int true_objects = 0, exact = 0, matched = 0, centroid_ok = 0, iou_ok = 0, plane_ok = 0;
    int unhidden_matched = 0, unhidden = 0;
    double worst_centroid = 0, worst_plane_deg = 0, worst_plane_m = 0, perceive_ms = 0;
    std::map<std::string, std::pair<int, int>> facts;
    int same_cost = 0, same_steps = 0, plans = 0;
    double cost_difference = 0;  ///< sum of |perceived − true| / true over the plans compared
  } total[2];
  constexpr double kCentroidTarget_m = 0.01, kIoUTarget = 0.7, kPlaneAngle_deg = 1, kPlaneOffset_m = 0.005;
  for (int m = 0; m < 2; ++m) {
    Totals& T = total[m];
    for (const LabelledRun& r : labelled) {
      T.truth += static_cast<int>(r.score[m].objects.size());
      T.found += r.score[m].found;
      T.over += r.score[m].over_segmented;
      T.under += r.score[m].under_segmented;
      T.ms += r.ms[m];
    }
    for (const RenderedRun& r : rendered) {
      T.true_objects += r.true_objects;
      T.unhidden += r.true_objects - r.hidden;
      T.exact += r.perceived[m] == r.true_objects ? 1 : 0;
      T.matched += static_cast<int>(r.matched[m].size());
      for (const Matched& x : r.matched[m]) {
        if (x.hidden) continue;
        ++T.unhidden_matched;
        T.centroid_ok += x.centroid_error_m < kCentroidTarget_m ? 1 : 0;
        T.iou_ok += x.footprint_iou >= kIoUTarget ? 1 : 0;
        T.worst_centroid = std::max(T.worst_centroid, x.centroid_error_m);  // of the unhidden
      }
      const bool plane_ok = std::abs(r.plane_angle_deg[m]) <= kPlaneAngle_deg && std::abs(r.plane_offset_m[m]) <= kPlaneOffset_m;
      T.plane_ok += plane_ok && r.error[m].empty() ? 1 : 0;
      T.worst_plane_deg = std::max(T.worst_plane_deg, r.plane_angle_deg[m]);
      T.worst_plane_m = std::max(T.worst_plane_m, std::abs(r.plane_offset_m[m]));
      T.perceive_ms += r.perceive_ms[m];
      for (const auto& [p, ae] : r.facts[m]) {
        T.facts[p].first += ae.first;
        T.facts[p].second += ae.second;
      }
      if (r.true_solved && r.perceived_solved[m]) {
        ++T.plans;
        T.same_cost += r.true_cost == r.perceived_cost[m] ? 1 : 0;
        T.same_steps += r.same_steps[m] ? 1 : 0;
        T.cost_difference += r.true_cost > 0 ? std::abs(r.perceived_cost[m] - r.true_cost) / r.true_cost : 0;
      }
    }
  }

  if (args.json) {
    nlohmann::json j;
    j["format"] = kBenchPerceptionFormat;
    nlohmann::json lj = nlohmann::json::array();
    for (const LabelledRun& r : labelled) {
      lj.push_back({{"cloud", r.cloud}, {"objects", r.truth_objects},
                    {"euclidean", score_json(r.score[0], r.ms[0])}, {"lccp", score_json(r.score[1], r.ms[1])}});
    }
    j["labelled"] = lj;
    nlohmann::json rj = nlohmann::json::array();
    for (const RenderedRun& r : rendered) {
      nlohmann::json e = {{"scene", r.name}, {"objects", r.true_objects}, {"plan_cost", r.true_cost},
                          {"plan_solved", r.true_solved}};
      for (int m = 0; m < 2; ++m) {
        nlohmann::json matched = nlohmann::json::array();
        for (const Matched& x : r.matched[m]) matched.push_back({{"centroid_error_m", x.centroid_error_m}, {"footprint_iou", x.footprint_iou}, {"hidden", x.hidden}});
        nlohmann::json facts;
        for (const auto& [p, ae] : r.facts[m]) facts[p] = {{"agree", ae.first}, {"either", ae.second}};
        e[method_name(kMethods[m])] = {{"perceived", r.perceived[m]}, {"matched", matched},
                                       {"plane_angle_deg", r.plane_angle_deg[m]}, {"plane_offset_m", r.plane_offset_m[m]},
                                       {"facts", facts}, {"plan_cost", r.perceived_cost[m]},
                                       {"plan_solved", r.perceived_solved[m]}, {"plan_same_steps", r.same_steps[m]},
                                       {"perceive_ms", r.perceive_ms[m]},
                                       {"error", r.error[m]}};
      }
      rj.push_back(e);
    }
    j["rendered"] = rj;
    nlohmann::json tj;
    for (int m = 0; m < 2; ++m) {
      const Totals& T = total[m];
      nlohmann::json facts;
      for (const auto& [p, ae] : T.facts) facts[p] = percent(ae.first, ae.second);
      tj[method_name(kMethods[m])] = {
          {"labelled_objects", T.truth}, {"found", T.found}, {"found_percent", percent(T.found, T.truth)},
          {"over_segmented", T.over}, {"under_segmented", T.under},
          {"rendered_scenes", rendered.size()}, {"exact_count_scenes", T.exact},
          {"true_objects", T.true_objects}, {"matched", T.matched},
          {"unhidden_objects", T.unhidden}, {"unhidden_matched", T.unhidden_matched},
          {"centroid_below_1cm", T.centroid_ok}, {"footprint_iou_at_least_0.7", T.iou_ok},
          {"worst_centroid_error_m", T.worst_centroid}, {"plane_within_1deg_5mm", T.plane_ok},
          {"fact_agreement_percent", facts}, {"plans_compared", T.plans}, {"plans_same_cost", T.same_cost},
          {"plans_same_steps", T.same_steps},
          {"mean_relative_cost_difference", T.plans > 0 ? T.cost_difference / T.plans : 0.0},
          {"perceive_ms_mean", rendered.empty() ? 0.0 : T.perceive_ms / static_cast<double>(rendered.size())}};
    }
    j["totals"] = tj;
    std::cout << json_text(j) << "\n";
    return kSolved;
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  if (!labelled.empty()) {
    out << "labelled clouds: objects found (best point IoU >= 0.5) / over- / under-segmented, per method\n";
    out << std::left << std::setw(44) << "cloud" << std::right << std::setw(8) << "objects"
        << std::setw(22) << "euclidean f/o/u" << std::setw(18) << "lccp f/o/u" << "  IoU per object (euclidean)\n";
    for (const LabelledRun& r : labelled) {
      std::string name = r.cloud.size() > 43 ? "…" + r.cloud.substr(r.cloud.size() - 40) : r.cloud;
      out << std::left << std::setw(44) << name << std::right << std::setw(8) << r.truth_objects;
      for (int m = 0; m < 2; ++m) {
        const auto& s = r.score[m];
        std::ostringstream cell;
        cell << s.found << "/" << s.over_segmented << "/" << s.under_segmented;
        out << std::setw(m == 0 ? 22 : 18) << cell.str();
      }
      out << " ";
      for (const auto& o : r.score[0].objects) out << " " << std::setprecision(2) << o.best_iou;
      out << "\n";
    }
    for (int m = 0; m < 2; ++m) {
      const Totals& T = total[m];
      out << method_name(kMethods[m]) << ": " << T.found << " of " << T.truth << " objects found ("
          << std::setprecision(1) << percent(T.found, T.truth) << " %), " << T.over << " over-, "
          << T.under << " under-segmented; segmentation " << std::setprecision(1)
          << (labelled.empty() ? 0 : T.ms / static_cast<double>(labelled.size())) << " ms a cloud\n";
    }
  }
  if (!rendered.empty()) {
    out << "rendered scenes (Kinect noise): true / perceived objects (euclidean, lccp)\n";
    for (const RenderedRun& r : rendered) {
      out << "  " << std::left << std::setw(44) << (r.name.size() > 43 ? "…" + r.name.substr(r.name.size() - 40) : r.name)
          << std::right << std::setw(4) << r.true_objects << std::setw(4) << r.perceived[0] << std::setw(4) << r.perceived[1];
      for (int m = 0; m < 2; ++m) {
        if (!r.error[m].empty()) out << "  " << method_name(kMethods[m]) << ": " << r.error[m].substr(0, 60);
      }
      out << "\n";
    }
    for (int m = 0; m < 2; ++m) {
      const Totals& T = total[m];
      out << method_name(kMethods[m]) << ": exact count " << T.exact << " of " << rendered.size()
          << " scenes; " << T.matched << " of " << T.true_objects << " objects matched; of the "
          << T.unhidden_matched << " matched unhidden ones (of " << T.unhidden << "), centroid < 1 cm "
          << T.centroid_ok << ", footprint IoU >= 0.7 " << T.iou_ok << " (worst centroid "
          << std::setprecision(1) << 1000 * T.worst_centroid << " mm); plane within 1 deg and 5 mm "
          << T.plane_ok << " (worst " << std::setprecision(2) << T.worst_plane_deg << " deg, "
          << std::setprecision(1) << 1000 * T.worst_plane_m << " mm); perceive "
          << T.perceive_ms / static_cast<double>(rendered.size()) << " ms a cloud\n";
      out << "  facts agreeing (|both| / |either|):";
      for (const auto& [p, ae] : T.facts) out << " " << p << " " << std::setprecision(1) << percent(ae.first, ae.second) << " %";
      out << "; plans with the same steps " << T.same_steps << ", the same cost " << T.same_cost << " of "
          << T.plans << " (mean cost difference " << std::setprecision(1)
          << (T.plans > 0 ? 100 * T.cost_difference / T.plans : 0.0) << " %)\n";
    }
  }
  std::cout << out.str();
  return kSolved;
}

}  // namespace

void register_bench_perception_command(CLI::App& bench, SelectedCommand& selected) {
  auto args = std::make_shared<BenchPerceptionArguments>();
  CLI::App* sub = bench.add_subcommand(
      "perception",
      "How well perception does, with both segmentations (euclidean, the default, and lccp).\n"
      "Labelled clouds (PCD with a `label` field as mOSD's: 1-9 table, 10k..10k+9 object k-1;\n"
      "directories: their .pcd/.ply files): per object its best point IoU with a segment (found\n"
      "when >= 0.5), over-segmented (two or more segments each with >= 10 % of its points,\n"
      "mostly in it), under-segmented (its best segment holds >= 10 % of another object).\n"
      "Scene files and --generated N tables (--objects K, seeds S, S+1, ...): rendered with\n"
      "Kinect noise (seed S + i), perceived, objects matched to the true ones by an optimal\n"
      "assignment on footprint IoU; centroid error and footprint IoU (of the objects others\n"
      "hide less than 10 % of), table plane error, facts\n"
      "(per predicate |in both| / |in either|, over matched objects; pushes by nearest world\n"
      "direction) and the plans (the same steps on the matched objects; cost difference).\n"
      "Output: a table, or --json (format tabula-bench-perception/1).\n"
      "Exit codes: 0 the benchmark ran; 30 bad command line; 31 bad cloud or scene file.");
  sub->add_option("input", args->inputs, "labelled clouds or directories of them; scene files to render");
  sub->add_option("--generated", args->generated,
                  "generated tables to render, N in [0, " + std::to_string(kMaxGenerated) + "]")
      ->check(integer_in(0, kMaxGenerated))
      ->capture_default_str();
  sub->add_option("--objects", args->objects,
                  "objects per generated table, K in [1, " + std::to_string(kMaxObjects) + "]")
      ->check(integer_in(1, kMaxObjects))
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "seed S of the first table and of the noise, in [0, 2^64 - 1]")
      ->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  sub->add_flag("--json", args->json, "print the results as JSON");
  sub->callback([args, &selected] {
    selected = {"bench perception", [args] { return run_bench_perception(*args); }};
  });
}

}  // namespace tabula::cli

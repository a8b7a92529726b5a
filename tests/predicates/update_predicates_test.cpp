// update_predicates against compute_predicates: after every change of a scene (an object
// removed, moved a little, a stacked one removed, one put back), the facts updated from the
// previous ones must equal those computed from scratch, every field bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <tuple>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "predicates/scene_builders.hpp"
#include "support/sanitized_build.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::predicates {
namespace {

namespace fs = std::filesystem;
using geometry::Vec2;
using geometry::Vec3;

const fs::path kScenes = fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes";

// ---- Bitwise equality, naming the first field that differs --------------------------------

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
template <class Matrix>
bool same_matrix(const Matrix& a, const Matrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!same_bits(a.data()[i], b.data()[i])) return false;
  }
  return true;
}
template <class Matrix>
bool same_matrices(const std::vector<Matrix>& a, const std::vector<Matrix>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_matrix(a[i], b[i])) return false;
  }
  return true;
}

// "" when equal, else the path of the first field that differs.
std::string first_difference(const SymbolicState& expected, const SymbolicState& actual) {
  if (expected.objects.size() != actual.objects.size()) return "objects.size()";
  if (expected.grasps.size() != actual.grasps.size()) return "grasps.size()";
  if (expected.pushes.size() != actual.pushes.size()) return "pushes.size()";
  for (std::size_t i = 0; i < expected.objects.size(); ++i) {
    const std::string at = "objects[" + std::to_string(i) + "].";
    const ObjectModel& x = expected.objects[i];
    const ObjectModel& y = actual.objects[i];
    if (x.id != y.id) return at + "id";
    if (!same_matrices(x.solid.vertices(), y.solid.vertices())) return at + "solid.vertices";
    if (x.solid.triangles() != y.solid.triangles()) return at + "solid.triangles";
    if (!same_matrices(x.footprint, y.footprint)) return at + "footprint";
    if (!same_bits(x.top_z, y.top_z)) return at + "top_z";
    if (!same_bits(x.bottom_z, y.bottom_z)) return at + "bottom_z";
    if (x.push_directions_W.size() != y.push_directions_W.size()) {
      return at + "push_directions_W.size()";
    }
    for (std::size_t k = 0; k < x.push_directions_W.size(); ++k) {
      if (!same_matrix(x.push_directions_W[k], y.push_directions_W[k])) {
        return at + "push_directions_W[" + std::to_string(k) + "]";
      }
    }
  }
  for (std::size_t i = 0; i < expected.grasps.size(); ++i) {
    const std::string at = "grasps[" + std::to_string(i) + "].";
    const GraspOption& x = expected.grasps[i];
    const GraspOption& y = actual.grasps[i];
    if (x.graspable != y.graspable) return at + "graspable";
    if (x.reason != y.reason) return at + "reason";
    if (!same_matrix(x.X_WG.matrix(), y.X_WG.matrix())) return at + "X_WG";
    if (!same_bits(x.width, y.width)) return at + "width";
    if (x.blockers != y.blockers) return at + "blockers";
  }
  if (!(expected.actions == actual.actions)) return "actions";
  if (expected.more_grasps.size() != actual.more_grasps.size()) return "more_grasps.size()";
  for (std::size_t i = 0; i < expected.more_grasps.size(); ++i) {
    if (expected.more_grasps[i].size() != actual.more_grasps[i].size()) {
      return "more_grasps[" + std::to_string(i) + "].size()";
    }
    for (std::size_t g = 0; g < expected.more_grasps[i].size(); ++g) {
      const std::string at = "more_grasps[" + std::to_string(i) + "][" + std::to_string(g) + "].";
      const GraspOption& x = expected.more_grasps[i][g];
      const GraspOption& y = actual.more_grasps[i][g];
      if (x.graspable != y.graspable) return at + "graspable";
      if (!same_matrix(x.X_WG.matrix(), y.X_WG.matrix())) return at + "X_WG";
      if (!same_bits(x.width, y.width)) return at + "width";
      if (x.blockers != y.blockers) return at + "blockers";
    }
  }
  for (std::size_t i = 0; i < expected.pushes.size(); ++i) {
    if (expected.pushes[i].size() != actual.pushes[i].size()) {
      return "pushes[" + std::to_string(i) + "].size()";
    }
    for (std::size_t k = 0; k < expected.pushes[i].size(); ++k) {
      const std::string at = "pushes[" + std::to_string(i) + "][" + std::to_string(k) + "].";
      const PushOption& x = expected.pushes[i][k];
      const PushOption& y = actual.pushes[i][k];
      if (x.offered != y.offered) return at + "offered";
      if (x.reason != y.reason) return at + "reason";
      if (!same_matrix(x.direction_W, y.direction_W)) return at + "direction_W";
      if (!same_bits(x.length, y.length)) return at + "length";
      if (!same_bits(x.d_min, y.d_min)) return at + "d_min";
      if (x.cost != y.cost) return at + "cost";
      if (!same_matrix(x.X_WG_start.matrix(), y.X_WG_start.matrix())) return at + "X_WG_start";
      if (x.blockers != y.blockers) return at + "blockers";
      if (x.pull != y.pull) return at + "pull";
    }
  }
  if (expected.on != actual.on) return "on";
  if (expected.aside_pushes.size() != actual.aside_pushes.size()) return "aside_pushes.size()";
  for (std::size_t i = 0; i < expected.aside_pushes.size(); ++i) {
    const std::string at = "aside_pushes[" + std::to_string(i) + "].";
    const AsidePush& x = expected.aside_pushes[i];
    const AsidePush& y = actual.aside_pushes[i];
    if (x.object != y.object || x.direction != y.direction || x.neighbour != y.neighbour ||
        x.candidate != y.candidate) {
      return at + "action";
    }
    if (x.push.offered != y.push.offered) return at + "offered";
    if (!same_matrix(x.push.direction_W, y.push.direction_W)) return at + "direction_W";
    if (!same_bits(x.push.length, y.push.length)) return at + "length";
    if (!same_bits(x.push.d_min, y.push.d_min)) return at + "d_min";
    if (x.push.cost != y.push.cost) return at + "cost";
    if (!same_matrix(x.push.X_WG_start.matrix(), y.push.X_WG_start.matrix())) return at + "X_WG_start";
    if (x.push.blockers != y.push.blockers) return at + "blockers";
  }
  if (expected.aside_scans.size() != actual.aside_scans.size()) return "aside_scans.size()";
  for (std::size_t i = 0; i < expected.aside_scans.size(); ++i) {
    const AsideScan& x = expected.aside_scans[i];
    const AsideScan& y = actual.aside_scans[i];
    if (std::tie(x.object, x.direction, x.neighbour, x.candidate, x.clear_at) !=
        std::tie(y.object, y.direction, y.neighbour, y.candidate, y.clear_at)) {
      return "aside_scans[" + std::to_string(i) + "]";
    }
  }
  return "";
}

TEST(FirstDifference, NamesTheFirstDifferingField) {
  scene::Scene scene = testing::empty_table();
  testing::add_box(scene, "a", {0.06, 0.06, 0.06}, 0.8, 0.0);
  testing::add_box(scene, "b", {0.06, 0.06, 0.06}, 0.9, 0.0);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_EQ(first_difference(state, state), "");
  SymbolicState other = state;
  other.pushes[1][2].d_min = -other.pushes[1][2].d_min;
  EXPECT_EQ(first_difference(state, other), "pushes[1][2].d_min");
  other.grasps[0].blockers.push_back(1);
  EXPECT_EQ(first_difference(state, other), "grasps[0].blockers");
}

// ---- Random changes that keep a scene physically valid ------------------------------------

// The scene's objects as models, and which rest on which.
struct Layout {
  std::vector<ObjectModel> models;
  std::vector<char> loaded;   ///< something rests on it
  std::vector<char> stacked;  ///< it rests on something
};

Layout layout_of(const scene::Scene& scene) {
  Layout layout;
  for (const scene::SceneObject& object : scene.objects) {
    layout.models.push_back(make_object_model(object));
  }
  const std::size_t n = layout.models.size();
  layout.loaded.assign(n, 0);
  layout.stacked.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (a != b && rests_on(layout.models[a], layout.models[b], scene.planning)) {
        layout.stacked[a] = 1;
        layout.loaded[b] = 1;
      }
    }
  }
  return layout;
}

bool on_table_top(const ObjectModel& model, const scene::Scene& scene) {
  return std::abs(model.bottom_z - scene.table.top_z()) <= scene.planning.contact_tolerance;
}

// Object i of the scene lies within the table's rectangle, and meets no other object deeper
// than the contact tolerance.
bool placement_is_valid(const scene::Scene& scene, int i) {
  const ObjectModel model = make_object_model(scene.objects[i]);
  const geometry::Pose X_TW = scene.table.X_WT.inverse();
  for (const Vec2& p_W : model.footprint) {
    const Vec3 p_T = X_TW * Vec3(p_W.x(), p_W.y(), scene.table.top_z());
    if (std::abs(p_T.x()) > scene.table.size.x() / 2 ||
        std::abs(p_T.y()) > scene.table.size.y() / 2) {
      return false;
    }
  }
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j != i && geometry::penetrates(model.solid, scene::solid_of(scene.objects[j]),
                                       scene.planning.contact_tolerance)) {
      return false;
    }
  }
  return true;
}

struct Change {
  scene::Scene scene;
  std::string kind;  ///< "move", "push", "remove", "remove stacked", "add back"
  std::string description;
};

// Largest random displacement of a move (metres, radians about the vertical).
constexpr double kMaxShift = 0.03;
constexpr double kMaxTurn = 0.3;
constexpr int kTriesPerObject = 3;
// Largest error in the distance of an executed push (metres).
constexpr double kMaxPushError = 0.01;

class SceneChanger {
 public:
  SceneChanger(const scene::Scene& scene, unsigned seed) : random_(seed) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) rank_[scene.objects[i].id] = i;
  }

  /// One random change of the scene (whose facts are `state`), or nothing when none is possible.
  std::optional<Change> next(const scene::Scene& scene, const SymbolicState& state) {
    const Layout layout = layout_of(scene);
    std::vector<int> kinds = {kMove,   kMove,          kPush,    kPush,    kPushAside,
                              kRemove, kRemoveStacked, kAddBack, kAddBack};
    std::shuffle(kinds.begin(), kinds.end(), random_);
    for (const int kind : kinds) {
      std::optional<Change> change;
      if (kind == kMove) change = move(scene, layout);
      if (kind == kPush) change = push(scene, state, layout);
      if (kind == kPushAside) change = push_aside(scene, state);
      if (kind == kRemove) change = remove(scene, layout, false);
      if (kind == kRemoveStacked) change = remove(scene, layout, true);
      if (kind == kAddBack) change = add_back(scene);
      if (change) return change;
    }
    return std::nullopt;
  }

 private:
  enum { kMove, kPush, kPushAside, kRemove, kRemoveStacked, kAddBack };

  // A push that makes room executed as planned (with a small error in distance), when the
  // object ends up on the table, clear of the others (none with the paper's model).
  std::optional<Change> push_aside(const scene::Scene& scene, const SymbolicState& state) {
    std::vector<int> candidates(state.aside_pushes.size());
    std::iota(candidates.begin(), candidates.end(), 0);
    std::uniform_real_distribution<double> error(-kMaxPushError, kMaxPushError);
    for (const int i : shuffled(candidates)) {
      const AsidePush& aside = state.aside_pushes[static_cast<std::size_t>(i)];
      Change change{scene, "push aside", ""};
      const double distance = aside.push.length + error(random_);
      change.scene.objects[aside.object].X_WO.translation() += distance * aside.push.direction_W;
      if (!placement_is_valid(change.scene, aside.object)) continue;
      std::ostringstream text;
      text << "push aside " << scene.objects[aside.object].id << " dir" << aside.direction + 1
           << " off " << scene.objects[aside.neighbour].id << " g" << aside.candidate + 1
           << " by " << distance;
      change.description = text.str();
      return change;
    }
    return std::nullopt;
  }

  std::vector<int> shuffled(std::vector<int> indices) {
    std::shuffle(indices.begin(), indices.end(), random_);
    return indices;
  }

  // An object on the table with nothing on it, shifted and turned a little about its centre.
  std::optional<Change> move(const scene::Scene& scene, const Layout& layout) {
    std::vector<int> candidates;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (!layout.loaded[i] && on_table_top(layout.models[i], scene)) candidates.push_back(i);
    }
    std::uniform_real_distribution<double> shift(-kMaxShift, kMaxShift);
    std::uniform_real_distribution<double> turn(-kMaxTurn, kMaxTurn);
    for (const int i : shuffled(candidates)) {
      for (int attempt = 0; attempt < kTriesPerObject; ++attempt) {
        Change change{scene, "move", ""};
        geometry::Pose& X_WO = change.scene.objects[i].X_WO;
        const double dx = shift(random_), dy = shift(random_), yaw = turn(random_);
        X_WO.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix() * X_WO.linear();
        X_WO.translation() += Vec3(dx, dy, 0);
        if (!placement_is_valid(change.scene, i)) continue;
        std::ostringstream text;
        text << "move " << scene.objects[i].id << " by (" << dx << ", " << dy << "), yaw " << yaw;
        change.description = text.str();
        return change;
      }
    }
    return std::nullopt;
  }

  // An offered push executed as planned (an object on the table with nothing on it, moved by
  // the push length along its direction, with a small error in distance), when the object
  // ends up on the table, clear of the others.
  std::optional<Change> push(const scene::Scene& scene, const SymbolicState& state,
                             const Layout& layout) {
    std::vector<int> candidates;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (!layout.loaded[i] && on_table_top(layout.models[i], scene)) candidates.push_back(i);
    }
    std::uniform_real_distribution<double> error(-kMaxPushError, kMaxPushError);
    for (const int i : shuffled(candidates)) {
      std::vector<int> directions = {0, 1, 2, 3};
      for (const int k : shuffled(directions)) {
        const PushOption& option = state.pushes[i][k];
        if (!option.offered) continue;
        Change change{scene, "push", ""};
        const double distance = option.length + error(random_);
        change.scene.objects[i].X_WO.translation() += distance * option.direction_W;
        if (!placement_is_valid(change.scene, i)) continue;
        std::ostringstream text;
        text << "push " << scene.objects[i].id << " dir" << k + 1 << " by " << distance;
        change.description = text.str();
        return change;
      }
    }
    return std::nullopt;
  }

  // An object with nothing on it (when `stacked`, one that rests on another object).
  std::optional<Change> remove(const scene::Scene& scene, const Layout& layout, bool stacked) {
    std::vector<int> candidates;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (!layout.loaded[i] && (!stacked || layout.stacked[i])) candidates.push_back(i);
    }
    if (candidates.empty()) return std::nullopt;
    const int i = shuffled(candidates).front();
    const std::string kind = stacked ? "remove stacked" : "remove";
    Change change{scene, kind, kind + " " + scene.objects[i].id};
    removed_.push_back(scene.objects[i]);
    change.scene.objects.erase(change.scene.objects.begin() + i);
    return change;
  }

  // A removed object put back where it was, among the others in their first order, when it
  // fits there and has its support (the table, or an object it rests on).
  std::optional<Change> add_back(const scene::Scene& scene) {
    std::vector<int> candidates(removed_.size());
    for (std::size_t r = 0; r < removed_.size(); ++r) candidates[r] = static_cast<int>(r);
    for (const int r : shuffled(candidates)) {
      const scene::SceneObject object = removed_[r];
      Change change{scene, "add back", "add back " + object.id};
      const auto before = std::find_if(
          change.scene.objects.begin(), change.scene.objects.end(),
          [&](const scene::SceneObject& other) { return rank_[other.id] > rank_[object.id]; });
      const int i = static_cast<int>(before - change.scene.objects.begin());
      change.scene.objects.insert(before, object);
      if (!placement_is_valid(change.scene, i)) continue;
      const ObjectModel model = make_object_model(object);
      bool supported = on_table_top(model, scene);
      for (const scene::SceneObject& other : scene.objects) {
        supported = supported || rests_on(model, make_object_model(other), scene.planning);
      }
      if (!supported) continue;
      removed_.erase(removed_.begin() + r);
      return change;
    }
    return std::nullopt;
  }

  std::mt19937 random_;
  std::map<std::string, std::size_t> rank_;
  std::vector<scene::SceneObject> removed_;
};

struct Totals {
  std::map<std::string, int> changes;  ///< by kind: the description's first word(s)
  int updates = 0;
  int pushes = 0;
  int pushes_recomputed = 0;
  int clearances_recomputed = 0;
  int grasps = 0;
  int grasps_recomputed = 0;
  int from_scratch = 0;
  int aside_pushes = 0;  ///< pushes that make room in the states compared
  int aside_searched = 0;
  int aside_kept = 0;
  int aside_lengths_tested = 0;
  int aside_lengths_kept = 0;
};

// `steps` random changes of the scene, each checked.
void check_random_changes(const scene::Scene& start, unsigned seed, int steps, Totals& totals,
                          const ActionModel& actions = ActionModel::paper()) {
  SceneChanger changer(start, seed);
  scene::Scene scene = start;
  SymbolicState state = compute_predicates(scene, actions);
  for (int step = 0; step < steps; ++step) {
    std::optional<Change> change = changer.next(scene, state);
    if (!change) break;
    SCOPED_TRACE("step " + std::to_string(step) + ": " + change->description);
    UpdateStatistics statistics;
    SymbolicState updated =
        update_predicates(change->scene, scene, state, actions, &statistics);
    const SymbolicState expected = compute_predicates(change->scene, actions);
    ASSERT_EQ(first_difference(expected, updated), "");
    const int n = static_cast<int>(change->scene.objects.size());
    ++totals.updates;
    ++totals.changes[change->kind];
    totals.pushes += actions.push_directions * n;
    totals.pushes_recomputed += statistics.pushes_recomputed;
    totals.clearances_recomputed += statistics.clearances_recomputed;
    totals.grasps += n;
    totals.grasps_recomputed += statistics.grasps_recomputed;
    totals.from_scratch += statistics.from_scratch;
    totals.aside_pushes += static_cast<int>(expected.aside_pushes.size());
    totals.aside_searched += statistics.aside_searched;
    totals.aside_kept += statistics.aside_kept;
    totals.aside_lengths_tested += statistics.aside_lengths_tested;
    totals.aside_lengths_kept += statistics.aside_lengths_kept;
    scene = std::move(change->scene);
    state = std::move(updated);  // the next update starts from an updated state
  }
}

constexpr int kStepsPerScene = 8;

TEST(UpdatePredicates, EqualsComputePredicatesAfterRandomChangesOfTheBundledScenes) {
  std::vector<fs::path> files = {kScenes / "paper_fig1.json"};
  for (const auto& entry : fs::directory_iterator(kScenes / "original")) {
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  Totals totals;
  unsigned seed = 1;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    check_random_changes(scene::read_scene_file(file), seed++, kStepsPerScene, totals);
  }
  EXPECT_GE(totals.updates, static_cast<int>(files.size()) * kStepsPerScene / 2);
  EXPECT_EQ(totals.from_scratch, 0);
}

TEST(UpdatePredicates, EqualsComputePredicatesAfterRandomChangesOfGeneratedScenes) {
  Totals totals;
  // Fewer tables under the sanitizers (support/sanitized_build.hpp).
  const std::vector<int> object_counts =
      test::kSanitizedBuild ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 30};
  const int seeds = test::cases(3, 2);
  int tables = 0;
  for (const int objects : object_counts) {
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
      ++tables;
      SCOPED_TRACE("objects " + std::to_string(objects) + " seed " + std::to_string(seed));
      scene::GenerateOptions options;
      options.objects = objects;
      options.seed = seed;
      options.stack_probability = 0.2;  // stacks to remove
      check_random_changes(scene::generate_scene(options), static_cast<unsigned>(seed),
                           kStepsPerScene, totals);
    }
  }
  EXPECT_EQ(totals.updates, tables * kStepsPerScene);
  EXPECT_EQ(totals.from_scratch, 0);
  for (const char* kind : {"move", "push", "remove", "remove stacked", "add back"}) {
    EXPECT_GE(totals.changes[kind], test::cases(3, 1)) << kind;
  }
  // Each way of reuse happened: pushes kept whole, kept but for d_min, and scanned again.
  EXPECT_GT(totals.pushes_recomputed, 0);
  EXPECT_GT(totals.clearances_recomputed, 0);
  EXPECT_LT(totals.pushes_recomputed + totals.clearances_recomputed, totals.pushes);
  EXPECT_LT(totals.grasps_recomputed, totals.grasps);
}

TEST(UpdatePredicates, EqualsComputePredicatesWithTheExtendedModel) {
  Totals totals;
  const int seeds = test::cases(2, 1);  // fewer under the sanitizers
  for (const int directions : {kExtendedPushDirections, 12}) {
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
      SCOPED_TRACE("K " + std::to_string(directions) + " seed " + std::to_string(seed));
      scene::GenerateOptions options;
      options.objects = 15;
      options.seed = seed;
      options.stack_probability = 0.2;
      ActionModel actions = ActionModel::extended();
      actions.push_directions = directions;
      check_random_changes(scene::generate_scene(options), static_cast<unsigned>(seed),
                           kStepsPerScene, totals, actions);
    }
  }
  EXPECT_EQ(totals.updates, 2 * seeds * kStepsPerScene);
  EXPECT_EQ(totals.from_scratch, 0);
  EXPECT_LT(totals.pushes_recomputed + totals.clearances_recomputed, totals.pushes);
  // Pushes that make room were compared, and executed as changes.
  EXPECT_GT(totals.aside_pushes, 0);
  EXPECT_GE(totals.changes["push aside"], 1);
  // Both ways of update_predicates' pushes aside were taken: the least length freeing a
  // candidate kept and searched again, the answer at a length kept and tested again.
  EXPECT_GT(totals.aside_kept, 0);
  EXPECT_GT(totals.aside_searched, 0);
  EXPECT_GT(totals.aside_lengths_kept, 0);
  EXPECT_GT(totals.aside_lengths_tested, 0);
}

TEST(UpdatePredicates, ADifferentActionModelIsComputedFromScratch) {
  scene::GenerateOptions options;
  options.objects = 8;
  options.seed = 3;
  const scene::Scene scene = scene::generate_scene(options);
  const SymbolicState paper = compute_predicates(scene);
  UpdateStatistics statistics;
  const SymbolicState updated =
      update_predicates(scene, scene, paper, ActionModel::extended(), &statistics);
  EXPECT_TRUE(statistics.from_scratch);
  EXPECT_EQ(statistics.pushes_recomputed, kExtendedPushDirections * 8);
  EXPECT_EQ(first_difference(compute_predicates(scene, ActionModel::extended()), updated), "");
  EXPECT_EQ(updated.push_directions(), kExtendedPushDirections);
}

TEST(UpdatePredicates, EqualsComputePredicatesWithFixedLengthPushes) {
  Totals totals;
  for (const std::uint64_t seed : {4, 5}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    scene::GenerateOptions options;
    options.objects = 15;
    options.seed = seed;
    scene::Scene scene = scene::generate_scene(options);
    scene.planning.fixed_length_push = true;
    check_random_changes(scene, static_cast<unsigned>(seed), kStepsPerScene, totals);
  }
  EXPECT_EQ(totals.updates, 2 * kStepsPerScene);
}

// ---- Reuse ----------------------------------------------------------------------------

// A 4 × 5 grid of 6 cm cubes 0.2 m apart over the whole table.
scene::Scene spread_out_grid() {
  scene::Scene scene = testing::empty_table();
  for (const double x : {0.45, 0.65, 0.85, 1.05}) {
    for (const double y : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
      testing::add_box(scene, "cube" + std::to_string(scene.objects.size()), {0.06, 0.06, 0.06},
                       x, y);
    }
  }
  return scene;
}

TEST(UpdatePredicates, MovingAFarObjectRecomputesOnlyWhatIsNearIt) {
  const scene::Scene before = spread_out_grid();
  const SymbolicState state = compute_predicates(before);
  scene::Scene after = before;
  after.objects.back().X_WO.translation() += Vec3(0.01, -0.005, 0);  // the corner (1.05, 0.4)
  UpdateStatistics statistics;
  const SymbolicState updated = update_predicates(after, before, state, &statistics);
  EXPECT_EQ(first_difference(compute_predicates(after), updated), "");
  EXPECT_FALSE(statistics.from_scratch);
  EXPECT_EQ(statistics.grasps_recomputed, 1);
  // Its own 4 pushes are scanned again. Its 2 grid neighbours, pushed away from it, have their
  // gripper start 2 cm from it (within n = 5 cm): those 2 pushes keep their length and blockers
  // and have d_min measured again. Nothing else is touched.
  EXPECT_EQ(statistics.pushes_recomputed, kPushDirections);
  EXPECT_EQ(statistics.clearances_recomputed, 2);
  // One of them: the cube at (1.05, 0.2) pushed along −y, its gripper 2 cm from the corner
  // cube, which moved 5 mm nearer.
  constexpr int kNeighbour = 18, kMinusY = 3;
  EXPECT_NEAR(state.pushes[kNeighbour][kMinusY].d_min, 0.02, 1e-9);
  EXPECT_NEAR(updated.pushes[kNeighbour][kMinusY].d_min, 0.015, 1e-9);
  EXPECT_EQ(updated.pushes[kNeighbour][kMinusY].cost, 34);  // ⌈e^3.5⌉
}

TEST(UpdatePredicates, RemovingAFarObjectRecomputesOnlyWhatIsNearIt) {
  const scene::Scene before = spread_out_grid();
  const SymbolicState state = compute_predicates(before);
  scene::Scene after = before;
  after.objects.erase(after.objects.begin());  // the corner (0.45, −0.4)
  UpdateStatistics statistics;
  const SymbolicState updated = update_predicates(after, before, state, &statistics);
  EXPECT_EQ(first_difference(compute_predicates(after), updated), "");
  EXPECT_EQ(statistics.grasps_recomputed, 0);
  // Nothing is scanned again; the 2 neighbours' pushes away from it have d_min measured again.
  EXPECT_EQ(statistics.pushes_recomputed, 0);
  EXPECT_EQ(statistics.clearances_recomputed, 2);
}

TEST(UpdatePredicates, SameSceneReusesEverything) {
  const scene::Scene scene = scene::read_scene_file(kScenes / "paper_fig1.json");
  const SymbolicState state = compute_predicates(scene);
  UpdateStatistics statistics;
  const SymbolicState updated = update_predicates(scene, scene, state, &statistics);
  EXPECT_EQ(first_difference(state, updated), "");
  EXPECT_EQ(statistics.grasps_recomputed, 0);
  EXPECT_EQ(statistics.pushes_recomputed, 0);
  EXPECT_EQ(statistics.clearances_recomputed, 0);
  EXPECT_FALSE(statistics.from_scratch);
}

TEST(UpdatePredicates, ARenamedObjectIsOneGoneAndOneNew) {
  const scene::Scene before = scene::read_scene_file(kScenes / "paper_fig1.json");
  const SymbolicState state = compute_predicates(before);
  scene::Scene after = before;
  after.objects[2].id = "renamed";
  UpdateStatistics statistics;
  const SymbolicState updated = update_predicates(after, before, state, &statistics);
  EXPECT_EQ(first_difference(compute_predicates(after), updated), "");
  EXPECT_EQ(statistics.grasps_recomputed, 1);
  EXPECT_FALSE(statistics.from_scratch);
}

TEST(UpdatePredicates, ChangedParametersOrOrderAreComputedFromScratch) {
  const scene::Scene before = scene::read_scene_file(kScenes / "paper_fig1.json");
  const SymbolicState state = compute_predicates(before);
  const int n = static_cast<int>(before.objects.size());
  scene::Scene wider = before;
  wider.gripper.opening += 0.01;
  scene::Scene safer = before;
  safer.planning.safe_distance = 0.08;
  scene::Scene reordered = before;
  std::swap(reordered.objects[1], reordered.objects[4]);
  for (const scene::Scene* after : {&wider, &safer, &reordered}) {
    UpdateStatistics statistics;
    const SymbolicState updated = update_predicates(*after, before, state, &statistics);
    EXPECT_EQ(first_difference(compute_predicates(*after), updated), "");
    EXPECT_TRUE(statistics.from_scratch);
    EXPECT_EQ(statistics.grasps_recomputed, n);
    EXPECT_EQ(statistics.pushes_recomputed, kPushDirections * n);
  }
}

TEST(UpdatePredicates, APreviousStateOfAnotherSceneIsAnError) {
  const scene::Scene scene = scene::read_scene_file(kScenes / "paper_fig1.json");
  const SymbolicState state = compute_predicates(scene);
  scene::Scene fewer = scene;
  fewer.objects.pop_back();
  try {
    update_predicates(scene, fewer, state);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "update_predicates: the previous state has 7 objects, the previous scene 6");
  }
  scene::Scene renamed = scene;
  renamed.objects[3].id = "other";
  try {
    update_predicates(scene, renamed, state);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "update_predicates: previous state object 3 is \"obj3\", the previous scene's "
                 "\"other\"");
  }
}

}  // namespace
}  // namespace tabula::predicates

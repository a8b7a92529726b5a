// Golden tests: the facts and the optimal plan cost of every bundled scene, against the files in
// tests/data/golden/ (reviewed by hand when written). A change of geometry that changes a fact
// or a cost shows up here as a diff. To rewrite the files after an intended change:
//   TABULA_UPDATE_GOLDEN=1 build/tests/clearing_golden_scenes_test
// and review `git diff tests/data/golden`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/pddl/writer.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::clearing {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes";
const fs::path kGolden = fs::path(TABULA_TEST_DATA_DIR) / "golden";

/// The facts (sorted PDDL atoms, with the id of each object) and the optimal cost, as text.
std::string summary(const fs::path& scene_file) {
  const scene::Scene scene = scene::read_scene_file(scene_file);
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  const ScenePlan plan = plan_scene(state, ScenePlanOptions{});
  std::vector<int> all(state.objects.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const pddl::Problem problem = make_problem(state, all, plan.goal, {});
  std::vector<std::string> facts;
  for (const pddl::Atom& a : problem.init) facts.push_back(pddl::write_atom(a));
  std::sort(facts.begin(), facts.end());
  std::ostringstream out;
  for (std::size_t i = 0; i < state.objects.size(); ++i) {
    out << object_name(static_cast<int>(i)) << " = " << state.objects[i].id << "\n";
  }
  for (const std::string& f : facts) out << f << "\n";
  out << "status " << planner::to_string(plan.status) << "\n";
  out << "optimal cost " << plan.cost << "\n";
  return out.str();
}

std::vector<fs::path> bundled_scenes() {
  std::vector<fs::path> out = {kScenes / "paper_fig1.json"};
  for (const auto& entry : fs::directory_iterator(kScenes / "original")) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GoldenScenes, FactsAndOptimalCostMatchTheReviewedFiles) {
  const bool update = std::getenv("TABULA_UPDATE_GOLDEN") != nullptr;
  for (const fs::path& scene : bundled_scenes()) {
    const fs::path golden = kGolden / (scene.stem().string() + ".txt");
    const std::string actual = summary(scene);
    if (update) {
      fs::create_directories(kGolden);
      std::ofstream(golden) << actual;
      continue;
    }
    std::ifstream in(golden);
    ASSERT_TRUE(in.good()) << "no golden file " << golden;
    std::stringstream expected;
    expected << in.rdbuf();
    EXPECT_EQ(actual, expected.str()) << scene;
  }
}

TEST(GoldenScenes, SummaryIsDeterministic) {
  const fs::path scene = kScenes / "paper_fig1.json";
  EXPECT_EQ(summary(scene), summary(scene));
}

}  // namespace
}  // namespace tabula::clearing

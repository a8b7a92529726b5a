// The SVG's robot base, reachable outline, zoomed view and label placement (viz::scene_svg with
// a reachability map).
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "support/xml_check.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/reachability/workspace_map.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/viz/scene_svg.hpp"

namespace tabula::viz {
namespace {

struct Box {
  double x, y, w, h;
};

std::vector<Box> label_boxes(const std::string& svg) {
  std::vector<Box> boxes;
  const std::regex pattern("class=\"label\" data-box=\"([-0-9.]+) ([-0-9.]+) ([0-9.]+) ([0-9.]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), pattern); it != std::sregex_iterator();
       ++it) {
    boxes.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]),
                     std::stod((*it)[4])});
  }
  return boxes;
}

double attribute(const std::string& svg, const std::string& name) {
  const std::size_t at = svg.find(name + "=\"");
  return at == std::string::npos ? -1 : std::stod(svg.substr(at + name.size() + 2));
}

scene::Scene generated(int objects, std::uint64_t seed, double spread = 0) {
  scene::GenerateOptions options;
  options.objects = objects;
  options.seed = seed;
  options.spread = spread;
  return scene::generate_scene(options);
}

/// The map of the generator's robot and table, built once for the file.
const reachability::WorkspaceMap& map() {
  static const reachability::WorkspaceMap built = [] {
    const scene::Scene setup = generated(0, 1);
    return reachability::WorkspaceMap::build(kinematics::load_robot("wam"), setup.robot.X_WB,
                                             setup.table);
  }();
  return built;
}

TEST(ReachSvg, DrawsTheBaseAndTheReachableOutline) {
  const scene::Scene scene = generated(8, 3);
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  SvgOptions options;
  options.workspace = &map();
  const std::string svg = scene_svg(scene, state, nullptr, options);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_NE(svg.find("<g class=\"robot-base\"><title>robot base: wam</title>"), std::string::npos);
  EXPECT_NE(svg.find(">wam</text>"), std::string::npos);  // the model's name beside it
  const std::size_t outline = svg.find("<path class=\"reachable-outline\" d=\"M");
  ASSERT_NE(outline, std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"6,4\"", outline), std::string::npos);
  EXPECT_NE(svg.find("dashed outline: where the arm reaches"), std::string::npos);
  // Without a map: the base, no outline.
  const std::string plain = scene_svg(scene, state, nullptr);
  EXPECT_NE(plain.find("class=\"robot-base\""), std::string::npos);
  EXPECT_EQ(plain.find("reachable-outline"), std::string::npos);
}

TEST(ReachSvg, TheViewIsZoomedToTheObjects) {
  // A tight cluster: a view smaller than the table's, enlarged (at most kMaxZoom).
  const scene::Scene cluster = generated(4, 2, 0.12);
  const std::string svg = scene_svg(cluster, predicates::compute_predicates(cluster), nullptr);
  const scene::Scene empty = generated(0, 1);
  const std::string whole = scene_svg(empty, predicates::compute_predicates(empty), nullptr);
  // The empty scene shows the table and its margin at 800 px/m: (1.0 + 0.1) m high.
  EXPECT_NEAR(attribute(whole, "height"), (1.0 + 0.1) * 800 + 86, 0.2);
  // The cluster (and the base, 0.1 m from the table's near edge) fills less than the table.
  EXPECT_LT(attribute(svg, "height"), attribute(whole, "height"));
  EXPECT_EQ(test::xml_problem(svg), "");
}

TEST(ReachSvg, LabelsDoNotOverlapOnADenseScene) {
  for (const std::uint64_t seed : {5u, 6u}) {
    const scene::Scene scene = generated(40, seed);
    const predicates::SymbolicState state = predicates::compute_predicates(scene);
    SvgOptions options;
    options.workspace = &map();
    const std::string svg = scene_svg(scene, state, nullptr, options);
    const std::vector<Box> boxes = label_boxes(svg);
    // The base's label, one per object, one per offered push.
    std::size_t pushes = 0;
    for (const auto& object : state.pushes) {
      for (const auto& push : object) pushes += push.offered ? 1 : 0;
    }
    ASSERT_EQ(boxes.size(), 1 + state.objects.size() + pushes);
    const double width = attribute(svg, "width");
    for (std::size_t a = 0; a < boxes.size(); ++a) {
      EXPECT_GE(boxes[a].x, 0);
      EXPECT_LE(boxes[a].x + boxes[a].w, width + 0.1);
      for (std::size_t b = a + 1; b < boxes.size(); ++b) {
        const bool overlap = boxes[a].x < boxes[b].x + boxes[b].w && boxes[b].x < boxes[a].x + boxes[a].w &&
                             boxes[a].y < boxes[b].y + boxes[b].h && boxes[b].y < boxes[a].y + boxes[a].h;
        EXPECT_FALSE(overlap) << "seed " << seed << ": labels " << a << " and " << b;
      }
    }
  }
}

}  // namespace
}  // namespace tabula::viz

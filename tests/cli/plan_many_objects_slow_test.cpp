// System test (slow): `tabula plan --json` on a generated scene of 20,000 objects, each apart
// from the others, so each is its own group: the plan grasps every object once, at cost 1 each.
// (No timing assertion; the time is measured by hand, see the issue 11 report.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/cli_run.hpp"
#include "support/spaced_scene.hpp"

namespace {

using tabula::test::CommandRun;

constexpr int kObjects = 20000;

class PlanManyObjects : public tabula::test::CliTest {};

TEST_F(PlanManyObjects, EveryObjectIsGraspedOnceAtCostOne) {
  const std::string scene = write("many.json", tabula::test::spaced_boxes_scene(kObjects));
  const CommandRun r = run("plan --json '" + scene + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("objects").size(), static_cast<std::size_t>(kObjects));
  EXPECT_EQ(j.at("goal").size(), static_cast<std::size_t>(kObjects));
  EXPECT_TRUE(j.at("dropped").empty());
  // Objects apart: no stacks, no blocks.
  for (const auto& fact : j.at("facts")) {
    const std::string text = fact.get<std::string>();
    EXPECT_EQ(text.find("block"), std::string::npos) << text;
    EXPECT_NE(text.rfind("(on ", 0), 0u) << text;
  }
  const auto& plan = j.at("plan");
  EXPECT_EQ(plan.at("status"), "solved");
  EXPECT_EQ(plan.at("optimal"), true);
  EXPECT_EQ(plan.at("cost").get<long long>(), kObjects);
  ASSERT_EQ(plan.at("steps").size(), static_cast<std::size_t>(kObjects));
  std::set<std::string> grasped;
  for (const auto& step : plan.at("steps")) {
    EXPECT_EQ(step.at("action"), "grasp");
    EXPECT_EQ(step.at("cost").get<long long>(), 1);
    grasped.insert(step.at("id").get<std::string>());
  }
  EXPECT_EQ(grasped.size(), static_cast<std::size_t>(kObjects));
  EXPECT_EQ(grasped.count("box0"), 1u);
  EXPECT_EQ(grasped.count("box" + std::to_string(kObjects - 1)), 1u);
}

}  // namespace

// System tests of pushes that make room (`--room-pushes on|off`, on by default with the extended
// model): two touching boxes on a narrow table, each blocking the other's every grasp candidate
// and every push (tests/clearing/room_push_test.cpp has the geometry). `clear` pushes one aside
// and clears both; off, or with the paper's model, it leaves both (exit 12). `plan` lists the
// pushes aside, and its grounded PDDL names the step as Fast Downward's plan would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;
using tabula::test::slurp;

// 7 × 12 cm boxes touching along their long faces; the 30 cm table leaves 9 cm to its edges.
constexpr const char* kPair = R"({
  "format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 0.3]},
  "objects": [
    {"id": "a", "shape": "box", "size": [0.07, 0.12, 0.06],
     "pose": {"xyz": [0.55, 0.0, 0.77], "rpy": [0, 0, 0]}},
    {"id": "b", "shape": "box", "size": [0.07, 0.12, 0.06],
     "pose": {"xyz": [0.62, 0.0, 0.77], "rpy": [0, 0, 0]}}
  ],
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}
})";

class RoomPushCli : public tabula::test::CliTest {
 protected:
  std::string pair() { return "'" + write("pair.json", kPair) + "'"; }
};

TEST_F(RoomPushCli, ClearPushesOneAsideAndClearsBoth) {
  // (Pulls until graspable off: with them the pair is cleared by a pull, graspable_pull_cli_test.)
  const CommandRun r = run("clear --json --graspable-pulls off " + pair());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "cleared");
  ASSERT_EQ(j.at("steps").size(), 3u);
  EXPECT_EQ(j.at("steps")[0].at("pddl").get<std::string>().rfind("(push_aside o", 0), 0u)
      << j.at("steps")[0].at("pddl");
  EXPECT_EQ(j.at("steps")[0].at("action"), "push");
  EXPECT_GT(j.at("steps")[0].at("length").get<double>(), 0.0);
  EXPECT_EQ(j.at("steps")[1].at("action"), "grasp");
  EXPECT_EQ(j.at("steps")[2].at("action"), "grasp");
}

TEST_F(RoomPushCli, WithoutThemOrWithThePapersModelBothAreLeft) {
  // (Without pulls until graspable too: a pull needs no room behind a box, and frees the pair.)
  for (const char* options : {"--room-pushes off --graspable-pulls off", "--actions paper"}) {
    const CommandRun r = run(std::string("clear --json ") + options + " " + pair());
    EXPECT_EQ(r.exit_code, 12) << options << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("steps").size(), 0u) << options;
    EXPECT_EQ(j.at("left").size(), 2u) << options;
  }
  // --room-pushes on with the paper's model changes nothing: they need several grasp poses.
  EXPECT_EQ(run("clear --actions paper --room-pushes on " + pair()).exit_code, 12);
}

TEST_F(RoomPushCli, PlanListsThePushesAsideAndWritesThemForFastDownward) {
  const CommandRun r = run("plan --json --graspable-pulls off " + pair());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& asides = j.at("objects")[0].at("pushes_aside");
  ASSERT_FALSE(asides.empty());
  EXPECT_EQ(asides[0].at("frees"), "o1");
  EXPECT_LE(asides[0].at("length").get<double>(), 0.09 + 1e-9);
  EXPECT_EQ(j.at("plan").at("steps")[0].at("action"), "push_aside");

  const CommandRun off = run("plan --json --room-pushes off --graspable-pulls off " + pair());
  EXPECT_EQ(off.exit_code, 11) << off.err;  // no plan
  EXPECT_FALSE(nlohmann::json::parse(off.out).at("objects")[0].contains("pushes_aside"));
  EXPECT_EQ(nlohmann::json::parse(off.out).at("plan").at("status"), "unsolvable");

  ASSERT_EQ(run("plan --graspable-pulls off --pddl-out lifted " + pair()).exit_code, 0);
  EXPECT_NE(slurp(dir_ / "lifted" / "domain.pddl").find("(:action push_aside"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "lifted" / "problem.pddl").find("(aside_offered o0 "), std::string::npos);
  ASSERT_EQ(run("plan --graspable-pulls off --pddl-out grounded --grounded " + pair()).exit_code,
            0);
  EXPECT_NE(slurp(dir_ / "grounded" / "sas_plan").find("(push_aside-o"), std::string::npos);
}

TEST_F(RoomPushCli, ABadValueIsExit30) {
  const CommandRun r = run("clear --room-pushes maybe " + pair());
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_NE(r.err.find("--room-pushes"), std::string::npos) << r.err;
}

// The MuJoCo executor simulates a pull (a drag): asked for with it, accepted.
TEST_F(RoomPushCli, PullsWithAPhysicalExecutorAreAccepted) {
  for (const char* command : {"clear", "bench clear"}) {
    const CommandRun r = run(std::string(command) + " --sim mujoco --pulls on " + pair());
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_EQ(r.err.find("does not simulate a drag"), std::string::npos) << r.err;
    EXPECT_FALSE(r.out.empty());
  }
}

}  // namespace

// The last two objects of a generated 30-object table (seed 122, after 35 actions), pressed
// together 0.30 m from the WAM's base: every push of the cylinder meets the box (the gripper
// behind it, or the cylinder itself), the box's free push and pushes aside start where the arm
// cannot reach, and a pull towards the robot would leave the table. A drag from the top along
// any direction (--pull-directions all) takes the box off the cylinder (along its dir8, away
// from the robot).
constexpr const char* kNearEdgePair = R"({
  "format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "objects": [
    {"id": "cyl1", "shape": "cylinder", "radius": 0.022156549674054126,
     "height": 0.1236007047356988,
     "pose": {"xyz": [0.3997254383555209, 0.09700558049124908, 0.8018003523678494],
              "rpy": [0, 0, 0.4749028345842219]}},
    {"id": "box21", "shape": "box",
     "size": [0.059429163470648125, 0.11354146743451002, 0.13440972122231853],
     "pose": {"xyz": [0.4234016742942274, 0.052566460358505165, 0.8072048606111593],
              "rpy": [0, 0, 2.0214561070636803]}}
  ],
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}
})";

TEST_F(RoomPushCli, PullsAlongEveryDirectionOpenAPairTheRobotCannotReachBehind) {
  const std::string scene = "'" + write("near.json", kNearEdgePair) + "'";
  const CommandRun towards = run("clear --json --pull-directions towards " + scene);
  EXPECT_EQ(towards.exit_code, 12) << towards.err;
  const auto left = nlohmann::json::parse(towards.out).at("left");
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].at("reason"), "blocked by box21");
  const CommandRun all = run("clear --json --pull-directions all " + scene);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const auto j = nlohmann::json::parse(all.out);
  EXPECT_EQ(j.at("status"), "cleared");
  ASSERT_FALSE(j.at("steps").empty());
  EXPECT_EQ(j.at("steps")[0].at("object"), "box21");
  EXPECT_TRUE(j.at("steps")[0].at("pull").get<bool>());
  EXPECT_EQ(j.at("steps").size(), 3u);
  EXPECT_FALSE(j.at("steps")[0].at("escalated").get<bool>());
  // By default (auto) the loop plans with pulls towards the robot, finds both objects stuck,
  // and makes the first decision again with pulls along every direction.
  const CommandRun automatic = run("clear --json " + scene);
  ASSERT_EQ(automatic.exit_code, 0) << automatic.err;
  const auto a = nlohmann::json::parse(automatic.out);
  EXPECT_EQ(a.at("status"), "cleared");
  ASSERT_FALSE(a.at("steps").empty());
  EXPECT_TRUE(a.at("steps")[0].at("escalated").get<bool>());
  EXPECT_EQ(a.at("steps")[0].at("escalated_from").size(), 2u);
  EXPECT_EQ(a.at("steps")[0].at("pddl"), j.at("steps")[0].at("pddl"));
  const CommandRun text = run("clear " + scene);
  EXPECT_NE(text.out.find("pulls along every direction from here on: 2 objects"),
            std::string::npos)
      << text.out;
}

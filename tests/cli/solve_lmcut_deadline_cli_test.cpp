// System test of `tabula solve --time-limit` on a task where one LM-cut evaluation takes seconds:
// the evaluation is abandoned at the limit (exit 23, "out of time while searching"), not finished.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

/// One action achieving (g ?x) for each of this many objects, every (g ?x) a goal: LM-cut finds
/// one landmark per object, each by a search over all operators (about 1e9 steps, seconds, for the
/// initial state alone), while parsing and grounding take a few tens of milliseconds.
constexpr int kObjects = 30000;

class SolveLmCutDeadlineCli : public tabula::test::CliTest {};

TEST_F(SolveLmCutDeadlineCli, TimeLimitHoldsInsideOneLmCutEvaluation) {
  const std::string domain = write(
      "domain.pddl",
      "(define (domain goals) (:requirements :strips :typing) (:types obj)\n"
      "  (:predicates (s) (g ?x - obj))\n"
      "  (:action achieve :parameters (?x - obj) :precondition (s) :effect (g ?x)))\n");
  std::string objects;
  std::string goals;
  for (int i = 0; i < kObjects; ++i) {
    objects += " o" + std::to_string(i);
    goals += " (g o" + std::to_string(i) + ")";
  }
  const std::string problem =
      write("problem.pddl", "(define (problem p) (:domain goals) (:objects" + objects +
                                " - obj) (:init (s)) (:goal (and" + goals + ")))\n");
  const CommandRun r =
      run("solve --json --heuristic lmcut --time-limit 1.5 " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 23) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "out of time");
  EXPECT_EQ(j["operators"], kObjects);
  // The initial state's evaluation was abandoned at the limit, not finished late.
  EXPECT_EQ(j["evaluated"], 0);
  EXPECT_EQ(j["expanded"], 0);

  const CommandRun text = run("solve --heuristic lmcut --time-limit 1.5 " + domain + " " + problem);
  EXPECT_EQ(text.exit_code, 23) << text.err;
  EXPECT_NE(text.err.find("tabula solve: out of time while searching (limit 1.5 s)"),
            std::string::npos)
      << text.err;
}

}  // namespace

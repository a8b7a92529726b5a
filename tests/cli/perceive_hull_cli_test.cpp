// A perceived object whose exact convex hull fails numerically (noisy points a hair off one
// plane: quickhull's "edge reused") is modelled from its points snapped to a 1 mm grid, or the
// prism of its footprint, instead of ending the run with an internal error (exit 35).
// tests/data/generate/objects10_seed4.json is `tabula generate --objects 10 --seed 4`; its 7th
// observation under `clear --perceive --seed 4` has such an object.
#include <gtest/gtest.h>

#include <string>

#include "exit_codes.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

class PerceiveHullCli : public tabula::test::CliTest {};

TEST_F(PerceiveHullCli, ANumericallyHardHullIsModelledNotAnInternalError) {
  const CommandRun r = run("clear '" TABULA_TEST_DATA_DIR
                           "/generate/objects10_seed4.json' --perceive --seed 4 --max-steps 8");
  EXPECT_NE(r.exit_code, tabula::cli::kInternalError) << r.err;
  EXPECT_EQ(r.err.find("convex hull"), std::string::npos) << r.err;
  // The run ends with its summary (cleared, partial or stopped), after the 7th observation:
  // at least 6 actions executed.
  EXPECT_NE(r.out.find("step  6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" objects removed in "), std::string::npos) << r.out;
}

}  // namespace

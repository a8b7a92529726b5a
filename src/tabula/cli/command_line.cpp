// What the two programs' command lines share (commands.hpp).
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "error_mapping.hpp"
#include "exit_codes.hpp"
#include "finish.hpp"

namespace tabula::cli {

const std::vector<std::string>& command_names() {
  static const std::vector<std::string> names = {"clear",  "plan",   "generate", "solve",
                                                 "bench",  "render", "perceive"};
  return names;
}

void describe_application(CLI::App& app) {
  app.description(
      "tabula: plan pushes and grasps that clear a cluttered table.\n"
      "Exit codes: 0 success; 11 no plan exists; 12 partially cleared; 13 stopped before\n"
      "clearing; 22 out of memory; 23 out of time;\n"
      "30 bad command line; 31 bad input file; 32 unsupported input; 33 cannot write output;\n"
      "34 plan failed validation; 35 internal error; 36 the external planner failed.");
  app.require_subcommand(1);
  app.set_version_flag("--version", "tabula 0.1.0");
}

int run_selected_command(const SelectedCommand& selected, StageErrors stage_errors) {
  int code = kInternalError;
  try {
    code = selected.run();
  } catch (...) {
    code = report_exception(selected.name, std::current_exception(), stage_errors);
  }
  return finish_command(selected.name, code);
}

}  // namespace tabula::cli

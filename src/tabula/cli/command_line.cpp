#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "errors.hpp"
#include "exit_codes.hpp"
#include "finish.hpp"
#include "tabula/common/output_file.hpp"

namespace tabula::cli {

const std::vector<std::string>& command_names() {
  static const std::vector<std::string> names = {"clear", "plan", "generate", "solve"};
  return names;
}

void build_command_line(CLI::App& app, SelectedCommand& selected) {
  app.description(
      "tabula: plan pushes and grasps that clear a cluttered table.\n"
      "Exit codes: 0 success; 11 no plan exists; 12 partially cleared; 13 stopped before\n"
      "clearing; 22 out of memory; 23 out of time;\n"
      "30 bad command line; 31 bad input file; 32 unsupported input; 33 cannot write output;\n"
      "34 plan failed validation; 35 internal error; 36 the external planner failed.");
  app.require_subcommand(1);
  app.set_version_flag("--version", "tabula 0.1.0");
  register_clear_command(app, selected);
  register_plan_command(app, selected);
  register_generate_command(app, selected);
  register_solve_command(app, selected);
}

namespace {

/// "tabula frobnicate" would otherwise be told "A subcommand is required".
bool is_unknown_command(const std::string& word) {
  if (word.empty() || word[0] == '-') return false;
  const auto& names = command_names();
  return std::find(names.begin(), names.end(), word) == names.end();
}

std::string command_list() {
  std::string list;
  for (const std::string& name : command_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

int run_command_line(int argc, const char* const* argv) {
  common::watch_stdout();  // stdout's write errors are exit 33 (finish.hpp)
  if (argc > 1 && is_unknown_command(argv[1])) {
    std::cerr << "tabula: unknown command " << one_line(std::string("'") + argv[1] + "'")
              << " (commands: " << command_list() << "; see tabula --help)\n";
    return kUsageError;
  }
  CLI::App app{"", "tabula"};
  SelectedCommand selected;
  build_command_line(app, selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return finish_command("--help", app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return finish_command("--help-all", app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return finish_command("--version", app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "tabula: " << one_line(e.what()) << " (see tabula --help)\n";
    return kUsageError;
  }
  if (!selected.run) {
    std::cerr << "tabula: no command given (commands: " << command_list() << ")\n";
    return kUsageError;
  }
  int code = kInternalError;
  try {
    code = selected.run();
  } catch (...) {
    code = report_exception(selected.name, std::current_exception());
  }
  return finish_command(selected.name, code);
}

}  // namespace tabula::cli

// The full program's command line (tabula-full): every command.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "errors.hpp"
#include "exit_codes.hpp"
#include "finish.hpp"
#include "tabula/common/output_file.hpp"

namespace tabula::cli {

void build_command_line(CLI::App& app, SelectedCommand& selected) {
  describe_application(app);
  register_clear_command(app, selected);
  register_plan_command(app, selected);
  register_generate_command(app, selected);
  register_solve_command(app, selected);
  register_bench_command(app, selected);
  register_render_command(app, selected);
  register_perceive_command(app, selected);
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
  return run_selected_command(selected, map_geometry_exception);
}

}  // namespace tabula::cli

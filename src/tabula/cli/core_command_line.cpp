// The core program's command line (`tabula`): `solve` runs here, with only the planner linked;
// everything else runs in the full program (commands.hpp).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "finish.hpp"
#include "tabula/common/output_file.hpp"

namespace tabula::cli {
namespace {

/// The running program's own path, through which the full program is found.
constexpr const char* kSelfPath = "/proc/self/exe";

/// True when the command line chose `solve` and nothing else.
bool only_solve_chosen(const CLI::App& app) {
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  return chosen.size() == 1 && chosen.front()->get_name() == "solve";
}

}  // namespace

std::filesystem::path full_program_path() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink(kSelfPath, error);
  if (error) return {};
  return (self.parent_path() / TABULA_FULL_PROGRAM).lexically_normal();
}

int run_full_program(char** argv) {
  const std::filesystem::path full = full_program_path();
  if (full.empty()) {
    std::cerr << "tabula: cannot run the full program: " << kSelfPath << ": cannot read it\n";
    return kInternalError;
  }
  ::execv(full.c_str(), argv);
  const int error = errno;  // execv returns only when it failed
  std::cerr << "tabula: cannot run " << full.string() << ": " << std::strerror(error) << "\n";
  return kInternalError;
}

int run_core_command_line(int argc, char** argv) {
  if (argc < 2 || std::string_view(argv[1]) != "solve") return run_full_program(argv);
  common::watch_stdout();  // stdout's write errors are exit 33 (finish.hpp)
  CLI::App app{"", "tabula"};
  describe_application(app);
  // The other commands by name only, in the full program's order: CLI11 then reads every word
  // as the full program does (a command's name is a command there too), and choosing one hands
  // the command line over.
  SelectedCommand selected;
  for (const std::string& name : command_names()) {
    if (name == "solve") {
      register_solve_command(app, selected);
    } else {
      app.add_subcommand(name);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    if (!only_solve_chosen(app)) return run_full_program(argv);
    return finish_command("--help", app.exit(e));
  } catch (const CLI::ParseError&) {
    // --version, --help-all, a bad command line: the full program words them (its messages
    // know every command), and nothing was read or written yet.
    return run_full_program(argv);
  }
  if (!selected.run || !only_solve_chosen(app)) return run_full_program(argv);
  return run_selected_command(selected, nullptr);
}

}  // namespace tabula::cli

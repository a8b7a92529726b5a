// tabula — plans and executes the clearing of a cluttered table by a robot arm that pushes and
// grasps. This is the command line; every stage is also a library (see the README).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "tabula/common/output_file.hpp"

int main(int argc, char** argv) {
  tabula::common::watch_stdout();  // stdout's write errors are exit 33 (cli/finish.hpp)
  CLI::App app{
      "tabula: plan pushes and grasps that clear a cluttered table.\n"
      "Exit codes: 0 success; 11 no plan exists; 12 partially cleared; 13 stopped before\n"
      "clearing; 22 out of memory; 23 out of time;\n"
      "30 bad command line; 31 bad input file; 32 unsupported input; 33 cannot write output;\n"
      "34 plan failed validation; 35 internal error; 36 the external planner failed.",
      "tabula"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tabula 0.1.0");
  int exit_code = tabula::cli::kSolved;
  tabula::cli::register_clear_command(app, exit_code);
  tabula::cli::register_plan_command(app, exit_code);
  tabula::cli::register_generate_command(app, exit_code);
  tabula::cli::register_solve_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tabula: " << e.what() << " (see tabula --help)\n";
    return tabula::cli::kUsageError;
  }
  return exit_code;
}

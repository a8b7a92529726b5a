// The end of every subcommand: what it printed must have reached stdout.
#pragma once

#include <iostream>
#include <string_view>

#include "exit_codes.hpp"
#include "tabula/common/output_file.hpp"

namespace tabula::cli {

/// Flushes stdout and returns `exit_code`, or kOutputError after "tabula COMMAND: stdout:
/// cannot write: REASON" on stderr when stdout failed (`> /dev/full`). An error code of the
/// command itself (30 and above) is kept: it says what went wrong first.
inline int finish_command(std::string_view command, int exit_code) {
  try {
    common::flush_stdout();
  } catch (const common::OutputError& e) {
    std::cerr << "tabula " << command << ": " << e.what() << "\n";
    return exit_code >= kUsageError ? exit_code : kOutputError;
  }
  return exit_code;
}

}  // namespace tabula::cli

// The one place where an exception that leaves a command becomes an exit code and a one-line
// message. Commands may catch what they can word better (adding the file or the field), but
// whatever they let through ends here: no input makes tabula abort or print "terminate called".
// This is the full program's mapping (every stage); the planning part, which the core program
// links alone, is in error_mapping.hpp.
#pragma once

#include <exception>
#include <optional>
#include <string>

#include "error_mapping.hpp"

namespace tabula::cli {

/// The geometry stages' exceptions (scene files, robot models, the external planner of
/// `tabula plan`): bad input 31, the external planner failed 36; std::nullopt for any other.
std::optional<MappedError> map_geometry_exception(const std::exception_ptr& error);

/// Prints "tabula COMMAND: MESSAGE" on stderr and returns the exit code of `error`
/// (cli/exit_codes.hpp): bad input 31, unsupported input 32, cannot write 33, out of memory 22
/// (std::bad_alloc included), the external planner failed 36; anything else is a tabula bug and
/// is reported as an internal error (35), never a crash.
int report_exception(const std::string& command, const std::exception_ptr& error);

}  // namespace tabula::cli

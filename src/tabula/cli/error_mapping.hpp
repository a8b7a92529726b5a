// The mapping of exceptions to exit codes, the part the core program (`solve`, core_main.cpp)
// needs: the planner's, the PDDL reader's and the files' exceptions, and the fallbacks. The
// geometry stages' exceptions are mapped in errors.cpp, which only the full program links; both
// go through `report_exception` here, so each exception is mapped in one place.
#pragma once

#include <exception>
#include <optional>
#include <string>

namespace tabula::cli {

/// What an exception says and the exit code it maps to (cli/exit_codes.hpp).
struct MappedError {
  int code;
  std::string message;
};

/// The exceptions of some stages mapped to their exit codes; std::nullopt for any other.
using StageErrors = std::optional<MappedError> (*)(const std::exception_ptr& error);

/// Prints "tabula COMMAND: MESSAGE" on stderr and returns the exit code of `error`: by
/// `stage_errors` first (nullptr: none), then bad input 31, unsupported input 32, cannot write
/// 33, out of time 23 or memory 22 in grounding, std::bad_alloc and std::length_error 22;
/// anything else is a tabula bug and is reported as an internal error (35), never a crash.
int report_exception(const std::string& command, const std::exception_ptr& error,
                     StageErrors stage_errors);

/// A one-line rendering of a message for a terminal: control characters (a newline in an object
/// id, say) shown escaped, so one error stays one line.
std::string one_line(const std::string& message);

}  // namespace tabula::cli

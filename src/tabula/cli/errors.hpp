// The one place where an exception that leaves a command becomes an exit code and a one-line
// message. Commands may catch what they can word better (adding the file or the field), but
// whatever they let through ends here: no input makes tabula abort or print "terminate called".
#pragma once

#include <exception>
#include <string>

namespace tabula::cli {

/// Prints "tabula COMMAND: MESSAGE" on stderr and returns the exit code of `error`
/// (cli/exit_codes.hpp): bad input 31, unsupported input 32, cannot write 33, out of memory 22
/// (std::bad_alloc included), the external planner failed 36; anything else is a tabula bug and
/// is reported as an internal error (35), never a crash.
int report_exception(const std::string& command, const std::exception_ptr& error);

/// A one-line rendering of a message for a terminal: control characters (a newline in an object
/// id, say) shown escaped, so one error stays one line.
std::string one_line(const std::string& message);

}  // namespace tabula::cli

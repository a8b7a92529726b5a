// tabula CLI exit codes, by range as in Fast Downward: 0 success, 1x no plan exists,
// 2x out of resources, 3x bad input or internal error. The README lists them.
#pragma once

#include "tabula/planner/search.hpp"

namespace tabula::cli {

enum ExitCode : int {
  kSolved = 0,             ///< a plan was found (and, with --validate, validated)
  kUnsolvable = 11,        ///< the search space was exhausted: no plan exists
  kCleared = 0,            ///< tabula clear: every goal object is off the table
  kPartiallyCleared = 12,  ///< tabula clear: the objects left cannot be removed
  kNotCleared = 13,        ///< tabula clear: stopped (step limit, or a step changed nothing)
  kOutOfMemory = 22,       ///< the memory limit was reached before a plan was found
  kOutOfTime = 23,         ///< the time limit was reached before a plan was found
  kUsageError = 30,        ///< bad command line
  kInputError = 31,        ///< a file cannot be read or is malformed (the message names it)
  kUnsupported = 32,       ///< the input uses something tabula does not support
  kOutputError = 33,       ///< an output file cannot be written
  kValidationFailed = 34,  ///< the plan failed validation (a planner bug: please report it)
  kInternalError = 35,     ///< an internal check failed (a bug), or a helper is not installed
  kExternalPlannerFailed = 36,  ///< the external planner (--planner-cmd) failed
};

/// Every exit code the program can return, each once (the README's table lists the same).
inline constexpr int kAllExitCodes[] = {kSolved,          kUnsolvable,  kPartiallyCleared,
                                        kNotCleared,      kOutOfMemory, kOutOfTime,
                                        kUsageError,      kInputError,  kUnsupported,
                                        kOutputError,     kValidationFailed, kInternalError,
                                        kExternalPlannerFailed};

/// The exit code of a search outcome.
inline int exit_code_for(planner::SearchStatus status) {
  switch (status) {
    case planner::SearchStatus::Solved:
      return kSolved;
    case planner::SearchStatus::Unsolvable:
      return kUnsolvable;
    case planner::SearchStatus::OutOfTime:
      return kOutOfTime;
    case planner::SearchStatus::OutOfMemory:
      return kOutOfMemory;
  }
  return kUnsolvable;
}

}  // namespace tabula::cli

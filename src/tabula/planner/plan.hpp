// tabula::planner — plans in the IPC form, as Fast Downward writes and VAL reads them.
//
//   (push o1 dir2)
//   (grasp o1)
//   ; cost = 4 (general cost)
//
// Names are lower-case. Blank lines and ';' comments are ignored when reading.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tabula/planner/task.hpp"

namespace tabula::planner {

struct PlanStep {
  std::string action;              ///< schema name, lower-case
  std::vector<std::string> args;   ///< object names, lower-case
  bool operator==(const PlanStep&) const = default;
};

/// A malformed plan file. what() is "file:line: message".
class PlanParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "(push o1 dir2)"
std::string format_step(const PlanStep& step);

/// One step per line, then "; cost = N (general cost)" (or "(unit cost)" without action costs).
std::string format_ipc_plan(const std::vector<PlanStep>& steps, Cost cost, bool uses_action_costs);

/// Parses an IPC plan. Throws PlanParseError naming file and line. If the file has a
/// "; cost = N" line, *stated_cost receives N (when stated_cost is not null).
std::vector<PlanStep> parse_ipc_plan(std::string_view text, const std::string& file = "sas_plan",
                                     std::optional<Cost>* stated_cost = nullptr);

/// The user-visible plan of a search result: operator names split into steps, artificial
/// operators dropped.
std::vector<PlanStep> plan_steps(const Task& task, const std::vector<OperatorId>& operators);

}  // namespace tabula::planner

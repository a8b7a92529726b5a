// tabula::planner — the heuristic interface and the factory that names them.
//
// Heuristics estimate the cost from a state to the goal. blind, hmax and lmcut are admissible
// (A* with them is optimal); ff is not (for greedy and weighted search). All handle the task's
// complement facts as ordinary facts; hmax and ff handle conditional effects (an effect's
// condition joins the operator's precondition in the relaxation); lmcut refuses tasks with
// conditional effects (UnsupportedTask) rather than compute an unsound value.
#pragma once

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "tabula/planner/state.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

/// The estimate for a state from which the relaxation proves the goal unreachable.
inline constexpr Cost kDeadEnd = std::numeric_limits<Cost>::max();

/// A heuristic cannot handle a construct of the task (e.g. lmcut with conditional effects).
/// construct() names it in a few words ("conditional effects"), or is empty when only the
/// message says what it is.
class UnsupportedTask : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  UnsupportedTask(const std::string& message, std::string construct)
      : std::runtime_error(message), construct_(std::move(construct)) {}
  const std::string& construct() const { return construct_; }

 private:
  std::string construct_;
};

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  /// Estimated cost to the goal from s, or kDeadEnd.
  virtual Cost evaluate(StateView s) = 0;
  virtual bool is_admissible() const = 0;
  virtual std::string_view name() const = 0;
};

/// "blind", "hmax", "lmcut" or "ff". Throws std::invalid_argument for another name and
/// UnsupportedTask when the heuristic cannot handle the task. The task must outlive the heuristic.
std::unique_ptr<Heuristic> make_heuristic(std::string_view name, const Task& task);

}  // namespace tabula::planner

#include "tabula/planner/task.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tabula::planner {
namespace {

void check_fact_list(const Task& task, const std::vector<FactId>& list, const std::string& what) {
  const auto n = static_cast<FactId>(task.facts.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] < 0 || list[i] >= n) {
      throw std::invalid_argument(what + ": fact id " + std::to_string(list[i]) + " out of range");
    }
    if (i > 0 && list[i - 1] >= list[i]) {
      throw std::invalid_argument(what + ": fact list not sorted and unique");
    }
  }
}

}  // namespace

void check_task(const Task& task) {
  check_fact_list(task, task.initial, "initial state");
  check_fact_list(task, task.goal, "goal");
  for (const Operator& op : task.operators) {
    const std::string where = "operator (" + op.name + ")";
    check_fact_list(task, op.pre, where + " precondition");
    check_fact_list(task, op.add, where + " add effects");
    check_fact_list(task, op.del, where + " delete effects");
    for (FactId f : op.add) {
      if (std::binary_search(op.del.begin(), op.del.end(), f)) {
        throw std::invalid_argument(where + ": fact " + task.facts[f].name + " both added and deleted");
      }
    }
    for (const ConditionalEffect& e : op.conditional) {
      check_fact_list(task, e.condition, where + " effect condition");
      check_fact_list(task, e.add, where + " conditional add effects");
      check_fact_list(task, e.del, where + " conditional delete effects");
    }
    if (op.cost < 0) throw std::invalid_argument(where + ": negative cost");
    if (op.cost > kMaxActionCost) {
      throw std::invalid_argument(where + ": cost " + std::to_string(op.cost) +
                                  " beyond the planner's range 0.." +
                                  std::to_string(kMaxActionCost));
    }
  }
}

}  // namespace tabula::planner

// tabula::planner — grounding a series of problems of one domain that differ in little, keeping
// the work that does not depend on the difference.
//
// ground() of grounding.hpp indexes and compiles the domain, explores the problem (relaxed
// reachability: which operators exist) and builds the task (constant atoms folded, operators
// simplified, facts numbered). The exploration reads the objects, the function values (costs),
// the metric and the :init atoms of predicates that occur positively in a condition or are
// static; it never reads the goal, nor the initial value of a fluent predicate that occurs in
// conditions only negated (relaxed reachability takes negative literals as true). A problem that
// differs from the explored one only there — e.g. table clearing's lazily added
// (ik_unfeasible_grasp o3), which push deletes and grasp requires false — needs only the last
// step: its task is built from the kept exploration with its own :init and goal.
// The exploration also folds the absent atoms of a predicate no action adds (false
// throughout): then it reads their initial values too, except for the `varying_predicates`
// the grounder is made with (table clearing's ik_unfeasible_*), left to the task to fold.
//
// The result is always exactly ground(domain, problem, options): the same facts, operators and
// initial state in the same order (facts numbered as a grounding from scratch interns atoms),
// so the search finds the same plan. A problem that differs elsewhere is explored anew and kept
// in place of the last one.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tabula/pddl/ast.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

class ReusableGrounder {
 public:
  /// `domain` must outlive this object. The problems of the series may differ in the initial
  /// atoms of `varying_predicates` (names) and keep the exploration, even where those are
  /// added by no action (see above).
  explicit ReusableGrounder(const pddl::Domain& domain,
                            std::vector<std::string> varying_predicates = {});
  ~ReusableGrounder();
  ReusableGrounder(ReusableGrounder&&) noexcept;
  ReusableGrounder& operator=(ReusableGrounder&&) = delete;

  /// Exactly ground(domain, problem, options), and throws as it does. The problem is copied
  /// when it is explored; the caller's need not outlive the call. A limit reached while
  /// exploring forgets the kept exploration; one reached while building keeps it.
  Task ground(const pddl::Problem& problem, const GroundingOptions& options = {});

  /// Whether the last ground() reused the kept exploration (false: it explored).
  bool reused() const { return reused_; }

 private:
  struct Kept;
  const pddl::Domain& domain_;
  std::vector<std::string> varying_predicates_;
  std::unique_ptr<Kept> kept_;
  bool reused_ = false;
};

}  // namespace tabula::planner

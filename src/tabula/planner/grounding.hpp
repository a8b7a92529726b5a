// tabula::planner — grounding a PDDL domain and problem into a Task.
//
// 1. Relaxed-reachability exploration: operators are instantiated only for parameter bindings
//    whose positive (fluent) preconditions are reachable when deletes are ignored; static
//    predicates (never in an effect) are evaluated against :init and compiled away.
// 2. Quantifiers are expanded over the objects of their type (constants included), conditions
//    brought to disjunctive normal form; a precondition with several disjuncts yields one operator
//    per disjunct, a goal with several disjuncts an artificial zero-cost goal operator per disjunct.
// 3. Negative literals on fluents become complement facts "(not (p ...))"; a negative literal
//    whose atom can never be true is dropped (it always holds).
// 4. Facts that no precondition, goal or effect condition mentions are dropped (irrelevant).
// 5. Derived predicates (:derived rules) are grounded like operators into axioms (task.hpp), one
//    per binding and DNF disjunct of the body, in the layer of the predicate's stratum
//    (pddl::derived_strata; rules that are not stratified are refused there). A condition whose
//    DNF would exceed GroundingOptions::max_dnf_disjuncts is grounded with auxiliary derived atoms
//    instead: each of its sub-conditions with several disjuncts inside a conjunction (and each
//    disjunction beyond the limit) becomes "(derived-condition-N args)" over the sub-condition's
//    free variables, with one axiom per disjunct, as Fast Downward's translator does: no
//    condition is refused for its size.
// Operators keep the order schema order × bindings in object declaration order.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "tabula/pddl/ast.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

/// The problem cannot be grounded as written (e.g. a cost function without a value for a needed
/// argument tuple), or it is valid PDDL that tabula cannot plan with (unsupported(): an action
/// cost beyond 0..kMaxActionCost, an effect it cannot compile). what() names the file (and line
/// and column where known); names in it are cut to 40 characters.
class GroundingError : public std::runtime_error {
 public:
  explicit GroundingError(const std::string& message, bool unsupported = false)
      : std::runtime_error(message), unsupported_(unsupported) {}
  bool unsupported() const { return unsupported_; }

 private:
  bool unsupported_;
};

/// Grounding ran past GroundingOptions::deadline or memory_limit_bytes. what() is e.g.
/// "out of time while grounding".
class GroundingLimitExceeded : public std::runtime_error {
 public:
  enum class Limit { Time, Memory };
  explicit GroundingLimitExceeded(Limit limit)
      : std::runtime_error(limit == Limit::Time ? "out of time while grounding"
                                                : "out of memory while grounding"),
        limit_(limit) {}
  Limit limit() const { return limit_; }

 private:
  Limit limit_;
};

struct GroundingOptions {
  /// Upper bound on the disjuncts of one condition in DNF (one operator per disjunct): a
  /// condition beyond it is grounded with auxiliary derived atoms (see above).
  std::size_t max_dnf_disjuncts = 4096;
  /// Grounding (binding enumeration, DNF expansion, relaxed reachability, building the task)
  /// stops with GroundingLimitExceeded once the steady clock passes this. The check runs every
  /// few hundred elementary steps (each well under a microsecond to a few microseconds), so the
  /// overrun is a few milliseconds at most.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// ... or once its own data (atoms, operators, DNFs, the sets of bindings done; estimated from
  /// element counts and sizes, a lower bound of the heap it uses) passes this many bytes.
  std::uint64_t memory_limit_bytes = std::numeric_limits<std::uint64_t>::max();
};

Task ground(const pddl::Domain& domain, const pddl::Problem& problem,
            const GroundingOptions& options = {});

}  // namespace tabula::planner

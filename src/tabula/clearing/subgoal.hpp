// tabula::clearing — a sub-goal for a decision whose searches all ran out of time.
//
// When neither the optimal search (within the decision's budget), nor the greedy fallback, nor
// the rest of the last plan (the incumbent) gives a plan for the whole goal, the loop falls back
// to the objects it can take at once: the goal objects with a grasp candidate that no object
// blocks, nothing resting on them, and no known reachability failure (Algorithm 1's facts). Their
// grasps are a plan of that sub-goal, optimal for it (one grasp each, every action costs ≥ 1),
// found without any search. The robot takes the first, looks again and plans the whole goal again
// (section 2.2 of the paper: sub-goals when no plan is found). Removing an object never hinders
// removing another in this domain (removability.hpp), so this never makes the table harder.
//
// When no goal object is free either, the loop plans for one object alone (the goal "o
// removed": a much smaller search than the whole table's), trying the objects fewest others
// stand in the way of first (nearest_to_free), ClearingOptions::subgoal_tries of them, each
// with ClearingOptions::subgoal_budget_s for its optimal search and as much for a greedy one.
#pragma once

#include <vector>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::clearing {

/// The grasps of the goal objects (scene indices) that can be grasped now, ascending by object:
/// for each, its first candidate (0-based; the paper's one grasp when the state has one pose)
/// that is graspable, blocked by no object, and not known unreachable (`facts`), with nothing
/// resting on the object. Empty when no goal object is free. Each step costs 1 (a grasp).
std::vector<PlannedStep> free_grasps(const predicates::SymbolicState& state,
                                     const ReachabilityFacts& facts, const std::vector<int>& goal);

/// The goal objects in the order to plan them alone: by the fewest objects in the way of any of
/// their usable candidates (graspable, not known unreachable: its blockers, plus the objects
/// resting on it), ties by index. Objects with no usable candidate are left out.
std::vector<int> nearest_to_free(const predicates::SymbolicState& state,
                                 const ReachabilityFacts& facts, const std::vector<int>& goal);

}  // namespace tabula::clearing

// tabula::clearing — the symbolic state of a scene as a PDDL problem of the table-clearing
// domain (data/pddl/table-clearing.pddl), or, when the state's action model has several grasp
// poses, of the extended domain (data/pddl/table-clearing-extended.pddl: grasp candidates g1..gM,
// M the most candidates of any object of the problem; block_grasp and ik_unfeasible_grasp per
// candidate; grasp_unavailable for the candidates an object does not have, for every
// candidate of an object too wide to grasp, in place of ungraspable, and for a candidate
// dominated by another one not known unreachable whose blockers are a subset of its own: the
// same grasp at the same cost with fewer preconditions, so the plans stay optimal; with
// pushes that make room, aside_offered, aside-cost and ik_unfeasible_aside for each of
// state.aside_pushes among the problem's objects whose candidate is offered).
//
// Names: object i of the scene is "o<i>", push direction k (0-based) is "dir<k+1>", grasp
// candidate g (0-based) is "g<g+1>". Scene ids are
// never PDDL names: an id may hold any text (spaces, parentheses, newlines, bytes that are not
// UTF-8), while "o<i>" is always a valid PDDL name, and the mapping is reversible by the index
// (o<i> ↔ scene.objects[i], parsed back by the number). Every output that shows PDDL names also
// shows the mapping to scene ids, each id written with id_for_comment.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tabula/pddl/ast.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::clearing {

/// Reachability facts found by IK checks (Algorithm 1): ik_unfeasible_grasp / _push.
struct ReachabilityFacts {
  std::set<int> grasp_unfeasible;                 ///< objects (the paper's one grasp)
  std::set<std::pair<int, int>> push_unfeasible;  ///< (object, direction)
  /// (object, grasp candidate), with several grasp poses (grasp_unfeasible is then unused).
  std::set<std::pair<int, int>> candidate_unfeasible;
  /// Pushes that make room found unreachable: indices into SymbolicState::aside_pushes.
  std::set<int> aside_unfeasible;

  /// Whether candidate g of o is known unreachable (`several`: the state has several grasp
  /// poses; else g is 0 and grasp_unfeasible answers).
  bool grasp_unreachable(int o, int g, bool several) const {
    return several ? candidate_unfeasible.count({o, g}) != 0 : grasp_unfeasible.count(o) != 0;
  }
};

/// The predicates of ReachabilityFacts (ik_unfeasible_grasp, _push, _aside): the replans of
/// one state differ in their initial atoms only.
const std::vector<std::string>& reachability_predicates();

std::string object_name(int object);      ///< "o3"
std::string direction_name(int direction);  ///< "dir1" for 0
std::string grasp_pose_name(int candidate);  ///< "g1" for 0
/// The arguments of push aside `aside` of a state: "o3 dir2 o5 g1".
std::string aside_arguments(const predicates::AsidePush& aside);

/// An id (or any text) as one line that no text can break, for the comments "; o3 = ID": as it
/// is when it is plain (not empty; printable characters only, none of " and \; no space at
/// either end), else as a JSON string literal ("…", with \" \\ and every control character,
/// DEL, U+2028 and U+2029 escaped; each invalid UTF-8 byte becomes U+FFFD). A plain id never
/// starts with ", so a reader can tell the two apart.
std::string id_for_comment(std::string_view text);

/// The domain file's path (found through common::data_file; throws std::runtime_error when it
/// is not installed).
std::filesystem::path domain_path();
/// The domain of the action model: the extended one when it has several grasp poses.
std::filesystem::path domain_path(const predicates::ActionModel& actions);

/// The domain file, parsed (found through common::data_file).
pddl::Domain load_domain();
pddl::Domain load_domain(const predicates::ActionModel& actions);

/// The problem over `objects` (scene indices, ascending) with goal "removed" for each of `goal`:
/// on, block_grasp, block_push among those objects; ungraspable and push_unavailable from the
/// geometry; the reachability facts; a push-cost for every object and direction (1 where the
/// push is unavailable); (= (total-cost) 0).
pddl::Problem make_problem(const predicates::SymbolicState& state, const std::vector<int>& objects,
                           const std::vector<int>& goal, const ReachabilityFacts& reachability);

/// Which of o's grasp candidates a problem offers (the others are grasp_unavailable): those not
/// dominated by another candidate not known unreachable whose blockers are a subset of theirs
/// (and, with pushes that make room, none of which can be pushed aside off theirs).
std::vector<bool> offered_candidates(const predicates::SymbolicState& state, int o,
                                     const ReachabilityFacts& reachability);
/// Groups of objects that share no fact (connected components of on, block_grasp and
/// block_push), each ascending, ordered by their smallest object. Planning them separately is
/// optimal: their costs add up.
std::vector<std::vector<int>> independent_groups(const predicates::SymbolicState& state);

}  // namespace tabula::clearing

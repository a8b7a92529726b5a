#include "tabula/clearing/pddl_problem.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

#include "tabula/common/data_path.hpp"
#include "tabula/common/utf8.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::clearing {
namespace {

constexpr const char* kObjectType = "obj";
constexpr const char* kDirectionType = "dir";
constexpr const char* kGraspPoseType = "gpose";
constexpr const char* kDomainFile = "pddl/table-clearing.pddl";
constexpr const char* kExtendedDomainFile = "pddl/table-clearing-extended.pddl";
/// push-cost of a push that is not offered (any value: push_unavailable forbids it).
constexpr predicates::Cost kUnavailablePushCost = 1;

pddl::Atom atom(const std::string& predicate, std::vector<std::string> args) {
  pddl::Atom a;
  a.predicate = predicate;
  a.args = std::move(args);
  return a;
}

}  // namespace

// Which of o's grasp candidates the problem offers: those not dominated by another candidate
// not known unreachable whose blockers are a subset of theirs (a strict subset, or the same set
// and a lower index). Every grasp costs 1, needs the same (nothing on o) and does the same, so a
// plan grasping with a dominated candidate is no cheaper than the one grasping with the other:
// leaving it out keeps the plans optimal and the search small. When the dominating candidate
// is found unreachable (ik_unfeasible_grasp), the candidates it dominated are offered again.
// With pushes that make room, h does not dominate g when one of h's blockers can be pushed
// aside off g (the plan through g may rely on it).
std::vector<bool> offered_candidates(const predicates::SymbolicState& state, int o,
                                     const ReachabilityFacts& reachability) {
  const int count = state.grasp_candidates(o);
  std::vector<bool> offered(static_cast<std::size_t>(count), true);
  auto subset = [](const std::vector<int>& a, const std::vector<int>& b) {  // both ascending
    return std::includes(b.begin(), b.end(), a.begin(), a.end());
  };
  // Per candidate, the objects that a push aside (not known unreachable) moves off it: such a
  // blocker of g may leave g free and h not, so h dominates g only when it shares none of them.
  std::vector<std::vector<int>> aside_off(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < state.aside_pushes.size(); ++i) {
    const predicates::AsidePush& aside = state.aside_pushes[i];
    if (aside.neighbour != o || reachability.aside_unfeasible.count(static_cast<int>(i)) != 0) {
      continue;
    }
    aside_off[static_cast<std::size_t>(aside.candidate)].push_back(aside.object);
  }
  for (std::vector<int>& objects : aside_off) {
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  }
  auto share_aside = [&](int g, const std::vector<int>& theirs) {
    const std::vector<int>& movable = aside_off[static_cast<std::size_t>(g)];
    return std::any_of(theirs.begin(), theirs.end(), [&](int b) {
      return std::binary_search(movable.begin(), movable.end(), b);
    });
  };
  for (int g = 0; g < count; ++g) {
    const std::vector<int>& mine = state.grasp_candidate(o, g).blockers;
    for (int h = 0; h < count && offered[static_cast<std::size_t>(g)]; ++h) {
      if (h == g || reachability.candidate_unfeasible.count({o, h}) != 0) continue;
      const std::vector<int>& theirs = state.grasp_candidate(o, h).blockers;
      if (!subset(theirs, mine) || share_aside(g, theirs)) continue;
      if (theirs.size() < mine.size() || h < g) offered[static_cast<std::size_t>(g)] = false;
    }
  }
  return offered;
}

const std::vector<std::string>& reachability_predicates() {
  static const std::vector<std::string> names = {"ik_unfeasible_grasp", "ik_unfeasible_push",
                                                 "ik_unfeasible_aside"};
  return names;
}

std::string object_name(int object) { return "o" + std::to_string(object); }
std::string direction_name(int direction) { return "dir" + std::to_string(direction + 1); }
std::string grasp_pose_name(int candidate) { return "g" + std::to_string(candidate + 1); }
std::string aside_arguments(const predicates::AsidePush& aside) {
  return object_name(aside.object) + " " + direction_name(aside.direction) + " " +
         object_name(aside.neighbour) + " " + grasp_pose_name(aside.candidate);
}

std::string id_for_comment(std::string_view text) {
  // C0 controls, DEL, C1 controls, and the two characters some readers take for line breaks.
  auto is_control = [](char32_t cp) {
    return cp < 0x20 || (cp >= 0x7F && cp < 0xA0) || cp == 0x2028 || cp == 0x2029;
  };
  bool plain = !text.empty() && text.front() != ' ' && text.back() != ' ';
  common::for_each_code_point(text, [&](char32_t cp, std::string_view) {
    plain = plain && cp != common::kInvalidCodePoint && !is_control(cp) && cp != '"' && cp != '\\';
  });
  if (plain) return std::string(text);
  std::string out = "\"";
  common::for_each_code_point(text, [&](char32_t cp, std::string_view bytes) {
    if (cp == common::kInvalidCodePoint) {
      out += common::kReplacementCharacter;
    } else if (cp == '"' || cp == '\\') {
      out += '\\';
      out += static_cast<char>(cp);
    } else if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (is_control(cp)) {
      char escape[16];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(cp));
      out += escape;
    } else {
      out += bytes;
    }
  });
  return out + "\"";
}

std::filesystem::path domain_path() { return common::data_file(kDomainFile); }

pddl::Domain load_domain() { return pddl::read_domain_file(domain_path()); }

std::filesystem::path domain_path(const predicates::ActionModel& actions) {
  return actions.several_grasps() ? common::data_file(kExtendedDomainFile) : domain_path();
}

pddl::Domain load_domain(const predicates::ActionModel& actions) {
  return pddl::read_domain_file(domain_path(actions));
}

pddl::Problem make_problem(const predicates::SymbolicState& state, const std::vector<int>& objects,
                           const std::vector<int>& goal, const ReachabilityFacts& reachability) {
  pddl::Problem p;
  p.name = "clear";
  const bool several = state.actions.several_grasps();
  p.domain_name = several ? "table-clearing-extended" : "table-clearing";
  p.file = "problem.pddl";
  p.metric_minimize_total_cost = true;
  std::vector<bool> in(state.objects.size(), false);
  std::vector<std::vector<bool>> offered_of(state.objects.size());  // per object, with several
  for (int o : objects) {
    in[static_cast<std::size_t>(o)] = true;
    p.objects.push_back({object_name(o), kObjectType, {}});
  }
  for (int d = 0; d < state.push_directions(); ++d) {
    p.objects.push_back({direction_name(d), kDirectionType, {}});
  }
  int candidates = 1;  // M: the most candidates of the problem's objects
  for (int o : objects) candidates = std::max(candidates, state.grasp_candidates(o));
  if (several) {
    for (int g = 0; g < candidates; ++g) p.objects.push_back({grasp_pose_name(g), kGraspPoseType, {}});
  }
  auto inside = [&](int o) { return in[static_cast<std::size_t>(o)]; };
  for (const auto& [a, b] : state.on) {
    if (inside(a) && inside(b)) p.init.push_back(atom("on", {object_name(a), object_name(b)}));
  }
  for (int o : objects) {
    if (several) {
      for (int g = 0; g < state.grasp_candidates(o); ++g) {
        for (int b : state.grasp_candidate(o, g).blockers) {
          if (inside(b)) {
            p.init.push_back(
                atom("block_grasp", {object_name(b), object_name(o), grasp_pose_name(g)}));
          }
        }
      }
      continue;
    }
    for (int b : state.grasps[static_cast<std::size_t>(o)].blockers) {
      if (inside(b)) p.init.push_back(atom("block_grasp", {object_name(b), object_name(o)}));
    }
  }
  for (int o : objects) {
    for (int d = 0; d < state.push_directions(); ++d) {
      for (int b : state.pushes[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)].blockers) {
        if (inside(b)) {
          p.init.push_back(atom("block_push", {object_name(b), object_name(o), direction_name(d)}));
        }
      }
    }
  }
  for (int o : objects) {
    const bool graspable = state.grasps[static_cast<std::size_t>(o)].graspable;
    if (several) {
      const std::vector<bool>& offered = offered_of[static_cast<std::size_t>(o)] =
          offered_candidates(state, o, reachability);
      for (int g = 0; g < candidates; ++g) {
        if (!graspable || g >= state.grasp_candidates(o) || !offered[static_cast<std::size_t>(g)]) {
          p.init.push_back(atom("grasp_unavailable", {object_name(o), grasp_pose_name(g)}));
        }
        if (reachability.candidate_unfeasible.count({o, g}) != 0) {
          p.init.push_back(atom("ik_unfeasible_grasp", {object_name(o), grasp_pose_name(g)}));
        }
      }
    } else {
      if (!graspable) p.init.push_back(atom("ungraspable", {object_name(o)}));
      if (reachability.grasp_unfeasible.count(o) != 0) {
        p.init.push_back(atom("ik_unfeasible_grasp", {object_name(o)}));
      }
    }
    for (int d = 0; d < state.push_directions(); ++d) {
      if (!state.pushes[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)].offered) {
        p.init.push_back(atom("push_unavailable", {object_name(o), direction_name(d)}));
      }
      if (reachability.push_unfeasible.count({o, d}) != 0) {
        p.init.push_back(atom("ik_unfeasible_push", {object_name(o), direction_name(d)}));
      }
    }
  }
  for (int o : objects) {
    for (int d = 0; d < state.push_directions(); ++d) {
      const predicates::PushOption& push =
          state.pushes[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)];
      pddl::FunctionValue v;
      v.term = atom("push-cost", {object_name(o), direction_name(d)});
      v.value = push.offered ? push.cost : kUnavailablePushCost;
      p.function_values.push_back(v);
    }
  }
  // Pushes that make room, for a candidate the problem offers (a dominated one is never
  // grasped, so freeing it is no use).
  for (std::size_t i = 0; i < state.aside_pushes.size(); ++i) {
    const predicates::AsidePush& aside = state.aside_pushes[i];
    if (!several || !inside(aside.object) || !inside(aside.neighbour)) continue;
    if (!offered_of[static_cast<std::size_t>(aside.neighbour)][static_cast<std::size_t>(aside.candidate)]) {
      continue;
    }
    std::vector<std::string> args = {object_name(aside.object), direction_name(aside.direction),
                                     object_name(aside.neighbour), grasp_pose_name(aside.candidate)};
    p.init.push_back(atom("aside_offered", args));
    if (reachability.aside_unfeasible.count(static_cast<int>(i)) != 0) {
      p.init.push_back(atom("ik_unfeasible_aside", args));
    }
    pddl::FunctionValue v;
    v.term = atom("aside-cost", std::move(args));
    v.value = aside.push.cost;
    p.function_values.push_back(v);
  }
  pddl::FunctionValue total;
  total.term = atom("total-cost", {});
  total.value = 0;
  p.function_values.push_back(total);
  p.goal.kind = pddl::Condition::Kind::And;
  for (int o : goal) {
    pddl::Condition c;
    c.kind = pddl::Condition::Kind::Atom;
    c.atom = atom("removed", {object_name(o)});
    p.goal.children.push_back(c);
  }
  return p;
}

std::vector<std::vector<int>> independent_groups(const predicates::SymbolicState& state) {
  const int n = static_cast<int>(state.objects.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  auto unite = [&](int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  for (const auto& [a, b] : state.on) unite(a, b);
  for (int o = 0; o < n; ++o) {
    for (int g = 0; g < state.grasp_candidates(o); ++g) {
      for (int b : state.grasp_candidate(o, g).blockers) unite(o, b);
    }
    for (const predicates::PushOption& push : state.pushes[static_cast<std::size_t>(o)]) {
      for (int b : push.blockers) unite(o, b);
    }
  }
  std::map<int, std::vector<int>> groups;
  for (int o = 0; o < n; ++o) groups[find(o)].push_back(o);
  std::vector<std::vector<int>> out;
  for (auto& [root, members] : groups) out.push_back(std::move(members));
  return out;
}

}  // namespace tabula::clearing

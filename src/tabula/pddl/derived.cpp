#include "tabula/pddl/derived.hpp"

#include <cstddef>
#include <vector>

#include "tabula/pddl/lexer.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::pddl {
namespace {

struct Dependency {
  int head = 0;
  int body = 0;
  bool negative = false;
};

/// Adds an edge head ← q for every derived q in `c`, with the polarity of its occurrence.
void collect(const Condition& c, bool negated, int head,
             const std::unordered_map<std::string, int>& index, std::vector<Dependency>& out) {
  switch (c.kind) {
    case Condition::Kind::Atom: {
      const auto it = index.find(c.atom.predicate);
      if (it != index.end()) out.push_back({head, it->second, negated});
      return;
    }
    case Condition::Kind::Not:
      collect(c.children.at(0), !negated, head, index, out);
      return;
    case Condition::Kind::Imply:
      collect(c.children.at(0), !negated, head, index, out);
      collect(c.children.at(1), negated, head, index, out);
      return;
    default:
      for (const Condition& child : c.children) collect(child, negated, head, index, out);
  }
}

}  // namespace

std::unordered_map<std::string, int> derived_strata(const Domain& domain) {
  std::unordered_map<std::string, int> index;
  std::vector<const DerivedRule*> first_rule;
  for (const DerivedRule& rule : domain.derived) {
    if (index.emplace(rule.head.predicate, static_cast<int>(first_rule.size())).second) {
      first_rule.push_back(&rule);
    }
  }
  std::vector<Dependency> edges;
  for (const DerivedRule& rule : domain.derived) {
    collect(rule.body, false, index.at(rule.head.predicate), index, edges);
  }
  // Longest-path relaxation: with n derived predicates, stratified rules settle with strata
  // ≤ n−1 within n rounds; a stratum above n−1 proves a cycle through a negative edge.
  const auto n = static_cast<int>(first_rule.size());
  std::vector<int> stratum(first_rule.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Dependency& e : edges) {
      const int need = stratum[static_cast<std::size_t>(e.body)] + (e.negative ? 1 : 0);
      int& s = stratum[static_cast<std::size_t>(e.head)];
      if (s >= need) continue;
      s = need;
      changed = true;
      if (s >= n) {
        const DerivedRule& rule = *first_rule[static_cast<std::size_t>(e.head)];
        throw ParseError(rule.loc,
                         "derived predicate " + detail::abbreviate(rule.head.predicate) +
                             " depends on its own negation (the :derived rules are not "
                             "stratified; not supported)",
                         ParseError::Kind::Unsupported);
      }
    }
  }
  std::unordered_map<std::string, int> result;
  for (const auto& [name, i] : index) result.emplace(name, stratum[static_cast<std::size_t>(i)]);
  return result;
}

}  // namespace tabula::pddl

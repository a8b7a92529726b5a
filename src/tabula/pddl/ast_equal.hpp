// tabula::pddl (internal, for tests and the fuzzer) — comparing ASTs up to source locations.
//
// first_difference(a, b) is "" when a and b are equal ignoring every SourceLocation and the
// `file` fields, otherwise a path to the first difference, e.g.
//   "actions[2].effect.children[1].atom.args[0]: 'a' vs 'b'".
// Used to check the writer's round trip: parse(write(x)) equals x.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tabula/pddl/ast.hpp"

namespace tabula::pddl::testing {

namespace detail {

// Each diff_* returns "" when equal, else the difference relative to its arguments
// ("predicate: 'a' vs 'b'"); callers prefix their field name only on a difference, so comparing
// deeply nested formulas stays linear.

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// "field" + "." + difference (or "field" + "[i]..." when the difference starts with an index).
inline std::string in(const std::string& field, const std::string& difference) {
  if (difference.empty()) return "";
  if (difference[0] == '[' || difference[0] == ':' || difference[0] == '.') {
    return field + difference;
  }
  return field + "." + difference;
}

inline std::string diff_value(const std::string& a, const std::string& b) {
  return a == b ? "" : ": " + quoted(a) + " vs " + quoted(b);
}

inline std::string diff_value(long long a, long long b) {
  return a == b ? "" : ": " + std::to_string(a) + " vs " + std::to_string(b);
}

/// Compares two vectors element-wise with `diff(x, y)`.
template <typename T, typename Diff>
std::string diff_list(const std::vector<T>& a, const std::vector<T>& b, Diff diff) {
  if (a.size() != b.size()) {
    return ".size: " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::string d = diff(a[i], b[i]);
    if (!d.empty()) return in("[" + std::to_string(i) + "]", d);
  }
  return "";
}

inline std::string diff_string(const std::string& a, const std::string& b) {
  return diff_value(a, b);
}

inline std::string diff_typed_name(const TypedName& a, const TypedName& b) {
  std::string d = in("name", diff_value(a.name, b.name));
  return d.empty() ? in("type", diff_value(a.type, b.type)) : d;
}

inline std::string diff_atom(const Atom& a, const Atom& b) {
  std::string d = in("predicate", diff_value(a.predicate, b.predicate));
  return d.empty() ? in("args", diff_list(a.args, b.args, diff_string)) : d;
}

inline std::string diff_kind(int a, int b) { return in("kind", diff_value(a, b)); }

inline std::string diff_condition(const Condition& a, const Condition& b) {
  if (a.kind != b.kind) return diff_kind(static_cast<int>(a.kind), static_cast<int>(b.kind));
  if (a.kind == Condition::Kind::Atom) return in("atom", diff_atom(a.atom, b.atom));
  std::string d = in("variables", diff_list(a.variables, b.variables, diff_typed_name));
  return d.empty() ? in("children", diff_list(a.children, b.children, diff_condition)) : d;
}

inline std::string diff_cost(const CostExpression& a, const CostExpression& b) {
  if (a.kind != b.kind) return diff_kind(static_cast<int>(a.kind), static_cast<int>(b.kind));
  if (a.kind == CostExpression::Kind::Constant) return in("value", diff_value(a.value, b.value));
  return in("function", diff_atom(a.function, b.function));
}

inline std::string diff_effect(const Effect& a, const Effect& b) {
  if (a.kind != b.kind) return diff_kind(static_cast<int>(a.kind), static_cast<int>(b.kind));
  switch (a.kind) {
    case Effect::Kind::Add:
    case Effect::Kind::Delete: return in("atom", diff_atom(a.atom, b.atom));
    case Effect::Kind::IncreaseCost: return in("cost", diff_cost(*a.cost, *b.cost));
    case Effect::Kind::When: {
      std::string d = in("condition", diff_condition(*a.condition, *b.condition));
      return d.empty() ? in("children", diff_list(a.children, b.children, diff_effect)) : d;
    }
    case Effect::Kind::And:
    case Effect::Kind::Forall: {
      std::string d = in("variables", diff_list(a.variables, b.variables, diff_typed_name));
      return d.empty() ? in("children", diff_list(a.children, b.children, diff_effect)) : d;
    }
  }
  return "";
}

inline std::string diff_type(const TypeDecl& a, const TypeDecl& b) {
  std::string d = in("name", diff_value(a.name, b.name));
  return d.empty() ? in("parent", diff_value(a.parent, b.parent)) : d;
}

template <typename Decl>
std::string diff_signature(const Decl& a, const Decl& b) {
  std::string d = in("name", diff_value(a.name, b.name));
  return d.empty() ? in("parameters", diff_list(a.parameters, b.parameters, diff_typed_name)) : d;
}

inline std::string diff_action(const Action& a, const Action& b) {
  std::string d = diff_signature(a, b);
  if (d.empty()) d = in("precondition", diff_condition(a.precondition, b.precondition));
  if (d.empty()) d = in("effect", diff_effect(a.effect, b.effect));
  return d;
}

inline std::string diff_derived(const DerivedRule& a, const DerivedRule& b) {
  std::string d = in("head", diff_atom(a.head, b.head));
  if (d.empty()) d = in("parameters", diff_list(a.parameters, b.parameters, diff_typed_name));
  if (d.empty()) d = in("body", diff_condition(a.body, b.body));
  return d;
}

inline std::string diff_function_value(const FunctionValue& a, const FunctionValue& b) {
  std::string d = in("term", diff_atom(a.term, b.term));
  return d.empty() ? in("value", diff_value(a.value, b.value)) : d;
}

}  // namespace detail

inline std::string first_difference(const Domain& a, const Domain& b) {
  using namespace detail;
  std::string d = in("name", diff_value(a.name, b.name));
  if (d.empty()) d = in("requirements", diff_list(a.requirements, b.requirements, diff_string));
  if (d.empty()) d = in("types", diff_list(a.types, b.types, diff_type));
  if (d.empty()) d = in("constants", diff_list(a.constants, b.constants, diff_typed_name));
  if (d.empty()) {
    d = in("predicates", diff_list(a.predicates, b.predicates, diff_signature<PredicateDecl>));
  }
  if (d.empty()) {
    d = in("functions", diff_list(a.functions, b.functions, diff_signature<FunctionDecl>));
  }
  if (d.empty()) d = in("derived", diff_list(a.derived, b.derived, diff_derived));
  if (d.empty()) d = in("actions", diff_list(a.actions, b.actions, diff_action));
  return d;
}

inline std::string first_difference(const Problem& a, const Problem& b) {
  using namespace detail;
  std::string d = in("name", diff_value(a.name, b.name));
  if (d.empty()) d = in("domain_name", diff_value(a.domain_name, b.domain_name));
  if (d.empty()) d = in("requirements", diff_list(a.requirements, b.requirements, diff_string));
  if (d.empty()) d = in("objects", diff_list(a.objects, b.objects, diff_typed_name));
  if (d.empty()) d = in("init", diff_list(a.init, b.init, diff_atom));
  if (d.empty()) {
    d = in("function_values", diff_list(a.function_values, b.function_values, diff_function_value));
  }
  if (d.empty()) d = in("goal", diff_condition(a.goal, b.goal));
  if (d.empty()) {
    d = in("metric_minimize_total_cost",
           diff_value(a.metric_minimize_total_cost ? 1 : 0, b.metric_minimize_total_cost ? 1 : 0));
  }
  return d;
}

}  // namespace tabula::pddl::testing

#include "tabula/pddl/instantiate.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "tabula/pddl/lexer.hpp"

namespace tabula::pddl {
namespace {

constexpr const char* kTotalCost = "total-cost";

/// Objects (constants first, then problem objects) of each type, subtypes included.
class TypedObjects {
 public:
  TypedObjects(const Domain& domain, const Problem& problem) {
    for (const TypeDecl& t : domain.types) parent_[t.name] = t.parent;
    std::set<std::string> seen;
    auto add = [&](const TypedName& o) {
      if (!seen.insert(o.name).second) return;
      for (const std::string& t : ancestors(o.type)) by_type_[t].push_back(o.name);
    };
    for (const TypedName& c : domain.constants) add(c);
    for (const TypedName& o : problem.objects) add(o);
  }

  const std::vector<std::string>& of(const std::string& type) const {
    static const std::vector<std::string> kNone;
    auto it = by_type_.find(type);
    return it == by_type_.end() ? kNone : it->second;
  }

 private:
  std::vector<std::string> ancestors(std::string type) const {
    std::vector<std::string> out;
    std::set<std::string> seen;
    while (seen.insert(type).second) {
      out.push_back(type);
      if (type == "object") break;
      auto it = parent_.find(type);
      type = it == parent_.end() ? "object" : it->second;
    }
    if (out.back() != "object") out.push_back("object");
    return out;
  }

  std::map<std::string, std::string> parent_;
  std::map<std::string, std::vector<std::string>> by_type_;
};

using Binding = std::map<std::string, std::string>;

std::string bind(const std::string& term, const Binding& binding) {
  if (!is_variable(term)) return term;
  auto it = binding.find(term);
  if (it == binding.end()) {
    throw std::invalid_argument("unbound variable " + detail::abbreviate(term));
  }
  return it->second;
}

Atom bind(const Atom& atom, const Binding& binding) {
  Atom out = atom;
  for (std::string& a : out.args) a = bind(a, binding);
  return out;
}

/// Calls f(binding') for every assignment of the variables to objects of their types.
template <typename F>
void for_each_assignment(const std::vector<TypedName>& variables, std::size_t i, Binding& binding,
                         const TypedObjects& objects, const F& f) {
  if (i == variables.size()) {
    f(binding);
    return;
  }
  for (const std::string& o : objects.of(variables[i].type)) {
    binding[variables[i].name] = o;
    for_each_assignment(variables, i + 1, binding, objects, f);
  }
  binding.erase(variables[i].name);
}

Condition instantiate(const Condition& c, Binding& binding, const TypedObjects& objects) {
  Condition out;
  out.loc = c.loc;
  switch (c.kind) {
    case Condition::Kind::True:
      out.kind = Condition::Kind::True;
      break;
    case Condition::Kind::Atom:
      out.kind = Condition::Kind::Atom;
      out.atom = bind(c.atom, binding);
      break;
    case Condition::Kind::Exists:
    case Condition::Kind::Forall: {
      out.kind = c.kind == Condition::Kind::Forall ? Condition::Kind::And : Condition::Kind::Or;
      Binding inner = binding;
      for_each_assignment(c.variables, 0, inner, objects, [&](Binding& b) {
        out.children.push_back(instantiate(c.children[0], b, objects));
      });
      break;
    }
    default:
      out.kind = c.kind;
      for (const Condition& child : c.children) out.children.push_back(instantiate(child, binding, objects));
  }
  return out;
}

/// The problem's function values by (function, arguments): the first one listed for each, as a
/// scan of problem.function_values in order finds it. Built once per problem, so that grounding
/// every schema is linear in the number of values rather than quadratic.
class FunctionValues {
 public:
  explicit FunctionValues(const Problem& problem) : problem_(problem) {
    for (const FunctionValue& v : problem.function_values) {
      index_.try_emplace(Key{v.term.predicate, v.term.args}, v.value);
    }
  }
  const Problem& problem() const { return problem_; }
  /// The value of term, or nullptr.
  const std::int64_t* find(const Atom& term) const {
    auto it = index_.find(Key{term.predicate, term.args});
    return it == index_.end() ? nullptr : &it->second;
  }

 private:
  using Key = std::pair<std::string, std::vector<std::string>>;
  const Problem& problem_;
  std::map<Key, std::int64_t> index_;
};

Effect instantiate(const Effect& e, Binding& binding, const TypedObjects& objects,
                   const FunctionValues& values) {
  Effect out;
  out.loc = e.loc;
  out.kind = e.kind;
  switch (e.kind) {
    case Effect::Kind::Add:
    case Effect::Kind::Delete:
      out.atom = bind(e.atom, binding);
      break;
    case Effect::Kind::Forall: {
      out.kind = Effect::Kind::And;
      Binding inner = binding;
      for_each_assignment(e.variables, 0, inner, objects, [&](Binding& b) {
        out.children.push_back(instantiate(e.children[0], b, objects, values));
      });
      break;
    }
    case Effect::Kind::When:
      out.condition = instantiate(*e.condition, binding, objects);
      for (const Effect& child : e.children) out.children.push_back(instantiate(child, binding, objects, values));
      break;
    case Effect::Kind::And:
      for (const Effect& child : e.children) out.children.push_back(instantiate(child, binding, objects, values));
      break;
    case Effect::Kind::IncreaseCost:
      out.cost->kind = CostExpression::Kind::Constant;
      out.cost->loc = e.cost->loc;
      if (e.cost->kind == CostExpression::Kind::Constant) {
        out.cost->value = e.cost->value;
      } else {
        const Atom term = bind(e.cost->function, binding);
        const std::int64_t* value = values.find(term);
        if (value != nullptr) out.cost->value = *value;
        if (value == nullptr) {
          std::string name = "(" + detail::abbreviate(term.predicate);
          for (const std::string& a : term.args) name += " " + detail::abbreviate(a);
          throw std::invalid_argument(values.problem().file + ": no value for " + name + ")");
        }
      }
      break;
  }
  return out;
}

Action instantiate_with(const Action& schema, const std::vector<std::string>& args,
                        const std::string& name, const TypedObjects& objects,
                        const FunctionValues& values) {
  if (args.size() != schema.parameters.size()) {
    throw std::invalid_argument("action " + detail::abbreviate(schema.name) + " takes " +
                                std::to_string(schema.parameters.size()) + " arguments, got " +
                                std::to_string(args.size()));
  }
  Binding binding;
  for (std::size_t i = 0; i < args.size(); ++i) binding[schema.parameters[i].name] = args[i];
  Action out;
  out.name = name;
  out.loc = schema.loc;
  out.precondition = instantiate(schema.precondition, binding, objects);
  out.effect = instantiate(schema.effect, binding, objects, values);
  return out;
}

}  // namespace

Action instantiate_action(const Domain& domain, const Problem& problem, const Action& schema,
                          const std::vector<std::string>& args, const std::string& name) {
  return instantiate_with(schema, args, name, TypedObjects(domain, problem),
                          FunctionValues(problem));
}

namespace {

// The predicates some effect of some action adds or deletes (the others are static).
void collect_fluents(const Effect& e, std::set<std::string>& fluents) {
  if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) fluents.insert(e.atom.predicate);
  for (const Effect& child : e.children) collect_fluents(child, fluents);
}

std::string atom_key(const Atom& atom) {
  std::string key = atom.predicate;
  for (const std::string& a : atom.args) key += '\0' + a;
  return key;
}

}  // namespace

GroundedPddl ground_to_parameterless(const Domain& domain, const Problem& problem) {
  // A binding whose precondition needs a static atom (of a predicate no action changes) that the
  // initial state lacks can never apply: it is left out (its cost term may have no value, as
  // push_aside's aside-cost exists only where aside_offered holds). Only the precondition's
  // top-level positive atoms are looked at.
  std::set<std::string> fluents;
  for (const Action& schema : domain.actions) collect_fluents(schema.effect, fluents);
  // A derived predicate is in no effect and no :init, yet not static.
  for (const DerivedRule& rule : domain.derived) fluents.insert(rule.head.predicate);
  std::set<std::string> initial;
  for (const Atom& atom : problem.init) initial.insert(atom_key(atom));
  auto statically_false = [&](const Action& schema, const Binding& b) {
    std::vector<const Condition*> conjuncts;
    if (schema.precondition.kind == Condition::Kind::Atom) conjuncts.push_back(&schema.precondition);
    if (schema.precondition.kind == Condition::Kind::And) {
      for (const Condition& c : schema.precondition.children) {
        if (c.kind == Condition::Kind::Atom) conjuncts.push_back(&c);
      }
    }
    return std::any_of(conjuncts.begin(), conjuncts.end(), [&](const Condition* c) {
      return fluents.count(c->atom.predicate) == 0 && initial.count(atom_key(bind(c->atom, b))) == 0;
    });
  };
  GroundedPddl g;
  g.domain = domain;
  g.domain.name = domain.name + "-grounded";
  g.domain.actions.clear();
  g.domain.functions.clear();
  for (const FunctionDecl& f : domain.functions) {
    if (f.name == kTotalCost) g.domain.functions.push_back(f);
  }
  for (const TypedName& o : problem.objects) g.domain.constants.push_back(o);
  // Built once for all the schemas' bindings (per action, they made grounding quadratic).
  const TypedObjects objects(domain, problem);
  const FunctionValues values(problem);
  for (const Action& schema : domain.actions) {
    Binding binding;
    for_each_assignment(schema.parameters, 0, binding, objects, [&](Binding& b) {
      if (statically_false(schema, b)) return;
      std::vector<std::string> args;
      std::string name = schema.name;
      for (const TypedName& p : schema.parameters) {
        args.push_back(b.at(p.name));
        name += "-" + b.at(p.name);
      }
      g.domain.actions.push_back(instantiate_with(schema, args, name, objects, values));
    });
  }
  g.problem = problem;
  g.problem.domain_name = g.domain.name;
  g.problem.objects.clear();
  g.problem.function_values.clear();
  for (const FunctionValue& v : problem.function_values) {
    if (v.term.predicate == kTotalCost) g.problem.function_values.push_back(v);
  }
  return g;
}

}  // namespace tabula::pddl

// The validator works on the parsed PDDL only (never on the grounded task): names are interned
// into integer symbols, a state is a hash set of ground atoms (predicate symbol, argument
// symbols), and formulas are evaluated recursively under a stack of variable bindings.
#include "tabula/planner/validator.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "tabula/pddl/derived.hpp"
#include "tabula/pddl/lexer.hpp"

namespace tabula::planner {
namespace {

using pddl::Condition;
using pddl::Effect;
using pddl::detail::abbreviate;

using Symbol = std::int32_t;
/// A ground atom or function term: the predicate (function) symbol, then the argument symbols.
using GroundAtom = std::vector<Symbol>;

constexpr std::string_view kObjectType = "object";
constexpr std::string_view kEquality = "=";
constexpr std::size_t kEqualityArity = 2;
/// A binding of a variable that is in scope but deliberately left unbound, so that printing a
/// quantified formula keeps the variable's name instead of an outer binding of the same name.
constexpr Symbol kUnbound = -1;

struct GroundAtomHash {
  std::size_t operator()(const GroundAtom& atom) const noexcept {
    // FNV-1a over the symbols: cheap, and good enough for short keys.
    constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
    constexpr std::uint64_t kPrime = 1099511628211ULL;
    std::uint64_t h = kOffsetBasis;
    for (const Symbol s : atom) {
      h ^= static_cast<std::uint32_t>(s);
      h *= kPrime;
    }
    return static_cast<std::size_t>(h);
  }
};

using AtomSet = std::unordered_set<GroundAtom, GroundAtomHash>;

struct Binding {
  const std::string* variable;
  Symbol value;  ///< kUnbound: in scope, printed as the variable itself
};
using Bindings = std::vector<Binding>;

/// A step cannot be executed (internal: caught per step and turned into the result's message).
struct StepFailure {
  std::string message;
};

std::string location_prefix(const pddl::SourceLocation& loc) {
  if (loc.file.empty() && loc.line == 0) return "";
  return loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": ";
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

class Validator {
 public:
  Validator(const pddl::Domain& domain, const pddl::Problem& problem) : problem_(problem) {
    for (const pddl::TypeDecl& t : domain.types) type_parent_.emplace(t.name, t.parent);
    for (const pddl::TypedName& c : domain.constants) declare_object(c);
    for (const pddl::TypedName& o : problem.objects) declare_object(o);
    for (const pddl::Action& a : domain.actions) actions_.emplace(a.name, &a);
    for (const pddl::Atom& a : problem.init) state_.insert(ground(a, {}));
    for (const pddl::FunctionValue& v : problem.function_values) {
      function_values_.insert_or_assign(ground(v.term, {}), v.value);
    }
    if (!domain.derived.empty()) {
      const std::unordered_map<std::string, int> strata = pddl::derived_strata(domain);
      for (const pddl::DerivedRule& rule : domain.derived) {
        const auto stratum = static_cast<std::size_t>(strata.at(rule.head.predicate));
        if (rules_by_stratum_.size() <= stratum) rules_by_stratum_.resize(stratum + 1);
        rules_by_stratum_[stratum].push_back(&rule);
        derived_predicates_.insert(intern(rule.head.predicate));
      }
      update_derived();
    }
  }

  ValidationResult run(const std::vector<PlanStep>& plan, std::optional<Cost> claimed_cost) {
    ValidationResult result;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const PlanStep& step = plan[i];
      try {
        const Cost step_cost = execute(step);
        if (__builtin_add_overflow(result.cost, step_cost, &result.cost)) {
          throw StepFailure{"the plan's cost exceeds the 64-bit integer range (9.2e18)"};
        }
      } catch (const StepFailure& failure) {
        result.failed_step = static_cast<int>(i);
        result.error = "step " + std::to_string(i + 1) + " " + format_step_cut(step) + ": " +
                       failure.message;
        return result;
      }
    }
    Bindings none;
    if (!holds(problem_.goal, none)) {
      result.error = "goal not satisfied: " + explain_false(problem_.goal, none) + " is false";
      return result;
    }
    if (claimed_cost && *claimed_cost != result.cost) {
      result.error = "plan cost " + std::to_string(result.cost) + " differs from the stated cost " +
                     std::to_string(*claimed_cost);
      return result;
    }
    result.valid = true;
    return result;
  }

 private:
  static std::string format_step_cut(const PlanStep& step) {
    std::string out = "(" + abbreviate(step.action);
    for (const std::string& arg : step.args) out += " " + abbreviate(arg);
    return out + ")";
  }

  struct Changes {
    std::vector<GroundAtom> add;
    std::vector<GroundAtom> del;
    Cost cost = 0;
  };

  // ---- names and types ------------------------------------------------------------------------

  Symbol intern(const std::string& name) {
    const auto [it, inserted] = symbols_.try_emplace(name, static_cast<Symbol>(names_.size()));
    if (inserted) names_.push_back(name);
    return it->second;
  }

  void declare_object(const pddl::TypedName& object) {
    const Symbol s = intern(object.name);
    if (object_type_.emplace(s, object.type).second) objects_.push_back(s);
  }

  /// Whether a value of type `type` is an instance of `ancestor` (every type is an "object").
  bool is_subtype(const std::string& type, const std::string& ancestor) const {
    if (ancestor == kObjectType) return true;
    std::string current = type;
    // Bounded walk up the hierarchy, so that a (malformed) cyclic hierarchy cannot hang us.
    for (std::size_t depth = 0; depth <= type_parent_.size(); ++depth) {
      if (current == ancestor) return true;
      const auto it = type_parent_.find(current);
      if (it == type_parent_.end()) return false;
      current = it->second;
    }
    return false;
  }

  /// The objects of a type (constants, then problem objects, in declaration order).
  const std::vector<Symbol>& objects_of_type(const std::string& type) {
    const auto cached = objects_by_type_.find(type);
    if (cached != objects_by_type_.end()) return cached->second;
    std::vector<Symbol> members;
    for (const Symbol o : objects_) {
      if (is_subtype(object_type_.at(o), type)) members.push_back(o);
    }
    return objects_by_type_.emplace(type, std::move(members)).first->second;
  }

  // ---- grounding terms ------------------------------------------------------------------------

  Symbol resolve(const std::string& term, const Bindings& bindings,
                 const pddl::SourceLocation& loc) {
    if (!pddl::is_variable(term)) return intern(term);
    for (auto it = bindings.rbegin(); it != bindings.rend(); ++it) {
      if (*it->variable == term) {
        if (it->value == kUnbound) break;
        return it->value;
      }
    }
    throw std::invalid_argument(location_prefix(loc) + "unbound variable " + abbreviate(term));
  }

  GroundAtom ground(const pddl::Atom& atom, const Bindings& bindings) {
    GroundAtom g;
    g.reserve(atom.args.size() + 1);
    g.push_back(intern(atom.predicate));
    for (const std::string& arg : atom.args) g.push_back(resolve(arg, bindings, atom.loc));
    return g;
  }

  /// Calls visit() for every assignment of objects to `variables` (first variable slowest), with
  /// the assignment pushed onto `bindings`, until visit() returns false. Returns false if stopped.
  template <class Visit>
  bool for_each_assignment(const std::vector<pddl::TypedName>& variables, Bindings& bindings,
                           std::size_t index, Visit&& visit) {
    if (index == variables.size()) return visit();
    const pddl::TypedName& v = variables[index];
    const std::vector<Symbol>& values = objects_of_type(v.type);
    for (const Symbol value : values) {
      bindings.push_back({&v.name, value});
      const bool go_on = for_each_assignment(variables, bindings, index + 1, visit);
      bindings.pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  // ---- conditions -----------------------------------------------------------------------------

  bool holds_atom(const pddl::Atom& atom, const Bindings& bindings) {
    if (atom.predicate == kEquality) {
      if (atom.args.size() != kEqualityArity) {
        throw std::invalid_argument(location_prefix(atom.loc) + "'=' takes 2 arguments, got " +
                                    std::to_string(atom.args.size()));
      }
      return resolve(atom.args[0], bindings, atom.loc) == resolve(atom.args[1], bindings, atom.loc);
    }
    return state_.count(ground(atom, bindings)) != 0;
  }

  bool holds(const Condition& c, Bindings& bindings) {
    switch (c.kind) {
      case Condition::Kind::True:
        return true;
      case Condition::Kind::Atom:
        return holds_atom(c.atom, bindings);
      case Condition::Kind::Not:
        return !holds(c.children.at(0), bindings);
      case Condition::Kind::And:
        for (const Condition& child : c.children) {
          if (!holds(child, bindings)) return false;
        }
        return true;
      case Condition::Kind::Or:
        for (const Condition& child : c.children) {
          if (holds(child, bindings)) return true;
        }
        return false;
      case Condition::Kind::Imply:
        return !holds(c.children.at(0), bindings) || holds(c.children.at(1), bindings);
      case Condition::Kind::Exists:
        return !for_each_assignment(c.variables, bindings, 0,
                                    [&] { return !holds(c.children.at(0), bindings); });
      case Condition::Kind::Forall:
        return for_each_assignment(c.variables, bindings, 0,
                                   [&] { return holds(c.children.at(0), bindings); });
    }
    return false;
  }

  /// For a condition that is false under `bindings`: the first false literal in depth-first
  /// order, looking through conjunctions and universal quantifiers (whose instances are
  /// expanded). Where no single literal is to blame (or, imply, exists, negated compounds) the
  /// whole formula, with its free variables replaced by their values.
  std::string explain_false(const Condition& c, Bindings& bindings) {
    switch (c.kind) {
      case Condition::Kind::And:
        for (const Condition& child : c.children) {
          if (!holds(child, bindings)) return explain_false(child, bindings);
        }
        break;
      case Condition::Kind::Forall: {
        std::string witness;
        for_each_assignment(c.variables, bindings, 0, [&] {
          if (holds(c.children.at(0), bindings)) return true;
          witness = explain_false(c.children.at(0), bindings);
          return false;
        });
        if (!witness.empty()) return witness;
        break;
      }
      default:
        break;
    }
    return format_condition(c, bindings);
  }

  // ---- printing ground formulas ---------------------------------------------------------------

  // Every name printed is cut to 40 characters (abbreviate), as all error messages quote them.
  std::string format_term(const std::string& term, const Bindings& bindings) const {
    if (!pddl::is_variable(term)) return abbreviate(term);
    for (auto it = bindings.rbegin(); it != bindings.rend(); ++it) {
      if (*it->variable == term) {
        return abbreviate(it->value == kUnbound ? term
                                                : names_.at(static_cast<std::size_t>(it->value)));
      }
    }
    return abbreviate(term);
  }

  std::string format_atom(const pddl::Atom& atom, const Bindings& bindings) const {
    std::string out = "(" + abbreviate(atom.predicate);
    for (const std::string& arg : atom.args) out += " " + format_term(arg, bindings);
    return out + ")";
  }

  std::string format_ground(const GroundAtom& atom) const {
    std::string out = "(";
    for (std::size_t i = 0; i < atom.size(); ++i) {
      if (i > 0) out += " ";
      out += abbreviate(names_.at(static_cast<std::size_t>(atom[i])));
    }
    return out + ")";
  }

  /// "?x ?y - obj ?d - dir" (consecutive variables of one type share it; "object" is implicit).
  static std::string format_variables(const std::vector<pddl::TypedName>& variables) {
    std::string out;
    for (std::size_t i = 0; i < variables.size(); ++i) {
      if (i > 0) out += " ";
      out += abbreviate(variables[i].name);
      const bool last_of_type =
          i + 1 == variables.size() || variables[i + 1].type != variables[i].type;
      if (last_of_type && variables[i].type != kObjectType) {
        out += " - " + abbreviate(variables[i].type);
      }
    }
    return out;
  }

  std::string format_condition(const Condition& c, Bindings& bindings) const {
    const auto join_children = [&](const std::string& head) {
      std::string out = "(" + head;
      for (const Condition& child : c.children) out += " " + format_condition(child, bindings);
      return out + ")";
    };
    switch (c.kind) {
      case Condition::Kind::True:
        return "(and)";
      case Condition::Kind::Atom:
        return format_atom(c.atom, bindings);
      case Condition::Kind::Not:
        return join_children("not");
      case Condition::Kind::And:
        return join_children("and");
      case Condition::Kind::Or:
        return join_children("or");
      case Condition::Kind::Imply:
        return join_children("imply");
      case Condition::Kind::Exists:
      case Condition::Kind::Forall: {
        const std::size_t depth = bindings.size();
        for (const pddl::TypedName& v : c.variables) bindings.push_back({&v.name, kUnbound});
        std::string out =
            std::string(c.kind == Condition::Kind::Exists ? "(exists (" : "(forall (") +
            format_variables(c.variables) + ")";
        for (const Condition& child : c.children) out += " " + format_condition(child, bindings);
        bindings.resize(depth);
        return out + ")";
      }
    }
    return "";
  }

  // ---- effects --------------------------------------------------------------------------------

  void collect(const Effect& e, Bindings& bindings, Changes& changes) {
    switch (e.kind) {
      case Effect::Kind::And:
        for (const Effect& child : e.children) collect(child, bindings, changes);
        return;
      case Effect::Kind::Add:
        changes.add.push_back(ground(e.atom, bindings));
        return;
      case Effect::Kind::Delete:
        changes.del.push_back(ground(e.atom, bindings));
        return;
      case Effect::Kind::Forall:
        for_each_assignment(e.variables, bindings, 0, [&] {
          for (const Effect& child : e.children) collect(child, bindings, changes);
          return true;
        });
        return;
      case Effect::Kind::When:
        // Effect conditions are read in the state before the step: nothing is applied yet.
        if (holds(*e.condition, bindings)) {
          for (const Effect& child : e.children) collect(child, bindings, changes);
        }
        return;
      case Effect::Kind::IncreaseCost:
        // Without the metric the cost is the plan length: cost terms are not even looked up.
        if (problem_.metric_minimize_total_cost &&
            __builtin_add_overflow(changes.cost, cost_amount(*e.cost, bindings), &changes.cost)) {
          throw StepFailure{"the step's cost exceeds the 64-bit integer range (9.2e18)"};
        }
        return;
    }
  }

  Cost cost_amount(const pddl::CostExpression& amount, const Bindings& bindings) {
    if (amount.kind == pddl::CostExpression::Kind::Constant) return amount.value;
    const GroundAtom term = ground(amount.function, bindings);
    const auto it = function_values_.find(term);
    if (it == function_values_.end()) throw StepFailure{"no value for " + format_ground(term)};
    return it->second;
  }

  // ---- derived predicates ---------------------------------------------------------------------

  /// Recomputes the derived atoms of the state from its basic atoms: all false, then stratum by
  /// stratum every rule is applied to every binding of its parameters until nothing changes (the
  /// least fixpoint; a stratum reads lower strata, which are complete, under negation only).
  void update_derived() {
    if (rules_by_stratum_.empty()) return;
    std::erase_if(state_,
                  [&](const GroundAtom& a) { return derived_predicates_.count(a[0]) != 0; });
    Bindings bindings;
    for (const std::vector<const pddl::DerivedRule*>& rules : rules_by_stratum_) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const pddl::DerivedRule* rule : rules) {
          for_each_assignment(rule->parameters, bindings, 0, [&] {
            GroundAtom head = ground(rule->head, bindings);
            if (state_.count(head) == 0 && holds(rule->body, bindings)) {
              state_.insert(std::move(head));
              changed = true;
            }
            return true;
          });
        }
      }
    }
  }

  // ---- steps ----------------------------------------------------------------------------------

  /// Checks and applies one step; returns its cost. Throws StepFailure.
  Cost execute(const PlanStep& step) {
    const auto found = actions_.find(step.action);
    if (found == actions_.end()) throw StepFailure{"unknown action " + abbreviate(step.action)};
    const pddl::Action& action = *found->second;
    if (step.args.size() != action.parameters.size()) {
      throw StepFailure{abbreviate(action.name) + " takes " +
                        plural(action.parameters.size(), "argument") +
                        ", got " + std::to_string(step.args.size())};
    }
    Bindings bindings;
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      const std::string& arg = step.args[i];
      const pddl::TypedName& parameter = action.parameters[i];
      const auto s = symbols_.find(arg);
      const auto type = s == symbols_.end() ? object_type_.end() : object_type_.find(s->second);
      if (type == object_type_.end()) {
        throw StepFailure{"argument " + abbreviate(arg) + " of " + abbreviate(action.name) +
                          " is not a declared object"};
      }
      if (!is_subtype(type->second, parameter.type)) {
        throw StepFailure{"argument " + abbreviate(arg) + " of " + abbreviate(action.name) +
                          " is not an object of type " + abbreviate(parameter.type)};
      }
      bindings.push_back({&parameter.name, s->second});
    }

    if (!holds(action.precondition, bindings)) {
      throw StepFailure{"precondition " + explain_false(action.precondition, bindings) +
                        " is false"};
    }
    Changes changes;
    collect(action.effect, bindings, changes);
    // Deletes first, then adds: an atom both added and deleted ends up true.
    for (const GroundAtom& a : changes.del) state_.erase(a);
    for (GroundAtom& a : changes.add) state_.insert(std::move(a));
    update_derived();
    // Without the metric every step costs 1 (plan length), as Fast Downward and VAL count it.
    return problem_.metric_minimize_total_cost ? changes.cost : 1;
  }

  const pddl::Problem& problem_;

  std::unordered_map<std::string, Symbol> symbols_;
  std::vector<std::string> names_;  ///< by symbol

  std::unordered_map<std::string, std::string> type_parent_;
  std::unordered_map<Symbol, std::string> object_type_;
  std::vector<Symbol> objects_;  ///< declaration order: constants, then problem objects
  std::unordered_map<std::string, std::vector<Symbol>> objects_by_type_;  ///< cache

  std::unordered_map<std::string, const pddl::Action*> actions_;
  std::vector<std::vector<const pddl::DerivedRule*>> rules_by_stratum_;
  std::unordered_set<Symbol> derived_predicates_;
  AtomSet state_;
  std::unordered_map<GroundAtom, Cost, GroundAtomHash> function_values_;
};

}  // namespace

ValidationResult validate_plan(const pddl::Domain& domain, const pddl::Problem& problem,
                               const std::vector<PlanStep>& plan,
                               std::optional<Cost> claimed_cost) {
  Validator validator(domain, problem);
  return validator.run(plan, claimed_cost);
}

}  // namespace tabula::planner

// Grounding: PDDL AST → Task. See grounding.hpp for the steps; the comments here explain how.
//
// Conditions are first compiled per schema into a small tree with predicate and variable indices
// (CompiledCondition), so that grounding a binding does no string work. Grounding a condition
// under a binding yields a DNF over fluent literals: static atoms and equality are decided on the
// spot (constant folding), quantifiers expand over the objects of their type.
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/reusable_grounder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "tabula/pddl/derived.hpp"
#include "tabula/pddl/lexer.hpp"
#include "tabula/pddl/name_table.hpp"

namespace tabula::planner {
namespace {

using pddl::detail::abbreviate;

/// The limits are checked every this many elementary steps (a binding tried, a quantifier or
/// forall instance, a conjunction formed, an operator built): each takes well under ~10 µs, so
/// a check every 256 steps keeps the overrun of the deadline in the milliseconds while the clock
/// read stays negligible.
constexpr std::uint32_t kLimitCheckInterval = 256;
/// Estimated heap overhead of one node of a std::unordered_set/map (bucket pointer, next pointer,
/// cached hash), added to the element itself when charging the memory budget.
constexpr std::uint64_t kHashNodeOverhead = 3 * sizeof(void*);
/// What the allocator adds to each heap block (glibc: an 8-byte header, sizes rounded up to 16).
constexpr std::uint64_t kMallocOverhead = 16;


using pddl::Condition;
using pddl::Effect;

/// The name of the predicate PDDL uses for equality.
constexpr const char* kEqualityPredicate = "=";
constexpr const char* kTotalCost = "total-cost";
/// The fact that replaces a goal with several DNF disjuncts.
constexpr const char* kGoalReachedFact = "(goal-reached)";
/// The fact of a goal that relaxed reachability already proves impossible: never true.
constexpr const char* kUnreachableGoalFact = "(unreachable-goal)";
/// The name of the auxiliary derived predicates that stand for sub-conditions whose DNF would be
/// too large (followed by a number: "derived-condition-3").
constexpr const char* kAuxiliaryPredicate = "derived-condition-";
/// predicate_stratum_ of a basic (not derived) predicate and of an auxiliary one.
constexpr int kBasicPredicate = -1;
constexpr int kAuxiliaryStratum = -2;

std::string where(const pddl::SourceLocation& loc) {
  return loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": ";
}

// ---- literals and DNF ---------------------------------------------------------------------------

/// A ground literal: atom id times two, plus one when negated.
using Lit = std::int32_t;
inline Lit make_lit(std::int32_t atom, bool negated) { return atom * 2 + (negated ? 1 : 0); }
inline std::int32_t lit_atom(Lit l) { return l >> 1; }
inline bool lit_negated(Lit l) { return (l & 1) != 0; }

/// A conjunction of literals, sorted and unique.
using Conjunction = std::vector<Lit>;

/// Disjunctive normal form: no disjuncts = false; one empty disjunct = true.
struct Dnf {
  std::vector<Conjunction> disjuncts;
  static Dnf truth() { return Dnf{{Conjunction{}}}; }
  static Dnf falsity() { return Dnf{}; }
  static Dnf literal(Lit l) { return Dnf{{Conjunction{l}}}; }
  bool is_false() const { return disjuncts.empty(); }
};

/// Merges two sorted conjunctions; nullopt when they contain a literal and its negation.
std::optional<Conjunction> conjoin(const Conjunction& a, const Conjunction& b) {
  Conjunction out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (lit_atom(out[i]) == lit_atom(out[i - 1])) return std::nullopt;  // p and (not p)
  }
  return out;
}

// ---- compiled conditions and effects ------------------------------------------------------------

/// A term: an object index (≥ 0) or a variable slot (−1 − slot).
using Term = std::int32_t;
inline bool is_slot(Term t) { return t < 0; }
inline int slot_of(Term t) { return -1 - t; }

/// The terms of a compiled atom: inline up to kInline of them (every atom of the table-clearing
/// domains and of most IPC domains), so that compiling and copying an atom allocates nothing.
class Terms {
 public:
  static constexpr std::size_t kInline = 4;
  void push_back(Term t) {
    if (size_ < kInline) {
      inline_[size_++] = t;
      return;
    }
    if (size_ == kInline) heap_.assign(inline_.begin(), inline_.end());
    heap_.push_back(t);
    ++size_;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Term* begin() const { return size_ <= kInline ? inline_.data() : heap_.data(); }
  const Term* end() const { return begin() + size_; }
  Term operator[](std::size_t i) const { return begin()[i]; }

 private:
  std::array<Term, kInline> inline_{};
  std::size_t size_ = 0;
  std::vector<Term> heap_;  ///< all the terms, once there are more than kInline
};

struct CompiledAtom {
  int predicate = -1;  ///< index into predicates; -1 for equality
  Terms args;
};

struct CompiledCondition {
  Condition::Kind kind = Condition::Kind::True;
  CompiledAtom atom;
  std::vector<CompiledCondition> children;
  std::vector<int> slots;       ///< quantified variables' slots
  std::vector<int> slot_types;  ///< their types (index into type_objects)
};

/// What only quantified, conditional and cost effects have. Out of line: a plain add or delete
/// (nearly every effect of a grounded domain: ~19,000 in the 20-object one) is then a third of
/// the size, and constructing them was a fifth of that domain's solve time.
struct CompiledEffectDetail {
  std::vector<int> slots;       ///< Forall: the quantified variables' slots
  std::vector<int> slot_types;  ///< their types (index into type_objects)
  CompiledCondition condition;  ///< When
  // IncreaseCost
  bool cost_is_function = false;
  std::int64_t cost_constant = 0;
  int cost_function = -1;
  std::vector<Term> cost_args;
  pddl::SourceLocation loc;  ///< where a cost out of the planner's range is reported
};

struct CompiledEffect {
  Effect::Kind kind = Effect::Kind::And;
  /// A delete, or an And or Forall with only deletes below it (no add, when or cost).
  bool deletes_only = false;
  CompiledAtom atom;  ///< Add, Delete
  std::vector<CompiledEffect> children;
  std::unique_ptr<CompiledEffectDetail> detail;  ///< Forall, When, IncreaseCost
};

struct CompiledSchema {
  std::string name;
  int num_parameters = 0;
  int num_slots = 0;                ///< parameters first, then quantified variables
  std::vector<int> parameter_types;
  CompiledCondition precondition;
  CompiledEffect effect;
  /// Top-level literals of the precondition, for pruning bindings: (literal, depth at which all
  /// its parameters are bound).
  std::vector<std::pair<const CompiledCondition*, int>> filters;
  /// A top-level positive literal of a static predicate that names every parameter (two or
  /// more), or null: its initial atoms give the bindings (enumerate), instead of every
  /// combination of objects (push_aside's (aside_offered ?o ?d ?n ?g): n² · K · M of them).
  const CompiledCondition* generator = nullptr;
  pddl::SourceLocation loc;
  /// A :derived rule rather than an action: its "operators" are axioms (effect: add the head).
  bool axiom = false;
};

/// A ground effect: under `condition` (a conjunction of fluent literals), add or delete `atom`.
struct GroundEffect {
  Conjunction condition;
  std::int32_t atom = 0;
  bool add = true;
  bool never_fires = false;  ///< its condition can never hold (found when building the task)
};

/// An operator, or an axiom (axiom: pre is the body, the one effect adds the head; schema is the
/// rule's, or -1 for the axioms of an auxiliary derived atom).
struct GroundOperator {
  bool axiom = false;
  int schema = 0;
  std::vector<std::int32_t> binding;  ///< object per parameter
  Conjunction pre;
  std::vector<GroundEffect> effects;
  Cost cost = 0;
  /// Its schema has unconditional deletes (outside every `when`), left out of `effects` during
  /// exploration and grounded by build_task (add_deferred_deletes) for the atoms that exist.
  bool deferred_deletes = false;
};

// ---- the grounder -------------------------------------------------------------------------------

class Grounder {
 public:
  Grounder(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options)
      : domain_(domain), problem_(&problem), options_(options) {}

  /// Predicates whose initial atoms are never folded (varying_); before explore_problem.
  void set_varying(const std::vector<std::string>& names) {
    varying_.insert(names.begin(), names.end());
  }

  /// One elementary step: checks the deadline every kLimitCheckInterval steps.
  void tick() {
    if (++ticks_ % kLimitCheckInterval != 0) return;
    if (std::chrono::steady_clock::now() >= options_.deadline) {
      throw GroundingLimitExceeded(GroundingLimitExceeded::Limit::Time);
    }
  }

  /// Counts `bytes` of grounder data against the memory limit.
  void charge(std::uint64_t bytes) {
    used_bytes_ += bytes;
    if (used_bytes_ > options_.memory_limit_bytes) {
      throw GroundingLimitExceeded(GroundingLimitExceeded::Limit::Memory);
    }
  }

  static std::uint64_t key_bytes(const std::vector<std::int32_t>& key) {
    // Two heap blocks: the node (holding the vector) and the vector's buffer.
    return sizeof(key) + key.size() * sizeof(std::int32_t) + kHashNodeOverhead +
           2 * kMallocOverhead;
  }

  static std::uint64_t conjunction_bytes(const Conjunction& c) {
    return sizeof(c) + c.size() * sizeof(Lit) + (c.empty() ? 0 : kMallocOverhead);
  }

  static std::uint64_t operator_bytes(const GroundOperator& op) {
    // The effects were charged as they were grounded; the binding and the effect vector are two
    // more heap blocks.
    return sizeof(op) + op.binding.size() * sizeof(std::int32_t) + 2 * kMallocOverhead +
           conjunction_bytes(op.pre);
  }

  Task run() {
    explore_problem();
    return build_task();
  }

  /// Indexes, compiles and explores the problem (everything but building the task). With
  /// `keep` (ReusableGrounder), also records what build_variant needs.
  void explore_problem(bool keep = false) {
    index_objects_and_types();
    index_predicates();
    index_functions();
    for (const pddl::Action& action : domain_.actions) schemas_.push_back(compile_schema(action));
    for (const pddl::DerivedRule& rule : domain_.derived) schemas_.push_back(compile_rule(rule));
    for (const pddl::Atom& atom : problem_->init) {
      const std::int32_t id = intern(predicate_index_.at(atom.predicate), object_ids(atom.args));
      if (keep && !in_init_[id]) init_order_.push_back(id);
      mark_initial(id);
    }
    keep_ = keep;
    logging_ = keep;
    explore();
    logging_ = false;
    if (!keep) return;
    explored_problem_ = problem_;
    exploration_order_ = std::move(use_log_);
    explored_operators_ = operators_;
    explored_bytes_ = used_bytes_;
    explored_init_ = in_init_;
    mark_positive_reads();
  }

  /// True when ground(domain, variant) would explore exactly as this grounder's problem did, so
  /// that build_variant(variant) gives its task: the same objects (names, types, order), metric
  /// and function values, and an :init that differs only in atoms of predicates exploration
  /// never reads — fluent (so their initial value is not folded as a static one) and never in a
  /// positive literal of a precondition or effect condition (relaxed reachability ignores
  /// negative literals). The goal may differ: exploration does not read it.
  bool explores_as(const pddl::Problem& variant) const {
    // Derived rules and auxiliary atoms (ground_bounded) are grounded along with the problem's
    // conditions; such tasks are not kept (always grounded from scratch), which is exact.
    if (!domain_.derived.empty() || with_auxiliaries_ || !overflowed_.empty() ||
        !auxiliary_sites_.empty()) {
      return false;
    }
    const pddl::Problem& p = *explored_problem_;
    if (variant.metric_minimize_total_cost != p.metric_minimize_total_cost ||
        variant.objects.size() != p.objects.size() ||
        variant.function_values.size() != p.function_values.size()) {
      return false;
    }
    for (std::size_t i = 0; i < p.objects.size(); ++i) {
      if (variant.objects[i].name != p.objects[i].name ||
          variant.objects[i].type != p.objects[i].type) {
        return false;
      }
    }
    for (std::size_t i = 0; i < p.function_values.size(); ++i) {
      const pddl::FunctionValue& a = variant.function_values[i];
      const pddl::FunctionValue& b = p.function_values[i];
      if (a.value != b.value || a.term.predicate != b.term.predicate || a.term.args != b.term.args) {
        return false;
      }
    }
    std::vector<bool> in_variant(atoms_.size(), false);
    std::vector<std::int32_t> key;
    for (const pddl::Atom& atom : variant.init) {
      const int* const predicate = predicate_index_.find(atom.predicate);
      if (predicate == nullptr) return false;
      key.assign(1, *predicate);
      for (const std::string& name : atom.args) {
        const std::int32_t* const object = object_index_.find(name);
        if (object == nullptr) return false;
        key.push_back(*object);
      }
      const std::int32_t id = find_atom(key);
      const bool known = id >= 0;
      if (known) in_variant[id] = true;
      const bool explored_initial = known && static_cast<std::size_t>(id) < explored_init_.size() &&
                                    explored_init_[id];
      if (!explored_initial && !unread_by_exploration(*predicate)) {
        return false;
      }
    }
    for (std::size_t a = 0; a < explored_init_.size(); ++a) {
      if (explored_init_[a] && !in_variant[a] && !unread_by_exploration(atoms_[a][0])) return false;
    }
    return true;
  }

  /// The task of `variant` (explores_as(variant) must hold), from the kept exploration: the
  /// initial values and the goal are the variant's; atoms (and so facts) are ordered as
  /// ground(domain, variant) would intern them: the variant's :init first, then in the order
  /// exploration first used them, then the goal's.
  Task build_variant(const pddl::Problem& variant, const GroundingOptions& options) {
    struct Restore {  // the explored problem again, on every path (explores_as reads it)
      Grounder& g;
      ~Restore() { g.problem_ = g.explored_problem_; }
    } restore{*this};
    problem_ = &variant;
    options_ = options;
    used_bytes_ = explored_bytes_;
    operators_ = explored_operators_;
    init_order_.clear();
    in_init_.assign(atoms_.size(), false);
    for (const pddl::Atom& atom : variant.init) {
      key_.assign(1, predicate_index_.at(atom.predicate));
      for (const std::string& name : atom.args) key_.push_back(object_index_.at(name));
      // An atom exploration never met is in no operator, but the goal may name it: interned
      // here (after the atoms known), it comes first in intern_order as in a fresh grounding.
      const std::int32_t id = intern_key();
      if (in_init_[id]) continue;
      in_init_[id] = true;
      init_order_.push_back(id);
    }
    return build_task();
  }

  /// The task of the problem explore_problem(true) explored.
  Task build_explored() { return build_task(); }

 private:
  // -- indexing --
  void index_objects_and_types() {
    // Type parents (roots under "object").
    std::map<std::string, std::string> parent;
    for (const pddl::TypeDecl& t : domain_.types) parent[t.name] = t.parent;
    auto add_object = [&](const pddl::TypedName& o) {
      if (!object_index_.emplace(o.name, static_cast<std::int32_t>(objects_.size()))) return;
      objects_.push_back(o.name);
      object_types_.push_back(o.type);
    };
    for (const pddl::TypedName& c : domain_.constants) add_object(c);
    for (const pddl::TypedName& o : problem_->objects) add_object(o);
    type_index_["object"] = 0;
    type_objects_.emplace_back();
    for (const pddl::TypeDecl& t : domain_.types) {
      if (type_index_.count(t.name) == 0) {
        type_index_[t.name] = static_cast<int>(type_objects_.size());
        type_objects_.emplace_back();
      }
    }
    for (std::size_t o = 0; o < objects_.size(); ++o) {
      // An object belongs to its type and every ancestor; guard against cyclic declarations.
      std::set<std::string> seen;
      std::string t = object_types_[o];
      while (seen.insert(t).second) {
        auto it = type_index_.find(t);
        if (it == type_index_.end()) {
          type_index_[t] = static_cast<int>(type_objects_.size());
          type_objects_.emplace_back();
          it = type_index_.find(t);
        }
        if (t != "object") type_objects_[it->second].push_back(static_cast<std::int32_t>(o));
        if (t == "object") break;
        auto p = parent.find(t);
        t = p == parent.end() ? "object" : p->second;
      }
      type_objects_[0].push_back(static_cast<std::int32_t>(o));
    }
  }

  int type_id(const std::string& name) {
    auto it = type_index_.find(name);
    if (it != type_index_.end()) return it->second;
    type_index_[name] = static_cast<int>(type_objects_.size());
    type_objects_.emplace_back();
    return type_index_[name];
  }

  void index_predicates() {
    for (const pddl::PredicateDecl& p : domain_.predicates) {
      predicate_index_.emplace(p.name, static_cast<int>(predicates_.size()));
      predicates_.push_back(p.name);
    }
    fluent_.assign(predicates_.size(), false);
    added_.assign(predicates_.size(), false);
    for (const pddl::Action& a : domain_.actions) mark_fluents(a.effect);
    predicate_stratum_.assign(predicates_.size(), kBasicPredicate);
    if (!domain_.derived.empty()) {
      for (const auto& [name, stratum] : pddl::derived_strata(domain_)) {
        const int p = predicate_index_.at(name);
        predicate_stratum_[p] = stratum;
        fluent_[p] = true;  // computed per state: never static
        added_[p] = true;
      }
    }
    delete_only_.assign(predicates_.size(), false);
    for (std::size_t p = 0; p < predicates_.size(); ++p) {
      delete_only_[p] = fluent_[p] && !added_[p] && varying_.count(predicates_[p]) == 0;
    }
    folded_by_init_.assign(predicates_.size(), false);
  }

  void mark_fluents(const Effect& e) {
    if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) {
      const int p = predicate_index_.at(e.atom.predicate);
      fluent_[p] = true;
      if (e.kind == Effect::Kind::Add) added_[p] = true;
    }
    for (const Effect& c : e.children) mark_fluents(c);
  }

  void index_functions() {
    for (const pddl::FunctionValue& v : problem_->function_values) {
      std::vector<std::int32_t> key = object_ids(v.term.args);
      function_values_[v.term.predicate][key] = v.value;
    }
  }

  std::vector<std::int32_t> object_ids(const std::vector<std::string>& names) const {
    std::vector<std::int32_t> ids;
    ids.reserve(names.size());
    for (const std::string& n : names) ids.push_back(object_index_.at(n));
    return ids;
  }

  // -- compiling the AST of a schema --
  struct Scope {
    std::vector<std::pair<std::string, int>> variables;  // name → slot
    int lookup(const std::string& name) const {
      for (auto it = variables.rbegin(); it != variables.rend(); ++it) {
        if (it->first == name) return it->second;
      }
      return -1;
    }
  };

  Term compile_term(const std::string& term, const Scope& scope, const pddl::SourceLocation& loc) {
    if (pddl::is_variable(term)) {
      const int slot = scope.lookup(term);
      if (slot < 0) throw GroundingError(where(loc) + "unbound variable " + abbreviate(term));
      return -1 - slot;
    }
    const std::int32_t* const object = object_index_.find(term);
    if (object == nullptr) throw GroundingError(where(loc) + "unknown object " + abbreviate(term));
    return *object;
  }

  void compile_atom_into(CompiledAtom& c, const pddl::Atom& atom, const Scope& scope) {
    if (atom.predicate == kEqualityPredicate) {
      c.predicate = -1;
    } else {
      const int* const predicate = predicate_index_.find(atom.predicate);
      if (predicate == nullptr) {
        throw GroundingError(where(atom.loc) + "unknown predicate " + abbreviate(atom.predicate));
      }
      c.predicate = *predicate;
    }
    for (const std::string& t : atom.args) c.args.push_back(compile_term(t, scope, atom.loc));
  }

  CompiledCondition compile_condition(const Condition& cond, Scope& scope, int& num_slots) {
    CompiledCondition c;
    compile_condition_into(c, cond, scope, num_slots);
    return c;
  }

  /// Compiles `cond` into `c` (default-constructed): children are compiled in place, not
  /// built apart and moved in (a grounded domain has tens of thousands of literals).
  void compile_condition_into(CompiledCondition& c, const Condition& cond, Scope& scope,
                              int& num_slots) {
    c.kind = cond.kind;
    switch (cond.kind) {
      case Condition::Kind::True:
        break;
      case Condition::Kind::Atom:
        compile_atom_into(c.atom, cond.atom, scope);
        break;
      case Condition::Kind::Exists:
      case Condition::Kind::Forall: {
        const std::size_t mark = scope.variables.size();
        for (const pddl::TypedName& v : cond.variables) {
          c.slots.push_back(num_slots);
          c.slot_types.push_back(type_id(v.type));
          scope.variables.emplace_back(v.name, num_slots++);
        }
        c.children.reserve(cond.children.size());
        for (const Condition& child : cond.children) {
          compile_condition_into(c.children.emplace_back(), child, scope, num_slots);
        }
        scope.variables.resize(mark);
        break;
      }
      default:
        c.children.reserve(cond.children.size());
        for (const Condition& child : cond.children) {
          compile_condition_into(c.children.emplace_back(), child, scope, num_slots);
        }
    }
  }

  /// Compiles `eff` into `c` (default-constructed), children in place (as
  /// compile_condition_into).
  void compile_effect_into(CompiledEffect& c, const Effect& eff, Scope& scope, int& num_slots,
                           bool conditional) {
    c.kind = eff.kind;
    if (eff.kind == Effect::Kind::Forall || eff.kind == Effect::Kind::When ||
        eff.kind == Effect::Kind::IncreaseCost) {
      c.detail = std::make_unique<CompiledEffectDetail>();
      c.detail->loc = eff.loc;
    }
    switch (eff.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete:
        compile_atom_into(c.atom, eff.atom, scope);
        break;
      case Effect::Kind::IncreaseCost:
        if (conditional) {
          throw GroundingError(
              where(eff.loc) + "costs inside conditional effects are not supported", true);
        }
        if (eff.cost->kind == pddl::CostExpression::Kind::Constant) {
          c.detail->cost_constant = eff.cost->value;
        } else {
          c.detail->cost_is_function = true;
          c.detail->cost_function = function_id(eff.cost->function.predicate);
          for (const std::string& t : eff.cost->function.args) {
            c.detail->cost_args.push_back(compile_term(t, scope, eff.cost->loc));
          }
        }
        break;
      case Effect::Kind::Forall: {
        const std::size_t mark = scope.variables.size();
        for (const pddl::TypedName& v : eff.variables) {
          c.detail->slots.push_back(num_slots);
          c.detail->slot_types.push_back(type_id(v.type));
          scope.variables.emplace_back(v.name, num_slots++);
        }
        c.children.reserve(eff.children.size());
        for (const Effect& child : eff.children) {
          compile_effect_into(c.children.emplace_back(), child, scope, num_slots, conditional);
        }
        scope.variables.resize(mark);
        break;
      }
      case Effect::Kind::When:
        compile_condition_into(c.detail->condition, *eff.condition, scope, num_slots);
        c.children.reserve(eff.children.size());
        for (const Effect& child : eff.children) {
          compile_effect_into(c.children.emplace_back(), child, scope, num_slots, true);
        }
        break;
      case Effect::Kind::And:
        c.children.reserve(eff.children.size());
        for (const Effect& child : eff.children) {
          compile_effect_into(c.children.emplace_back(), child, scope, num_slots, conditional);
        }
        break;
    }
    c.deletes_only =
        eff.kind == Effect::Kind::Delete ||
        ((eff.kind == Effect::Kind::And || eff.kind == Effect::Kind::Forall) &&
         std::all_of(c.children.begin(), c.children.end(),
                     [](const CompiledEffect& child) { return child.deletes_only; }));
  }

  int function_id(const std::string& name) {
    auto it = function_names_.find(name);
    if (it != function_names_.end()) return it->second;
    const int id = static_cast<int>(function_list_.size());
    function_names_[name] = id;
    function_list_.push_back(name);
    return id;
  }

  /// Collects the literals that every satisfying assignment must make true (the top-level
  /// conjunction), to filter bindings before grounding the whole precondition.
  static void collect_filters(const CompiledCondition& c, bool negated,
                              std::vector<const CompiledCondition*>& out) {
    if (!negated && c.kind == Condition::Kind::And) {
      for (const CompiledCondition& child : c.children) collect_filters(child, false, out);
    } else if (c.kind == Condition::Kind::Atom) {
      out.push_back(&c);
    } else if (!negated && c.kind == Condition::Kind::Not && c.children.size() == 1 &&
               c.children[0].kind == Condition::Kind::Atom) {
      out.push_back(&c);
    }
  }

  CompiledSchema compile_schema(const pddl::Action& action) {
    CompiledSchema s;
    s.name = action.name;
    s.loc = action.loc;
    Scope scope;
    int num_slots = 0;
    for (const pddl::TypedName& p : action.parameters) {
      s.parameter_types.push_back(type_id(p.type));
      scope.variables.emplace_back(p.name, num_slots++);
    }
    s.num_parameters = num_slots;
    compile_condition_into(s.precondition, action.precondition, scope, num_slots);
    compile_effect_into(s.effect, action.effect, scope, num_slots, false);
    s.num_slots = num_slots;
    return s;
  }

  /// A :derived rule as a schema whose parameters are the head's and whose effect adds the head.
  CompiledSchema compile_rule(const pddl::DerivedRule& rule) {
    CompiledSchema s;
    s.name = rule.head.predicate;
    s.loc = rule.loc;
    s.axiom = true;
    Scope scope;
    int num_slots = 0;
    s.effect.kind = Effect::Kind::Add;
    s.effect.atom.predicate = predicate_index_.at(rule.head.predicate);
    for (const pddl::TypedName& p : rule.parameters) {
      s.parameter_types.push_back(type_id(p.type));
      s.effect.atom.args.push_back(-1 - num_slots);
      scope.variables.emplace_back(p.name, num_slots++);
    }
    s.num_parameters = num_slots;
    s.precondition = compile_condition(rule.body, scope, num_slots);
    s.num_slots = num_slots;
    return s;
  }

  void prepare_filters(CompiledSchema& s) {
    std::vector<const CompiledCondition*> literals;
    collect_filters(s.precondition, false, literals);
    for (const CompiledCondition* lit : literals) {
      const CompiledAtom& atom =
          lit->kind == Condition::Kind::Atom ? lit->atom : lit->children[0].atom;
      int depth = 0;
      for (Term t : atom.args) {
        if (is_slot(t)) depth = std::max(depth, slot_of(t) + 1);
      }
      s.filters.emplace_back(lit, depth);
    }
    s.generator = nullptr;
    if (s.num_parameters < 2) return;
    for (const CompiledCondition* lit : literals) {
      if (lit->kind != Condition::Kind::Atom || lit->atom.predicate < 0 ||
          fluent_[static_cast<std::size_t>(lit->atom.predicate)]) {
        continue;
      }
      std::vector<bool> named(static_cast<std::size_t>(s.num_parameters), false);
      for (Term t : lit->atom.args) {
        if (is_slot(t) && slot_of(t) < s.num_parameters) {
          named[static_cast<std::size_t>(slot_of(t))] = true;
        }
      }
      if (std::all_of(named.begin(), named.end(), [](bool b) { return b; })) {
        s.generator = lit;
        return;
      }
    }
  }

  /// The bindings of schema s's parameters that its generator's initial atoms give (objects of
  /// the parameters' types, the same object where a parameter repeats, its constants), in
  /// ascending order: the order enumerate visits them in without a generator.
  std::vector<std::vector<std::int32_t>> generated_bindings(const CompiledSchema& s) {
    const CompiledAtom& atom = s.generator->atom;
    std::vector<std::vector<std::int32_t>> bindings;
    std::vector<std::int32_t> binding;
    for (const std::int32_t id : static_atoms_[static_cast<std::size_t>(atom.predicate)]) {
      tick();
      const std::vector<std::int32_t>& key = atoms_[static_cast<std::size_t>(id)];
      binding.assign(static_cast<std::size_t>(s.num_parameters), -1);
      bool match = true;
      for (std::size_t i = 0; match && i < atom.args.size(); ++i) {
        const Term t = atom.args[i];
        const std::int32_t object = key[i + 1];
        if (!is_slot(t)) {
          match = t == object;
          continue;
        }
        std::int32_t& bound = binding[static_cast<std::size_t>(slot_of(t))];
        if (bound >= 0) {
          match = bound == object;
        } else {
          const auto slot = static_cast<std::size_t>(slot_of(t));
          const auto type = static_cast<std::size_t>(s.parameter_types[slot]);
          match = type_members_[type][static_cast<std::size_t>(object)];
          bound = object;
        }
      }
      if (match) bindings.push_back(binding);
    }
    std::sort(bindings.begin(), bindings.end());
    bindings.erase(std::unique(bindings.begin(), bindings.end()), bindings.end());
    return bindings;
  }

  /// Per type, which objects are of it (type_members_); per static predicate, its initial atoms
  /// (static_atoms_), ascending: for generated_bindings and add_deferred_deletes.
  void index_static_atoms() {
    type_members_.assign(type_objects_.size(), std::vector<bool>(objects_.size(), false));
    for (std::size_t t = 0; t < type_objects_.size(); ++t) {
      for (const std::int32_t o : type_objects_[t]) {
        type_members_[t][static_cast<std::size_t>(o)] = true;
      }
    }
    static_atoms_.assign(predicates_.size(), {});
    generated_.assign(schemas_.size(), std::nullopt);
    for (std::size_t a = 0; a < atoms_.size(); ++a) {
      const auto p = static_cast<std::size_t>(atoms_[a][0]);
      if (in_init_[a] && p < fluent_.size() && !fluent_[p]) {
        static_atoms_[p].push_back(static_cast<std::int32_t>(a));
      }
    }
  }

  // -- atoms --
  struct KeyHash {
    std::size_t operator()(const std::vector<std::int32_t>& v) const {
      std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the words
      for (std::int32_t x : v) {
        h ^= static_cast<std::uint32_t>(x);
        h *= 1099511628211ULL;
      }
      return static_cast<std::size_t>(h);
    }
  };

  std::int32_t intern(int predicate, const std::vector<std::int32_t>& args) {
    key_.assign(1, predicate);
    key_.insert(key_.end(), args.begin(), args.end());
    return intern_key();
  }

  /// Keys of at most kMaxPackedFields numbers, each below 2^kPackedFieldBits (a predicate and up
  /// to three arguments: nearly every atom), are packed into one 64-bit number with their count
  /// in the top bits, so that an atom is looked up in a flat table of numbers instead of hashing
  /// and comparing a vector in a node-based map (~250 instructions per effect before).
  static constexpr std::size_t kMaxPackedFields = 4;
  static constexpr unsigned kPackedFieldBits = 15;
  static constexpr unsigned kPackedCountShift = kMaxPackedFields * kPackedFieldBits;  // 60
  static constexpr std::uint64_t kUnpacked = 0;  ///< no key packs to 0: its count is at least 1

  static std::uint64_t pack_key(const std::vector<std::int32_t>& key) {
    if (key.empty() || key.size() > kMaxPackedFields) return kUnpacked;
    std::uint64_t packed = static_cast<std::uint64_t>(key.size()) << kPackedCountShift;
    for (std::size_t i = 0; i < key.size(); ++i) {
      const std::int32_t x = key[i];
      if (x < 0 || x >= (std::int32_t{1} << kPackedFieldBits)) return kUnpacked;
      packed |= static_cast<std::uint64_t>(x) << (i * kPackedFieldBits);
    }
    return packed;
  }

  /// Packed key -> atom id: open addressing with linear probing, power-of-two capacity, at most
  /// half full; kUnpacked marks a free slot.
  class PackedAtomIndex {
   public:
    std::int32_t find(std::uint64_t key) const {
      if (keys_.empty()) return -1;
      const std::size_t i = slot_of(key);
      return keys_[i] == key ? ids_[i] : -1;
    }
    /// The id of `key`, adding it with `id` when absent (`inserted` says which).
    std::int32_t find_or_add(std::uint64_t key, std::int32_t id, bool& inserted) {
      if (2 * (size_ + 1) > keys_.size()) grow();
      const std::size_t i = slot_of(key);
      inserted = keys_[i] != key;
      if (inserted) {
        keys_[i] = key;
        ids_[i] = id;
        ++size_;
      }
      return ids_[i];
    }

   private:
    static constexpr std::size_t kFirstSlots = 64;
    static constexpr std::uint64_t kMixMultiplier = 0x9E3779B97F4A7C15ULL;  ///< 2^64 / golden ratio
    static constexpr unsigned kHashBits = 64;

    /// The slot holding `key`, or the free one where it goes.
    std::size_t slot_of(std::uint64_t key) const {
      const std::size_t mask = keys_.size() - 1;
      std::size_t i = static_cast<std::size_t>((key * kMixMultiplier) >> (kHashBits - bits_));
      while (keys_[i] != key && keys_[i] != kUnpacked) i = (i + 1) & mask;
      return i;
    }
    void grow() {
      std::vector<std::uint64_t> old_keys = std::move(keys_);
      std::vector<std::int32_t> old_ids = std::move(ids_);
      const std::size_t slots = old_keys.empty() ? kFirstSlots : 2 * old_keys.size();
      bits_ = static_cast<unsigned>(std::countr_zero(slots));
      keys_.assign(slots, kUnpacked);
      ids_.assign(slots, -1);
      for (std::size_t j = 0; j < old_keys.size(); ++j) {
        if (old_keys[j] == kUnpacked) continue;
        const std::size_t i = slot_of(old_keys[j]);
        keys_[i] = old_keys[j];
        ids_[i] = old_ids[j];
      }
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::int32_t> ids_;
    std::size_t size_ = 0;
    unsigned bits_ = 0;  ///< log2 of the slot count
  };

  std::int32_t intern_key() {
    const std::int32_t next = static_cast<std::int32_t>(atoms_.size());
    bool inserted = false;
    std::int32_t id = 0;
    const std::uint64_t packed = pack_key(key_);
    if (packed != kUnpacked) {
      id = packed_atom_index_.find_or_add(packed, next, inserted);
    } else {
      auto [it, added] = atom_index_.try_emplace(key_, next);
      inserted = added;
      id = it->second;
    }
    if (inserted) {
      // The index's node and key, atoms_'s copy.
      charge(2 * key_bytes(key_));
      atoms_.push_back(key_);
      in_init_.push_back(false);
      reached_.push_back(false);
    }
    if (logging_) log_use(id);
    return id;
  }

  /// Records the first use of an atom since use_log_ was cleared (see logging_).
  void log_use(std::int32_t id) {
    if (logged_.size() < atoms_.size()) logged_.resize(atoms_.size(), false);
    if (logged_[id]) return;
    logged_[id] = true;
    use_log_.push_back(id);
  }

  void clear_use_log() {
    use_log_.clear();
    logged_.assign(atoms_.size(), false);
  }

  /// The atoms in the order a grounding of the current problem from scratch interns them (see
  /// build_variant): its :init (in_init_ then holds exactly those), the atoms in the order
  /// exploration first used them, those of the goal (`goal_log`), then any left (in no
  /// operator and not in the goal: they get no fact).
  std::vector<std::int32_t> intern_order(const std::vector<std::int32_t>& goal_log) const {
    std::vector<std::int32_t> order;
    order.reserve(atoms_.size());
    std::vector<bool> placed(atoms_.size(), false);
    auto place = [&](std::int32_t a) {
      if (placed[a]) return;
      placed[a] = true;
      order.push_back(a);
    };
    for (std::int32_t a : init_order_) place(a);
    for (std::int32_t a : exploration_order_) place(a);
    for (std::int32_t a : goal_log) place(a);
    for (std::size_t a = 0; a < atoms_.size(); ++a) place(static_cast<std::int32_t>(a));
    return order;
  }

  /// Marks the predicates that occur in a positive literal of a precondition or effect
  /// condition (after pushing negations inward, as ground_condition does).
  void mark_positive_reads() {
    read_positively_.assign(predicates_.size(), false);
    for (const CompiledSchema& s : schemas_) {
      mark_positive_reads(s.precondition, false);
      mark_positive_reads(s.effect);
    }
  }

  void mark_positive_reads(const CompiledCondition& c, bool negated) {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::True:
        return;
      case K::Atom:
        if (!negated && c.atom.predicate >= 0) read_positively_[c.atom.predicate] = true;
        return;
      case K::Not:
        mark_positive_reads(c.children[0], !negated);
        return;
      case K::Imply:
        mark_positive_reads(c.children[0], !negated);
        mark_positive_reads(c.children[1], negated);
        return;
      default:
        for (const CompiledCondition& child : c.children) mark_positive_reads(child, negated);
    }
  }

  void mark_positive_reads(const CompiledEffect& e) {
    if (e.kind == Effect::Kind::When) mark_positive_reads(e.detail->condition, false);
    for (const CompiledEffect& child : e.children) mark_positive_reads(child);
  }

  bool unread_by_exploration(int predicate) const {
    return fluent_[predicate] && !read_positively_[predicate] && !folded_by_init_[predicate];
  }

  /// The atom id of a key if it exists, else -1 (no insertion).
  std::int32_t find_key() const { return find_atom(key_); }

  /// The atom id of `key` (predicate, then arguments) if it was interned, else -1.
  std::int32_t find_atom(const std::vector<std::int32_t>& key) const {
    const std::uint64_t packed = pack_key(key);
    if (packed != kUnpacked) return packed_atom_index_.find(packed);
    auto it = atom_index_.find(key);
    return it == atom_index_.end() ? -1 : it->second;
  }

  void mark_initial(std::int32_t id) {
    in_init_[id] = true;
    reached_[id] = true;
  }

  std::string atom_name(std::int32_t id) const {
    const std::vector<std::int32_t>& key = atoms_[id];
    std::string s = "(" + predicates_[key[0]];
    for (std::size_t i = 1; i < key.size(); ++i) s += " " + objects_[key[i]];
    return s + ")";
  }

  /// Builds the key of a compiled atom under the binding into key_.
  void bind_key(const CompiledAtom& atom, const std::vector<std::int32_t>& slots) {
    // Sized once and written through a pointer: this runs for every literal and effect grounded.
    key_.resize(1 + atom.args.size());
    std::int32_t* out = key_.data();
    *out++ = atom.predicate;
    for (Term t : atom.args) *out++ = is_slot(t) ? slots[slot_of(t)] : t;
  }

  std::int32_t resolve(Term t, const std::vector<std::int32_t>& slots) const {
    return is_slot(t) ? slots[slot_of(t)] : t;
  }

  /// Evaluates a literal whose value is known now: equality, static atoms, and an atom of a
  /// predicate no action adds (delete_only_) that is not in :init — false throughout, as the
  /// task's constant atoms would make it (build_task), but without interning it: a quantified
  /// precondition such as `(forall (?x) (not (block_grasp ?x ?o ?g)))` names every object,
  /// nearly all never blocking. nullopt for the others (fluents).
  std::optional<bool> decided_value(const CompiledAtom& atom, const std::vector<std::int32_t>& slots) {
    if (atom.predicate < 0) return resolve(atom.args[0], slots) == resolve(atom.args[1], slots);
    const auto p = static_cast<std::size_t>(atom.predicate);
    if (fluent_[p] && !delete_only_[p]) return std::nullopt;
    bind_key(atom, slots);
    const std::int32_t id = find_key();
    const bool initially = id >= 0 && in_init_[id];
    if (!fluent_[p]) return initially;
    // Its initial value decided the literal either way (kept, or folded): a variant must have
    // the same initial atoms of it.
    folded_by_init_[p] = true;
    if (initially) return std::nullopt;  // may be deleted
    return false;
  }

  // -- grounding conditions into DNF --
  void conjoin_into(Dnf& acc, const Dnf& other) {
    Dnf result;
    std::uint64_t result_bytes = 0;
    for (const Conjunction& a : acc.disjuncts) {
      for (const Conjunction& b : other.disjuncts) {
        tick();
        if (auto c = conjoin(a, b)) {
          result_bytes += conjunction_bytes(*c);
          result.disjuncts.push_back(std::move(*c));
          check_size(result);
        }
      }
    }
    check_transient(result_bytes);
    acc = std::move(result);
  }

  void check_size(const Dnf& d) const {
    if (d.disjuncts.size() > options_.max_dnf_disjuncts) {
      throw GroundingError(problem_->file + ": a condition has more than " +
                               std::to_string(options_.max_dnf_disjuncts) +
                               " disjuncts in disjunctive normal form (not supported)",
                           true);
    }
  }

  /// A DNF lives only while its condition is grounded: it must fit beside what is charged.
  void check_transient(std::uint64_t bytes) const {
    if (bytes > options_.memory_limit_bytes - std::min(used_bytes_, options_.memory_limit_bytes)) {
      throw GroundingLimitExceeded(GroundingLimitExceeded::Limit::Memory);
    }
  }

  static void disjoin_into(Dnf& acc, Dnf&& other) {
    for (Conjunction& c : other.disjuncts) acc.disjuncts.push_back(std::move(c));
  }

  Dnf ground_condition(const CompiledCondition& c, bool negated, std::vector<std::int32_t>& slots) {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::True:
        return negated ? Dnf::falsity() : Dnf::truth();
      case K::Atom: {
        if (auto v = decided_value(c.atom, slots)) {
          return (*v != negated) ? Dnf::truth() : Dnf::falsity();
        }
        bind_key(c.atom, slots);
        return Dnf::literal(make_lit(intern_key(), negated));
      }
      case K::Not:
        return ground_condition(c.children[0], !negated, slots);
      case K::And:
      case K::Or: {
        const bool conjunctive = (c.kind == K::And) != negated;
        return combine(c, negated, conjunctive, slots);
      }
      case K::Imply: {
        // (imply a b) = (or (not a) b); negated: (and a (not b)).
        Dnf a = ground_condition(c.children[0], !negated, slots);
        Dnf b = ground_condition(c.children[1], negated, slots);
        if (negated) {
          conjoin_bounded(a, std::move(b), c.children[1], negated, slots);
        } else {
          disjoin_into(a, std::move(b));
          a = bounded_disjunction(c, negated, slots, std::move(a));
        }
        return a;
      }
      case K::Exists:
      case K::Forall: {
        const bool conjunctive = (c.kind == K::Forall) != negated;
        Dnf acc = conjunctive ? Dnf::truth() : Dnf::falsity();
        LongConjunction long_conjunction;
        expand_quantifier(c, 0, negated, conjunctive, slots, acc, long_conjunction);
        if (conjunctive) {
          finish(acc, long_conjunction);
          return acc;
        }
        return bounded_disjunction(c, negated, slots, std::move(acc));
      }
    }
    return Dnf::falsity();
  }

  /// A long conjunction of single-disjunct children, as grounded domains have (a precondition of
  /// hundreds of literals), merged without copying the whole conjunction for every child: the
  /// literals of such children collect in `pending` (unsorted, distinct, none in `base`, never
  /// complementary) and are merged into the one disjunct of the accumulated DNF once there are
  /// kPendingLiterals of them. Exactly what conjoin_into does child by child: the same result,
  /// a conflict (p and not p) found at the same child, the same limit checks.
  struct LongConjunction {
    Conjunction pending;
    std::uint64_t distinct = 0;  ///< literals of base and pending
    Conjunction merged;          ///< scratch for the merge

    /// Adds the literals of `lits` (sorted, consistent) to the conjunction `base` ∪ pending.
    /// False, changing nothing, when one of them contradicts it.
    bool add(Conjunction& base, std::span<const Lit> lits) {
      const std::size_t old_size = pending.size();
      for (const Lit l : lits) {
        const Lit complement = l ^ 1;
        if (std::binary_search(base.begin(), base.end(), complement) ||
            std::find(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(old_size),
                      complement) != pending.begin() + static_cast<std::ptrdiff_t>(old_size)) {
          pending.resize(old_size);
          return false;
        }
        if (std::binary_search(base.begin(), base.end(), l) ||
            std::find(pending.begin(), pending.end(), l) != pending.end()) {
          continue;
        }
        pending.push_back(l);
      }
      distinct += pending.size() - old_size;
      if (pending.size() >= kPendingLiterals) flush(base);
      return true;
    }

    void flush(Conjunction& base) {
      if (pending.empty()) return;
      std::sort(pending.begin(), pending.end());
      merged.clear();
      merged.reserve(base.size() + pending.size());
      std::merge(base.begin(), base.end(), pending.begin(), pending.end(),
                 std::back_inserter(merged));
      base.swap(merged);
      pending.clear();
    }

    /// Literals collected before a merge; small enough that the linear scans of `pending` cost
    /// less than the merges they save.
    static constexpr std::size_t kPendingLiterals = 32;
  };

  /// conjoin_bounded(acc, d, node, negated, slots), through `long_conjunction` when both sides
  /// have one disjunct (then acc's disjunct lacks the pending literals: finish() adds them).
  void conjoin_step(Dnf& acc, Dnf&& d, const CompiledCondition& node, bool negated,
                    const std::vector<std::int32_t>& slots, LongConjunction& long_conjunction) {
    if (options_.max_dnf_disjuncts >= 1 && acc.disjuncts.size() == 1 && d.disjuncts.size() == 1) {
      // conjoin_into with one disjunct on each side: one step, one conjunction.
      tick();
      if (!long_conjunction.add(acc.disjuncts.front(), d.disjuncts.front())) {
        acc = Dnf::falsity();
        return;
      }
      check_transient(sizeof(Conjunction) + long_conjunction.distinct * sizeof(Lit) +
                      (long_conjunction.distinct == 0 ? 0 : kMallocOverhead));
      return;
    }
    finish(acc, long_conjunction);
    conjoin_bounded(acc, std::move(d), node, negated, slots);
    long_conjunction.distinct = acc.disjuncts.size() == 1 ? acc.disjuncts.front().size() : 0;
  }

  /// Adds the literals conjoin_step left pending to acc.
  static void finish(Dnf& acc, LongConjunction& long_conjunction) {
    if (acc.disjuncts.size() == 1) long_conjunction.flush(acc.disjuncts.front());
  }

  /// The atom of a literal child (an atom under any number of nots; *negated then says whether
  /// it is negated, starting from `negated`), or null.
  static const CompiledCondition* literal_atom(const CompiledCondition* c, bool& negated) {
    while (c->kind == Condition::Kind::Not) {
      c = &c->children[0];
      negated = !negated;
    }
    return c->kind == Condition::Kind::Atom ? c : nullptr;
  }

  enum class LiteralStep { Done, Contradiction, NotALiteral };

  /// conjoin_step(acc, ground_condition(child, negated, slots), …) for a literal child while acc
  /// has one disjunct, without building the literal's DNF: the same interning, the same checks.
  LiteralStep conjoin_literal(Dnf& acc, const CompiledCondition& child, bool negated,
                              const std::vector<std::int32_t>& slots,
                              LongConjunction& long_conjunction) {
    if (options_.max_dnf_disjuncts < 1 || acc.disjuncts.size() != 1) {
      return LiteralStep::NotALiteral;
    }
    bool literal_negated = negated;
    const CompiledCondition* atom = literal_atom(&child, literal_negated);
    if (atom == nullptr) return LiteralStep::NotALiteral;
    Lit lit = 0;
    if (auto v = decided_value(atom->atom, slots)) {
      if (*v == literal_negated) {  // false: conjoin_into with no disjunct empties acc
        acc = Dnf::falsity();
        return LiteralStep::Contradiction;
      }
      tick();  // true: one (empty) disjunct to conjoin with
      check_transient(sizeof(Conjunction) + long_conjunction.distinct * sizeof(Lit) +
                      (long_conjunction.distinct == 0 ? 0 : kMallocOverhead));
      return LiteralStep::Done;
    }
    bind_key(atom->atom, slots);
    lit = make_lit(intern_key(), literal_negated);
    tick();
    if (!long_conjunction.add(acc.disjuncts.front(), std::span<const Lit>(&lit, 1))) {
      acc = Dnf::falsity();
      return LiteralStep::Contradiction;
    }
    check_transient(sizeof(Conjunction) + long_conjunction.distinct * sizeof(Lit) +
                    (long_conjunction.distinct == 0 ? 0 : kMallocOverhead));
    return LiteralStep::Done;
  }

  Dnf combine(const CompiledCondition& c, bool negated, bool conjunctive,
              std::vector<std::int32_t>& slots) {
    Dnf acc = conjunctive ? Dnf::truth() : Dnf::falsity();
    LongConjunction long_conjunction;
    for (const CompiledCondition& child : c.children) {
      if (conjunctive) {
        const LiteralStep step = conjoin_literal(acc, child, negated, slots, long_conjunction);
        if (step == LiteralStep::Contradiction) break;
        if (step == LiteralStep::Done) continue;
      }
      Dnf d = ground_condition(child, negated, slots);
      if (conjunctive) {
        conjoin_step(acc, std::move(d), child, negated, slots, long_conjunction);
        if (acc.is_false()) break;
      } else {
        disjoin_into(acc, std::move(d));
      }
    }
    if (conjunctive) finish(acc, long_conjunction);
    return conjunctive ? std::move(acc) : bounded_disjunction(c, negated, slots, std::move(acc));
  }

  // -- auxiliary derived atoms (instead of a DNF beyond max_dnf_disjuncts) --
  //
  // A whole condition (precondition, effect condition, goal, rule body) whose DNF has at most
  // max_dnf_disjuncts disjuncts is multiplied out, as always. One that would have more is grounded
  // again (and so is that condition for every later binding) with auxiliary atoms: every
  // sub-condition (node, negated) with several disjuncts inside a conjunction, and every
  // disjunction with more disjuncts than the limit, becomes one auxiliary derived atom whose
  // arguments are the values of the node's free variables, with one axiom per disjunct. The DNF
  // is then at most max_dnf_disjuncts long, and the axioms are linear in the size of the ground
  // formula (Fast Downward's translator introduces such axioms as well).

  /// Thrown (and caught in ground_bounded) when a DNF would pass the limit without auxiliaries.
  struct DnfOverflow {};

  Dnf ground_bounded(const CompiledCondition& c, std::vector<std::int32_t>& slots) {
    if (overflowed_.count(&c) == 0) {
      try {
        return ground_condition(c, false, slots);
      } catch (const DnfOverflow&) {
        overflowed_.insert(&c);
      }
    }
    with_auxiliaries_ = true;
    Dnf d = ground_condition(c, false, slots);
    with_auxiliaries_ = false;
    return d;
  }

  /// acc ∧ d; with auxiliaries, d becomes an auxiliary atom when it has several disjuncts.
  void conjoin_bounded(Dnf& acc, Dnf&& d, const CompiledCondition& node, bool negated,
                       const std::vector<std::int32_t>& slots) {
    const std::size_t n = d.disjuncts.size();
    if (n > 1) {
      if (with_auxiliaries_) {
        d = auxiliary(node, negated, slots, std::move(d));
      } else if (acc.disjuncts.size() > options_.max_dnf_disjuncts / n) {
        throw DnfOverflow{};
      }
    }
    conjoin_into(acc, d);
  }

  /// A disjunction with more disjuncts than the limit: with auxiliaries, an auxiliary atom.
  Dnf bounded_disjunction(const CompiledCondition& node, bool negated,
                          const std::vector<std::int32_t>& slots, Dnf&& d) {
    if (d.disjuncts.size() <= options_.max_dnf_disjuncts) return std::move(d);
    if (!with_auxiliaries_) throw DnfOverflow{};
    return auxiliary(node, negated, slots, std::move(d));
  }

  struct AuxiliarySite {
    int predicate = 0;
    std::vector<int> free_slots;  ///< ascending
  };

  static void collect_free_slots(const CompiledCondition& c, std::vector<bool>& bound,
                                 std::set<int>& out) {
    for (Term t : c.atom.args) {
      if (c.kind == Condition::Kind::Atom && is_slot(t) &&
          (static_cast<std::size_t>(slot_of(t)) >= bound.size() || !bound[slot_of(t)])) {
        out.insert(slot_of(t));
      }
    }
    std::vector<int> newly;
    for (int slot : c.slots) {
      if (static_cast<std::size_t>(slot) >= bound.size()) bound.resize(slot + 1, false);
      if (!bound[slot]) newly.push_back(slot);
      bound[slot] = true;
    }
    for (const CompiledCondition& child : c.children) collect_free_slots(child, bound, out);
    for (int slot : newly) bound[slot] = false;
  }

  const AuxiliarySite& auxiliary_site(const CompiledCondition& node, bool negated) {
    const auto key = std::make_pair(&node, negated);
    auto it = auxiliary_sites_.find(key);
    if (it != auxiliary_sites_.end()) return it->second;
    AuxiliarySite site;
    site.predicate = static_cast<int>(predicates_.size());
    predicates_.push_back(kAuxiliaryPredicate + std::to_string(auxiliary_sites_.size()));
    fluent_.push_back(true);
    added_.push_back(true);
    delete_only_.push_back(false);
    folded_by_init_.push_back(false);
    predicate_stratum_.push_back(kAuxiliaryStratum);
    std::vector<bool> bound;
    std::set<int> free;
    collect_free_slots(node, bound, free);
    site.free_slots.assign(free.begin(), free.end());
    return auxiliary_sites_.emplace(key, std::move(site)).first->second;
  }

  /// The layer in which a derived atom is computed; -1 for a basic atom.
  int atom_layer(std::int32_t atom) const {
    const int stratum = predicate_stratum_[atoms_[atom][0]];
    if (stratum == kAuxiliaryStratum) return auxiliary_layer_.at(atom);
    return stratum;
  }

  /// The lowest layer an axiom with this literal in its body can be in.
  int literal_layer(Lit l) const {
    const int layer = atom_layer(lit_atom(l));
    if (layer < 0) return 0;
    return lit_negated(l) ? layer + 1 : layer;
  }

  Dnf auxiliary(const CompiledCondition& node, bool negated, const std::vector<std::int32_t>& slots,
                Dnf&& d) {
    if (d.disjuncts.size() <= 1) return std::move(d);
    for (const Conjunction& c : d.disjuncts) {
      if (c.empty()) return Dnf::truth();
    }
    const AuxiliarySite& site = auxiliary_site(node, negated);
    key_.assign(1, site.predicate);
    for (int slot : site.free_slots) key_.push_back(slots[slot]);
    const std::size_t before = atoms_.size();
    const std::int32_t id = intern_key();
    if (atoms_.size() != before) {  // a new atom: its axioms
      int layer = 0;
      for (const Conjunction& c : d.disjuncts) {
        for (Lit l : c) layer = std::max(layer, literal_layer(l));
      }
      auxiliary_layer_[id] = layer;
      for (Conjunction& c : d.disjuncts) {
        tick();
        GroundOperator axiom;
        axiom.axiom = true;
        axiom.schema = -1;
        axiom.pre = std::move(c);
        axiom.effects.push_back(GroundEffect{Conjunction{}, id, true});
        charge(operator_bytes(axiom) + sizeof(GroundEffect));
        operators_.push_back(std::move(axiom));
      }
    }
    return Dnf::literal(make_lit(id, false));
  }

  void expand_quantifier(const CompiledCondition& c, std::size_t i, bool negated, bool conjunctive,
                         std::vector<std::int32_t>& slots, Dnf& acc,
                         LongConjunction& long_conjunction) {
    if (conjunctive && acc.is_false()) return;
    tick();
    if (i == c.slots.size()) {
      Dnf body = ground_condition(c.children[0], negated, slots);
      if (conjunctive) {
        conjoin_step(acc, std::move(body), c.children[0], negated, slots, long_conjunction);
      } else {
        disjoin_into(acc, std::move(body));
      }
      return;
    }
    for (std::int32_t o : type_objects_[c.slot_types[i]]) {
      slots[c.slots[i]] = o;
      expand_quantifier(c, i + 1, negated, conjunctive, slots, acc, long_conjunction);
    }
  }

  // -- grounding effects --
  /// Whether ground_effect grounds a delete or leaves it to add_deferred_deletes.
  enum class Deletes {
    Ground,       ///< outside every forall and when: grounded here
    Defer,        ///< in a forall, outside every when: deferred
    GroundAlways  ///< in a when: grounded with its condition
  };

  /// Grounds effect `e` under `condition` into op.effects. A delete in a forall (outside every
  /// `when`) is not grounded here but marks op.deferred_deletes: deletes do not change relaxed
  /// reachability, and a quantified one (`(forall (?x ?h) (not (block_grasp ?o ?x ?h)))`)
  /// would otherwise intern an atom for every combination, nearly all never true.
  void ground_effect(const CompiledEffect& e, const Conjunction& condition,
                     std::vector<std::int32_t>& slots, GroundOperator& op, Deletes deletes) {
    using K = Effect::Kind;
    switch (e.kind) {
      case K::And:
        for (const CompiledEffect& child : e.children) {
          ground_effect(child, condition, slots, op, deletes);
        }
        break;
      case K::Delete:
        if (deletes == Deletes::Defer) {
          op.deferred_deletes = true;
          break;
        }
        [[fallthrough]];
      case K::Add:
        bind_key(e.atom, slots);
        charge(sizeof(GroundEffect) + conjunction_bytes(condition));
        op.effects.push_back(GroundEffect{condition, intern_key(), e.kind == K::Add});
        break;
      case K::Forall:
        if (deletes != Deletes::GroundAlways && e.deletes_only) {
          op.deferred_deletes = true;  // nothing here but deferred deletes: no need to expand
          break;
        }
        expand_effect(e, 0, condition, slots, op,
                      deletes == Deletes::GroundAlways ? deletes : Deletes::Defer);
        break;
      case K::When: {
        Dnf cond = ground_bounded(e.detail->condition, slots);
        for (const Conjunction& disjunct : cond.disjuncts) {
          auto merged = conjoin(condition, disjunct);
          if (!merged) continue;
          for (const CompiledEffect& child : e.children) {
            ground_effect(child, *merged, slots, op, Deletes::GroundAlways);
          }
        }
        break;
      }
      case K::IncreaseCost:
        // Without (:metric minimize (total-cost)) every action costs 1 and costs are not read.
        if (problem_->metric_minimize_total_cost) {
          add_cost(op, cost_value(e, slots, op), e.detail->loc);
        }
        break;
    }
  }

  void expand_effect(const CompiledEffect& e, std::size_t i, const Conjunction& condition,
                     std::vector<std::int32_t>& slots, GroundOperator& op, Deletes deletes) {
    tick();
    const CompiledEffectDetail& forall = *e.detail;
    if (i == forall.slots.size()) {
      for (const CompiledEffect& child : e.children) {
        ground_effect(child, condition, slots, op, deletes);
      }
      return;
    }
    for (std::int32_t o : type_objects_[forall.slot_types[i]]) {
      slots[forall.slots[i]] = o;
      expand_effect(e, i + 1, condition, slots, op, deletes);
    }
  }

  /// The atoms that can be true, by predicate and by (predicate, argument position, object),
  /// each list ascending, for add_deferred_deletes.
  class DeferredDeleteIndex {
   public:
    /// Of the atoms with `relevant` set whose predicate is in `predicates`.
    DeferredDeleteIndex(const std::vector<std::vector<std::int32_t>>& atoms,
                        const std::vector<bool>& relevant, const std::vector<bool>& predicates) {
      std::vector<std::pair<Key, std::int32_t>> entries;
      for (std::size_t a = 0; a < atoms.size(); ++a) {
        const std::vector<std::int32_t>& key = atoms[a];
        if (!relevant[a] || !predicates[static_cast<std::size_t>(key[0])]) continue;
        const auto atom = static_cast<std::int32_t>(a);
        entries.emplace_back(pack(key[0], kAnyPosition, 0), atom);
        for (std::size_t i = 1; i < key.size(); ++i) {
          entries.emplace_back(pack(key[0], static_cast<std::int32_t>(i - 1), key[i]), atom);
        }
      }
      std::sort(entries.begin(), entries.end());
      keys_.reserve(entries.size());
      atoms_.reserve(entries.size());
      for (const auto& [k, atom] : entries) {
        keys_.push_back(k);
        atoms_.push_back(atom);
      }
    }
    /// The predicate's atoms.
    std::span<const std::int32_t> of(int predicate) const {
      return range(pack(predicate, kAnyPosition, 0));
    }
    /// Its atoms with `object` at argument `position` (0-based).
    std::span<const std::int32_t> of(int predicate, std::size_t position,
                                     std::int32_t object) const {
      return range(pack(predicate, static_cast<std::int32_t>(position), object));
    }
    /// The index's entries (for the memory limit).
    std::size_t size() const { return keys_.size(); }

   private:
    using Key = std::array<std::int32_t, 3>;  ///< (predicate, position, object)
    static constexpr std::int32_t kAnyPosition = -1;  ///< the predicate's whole list
    static Key pack(int predicate, std::int32_t position, std::int32_t object) {
      return {predicate, position, object};
    }
    std::span<const std::int32_t> range(const Key& key) const {
      const auto [first, last] = std::equal_range(keys_.begin(), keys_.end(), key);
      return {atoms_.data() + (first - keys_.begin()), static_cast<std::size_t>(last - first)};
    }
    std::vector<Key> keys_;
    std::vector<std::int32_t> atoms_;
  };

  /// A delete outside every `when` (see ground_effect), with the quantified variables of the
  /// foralls around it: its atoms are found by matching (deferred_delete_atoms), not by
  /// enumerating those variables.
  struct DeferredDelete {
    const CompiledAtom* atom = nullptr;
    std::vector<int> slots;       ///< the enclosing foralls' slots, outermost first
    std::vector<int> slot_types;  ///< their types
  };

  void collect_deferred_deletes(const CompiledEffect& e, DeferredDelete& around,
                                std::vector<DeferredDelete>& out) const {
    using K = Effect::Kind;
    switch (e.kind) {
      case K::And:
        for (const CompiledEffect& child : e.children) collect_deferred_deletes(child, around, out);
        break;
      case K::Delete:  // outside every forall: grounded by ground_effect
        if (!around.slots.empty()) {
          out.push_back(DeferredDelete{&e.atom, around.slots, around.slot_types});
        }
        break;
      case K::Forall: {
        const std::size_t depth = around.slots.size();
        around.slots.insert(around.slots.end(), e.detail->slots.begin(), e.detail->slots.end());
        around.slot_types.insert(around.slot_types.end(), e.detail->slot_types.begin(),
                                 e.detail->slot_types.end());
        for (const CompiledEffect& child : e.children) collect_deferred_deletes(child, around, out);
        around.slots.resize(depth);
        around.slot_types.resize(depth);
        break;
      }
      case K::Add:
      case K::When:  // grounded with its condition, deletes included
      case K::IncreaseCost:
        break;
    }
  }

  /// The deferred deletes of schema `schema` (computed once).
  const std::vector<DeferredDelete>& deferred_deletes_of(int schema) {
    if (deferred_deletes_.size() < schemas_.size()) deferred_deletes_.resize(schemas_.size());
    auto& entry = deferred_deletes_[static_cast<std::size_t>(schema)];
    if (!entry) {
      entry.emplace();
      DeferredDelete around;
      collect_deferred_deletes(schemas_[static_cast<std::size_t>(schema)].effect, around, *entry);
    }
    return *entry;
  }

  /// The atoms among `candidates` that delete `d` of an operator bound as `slots` deletes:
  /// those whose arguments are its constants and bound parameters, with an object of the right
  /// type for each quantified variable (the same one where a variable repeats).
  void match_deferred_delete(const DeferredDelete& d, const std::vector<std::int32_t>& slots,
                             std::span<const std::int32_t> candidates, GroundOperator& op) {
    const Terms& args = d.atom->args;
    for (const std::int32_t a : candidates) {
      tick();
      const std::vector<std::int32_t>& key = atoms_[static_cast<std::size_t>(a)];
      std::fill(deferred_binding_.begin(), deferred_binding_.end(), -1);
      bool match = true;
      for (std::size_t i = 0; match && i < args.size(); ++i) {
        const Term t = args[i];
        const std::int32_t value = key[i + 1];
        if (!is_slot(t)) {
          match = t == value;
          continue;
        }
        const int slot = slot_of(t);
        const auto q = std::find(d.slots.begin(), d.slots.end(), slot);
        if (q == d.slots.end()) {  // a parameter of the action
          match = slots[static_cast<std::size_t>(slot)] == value;
          continue;
        }
        const auto k = static_cast<std::size_t>(q - d.slots.begin());
        std::int32_t& bound = deferred_binding_[k];
        if (bound >= 0) {
          match = bound == value;
        } else {
          match = type_members_[static_cast<std::size_t>(d.slot_types[k])]
                               [static_cast<std::size_t>(value)];
          bound = value;
        }
      }
      if (!match) continue;
      charge(sizeof(GroundEffect));
      op.effects.push_back(GroundEffect{Conjunction{}, a, false});
    }
  }

  /// Delete `d` for every combination of its quantified objects, where its atom exists and can
  /// be true (`relevant`).
  void enumerate_deferred_delete(const DeferredDelete& d, std::size_t k,
                                 std::vector<std::int32_t>& slots,
                                 const std::vector<bool>& relevant, GroundOperator& op) {
    tick();
    if (k == d.slots.size()) {
      bind_key(*d.atom, slots);
      const std::int32_t id = find_key();
      if (id < 0 || !relevant[static_cast<std::size_t>(id)]) return;
      charge(sizeof(GroundEffect));
      op.effects.push_back(GroundEffect{Conjunction{}, id, false});
      return;
    }
    for (const std::int32_t o : type_objects_[static_cast<std::size_t>(d.slot_types[k])]) {
      slots[static_cast<std::size_t>(d.slots[k])] = o;
      enumerate_deferred_delete(d, k + 1, slots, relevant, op);
    }
  }

  /// Grounds every operator's deferred deletes (see ground_effect) for the atoms that can be
  /// true: in :init or added by an operator. A delete of any other atom, false throughout, would
  /// be dropped by build_task, so the task is the one all the deletes give; but they are found
  /// among those atoms instead of by enumerating every quantified variable (and interning an
  /// atom for each combination).
  void add_deferred_deletes() {
    const bool any = std::any_of(operators_.begin(), operators_.end(),
                                 [](const GroundOperator& op) { return op.deferred_deletes; });
    if (!any) return;
    std::vector<bool> relevant(in_init_.begin(), in_init_.end());
    for (const GroundOperator& op : operators_) {
      for (const GroundEffect& e : op.effects) {
        if (e.add) relevant[static_cast<std::size_t>(e.atom)] = true;
      }
    }
    std::vector<bool> deleted_later(predicates_.size(), false);
    for (const GroundOperator& op : operators_) {
      if (!op.deferred_deletes) continue;
      for (const DeferredDelete& d : deferred_deletes_of(op.schema)) {
        deleted_later[static_cast<std::size_t>(d.atom->predicate)] = true;
      }
    }
    tick();
    const DeferredDeleteIndex index(atoms_, relevant, deleted_later);
    charge(index.size() * (sizeof(std::array<std::int32_t, 3>) + sizeof(std::int32_t)));
    std::vector<std::int32_t> slots;
    for (GroundOperator& op : operators_) {
      if (!op.deferred_deletes) continue;
      op.deferred_deletes = false;
      const CompiledSchema& s = schemas_[static_cast<std::size_t>(op.schema)];
      slots.assign(static_cast<std::size_t>(s.num_slots), 0);
      std::copy(op.binding.begin(), op.binding.end(), slots.begin());
      for (const DeferredDelete& d : deferred_deletes_of(op.schema)) {
        // A forall over an empty type deletes nothing, whether or not its variable is used.
        const bool empty_type = std::any_of(d.slot_types.begin(), d.slot_types.end(),
                                            [&](int t) { return type_objects_[t].empty(); });
        if (empty_type) continue;
        // The candidates: the atoms that can be true of the predicate with the argument of
        // fewest atoms that the operator fixes (a constant or a parameter).
        std::span<const std::int32_t> candidates = index.of(d.atom->predicate);
        for (std::size_t i = 0; i < d.atom->args.size(); ++i) {
          const Term t = d.atom->args[i];
          const bool quantified =
              is_slot(t) && std::find(d.slots.begin(), d.slots.end(), slot_of(t)) != d.slots.end();
          if (quantified) continue;
          const auto with = index.of(d.atom->predicate, i, resolve(t, slots));
          if (with.size() < candidates.size()) candidates = with;
        }
        // Matching visits those candidates; enumerating, every combination of the quantified
        // objects (with a lookup each): whichever is fewer.
        std::size_t combinations = 1;
        for (const int t : d.slot_types) {
          combinations *= type_objects_[static_cast<std::size_t>(t)].size();
          if (combinations > candidates.size()) break;
        }
        if (combinations < candidates.size()) {
          enumerate_deferred_delete(d, 0, slots, relevant, op);
        } else {
          deferred_binding_.assign(d.slots.size(), -1);
          match_deferred_delete(d, slots, candidates, op);
        }
      }
    }
  }

  /// Adds an action's cost, which must lie in the planner's range 0..kMaxActionCost (task.hpp):
  /// beyond it, the task is unsupported.
  void add_cost(GroundOperator& op, Cost amount, const pddl::SourceLocation& loc) const {
    Cost total = 0;
    if (amount < 0 || amount > kMaxActionCost || __builtin_add_overflow(op.cost, amount, &total) ||
        total > kMaxActionCost) {
      throw GroundingError(where(loc) + "action (" + abbreviate(operator_name(op)) + ") costs " +
                               std::to_string(amount) + ", outside the planner's range 0.." +
                               std::to_string(kMaxActionCost) + " (not supported)",
                           true);
    }
    op.cost = total;
  }

  Cost cost_value(const CompiledEffect& e, const std::vector<std::int32_t>& slots,
                  const GroundOperator& op) const {
    const CompiledEffectDetail& cost = *e.detail;
    if (!cost.cost_is_function) return cost.cost_constant;
    std::vector<std::int32_t> args;
    for (Term t : cost.cost_args) args.push_back(resolve(t, slots));
    const std::string& name = function_list_[cost.cost_function];
    auto f = function_values_.find(name);
    if (f != function_values_.end()) {
      auto v = f->second.find(args);
      if (v != f->second.end()) return v->second;
    }
    std::string term = "(" + name;
    for (std::int32_t a : args) term += " " + objects_[a];
    throw GroundingError(problem_->file + ": no value for " + abbreviate(term + ")") +
                         " in :init, needed by (" + abbreviate(operator_name(op)) + ")");
  }

  std::string operator_name(const GroundOperator& op) const {
    if (op.schema < 0) return "axiom";
    std::string s = schemas_[op.schema].name;
    for (std::int32_t o : op.binding) s += " " + objects_[o];
    return s;
  }

  // -- relaxed reachability --
  bool relaxed_true(const Conjunction& c) const {
    return std::all_of(c.begin(), c.end(),
                       [this](Lit l) { return lit_negated(l) || reached_[lit_atom(l)]; });
  }

  /// Checks the filters whose parameters are all bound at `depth`.
  bool filters_pass(const CompiledSchema& s, int depth, const std::vector<std::int32_t>& slots) {
    for (const auto& [lit, d] : s.filters) {
      if (d != depth) continue;
      const bool negated = lit->kind == Condition::Kind::Not;
      const CompiledAtom& atom = negated ? lit->children[0].atom : lit->atom;
      if (auto v = decided_value(atom, slots)) {
        if (*v == negated) return false;
        continue;
      }
      if (negated) continue;  // negative fluent literals always hold in the relaxation
      bind_key(atom, slots);
      const std::int32_t id = find_key();
      if (id < 0 || !reached_[id]) return false;
    }
    return true;
  }

  void enumerate(int schema, int depth, std::vector<std::int32_t>& slots, bool& changed) {
    tick();
    const CompiledSchema& s = schemas_[schema];
    if (!filters_pass(s, depth, slots)) return;
    if (depth == 0 && s.generator != nullptr) {
      // Static atoms do not change while exploring: the bindings are made once per exploration.
      auto& bindings = generated_[static_cast<std::size_t>(schema)];
      if (!bindings) bindings = generated_bindings(s);
      for (const std::vector<std::int32_t>& binding : *bindings) {
        std::copy(binding.begin(), binding.end(), slots.begin());
        bool pass = true;
        for (int d = 1; pass && d <= s.num_parameters; ++d) pass = filters_pass(s, d, slots);
        if (pass) instantiate(schema, slots, changed);
      }
      return;
    }
    if (depth == s.num_parameters) {
      instantiate(schema, slots, changed);
      return;
    }
    for (std::int32_t o : type_objects_[s.parameter_types[depth]]) {
      slots[depth] = o;
      enumerate(schema, depth + 1, slots, changed);
    }
  }

  void instantiate(int schema, std::vector<std::int32_t>& slots, bool& changed) {
    const CompiledSchema& s = schemas_[schema];
    std::vector<std::int32_t> binding(slots.begin(), slots.begin() + s.num_parameters);
    std::vector<std::int32_t> done_key = binding;
    done_key.push_back(schema);
    if (completed_bindings_.count(done_key) != 0) return;
    tick();
    // A rule body is grounded once per binding and kept until all its disjuncts are instantiated:
    // recursive rules take many rounds of the exploration to reach.
    Dnf computed;
    const Dnf* body = &computed;
    const auto cached = s.axiom ? pending_rule_bodies_.find(done_key) : pending_rule_bodies_.end();
    if (cached != pending_rule_bodies_.end()) {
      body = &cached->second;
    } else {
      computed = ground_bounded(s.precondition, slots);
    }
    const Dnf& pre = *body;
    bool all_done = true;
    for (std::size_t d = 0; d < pre.disjuncts.size(); ++d) {
      std::vector<std::int32_t> op_key = done_key;
      op_key.push_back(static_cast<std::int32_t>(d));
      if (instantiated_.count(op_key) != 0) continue;
      if (!relaxed_true(pre.disjuncts[d])) {
        all_done = false;
        continue;
      }
      instantiated_.insert(op_key);
      charge(key_bytes(op_key));
      GroundOperator op;
      op.axiom = s.axiom;
      op.schema = schema;
      op.binding = binding;
      op.pre = pre.disjuncts[d];
      ground_effect(s.effect, Conjunction{}, slots, op,
                    s.axiom ? Deletes::GroundAlways : Deletes::Ground);
      if (!problem_->metric_minimize_total_cost) op.cost = 1;
      charge(operator_bytes(op));
      operators_.push_back(std::move(op));
      changed = true;
    }
    if (all_done) {
      if (cached != pending_rule_bodies_.end()) pending_rule_bodies_.erase(cached);
      completed_bindings_.insert(done_key);
      charge(key_bytes(done_key));
    } else if (s.axiom && cached == pending_rule_bodies_.end()) {
      std::uint64_t bytes = key_bytes(done_key);
      for (const Conjunction& c : computed.disjuncts) bytes += conjunction_bytes(c);
      charge(bytes);
      pending_rule_bodies_.emplace(std::move(done_key), std::move(computed));
    }
  }

  void explore() {
    index_static_atoms();
    for (CompiledSchema& s : schemas_) prepare_filters(s);
    bool changed = true;
    while (changed) {
      changed = false;
      for (int i = 0; i < static_cast<int>(schemas_.size()); ++i) {
        std::vector<std::int32_t> slots(schemas_[i].num_slots, 0);
        enumerate(i, 0, slots, changed);
      }
      for (const GroundOperator& op : operators_) {
        tick();
        for (const GroundEffect& e : op.effects) {
          if (e.add && !reached_[e.atom] && relaxed_true(e.condition)) {
            reached_[e.atom] = true;
            changed = true;
          }
        }
      }
    }
  }

  // -- building the task --
  enum class Value { Fluent, AlwaysTrue, AlwaysFalse };

  /// Simplifies a conjunction with the atoms' constant values; false when it can never hold.
  bool simplify(Conjunction& c, const std::vector<Value>& value) const {
    Conjunction out;
    for (Lit l : c) {
      const Value v = value[lit_atom(l)];
      if (v == Value::Fluent) {
        out.push_back(l);
      } else if ((v == Value::AlwaysTrue) == lit_negated(l)) {
        return false;
      }
    }
    c = std::move(out);
    return true;
  }

  Task build_task() {
    Scope goal_scope;
    int goal_slots = 0;
    const CompiledCondition goal_condition = compile_condition(problem_->goal, goal_scope, goal_slots);
    std::vector<std::int32_t> slots(static_cast<std::size_t>(goal_slots), 0);
    if (keep_) {
      clear_use_log();
      logging_ = true;
    }
    Dnf goal = ground_bounded(goal_condition, slots);
    logging_ = false;
    add_deferred_deletes();
    const std::size_t num_atoms = atoms_.size();
    // Facts are numbered in the order atoms were interned: their ids, or for a grounder that is
    // reused (keep_), the ids a grounding from scratch would have given them.
    std::vector<std::int32_t> order;
    rank_.clear();
    if (keep_) {
      order = intern_order(use_log_);
      rank_.assign(num_atoms, 0);
      for (std::size_t i = 0; i < num_atoms; ++i) rank_[order[i]] = static_cast<std::int32_t>(i);
    }
    // Constant atoms: never added and false initially, or never deleted and true initially.
    // Dropping operators can make more atoms constant, so iterate to a fixpoint.
    std::vector<Value> value(num_atoms, Value::Fluent);
    std::vector<bool> alive(operators_.size(), true);
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<bool> added(num_atoms, false), deleted(num_atoms, false);
      for (std::size_t i = 0; i < operators_.size(); ++i) {
        tick();
        if (!alive[i]) continue;
        for (const GroundEffect& e : operators_[i].effects) (e.add ? added : deleted)[e.atom] = true;
      }
      for (std::size_t a = 0; a < num_atoms; ++a) {
        Value v = Value::Fluent;
        if (!in_init_[a] && !added[a]) v = Value::AlwaysFalse;
        if (in_init_[a] && !deleted[a]) v = Value::AlwaysTrue;
        if (v != value[a]) {
          value[a] = v;
          changed = true;
        }
      }
      for (std::size_t i = 0; i < operators_.size(); ++i) {
        if (alive[i] && !simplify(operators_[i].pre, value)) {
          alive[i] = false;
          changed = true;
        }
      }
    }
    std::erase_if(goal.disjuncts, [&](Conjunction& d) { return !simplify(d, value); });

    // Relevance: which literals are used by preconditions, effect conditions and the goal.
    std::vector<bool> used_positive(num_atoms, false), used_negative(num_atoms, false);
    auto mark = [&](const Conjunction& c) {
      for (Lit l : c) (lit_negated(l) ? used_negative : used_positive)[lit_atom(l)] = true;
    };
    for (std::size_t i = 0; i < operators_.size(); ++i) {
      if (!alive[i] || operators_[i].axiom) continue;
      mark(operators_[i].pre);
      for (GroundEffect& e : operators_[i].effects) {
        e.never_fires = !simplify(e.condition, value);
        if (!e.never_fires) mark(e.condition);
      }
    }
    for (const Conjunction& d : goal.disjuncts) mark(d);
    mark_axiom_bodies(alive, used_positive, used_negative);

    Task task;
    task.uses_action_costs = problem_->metric_minimize_total_cost;
    std::vector<FactId> positive_fact(num_atoms, -1), negative_fact(num_atoms, -1);
    for (std::size_t i = 0; i < num_atoms; ++i) {
      const std::size_t a = order.empty() ? i : static_cast<std::size_t>(order[i]);
      if (value[a] != Value::Fluent) continue;
      const std::string name = atom_name(static_cast<std::int32_t>(a));
      const bool derived = atom_layer(static_cast<std::int32_t>(a)) >= 0;
      if (used_positive[a]) {
        positive_fact[a] = static_cast<FactId>(task.facts.size());
        task.facts.push_back(Fact{name, false, derived});
        if (in_init_[a] && !derived) task.initial.push_back(positive_fact[a]);
      }
      if (used_negative[a]) {
        negative_fact[a] = static_cast<FactId>(task.facts.size());
        task.facts.push_back(Fact{"(not " + name + ")", true, derived});
        if (!in_init_[a] && !derived) task.initial.push_back(negative_fact[a]);
        if (derived) {
          task.derived_negations.push_back(DerivedNegation{
              positive_fact[a], negative_fact[a], atom_layer(static_cast<std::int32_t>(a))});
        }
      }
    }
    auto to_facts = [&](const Conjunction& c) {
      std::vector<FactId> facts;
      for (Lit l : c) {
        const FactId f = (lit_negated(l) ? negative_fact : positive_fact)[lit_atom(l)];
        facts.push_back(f);
      }
      std::sort(facts.begin(), facts.end());
      facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
      return facts;
    };

    for (std::size_t i = 0; i < operators_.size(); ++i) {
      tick();
      if (!alive[i]) continue;
      if (operators_[i].axiom) {
        const std::int32_t head = operators_[i].effects.front().atom;
        if (value[head] != Value::Fluent || positive_fact[head] < 0) continue;
        task.axioms.push_back(
            Axiom{to_facts(operators_[i].pre), positive_fact[head], atom_layer(head)});
        continue;
      }
      if (auto op = make_operator(operators_[i], value, positive_fact, negative_fact, to_facts)) {
        task.has_conditional_effects = task.has_conditional_effects || !op->conditional.empty();
        task.operators.push_back(std::move(*op));
      }
    }

    if (goal.disjuncts.empty()) {
      const auto f = static_cast<FactId>(task.facts.size());
      task.facts.push_back(Fact{kUnreachableGoalFact, false});
      task.goal = {f};
    } else if (goal.disjuncts.size() == 1) {
      task.goal = to_facts(goal.disjuncts[0]);
    } else {
      const auto f = static_cast<FactId>(task.facts.size());
      task.facts.push_back(Fact{kGoalReachedFact, false});
      for (std::size_t d = 0; d < goal.disjuncts.size(); ++d) {
        Operator op;
        op.name = "reach-goal-" + std::to_string(d);
        op.pre = to_facts(goal.disjuncts[d]);
        op.add = {f};
        op.cost = 0;
        op.artificial = true;
        task.operators.push_back(std::move(op));
      }
      task.goal = {f};
    }
    std::sort(task.initial.begin(), task.initial.end());
    std::stable_sort(task.axioms.begin(), task.axioms.end(),
                     [](const Axiom& a, const Axiom& b) { return a.layer < b.layer; });
    std::stable_sort(task.derived_negations.begin(), task.derived_negations.end(),
                     [](const DerivedNegation& a, const DerivedNegation& b) {
                       return a.layer < b.layer;
                     });
    check_task(task);
    return task;
  }

  /// Relevance through the axioms: the body of an axiom matters when its head is used (either
  /// way); a derived atom used negatively needs its positive fact (its complement is computed).
  void mark_axiom_bodies(const std::vector<bool>& alive, std::vector<bool>& used_positive,
                         std::vector<bool>& used_negative) {
    std::vector<std::vector<std::size_t>> axioms_of(atoms_.size());
    for (std::size_t i = 0; i < operators_.size(); ++i) {
      if (alive[i] && operators_[i].axiom) {
        axioms_of[operators_[i].effects.front().atom].push_back(i);
      }
    }
    std::vector<std::int32_t> work;
    std::vector<bool> done(atoms_.size(), false);
    for (std::size_t a = 0; a < atoms_.size(); ++a) {
      if ((used_positive[a] || used_negative[a]) && !axioms_of[a].empty()) {
        work.push_back(static_cast<std::int32_t>(a));
      }
    }
    while (!work.empty()) {
      const std::int32_t a = work.back();
      work.pop_back();
      if (done[a]) continue;
      done[a] = true;
      used_positive[a] = true;
      for (std::size_t i : axioms_of[a]) {
        tick();
        for (Lit l : operators_[i].pre) {
          const std::int32_t b = lit_atom(l);
          (lit_negated(l) ? used_negative : used_positive)[b] = true;
          if (!done[b] && !axioms_of[b].empty()) work.push_back(b);
        }
      }
    }
  }

  template <typename ToFacts>
  std::optional<Operator> make_operator(const GroundOperator& g, const std::vector<Value>& value,
                                        const std::vector<FactId>& positive_fact,
                                        const std::vector<FactId>& negative_fact,
                                        const ToFacts& to_facts) const {
    Operator op;
    op.name = operator_name(g);
    op.pre = to_facts(g.pre);
    op.cost = g.cost;  // in 0..kMaxActionCost (add_cost)
    // Group effects by condition; an unconditional add of p beats any delete of p (add wins).
    std::set<std::int32_t> unconditional_add;
    for (const GroundEffect& e : g.effects) {
      if (e.add && e.condition.empty()) unconditional_add.insert(e.atom);
    }
    std::map<std::vector<FactId>, ConditionalEffect> by_condition;
    // For complement facts: an atom added under one condition and deleted under another, both of
    // which may hold at once, has no conjunctive complement compilation. Refuse it.
    std::map<std::int32_t, std::vector<const Conjunction*>> cond_adds, cond_dels;
    for (const GroundEffect& e : g.effects) {
      if (e.never_fires) continue;
      if (value[e.atom] != Value::Fluent) continue;
      if (!e.add && unconditional_add.count(e.atom) != 0) continue;
      const std::vector<FactId> cond = to_facts(e.condition);
      ConditionalEffect& target = by_condition[cond];
      target.condition = cond;
      const FactId pos = positive_fact[e.atom];
      const FactId neg = negative_fact[e.atom];
      if (e.add) {
        if (pos >= 0) target.add.push_back(pos);
        if (neg >= 0) target.del.push_back(neg);
        if (neg >= 0 && !e.condition.empty()) cond_adds[e.atom].push_back(&e.condition);
      } else {
        if (pos >= 0) target.del.push_back(pos);
        if (neg >= 0) target.add.push_back(neg);
        if (neg >= 0) cond_dels[e.atom].push_back(&e.condition);
      }
    }
    // The first atom as a grounding from scratch numbers them (the same error from a variant).
    std::vector<std::int32_t> conflict_order;
    for (const auto& entry : cond_adds) conflict_order.push_back(entry.first);
    if (!rank_.empty()) {
      std::sort(conflict_order.begin(), conflict_order.end(),
                [&](std::int32_t a, std::int32_t b) { return rank_[a] < rank_[b]; });
    }
    for (const std::int32_t atom : conflict_order) {
      const std::vector<const Conjunction*>& adds = cond_adds.at(atom);
      auto dels = cond_dels.find(atom);
      if (dels == cond_dels.end()) continue;
      for (const Conjunction* a : adds) {
        for (const Conjunction* d : dels->second) {
          if (*a != *d && conjoin(*a, *d)) {
            throw GroundingError(where(schemas_[g.schema].loc) + "action (" + abbreviate(op.name) +
                                     ") may both add and delete " + abbreviate(atom_name(atom)) +
                                     " under different conditions; tabula cannot compile its "
                                     "negation (not supported)",
                                 true);
          }
        }
      }
    }
    bool has_effect = false;
    for (auto& entry : by_condition) {
      // Named, not a structured binding: clang before 16 cannot capture bindings in lambdas.
      const auto& cond = entry.first;
      auto& e = entry.second;
      auto normalize = [](std::vector<FactId>& v) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
      };
      normalize(e.add);
      normalize(e.del);
      // Within one condition, add wins over delete.
      std::erase_if(e.del, [&](FactId f) { return std::binary_search(e.add.begin(), e.add.end(), f); });
      if (e.add.empty() && e.del.empty()) continue;
      has_effect = true;
      if (cond.empty()) {
        op.add = e.add;
        op.del = e.del;
      } else {
        op.conditional.push_back(std::move(e));
      }
    }
    // A conditional delete of a fact the operator adds unconditionally is void (add wins).
    for (ConditionalEffect& e : op.conditional) {
      std::erase_if(e.del, [&](FactId f) { return std::binary_search(op.add.begin(), op.add.end(), f); });
    }
    if (!has_effect) return std::nullopt;  // changes nothing the task cares about
    return op;
  }

  const pddl::Domain& domain_;
  const pddl::Problem* problem_;  ///< the problem explored, or the variant being built
  GroundingOptions options_;
  std::uint64_t ticks_ = 0;       ///< elementary steps so far (see tick())
  std::uint64_t used_bytes_ = 0;  ///< grounder data charged so far (see charge())

  std::vector<std::string> objects_;
  std::vector<std::string> object_types_;
  pddl::NameTable<std::int32_t> object_index_;
  std::map<std::string, int> type_index_;
  std::vector<std::vector<std::int32_t>> type_objects_;  ///< type → objects (with subtypes)

  std::vector<std::string> predicates_;
  pddl::NameTable<int> predicate_index_;
  std::vector<bool> fluent_;
  std::vector<bool> added_;  ///< some action adds it (or it is derived)
  /// Fluent, added by no action, and not among varying_: an atom of it not in :init is false
  /// throughout (decided_value).
  std::vector<bool> delete_only_;
  /// decided_value folded an atom of it by its absence from :init: a variant must have the
  /// same initial atoms of it (explores_as).
  std::vector<bool> folded_by_init_;
  /// Predicates whose initial atoms the problems of a ReusableGrounder series differ in: never
  /// folded, so that such variants keep the exploration.
  std::set<std::string> varying_;
  /// Per predicate: its stratum when derived (derived.hpp), kBasicPredicate, or kAuxiliaryStratum.
  std::vector<int> predicate_stratum_;
  std::map<std::pair<const CompiledCondition*, bool>, AuxiliarySite> auxiliary_sites_;
  std::unordered_map<std::int32_t, int> auxiliary_layer_;  ///< layer of each auxiliary atom
  /// Top-level conditions whose DNF passed the limit once: grounded with auxiliaries since.
  std::unordered_set<const CompiledCondition*> overflowed_;
  bool with_auxiliaries_ = false;  ///< see ground_bounded

  std::map<std::string, int> function_names_;
  std::vector<std::string> function_list_;
  std::map<std::string, std::map<std::vector<std::int32_t>, std::int64_t>> function_values_;

  std::vector<CompiledSchema> schemas_;

  std::vector<std::int32_t> key_;  ///< scratch key for atom look-ups
  PackedAtomIndex packed_atom_index_;  ///< atoms whose keys pack (pack_key)
  std::unordered_map<std::vector<std::int32_t>, std::int32_t, KeyHash> atom_index_;  ///< the others
  std::vector<std::vector<std::int32_t>> atoms_;
  /// Per schema, its deferred deletes (deferred_deletes_of), once asked for.
  std::vector<std::optional<std::vector<DeferredDelete>>> deferred_deletes_;
  std::vector<std::vector<bool>> type_members_;  ///< type → object → of that type
  std::vector<std::vector<std::int32_t>> static_atoms_;  ///< static predicate → initial atoms
  /// Per schema with a generator, its bindings (generated_bindings), made once per exploration.
  std::vector<std::optional<std::vector<std::vector<std::int32_t>>>> generated_;
  std::vector<std::int32_t> deferred_binding_;   ///< match_deferred_delete's quantified objects
  std::vector<bool> in_init_;
  std::vector<bool> reached_;

  std::vector<GroundOperator> operators_;
  std::unordered_set<std::vector<std::int32_t>, KeyHash> instantiated_;
  std::unordered_set<std::vector<std::int32_t>, KeyHash> completed_bindings_;
  /// Ground bodies of rule bindings not completed yet (see instantiate).
  std::unordered_map<std::vector<std::int32_t>, Dnf, KeyHash> pending_rule_bodies_;

  // -- kept for variants (ReusableGrounder; explore_problem(true)) --
  bool keep_ = false;
  bool logging_ = false;                        ///< intern_key records first uses (log_use)
  std::vector<std::int32_t> use_log_;           ///< atoms in the order of their first use
  std::vector<bool> logged_;                    ///< atom → in use_log_
  std::vector<std::int32_t> exploration_order_;  ///< the use log of exploration
  std::vector<GroundOperator> explored_operators_;  ///< as explored (build_task simplifies them)
  std::uint64_t explored_bytes_ = 0;            ///< charged when exploration ended
  std::vector<bool> explored_init_;             ///< atom → in the explored problem's :init
  std::vector<std::int32_t> init_order_;        ///< a variant's :init atoms, first occurrences
  std::vector<bool> read_positively_;           ///< predicate → in a positive condition literal
  std::vector<std::int32_t> rank_;  ///< atom → its place in intern_order (empty: its id)
  const pddl::Problem* explored_problem_ = nullptr;  ///< the problem explore_problem(true) read
};

/// A stopped grounding may hold millions of small heap blocks, whose freeing takes a good part
/// of a second: more than the slack the limits promise. A detached thread frees them (it
/// touches nothing but the grounder's own containers) while the caller reports the limit.
void free_detached(std::unique_ptr<Grounder> grounder) {
  try {
    std::thread([doomed = std::move(grounder)]() mutable { doomed.reset(); }).detach();
  } catch (const std::system_error&) {
    grounder.reset();  // no thread to be had: free them here
  }
}

}  // namespace

Task ground(const pddl::Domain& domain, const pddl::Problem& problem,
            const GroundingOptions& options) {
  auto grounder = std::make_unique<Grounder>(domain, problem, options);
  try {
    return grounder->run();
  } catch (const GroundingLimitExceeded&) {
    free_detached(std::move(grounder));
    throw;
  }
}

struct ReusableGrounder::Kept {
  pddl::Problem problem;  ///< the problem explored (the grounder reads it)
  std::unique_ptr<Grounder> grounder;
};

ReusableGrounder::ReusableGrounder(const pddl::Domain& domain,
                                   std::vector<std::string> varying_predicates)
    : domain_(domain), varying_predicates_(std::move(varying_predicates)) {}
ReusableGrounder::~ReusableGrounder() = default;
ReusableGrounder::ReusableGrounder(ReusableGrounder&&) noexcept = default;

Task ReusableGrounder::ground(const pddl::Problem& problem, const GroundingOptions& options) {
  reused_ = kept_ != nullptr && kept_->grounder->explores_as(problem);
  if (reused_) return kept_->grounder->build_variant(problem, options);
  kept_.reset();
  auto kept = std::make_unique<Kept>();
  kept->problem = problem;
  kept->grounder = std::make_unique<Grounder>(domain_, kept->problem, options);
  kept->grounder->set_varying(varying_predicates_);
  try {
    kept->grounder->explore_problem(true);
  } catch (const GroundingLimitExceeded&) {
    free_detached(std::move(kept->grounder));
    throw;
  }
  // Kept even when building fails (a limit, an unsupported effect): the exploration is sound,
  // and build_variant starts again from the explored operators.
  kept_ = std::move(kept);
  return kept_->grounder->build_explored();
}

}  // namespace tabula::planner

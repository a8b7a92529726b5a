// tabula::pddl — the abstract syntax of the PDDL subset tabula reads and writes.
//
// The AST is what the parser produces, what the writer prints, and what the plan validator and
// the grounder read. It is plain data: no behaviour beyond small helpers.
//
// Conventions
// - Every identifier is stored lower-case (PDDL is case-insensitive); variables keep their '?'.
// - Equality is an Atom whose predicate is "=".
// - Types: every declared type has a parent; roots have parent "object". "object" itself is
//   implicit and never listed. Untyped names have type "object".
// - Costs are integers (as in the IPC and Fast Downward): `(increase (total-cost) N)` or
//   `(increase (total-cost) (f args...))` with f a static function given in the problem's :init.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tabula::pddl {

/// The name of the file a construct comes from, cheap to copy: every location of a parse shares
/// one immutable copy of it. Names are interned: each distinct name is kept once for the life of
/// the process (a program reads few distinct files), so copying a location copies a pointer.
/// Reads like a const std::string (str(), empty(), comparison and + with strings).
class FileName {
 public:
  FileName() = default;  ///< ""
  // Implicit, so that a location is written {file, line, column} with a std::string file.
  FileName(const std::string& name);  // NOLINT(google-explicit-constructor)
  FileName(std::string_view name);    // NOLINT(google-explicit-constructor)
  FileName(const char* name);         // NOLINT(google-explicit-constructor)

  const std::string& str() const { return name_ != nullptr ? *name_ : empty_name(); }
  operator const std::string&() const { return str(); }  // NOLINT(google-explicit-constructor)
  bool empty() const { return name_ == nullptr || name_->empty(); }

  friend bool operator==(const FileName& a, const FileName& b) { return a.str() == b.str(); }
  friend bool operator==(const FileName& a, std::string_view b) { return a.str() == b; }
  friend bool operator==(const FileName& a, const std::string& b) { return a.str() == b; }
  friend bool operator==(const FileName& a, const char* b) { return a.str() == b; }
  friend std::string operator+(const FileName& a, std::string_view b) {
    return a.str() + std::string(b);
  }
  friend std::string operator+(std::string_view a, const FileName& b) {
    return std::string(a) + b.str();
  }
  friend std::ostream& operator<<(std::ostream& out, const FileName& name);

 private:
  static const std::string& empty_name();
  const std::string* name_ = nullptr;  ///< the interned name; null for ""
};

/// Where a construct starts in its file (1-based line and column).
struct SourceLocation {
  FileName file;
  int line = 0;
  int column = 0;
};

/// A name with its type: a variable ("?x") or an object/constant ("o1").
struct TypedName {
  std::string name;
  std::string type = "object";
  SourceLocation loc;
};

struct TypeDecl {
  std::string name;
  std::string parent = "object";
  SourceLocation loc;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation loc;
};

struct FunctionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation loc;
};

/// A predicate (or function, or "=") applied to terms; a term is a variable ("?x") or a name.
struct Atom {
  std::string predicate;
  std::vector<std::string> args;
  SourceLocation loc;
};

inline bool is_variable(const std::string& term) { return !term.empty() && term[0] == '?'; }

/// A goal description (precondition, effect condition, goal).
struct Condition {
  enum class Kind { True, Atom, Not, And, Or, Imply, Exists, Forall };
  Kind kind = Kind::True;
  Atom atom;                         ///< Kind::Atom
  std::vector<Condition> children;   ///< Not: 1; And, Or: any; Imply: 2 (if, then); Exists, Forall: 1 (body)
  std::vector<TypedName> variables;  ///< Exists, Forall
  SourceLocation loc;
};

/// The amount of an `increase (total-cost)` effect: a constant or a static function term.
struct CostExpression {
  enum class Kind { Constant, Function };
  Kind kind = Kind::Constant;
  std::int64_t value = 0;  ///< Kind::Constant
  Atom function;           ///< Kind::Function: predicate = function name, args = terms
  SourceLocation loc;
};

/// A T held out of line, for a part only some kinds of a node have: an empty box costs a pointer
/// and reads as a default T; the first write through a non-const box makes its T. Copies copy
/// the T (value semantics, as if it were a plain member). Read through `*box` or `box->`.
template <typename T>
class OutOfLine {
 public:
  OutOfLine() = default;
  OutOfLine(const OutOfLine& other)
      : value_(other.value_ != nullptr ? std::make_unique<T>(*other.value_) : nullptr) {}
  OutOfLine(OutOfLine&&) noexcept = default;
  OutOfLine& operator=(const OutOfLine& other) {
    if (this != &other) {
      value_ = other.value_ != nullptr ? std::make_unique<T>(*other.value_) : nullptr;
    }
    return *this;
  }
  OutOfLine& operator=(OutOfLine&&) noexcept = default;
  ~OutOfLine() = default;
  /// Replaces the held T (making one when the box is empty).
  OutOfLine& operator=(T value) {
    get() = std::move(value);
    return *this;
  }

  const T& operator*() const { return value_ != nullptr ? *value_ : empty_value(); }
  const T* operator->() const { return &**this; }
  T& operator*() { return get(); }
  T* operator->() { return &get(); }

 private:
  T& get() {
    if (value_ == nullptr) value_ = std::make_unique<T>();
    return *value_;
  }
  static const T& empty_value() {
    static const T kEmpty{};
    return kEmpty;
  }
  std::unique_ptr<T> value_;
};

struct Effect {
  enum class Kind { And, Add, Delete, Forall, When, IncreaseCost };
  Kind kind = Kind::And;
  Atom atom;                         ///< Add, Delete
  std::vector<Effect> children;      ///< And: any; Forall, When: 1 (body)
  std::vector<TypedName> variables;  ///< Forall
  // Out of line: a grounded domain has tens of thousands of Add/Delete effects, which need
  // neither (inline, they made an effect 392 bytes instead of 160).
  OutOfLine<Condition> condition;    ///< When
  OutOfLine<CostExpression> cost;    ///< IncreaseCost
  SourceLocation loc;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  Condition precondition;  ///< Kind::True when absent
  Effect effect;           ///< Kind::And with no children when absent
  SourceLocation loc;
};

/// `(:derived (p ?x - t ...) CONDITION)`: p(x...) holds in a state exactly when some rule for p
/// makes it hold (the least fixpoint, stratum by stratum: a derived predicate negated in a body is
/// complete before the rules that negate it are applied). `head.predicate` is a declared
/// predicate, `head.args` are the parameters' names; `parameters` types them. Derived predicates
/// appear in no effect and in no :init.
struct DerivedRule {
  Atom head;
  std::vector<TypedName> parameters;
  Condition body;
  SourceLocation loc;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  ///< as written, e.g. ":typing"
  std::vector<TypeDecl> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;  ///< includes total-cost when declared
  std::vector<Action> actions;
  std::vector<DerivedRule> derived;  ///< in file order (several rules may share a predicate)
  std::string file;  ///< the file it was read from ("" for text)
};

/// `(= (f args...) value)` in a problem's :init.
struct FunctionValue {
  Atom term;  ///< predicate = function name, args = object names
  std::int64_t value = 0;
  SourceLocation loc;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;                    ///< ground atoms (no "=" atoms)
  std::vector<FunctionValue> function_values;
  Condition goal;
  bool metric_minimize_total_cost = false;   ///< `(:metric minimize (total-cost))` present
  std::string file;
};

}  // namespace tabula::pddl

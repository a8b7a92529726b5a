#include "tabula/pddl/parser.hpp"

#include "tabula/common/input_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "tabula/pddl/derived.hpp"
#include "tabula/pddl/lexer.hpp"
#include "tabula/pddl/name_table.hpp"

namespace tabula::pddl {

namespace {
std::string format_error(const SourceLocation& loc, const std::string& message) {
  if (loc.line <= 0) return loc.file + ": " + message;  // no position: the file as a whole
  return loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": " +
         message;
}
}  // namespace

ParseError::ParseError(SourceLocation loc, const std::string& message, Kind kind)
    : std::runtime_error(format_error(loc, message)),
      loc_(std::move(loc)),
      message_(message),
      kind_(kind) {}

ParseLimitExceeded::ParseLimitExceeded(Limit limit, const std::string& file)
    : std::runtime_error(std::string(limit == Limit::Time ? "out of time" : "out of memory") +
                         " while parsing " + file),
      limit_(limit),
      file_(file) {}

namespace {

using detail::AtomKind;
using detail::Node;

/// How many atoms the parser builds between two looks at the clock: an atom takes well under a
/// microsecond, so the deadline is overrun by under a millisecond.
constexpr int kAtomsPerLimitCheck = 512;

const std::string kObjectType = "object";
const std::string kNumberType = "number";
const std::string kTotalCost = "total-cost";

const std::string kNumericError =
    "numeric fluents are not supported (only (increase (total-cost) ...))";
const std::string kCostValueError = "action costs must be non-negative integers";
const std::string kMetricError = "only the metric (minimize (total-cost)) is supported";

/// Requirement flags tabula plans with.
// clang-format off
constexpr std::array<std::string_view, 12> kSupportedRequirements = {
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":adl", ":action-costs", ":derived-predicates"};
/// Other PDDL flags: accepted as declarations; the constructs they enable are rejected where used.
constexpr std::array<std::string_view, 9> kDeclaredOnlyRequirements = {
    ":fluents", ":numeric-fluents", ":durative-actions",
    ":timed-initial-literals", ":preferences", ":constraints", ":object-fluents",
    ":duration-inequalities", ":continuous-effects"};
// clang-format on

bool is_known_requirement(std::string_view flag) {
  for (std::string_view f : kSupportedRequirements) {
    if (flag == f) return true;
  }
  for (std::string_view f : kDeclaredOnlyRequirements) {
    if (flag == f) return true;
  }
  return false;
}

/// A short description of a node for "expected X, got Y" messages.
std::string describe(const Node& node) {
  if (node.is_list) return node.items.empty() ? "()" : "a list";
  return "'" + detail::abbreviate(node.text) + "'";
}

/// A name or token for an error message, cut to the quoted length (see detail::abbreviate).
std::string q(std::string_view name) { return detail::abbreviate(name); }

std::string plural(std::size_t count, const std::string& word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
}

/// Hashes strings and string views alike, so that the tables below are looked up with a token's
/// text (a view into the text read) without making a std::string of it. FNV-1a: names are a few
/// bytes long, where it is cheaper than std::hash's general-purpose byte hash.
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view name) const {
    constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
    constexpr std::uint64_t kPrime = 1099511628211ULL;
    std::uint64_t hash = kOffsetBasis;
    for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * kPrime;
    return static_cast<std::size_t>(hash);
  }
};
using NameSet = std::unordered_set<std::string, NameHash, std::equal_to<>>;
template <typename Value>
using NameMap = std::unordered_map<std::string, Value, NameHash, std::equal_to<>>;

/// The words that open a condition or an effect (anything else there is a predicate).
enum class HeadWord {
  Other, And, Or, Not, Imply, Exists, Forall, Preference, When, Increase, OtherNumeric
};

/// Which keyword `word` is: a switch on its length and at most three comparisons, since the
/// parser asks this of every atom's head.
HeadWord head_word(std::string_view word) {
  using detail::same_text;
  switch (word.size()) {
    case 2: return same_text(word, "or") ? HeadWord::Or : HeadWord::Other;
    case 3:
      if (same_text(word, "and")) return HeadWord::And;
      return same_text(word, "not") ? HeadWord::Not : HeadWord::Other;
    case 4: return same_text(word, "when") ? HeadWord::When : HeadWord::Other;
    case 5: return same_text(word, "imply") ? HeadWord::Imply : HeadWord::Other;
    case 6:
      if (same_text(word, "exists")) return HeadWord::Exists;
      if (same_text(word, "forall")) return HeadWord::Forall;
      return same_text(word, "assign") ? HeadWord::OtherNumeric : HeadWord::Other;
    case 8:
      if (same_text(word, "increase")) return HeadWord::Increase;
      return same_text(word, "decrease") || same_text(word, "scale-up") ? HeadWord::OtherNumeric
                                                                          : HeadWord::Other;
    case 10:
      if (same_text(word, "preference")) return HeadWord::Preference;
      return same_text(word, "scale-down") ? HeadWord::OtherNumeric : HeadWord::Other;
    default: return HeadWord::Other;
  }
}

/// What a name in an argument position may refer to.
enum class NameKind { Variable, Object, Type };

/// The names a condition or effect may use: declared in the domain (and, for a problem, its
/// objects), plus the variables bound by the enclosing action and quantifiers.
struct Symbols {
  NameSet types;  ///< declared types plus "object"
  NameMap<std::string> type_parent;  ///< declared type -> its parent
  NameTable<std::size_t> predicate_arity;
  NameTable<std::size_t> function_arity;
  NameTable<bool> objects;  ///< constants (domain) or constants + objects (problem)
  const char* object_word = "constant";     ///< "constant" in a domain, "object" in a problem
};

class Parser {
 public:
  Parser(const std::string& file, const ParseOptions& options)
      : file_(file), file_name_(file), options_(options) {}

 protected:
  SourceLocation loc(const Node& node) const {
    return SourceLocation{file_name_, node.line, node.column};
  }

  [[noreturn]] void fail(const Node& node, const std::string& message) const {
    throw ParseError(loc(node), message);
  }

  /// Valid PDDL that tabula cannot plan with (the CLI's exit 32).
  [[noreturn]] void unsupported(const Node& node, const std::string& message) const {
    throw ParseError(loc(node), message, ParseError::Kind::Unsupported);
  }

  // `what` is a view: the message is built only on failure (these run for every atom).
  const Node& expect_list(const Node& node, std::string_view what) const {
    if (!node.is_list) fail(node, "expected " + std::string(what) + ", got " + describe(node));
    return node;
  }

  std::string_view expect_name(const Node& node, std::string_view what) const {
    if (!node.is_atom(AtomKind::Name)) {
      fail(node, "expected " + std::string(what) + ", got " + describe(node));
    }
    return node.text;
  }

  /// `(define (KIND NAME) ...)`: returns NAME and checks the header.
  std::string parse_define_header(const Node& root, const std::string& kind) const {
    const std::string shape = "(define (" + kind + " NAME) ...)";
    if (root.items.empty() || !root.items[0].is_name("define")) fail(root, "expected " + shape);
    if (root.items.size() < 2 || !root.items[1].is_list) fail(root, "expected " + shape);
    const Node& header = root.items[1];
    if (header.items.size() != 2 || !header.items[0].is_name(kind)) {
      fail(header, "expected (" + kind + " NAME)");
    }
    return std::string(expect_name(header.items[1], kind + " name"));
  }

  /// A section `(:keyword ...)` of a define; returns the keyword.
  std::string section_keyword(const Node& section) const {
    if (!section.is_list || section.items.empty() || !section.items[0].is_atom(AtomKind::Keyword)) {
      fail(section, "expected a section (:keyword ...), got " + describe(section));
    }
    return std::string(section.items[0].text);
  }

  std::vector<std::string> parse_requirements(const Node& section) const {
    std::vector<std::string> flags;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const Node& item = section.items[i];
      if (!item.is_atom(AtomKind::Keyword)) {
        fail(item, "expected a requirement flag, got " + describe(item));
      }
      if (!is_known_requirement(item.text)) fail(item, "unknown requirement " + q(item.text));
      flags.emplace_back(item.text);
    }
    return flags;
  }

  /// One entry of a typed list, with where its type was written (for "undeclared type").
  struct TypedEntry {
    TypedName name;
    SourceLocation type_loc;
  };

  /// How `(either t1 t2 ...)` is read as a type. In a predicate's or function's declaration the
  /// types only say what may be written there (nothing is grounded over them, as in Fast
  /// Downward, which reads IPC's storage: `(in ?x - (either storearea crate) ?p - place)`): the
  /// types' nearest common ancestor accepts every argument they accept. Where variables range
  /// over objects (parameters, quantifiers) or objects are declared, a union type is unsupported.
  enum class Either { Refused, CommonAncestor };

  /// The most specific type that every one of `types` is (a subtype of), "object" at worst.
  static std::string common_ancestor(const std::vector<std::string>& types,
                                     const Symbols& symbols) {
    const auto parent_of = [&](const std::string& type) -> const std::string& {
      const auto it = symbols.type_parent.find(type);
      return it == symbols.type_parent.end() ? kObjectType : it->second;
    };
    std::vector<std::string> chain;  // types[0] and its ancestors, most specific first
    for (std::string t = types[0]; t != kObjectType; t = parent_of(t)) chain.push_back(t);
    chain.push_back(kObjectType);
    for (std::size_t i = 1; i < types.size(); ++i) {
      std::unordered_set<std::string> ancestors;
      for (std::string t = types[i]; t != kObjectType; t = parent_of(t)) ancestors.insert(t);
      std::size_t keep = 0;  // the first of chain that is an ancestor of types[i] (or object)
      while (chain[keep] != kObjectType && ancestors.count(chain[keep]) == 0) ++keep;
      chain.erase(chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(keep));
    }
    return chain.front();
  }

  /// `a b - t c - u d`: names of `kind`, each with its type ("object" when untyped). Types are
  /// checked against `symbols` unless it is null (the :types section checks its own).
  std::vector<TypedEntry> parse_typed_list(const detail::NodeList& items, std::size_t begin,
                                           NameKind kind, const Symbols* symbols,
                                           Either either = Either::Refused) const {
    std::vector<TypedEntry> entries;
    std::size_t untyped_begin = 0;  // first entry still waiting for its type
    for (std::size_t i = begin; i < items.size(); ++i) {
      const Node& item = items[i];
      if (item.is_symbol("-")) {
        if (entries.size() == untyped_begin) fail(item, "expected a name before '-'");
        if (i + 1 >= items.size()) fail(item, "expected a type after '-'");
        const Node& type_node = items[++i];
        std::string type;
        if (type_node.is_list && !type_node.items.empty() && type_node.items[0].is_name("either")) {
          if (either == Either::Refused || symbols == nullptr) {
            unsupported(type_node, "either types are not supported outside predicate and "
                                   "function declarations");
          }
          if (type_node.items.size() < 2) fail(type_node, "expected (either TYPE ...)");
          std::vector<std::string> members;
          for (std::size_t m = 1; m < type_node.items.size(); ++m) {
            const Node& member = type_node.items[m];
            members.emplace_back(expect_name(member, "a type"));
            if (symbols->types.count(members.back()) == 0) {
              fail(member, "undeclared type " + q(members.back()));
            }
          }
          type = common_ancestor(members, *symbols);
        } else {
          type = std::string(expect_name(type_node, "a type"));
          if (symbols != nullptr && symbols->types.count(type) == 0) {
            fail(type_node, "undeclared type " + q(type));
          }
        }
        for (std::size_t k = untyped_begin; k < entries.size(); ++k) {
          entries[k].name.type = type;
          entries[k].type_loc = loc(type_node);
        }
        untyped_begin = entries.size();
        continue;
      }
      if (kind == NameKind::Variable) {
        if (!item.is_atom(AtomKind::Variable)) {
          fail(item, "expected a variable, got " + describe(item));
        }
      } else {
        expect_name(item, kind == NameKind::Type ? "a type name" : "an object name");
      }
      TypedEntry entry;
      entry.name.name = item.text;
      entry.name.type = kObjectType;
      entry.name.loc = loc(item);
      entry.type_loc = loc(item);
      entries.push_back(std::move(entry));
    }
    return entries;
  }

  /// Whether a variable may be named twice in one list: in a predicate's or function's
  /// declaration the names are placeholders (`(in ?obj ?obj)` as in IPC's logistics00, which
  /// Fast Downward reads); where they bind (parameters, quantifiers) a repeat is an error.
  enum class Repeats { Allowed, Refused };

  std::vector<TypedName> parse_variables(const detail::NodeList& items, std::size_t begin,
                                         const Symbols& symbols,
                                         Repeats repeats = Repeats::Refused,
                                         Either either = Either::Refused) const {
    std::vector<TypedName> variables;
    std::vector<TypedEntry> entries =
        parse_typed_list(items, begin, NameKind::Variable, &symbols, either);
    variables.reserve(entries.size());
    // Repeats: lists are short, where comparing with the earlier names is cheaper than a set;
    // a long list (rare) gets one.
    constexpr std::size_t kLongList = 16;
    std::unordered_set<std::string_view> seen;  // views of variables' names (reserved: stable)
    for (TypedEntry& entry : entries) {
      variables.push_back(std::move(entry.name));
      if (repeats == Repeats::Allowed) continue;
      const TypedName& variable = variables.back();
      bool repeated = false;
      if (entries.size() <= kLongList) {
        for (std::size_t k = 0; k + 1 < variables.size() && !repeated; ++k) {
          repeated = variables[k].name == variable.name;
        }
      } else {
        repeated = !seen.insert(variable.name).second;
      }
      if (repeated) throw ParseError(variable.loc, "duplicate variable " + q(variable.name));
    }
    return variables;
  }

  /// Parses a non-negative integer written as a number token ("5", "5.0").
  std::int64_t parse_cost_value(const Node& node) const {
    // The message is built only on a refusal (this runs for every action's cost).
    const auto refuse = [&] { unsupported(node, kCostValueError + ", got " + describe(node)); };
    if (!node.is_atom(AtomKind::Number)) refuse();
    const std::string_view text = node.text;
    if (text[0] == '-') refuse();
    const std::size_t dot = text.find('.');
    if (dot != std::string::npos && text.find_first_not_of('0', dot + 1) != std::string::npos) {
      refuse();
    }
    const std::size_t digits = dot == std::string::npos ? text.size() : dot;
    std::int64_t value = 0;
    constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
    constexpr int kBase = 10;
    for (std::size_t i = 0; i < digits; ++i) {
      const int digit = text[i] - '0';
      if (value > (kMax - digit) / kBase) {
        unsupported(node, "cost " + q(text) + " is beyond the 64-bit integer range (9.2e18)");
      }
      value = value * kBase + digit;
    }
    return value;
  }

  // ---- conditions and effects --------------------------------------------------------------

  void bind(const std::vector<TypedName>& variables) {
    for (const TypedName& v : variables) ++bound_[v.name];
  }
  void unbind(const std::vector<TypedName>& variables) {
    for (const TypedName& v : variables) {
      auto it = bound_.find(v.name);
      if (--it->second == 0) bound_.erase(it);
    }
  }

  /// A term of an atom: a bound variable or a declared constant/object.
  std::string_view parse_term(const Node& node) const {
    if (node.is_atom(AtomKind::Name)) {  // first: every term of a grounded domain is a name
      if (symbols_->objects.find(node.text) == nullptr) {
        fail(node, std::string("undeclared ") + symbols_->object_word + " " + q(node.text));
      }
      return node.text;
    }
    if (node.is_atom(AtomKind::Variable)) {
      if (bound_.count(node.text) == 0) fail(node, "unbound variable " + q(node.text));
      return node.text;
    }
    fail(node, "expected a variable or an object name, got " + describe(node));
  }

  std::vector<std::string> parse_terms(const Node& list, std::size_t begin) const {
    std::vector<std::string> args;
    args.reserve(list.items.size() - std::min(begin, list.items.size()));
    for (std::size_t i = begin; i < list.items.size(); ++i) {
      args.emplace_back(parse_term(list.items[i]));
    }
    return args;
  }

  /// `(p t1 ... tn)` with p a declared predicate of arity n.
  Atom parse_predicate_atom(const Node& list) const {
    const Node& head = list.items[0];
    tick();
    const std::string_view name = expect_name(head, "a predicate");
    const std::size_t* const arity = symbols_->predicate_arity.find(name);
    if (arity == nullptr) fail(head, "undeclared predicate " + q(name));
    const std::size_t got = list.items.size() - 1;
    if (got != *arity) {
      fail(list, "predicate " + q(name) + " expects " + plural(*arity, "argument") + ", got " +
                     std::to_string(got));
    }
    Atom atom;
    atom.predicate = name;
    atom.args = parse_terms(list, 1);
    atom.loc = loc(list);
    return atom;
  }

  /// `(f t1 ... tn)` with f a declared function of arity n (a cost function).
  Atom parse_function_term(const Node& list) const {
    const Node& head = list.items[0];
    const std::string_view name = expect_name(head, "a function");
    const std::size_t* const arity = symbols_->function_arity.find(name);
    if (arity == nullptr) fail(head, "undeclared function " + q(name));
    const std::size_t got = list.items.size() - 1;
    if (got != *arity) {
      fail(list, "function " + q(name) + " expects " + plural(*arity, "argument") + ", got " +
                     std::to_string(got));
    }
    Atom term;
    term.predicate = name;
    term.args = parse_terms(list, 1);
    term.loc = loc(list);
    return term;
  }

  void expect_arguments(const Node& list, std::size_t count) const {
    const std::size_t got = list.items.size() - 1;
    if (got != count) {
      fail(list, q(list.items[0].text) + " expects " + plural(count, "argument") + ", got " +
                     std::to_string(got));
    }
  }

  Condition parse_condition(const Node& node) {
    Condition condition;
    parse_condition(node, condition);
    return condition;
  }

  /// Parses into `condition`, a default-constructed one (a new element of its parent's children,
  /// so that no condition is built apart and moved there).
  void parse_condition(const Node& node, Condition& condition) {
    if (!node.is_list) fail(node, "expected a condition, got " + describe(node));
    condition.loc = loc(node);
    strict_no_empty(node, "condition");
    if (node.items.empty()) return;  // () is the empty conjunction: true
    const Node& head = node.items[0];
    if (head.is_atom(AtomKind::Name)) {
      const HeadWord word = head_word(head.text);
      if (word == HeadWord::And || word == HeadWord::Or) {
        if (word == HeadWord::And && node.items.size() == 1) return;  // (and) is true
        condition.kind = word == HeadWord::And ? Condition::Kind::And : Condition::Kind::Or;
        condition.children.reserve(node.items.size() - 1);
        for (std::size_t i = 1; i < node.items.size(); ++i) {
          parse_condition(node.items[i], condition.children.emplace_back());
        }
        return;
      }
      if (word == HeadWord::Not) {
        expect_arguments(node, 1);
        condition.kind = Condition::Kind::Not;
        parse_condition(node.items[1], condition.children.emplace_back());
        return;
      }
      if (word == HeadWord::Imply) {
        expect_arguments(node, 2);
        condition.kind = Condition::Kind::Imply;
        parse_condition(node.items[1], condition.children.emplace_back());
        parse_condition(node.items[2], condition.children.emplace_back());
        return;
      }
      if (word == HeadWord::Exists || word == HeadWord::Forall) {
        expect_arguments(node, 2);
        condition.kind =
            word == HeadWord::Exists ? Condition::Kind::Exists : Condition::Kind::Forall;
        const Node& list = expect_list(node.items[1], "a variable list");
        condition.variables = parse_variables(list.items, 0, *symbols_);
        bind(condition.variables);
        parse_condition(node.items[2], condition.children.emplace_back());
        unbind(condition.variables);
        return;
      }
      if (word == HeadWord::Preference) unsupported(node, "preferences are not supported");
      condition.kind = Condition::Kind::Atom;
      condition.atom = parse_predicate_atom(node);
      return;
    }
    if (head.is_symbol("=")) {
      for (std::size_t i = 1; i < node.items.size(); ++i) {
        const Node& arg = node.items[i];
        if (arg.is_list || arg.is_atom(AtomKind::Number)) unsupported(node, kNumericError);
      }
      expect_arguments(node, 2);
      condition.kind = Condition::Kind::Atom;
      condition.atom.predicate = "=";
      condition.atom.args = parse_terms(node, 1);
      condition.atom.loc = loc(node);
      return;
    }
    if (head.is_symbol("<") || head.is_symbol(">") || head.is_symbol("<=") ||
        head.is_symbol(">=")) {
      unsupported(node, kNumericError);
    }
    fail(head, "expected a condition, got " + describe(head));
  }

  /// State of the effect being parsed: whether a cost effect was seen already.
  struct EffectContext {
    bool has_cost = false;
  };

  Effect parse_effect(const Node& node, EffectContext& context, bool conditional) {
    Effect effect;
    parse_effect(node, context, conditional, effect);
    return effect;
  }

  /// Parses into `effect`, a default-constructed one (as parse_condition does).
  void parse_effect(const Node& node, EffectContext& context, bool conditional, Effect& effect) {
    if (!node.is_list) fail(node, "expected an effect, got " + describe(node));
    effect.loc = loc(node);
    strict_no_empty(node, "effect");
    if (node.items.empty()) return;  // () is the empty conjunction
    const Node& head = node.items[0];
    if (head.is_atom(AtomKind::Name)) {
      const HeadWord word = head_word(head.text);
      if (word == HeadWord::And) {
        effect.children.reserve(node.items.size() - 1);
        for (std::size_t i = 1; i < node.items.size(); ++i) {
          if (options_.strict) {  // the message is built only when it may be needed
            strict_check(!has_head(node.items[i], "and"), node.items[i],
                         "an effect conjunction (and ...) inside an effect conjunction");
          }
          parse_effect(node.items[i], context, conditional, effect.children.emplace_back());
        }
        return;
      }
      if (word == HeadWord::Not) {
        expect_arguments(node, 1);
        const Node& inner = node.items[1];
        if (!inner.is_list || inner.items.empty()) {
          fail(inner, "expected an atom, got " + describe(inner));
        }
        if (inner.items[0].is_symbol("=")) fail(inner, "equality cannot be an effect");
        if (!inner.items[0].is_atom(AtomKind::Name) || is_effect_keyword(inner.items[0].text)) {
          fail(inner, "expected an atom after not");
        }
        effect.kind = Effect::Kind::Delete;
        effect.atom = parse_predicate_atom(inner);
        return;
      }
      if (word == HeadWord::Forall) {
        expect_arguments(node, 2);
        effect.kind = Effect::Kind::Forall;
        const Node& list = expect_list(node.items[1], "a variable list");
        effect.variables = parse_variables(list.items, 0, *symbols_);
        bind(effect.variables);
        parse_effect(node.items[2], context, true, effect.children.emplace_back());
        unbind(effect.variables);
        return;
      }
      if (word == HeadWord::When) {
        expect_arguments(node, 2);
        effect.kind = Effect::Kind::When;
        parse_condition(node.items[1], *effect.condition);
        strict_cond_effect(node.items[2]);
        parse_effect(node.items[2], context, true, effect.children.emplace_back());
        return;
      }
      if (word == HeadWord::Increase) {
        effect.kind = Effect::Kind::IncreaseCost;
        effect.cost = parse_cost_effect(node, context, conditional);
        return;
      }
      if (word == HeadWord::OtherNumeric) unsupported(node, kNumericError);
      effect.kind = Effect::Kind::Add;
      effect.atom = parse_predicate_atom(node);
      return;
    }
    if (head.is_symbol("=")) fail(node, "equality cannot be an effect");
    fail(head, "expected an effect, got " + describe(head));
  }

  static bool has_head(const Node& node, std::string_view word) {
    return node.is_list && !node.items.empty() && node.items[0].is_name(word);
  }

  /// Strict mode: a when's inner effect is `(and p-effect*)` or one p-effect (a literal or a cost
  /// increase): no forall, when or nested and.
  void strict_cond_effect(const Node& node) const {
    const auto check_primitive = [this](const Node& n) {
      for (std::string_view word : {"and", "forall", "when"}) {
        strict_check(!has_head(n, word), n,
                     "(" + std::string(word) + " ...) inside the effect of a when");
      }
    };
    if (has_head(node, "and")) {
      for (std::size_t i = 1; i < node.items.size(); ++i) check_primitive(node.items[i]);
    } else {
      check_primitive(node);
    }
  }

  static bool is_effect_keyword(std::string_view word) {
    const HeadWord head = head_word(word);
    return head == HeadWord::And || head == HeadWord::Not || head == HeadWord::Forall ||
           head == HeadWord::When || head == HeadWord::Increase || head == HeadWord::OtherNumeric;
  }

  /// `(increase (total-cost) N)` or `(increase (total-cost) (f args...))`.
  CostExpression parse_cost_effect(const Node& node, EffectContext& context, bool conditional) {
    if (node.items.size() != 3) unsupported(node, kNumericError);
    const Node& target = node.items[1];
    if (!target.is_list || target.items.size() != 1 || !target.items[0].is_name(kTotalCost)) {
      unsupported(node, kNumericError);
    }
    if (symbols_->function_arity.count(kTotalCost) == 0) {
      fail(target, "undeclared function total-cost");
    }
    if (conditional) unsupported(node, "cost effects inside forall or when are not supported");
    if (context.has_cost) unsupported(node, "an action can increase total-cost only once");
    context.has_cost = true;
    const Node& amount = node.items[2];
    CostExpression cost;
    cost.loc = loc(amount);
    if (amount.is_atom(AtomKind::Number)) {
      cost.kind = CostExpression::Kind::Constant;
      cost.value = parse_cost_value(amount);
      return cost;
    }
    if (amount.is_list && !amount.items.empty() && amount.items[0].is_atom(AtomKind::Name) &&
        !amount.items[0].is_name(kTotalCost)) {
      cost.kind = CostExpression::Kind::Function;
      cost.function = parse_function_term(amount);
      return cost;
    }
    unsupported(amount, kNumericError);
  }

  void reject_unsupported_section(const Node& section, const std::string& keyword) const {
    if (keyword == ":constraints") unsupported(section, "constraints are not supported");
    if (keyword == ":derived") unsupported(section, "derived predicates are not supported");
    if (keyword == ":durative-action") unsupported(section, "durative actions are not supported");
  }

  /// Strict mode: rejects `node` for breaking the PDDL 3.1 grammar.
  void strict_check(bool ok, const Node& node, const std::string& message) const {
    if (options_.strict && !ok) fail(node, message + " (strict mode: not in the PDDL 3.1 grammar)");
  }

  /// Counts an atom built; every kAtomsPerLimitCheck atoms, throws ParseLimitExceeded past the
  /// deadline (the reader checks the memory: the tree is what grows with the text).
  void tick() const {
    if (++atoms_since_check_ < kAtomsPerLimitCheck) return;
    atoms_since_check_ = 0;
    if (options_.deadline != std::chrono::steady_clock::time_point::max() &&
        std::chrono::steady_clock::now() > options_.deadline) {
      throw ParseLimitExceeded(ParseLimitExceeded::Limit::Time, file_);
    }
  }

  /// Strict mode: `()` is allowed only as a whole :precondition or :effect, which the callers
  /// accept before parsing.
  void strict_no_empty(const Node& node, const char* what) const {
    if (!options_.strict) return;  // the message is built only when it may be needed
    strict_check(!node.is_list || !node.items.empty(), node, std::string("empty ") + what + " ()");
  }

  const std::string& file_;
  const FileName file_name_;  ///< file_, shared by every location of the parse
  ParseOptions options_;
  const Symbols* symbols_ = nullptr;
  NameMap<int> bound_;  ///< variable -> how many enclosing scopes bind it
  mutable int atoms_since_check_ = 0;  ///< see tick()
};

// ---- domains --------------------------------------------------------------------------------

class DomainParser : public Parser {
 public:
  DomainParser(const std::string& file, const ParseOptions& options) : Parser(file, options) {
    symbols_ = &symbols_storage_;
  }

  Domain parse(std::string_view text) {
    const detail::Document root = detail::read_document(text, file_, options_);
    domain_.file = file_;
    domain_.name = parse_define_header(root, "domain");
    symbols_storage_.types.insert(kObjectType);

    // Header sections may come in any order (as Fast Downward allows); they are processed in the
    // order of the PDDL grammar so that every name is declared before it is used.
    std::map<int, const Node*> headers;
    std::vector<const Node*> actions;
    std::vector<const Node*> derived;
    int last_rank = -1;  // for strict mode's order check
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const Node& section = root.items[i];
      const std::string& keyword = section_keyword(section);
      if (keyword == ":derived") {  // parsed after the headers, which declare its names
        derived.push_back(&section);
        continue;
      }
      reject_unsupported_section(section, keyword);
      const int rank = header_rank(keyword);
      if (options_.strict) {  // the message is built only when it may be needed
        strict_check(keyword == ":action" || rank < 0 || (actions.empty() && rank > last_rank),
                     section, "section " + q(keyword) + " out of order");
      }
      if (rank > last_rank) last_rank = rank;
      if (keyword == ":action") {
        actions.push_back(&section);
      } else if (rank < 0) {
        fail(section, "unknown domain section " + q(keyword));
      } else if (!headers.emplace(rank, &section).second) {
        fail(section, "duplicate " + keyword + " section");
      }
    }
    for (const auto& [rank, section] : headers) {
      switch (rank) {
        case kRequirements: domain_.requirements = parse_requirements(*section); break;
        case kTypes: parse_types(*section); break;
        case kConstants: parse_constants(*section); break;
        case kPredicates: parse_predicates(*section); break;
        case kFunctions: parse_functions(*section); break;
        default: break;
      }
    }
    for (const Node* section : derived) domain_.derived.push_back(parse_derived(*section));
    std::unordered_set<std::string> action_names;
    for (const Node* section : actions) {
      domain_.actions.push_back(parse_action(*section));
      if (!action_names.insert(domain_.actions.back().name).second) {
        fail(section->items[1], "duplicate action " + q(domain_.actions.back().name));
      }
      // Done with the action's nodes: their memory goes to the next actions' AST.
      detail::release_items(root, static_cast<std::size_t>(section - root.items.begin()));
    }
    if (!domain_.derived.empty()) check_derived_predicates();
    return std::move(domain_);
  }

 private:
  enum HeaderRank { kRequirements, kTypes, kConstants, kPredicates, kFunctions };

  static int header_rank(const std::string& keyword) {
    if (keyword == ":requirements") return kRequirements;
    if (keyword == ":types") return kTypes;
    if (keyword == ":constants") return kConstants;
    if (keyword == ":predicates") return kPredicates;
    if (keyword == ":functions") return kFunctions;
    return -1;
  }

  void parse_types(const Node& section) {
    std::vector<TypedEntry> entries = parse_typed_list(section.items, 1, NameKind::Type, nullptr);
    std::vector<SourceLocation> parent_locs;
    for (TypedEntry& entry : entries) {
      if (entry.name.name == kObjectType) {
        // "object" is implicit; listing it (as a root) is harmless.
        if (entry.name.type != kObjectType) {
          throw ParseError(entry.name.loc, "type object cannot have a parent");
        }
        continue;
      }
      if (!symbols_storage_.types.insert(entry.name.name).second) {
        // Declared again (IPC's storage: `area - object` then `area crate - surface`), as Fast
        // Downward reads it: the same parent or `object` adds nothing, a more specific parent
        // replaces `object`; two different parents would be multiple inheritance.
        const auto earlier = std::find_if(domain_.types.begin(), domain_.types.end(),
                                          [&](const TypeDecl& t) { return t.name == entry.name.name; });
        const std::size_t i = static_cast<std::size_t>(earlier - domain_.types.begin());
        if (entry.name.type == kObjectType || entry.name.type == earlier->parent) continue;
        if (earlier->parent != kObjectType) {
          throw ParseError(entry.type_loc, "type " + q(entry.name.name) + " declared with two parents, " +
                                             q(earlier->parent) + " and " + q(entry.name.type) +
                                             " (multiple inheritance is not supported)",
                           ParseError::Kind::Unsupported);
        }
        earlier->parent = entry.name.type;
        parent_locs[i] = entry.type_loc;
        continue;
      }
      domain_.types.push_back(TypeDecl{entry.name.name, entry.name.type, entry.name.loc});
      parent_locs.push_back(entry.type_loc);
    }
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < domain_.types.size(); ++i) index[domain_.types[i].name] = i;
    for (std::size_t i = 0; i < domain_.types.size(); ++i) {
      const std::string& parent = domain_.types[i].parent;
      if (symbols_storage_.types.count(parent) == 0) {
        throw ParseError(parent_locs[i], "undeclared type " + q(parent));
      }
    }
    // Cycle check: walk up from each type, marking the chain; meeting the current chain again is
    // a cycle, meeting a finished type or "object" ends the walk. Linear overall.
    enum class Mark { None, OnChain, Done };
    std::vector<Mark> marks(domain_.types.size(), Mark::None);
    std::vector<std::size_t> chain;
    for (std::size_t start = 0; start < domain_.types.size(); ++start) {
      chain.clear();
      std::size_t current = start;
      for (;;) {
        if (marks[current] == Mark::Done) break;
        if (marks[current] == Mark::OnChain) {
          throw ParseError(domain_.types[current].loc,
                           "cyclic type hierarchy at " + q(domain_.types[current].name));
        }
        marks[current] = Mark::OnChain;
        chain.push_back(current);
        const std::string& parent = domain_.types[current].parent;
        if (parent == kObjectType) break;
        current = index.at(parent);
      }
      for (std::size_t t : chain) marks[t] = Mark::Done;
    }
    for (const TypeDecl& t : domain_.types) symbols_storage_.type_parent[t.name] = t.parent;
  }

  void parse_constants(const Node& section) {
    for (TypedEntry& entry :
         parse_typed_list(section.items, 1, NameKind::Object, &symbols_storage_)) {
      if (!symbols_storage_.objects.insert(entry.name.name)) {
        throw ParseError(entry.name.loc, "duplicate constant " + q(entry.name.name));
      }
      domain_.constants.push_back(std::move(entry.name));
    }
  }

  void parse_predicates(const Node& section) {
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const Node& item = section.items[i];
      if (!item.is_list || item.items.empty()) fail(item, "expected a predicate (name ?x ...)");
      PredicateDecl predicate;
      predicate.name = expect_name(item.items[0], "a predicate name");
      predicate.parameters =
          parse_variables(item.items, 1, symbols_storage_, Repeats::Allowed,
                          Either::CommonAncestor);
      predicate.loc = loc(item);
      const bool is_new =
          symbols_storage_.predicate_arity.emplace(predicate.name, predicate.parameters.size());
      if (!is_new) fail(item.items[0], "duplicate predicate " + q(predicate.name));
      domain_.predicates.push_back(std::move(predicate));
    }
  }

  /// `(f ?x - t) (g) - number (h)`: function declarations, optionally typed "number".
  void parse_functions(const Node& section) {
    const detail::NodeList& items = section.items;
    for (std::size_t i = 1; i < items.size(); ++i) {
      const Node& item = items[i];
      if (item.is_symbol("-")) {
        if (i == 1 || items[i - 1].is_symbol("-")) fail(item, "expected a function before '-'");
        if (i + 1 >= items.size()) fail(item, "expected a type after '-'");
        const Node& type = items[++i];
        if (!type.is_name(kNumberType)) {
          if (type.is_atom(AtomKind::Name) || type.is_list) {
            unsupported(type, "object fluents are not supported");
          }
          fail(type, "expected a type after '-'");
        }
        continue;
      }
      if (!item.is_list || item.items.empty()) fail(item, "expected a function (name ?x ...)");
      FunctionDecl function;
      function.name = expect_name(item.items[0], "a function name");
      function.parameters =
          parse_variables(item.items, 1, symbols_storage_, Repeats::Allowed,
                          Either::CommonAncestor);
      function.loc = loc(item);
      if (function.name == kTotalCost && !function.parameters.empty()) {
        fail(item, "total-cost takes no arguments");
      }
      const bool is_new =
          symbols_storage_.function_arity.emplace(function.name, function.parameters.size());
      if (!is_new) fail(item.items[0], "duplicate function " + q(function.name));
      domain_.functions.push_back(std::move(function));
    }
  }

  Action parse_action(const Node& section) {
    if (section.items.size() < 2) fail(section, "expected (:action NAME ...)");
    Action action;
    action.name = expect_name(section.items[1], "an action name");
    action.loc = loc(section);
    action.effect.loc = loc(section);
    action.precondition.loc = loc(section);
    const Node* parameters = nullptr;
    const Node* precondition = nullptr;
    const Node* effect = nullptr;
    for (std::size_t i = 2; i < section.items.size(); i += 2) {
      const Node& key = section.items[i];
      if (!key.is_atom(AtomKind::Keyword)) {
        fail(key, "expected an action field (:parameters, :precondition, :effect), got " +
                      describe(key));
      }
      const Node** slot = nullptr;
      if (key.text == ":parameters") {
        slot = &parameters;
      } else if (key.text == ":precondition") {
        slot = &precondition;
      } else if (key.text == ":effect") {
        slot = &effect;
      } else {
        fail(key, "unknown action field " + q(key.text));
      }
      if (*slot != nullptr) fail(key, "duplicate " + std::string(key.text));
      if (i + 1 >= section.items.size()) fail(key, "missing value for " + std::string(key.text));
      *slot = &section.items[i + 1];
      if (options_.strict) {  // the message is built only when it may be needed
        strict_check((slot != &parameters || (precondition == nullptr && effect == nullptr)) &&
                         (slot != &precondition || effect == nullptr),
                     key, "action field " + std::string(key.text) + " out of order");
      }
    }
    if (options_.strict) {
      strict_check(parameters != nullptr, section,
                   "action " + q(action.name) + " without :parameters");
    }
    if (parameters != nullptr) {
      const Node& list = expect_list(*parameters, "a parameter list");
      action.parameters = parse_variables(list.items, 0, symbols_storage_);
    }
    bind(action.parameters);
    const auto is_empty_list = [](const Node* n) { return n->is_list && n->items.empty(); };
    if (precondition != nullptr && !is_empty_list(precondition)) {
      action.precondition = parse_condition(*precondition);
    }
    if (effect != nullptr && !is_empty_list(effect)) {
      EffectContext context;
      action.effect = parse_effect(*effect, context, false);
    }
    unbind(action.parameters);
    return action;
  }

  /// `(:derived (p ?x - t ...) CONDITION)`: p a declared predicate, the parameters distinct
  /// variables (typed as in any typed list), the body a condition over them.
  DerivedRule parse_derived(const Node& section) {
    if (section.items.size() != 3) {
      fail(section, "expected (:derived (PREDICATE ?x ...) CONDITION)");
    }
    const Node& head = section.items[1];
    if (!head.is_list || head.items.empty()) {
      fail(head, "expected (PREDICATE ?x ...) after :derived, got " + describe(head));
    }
    DerivedRule rule;
    rule.loc = loc(section);
    rule.head.predicate = expect_name(head.items[0], "a predicate");
    rule.head.loc = loc(head);
    const std::size_t* const declared = symbols_storage_.predicate_arity.find(rule.head.predicate);
    if (declared == nullptr) {
      fail(head.items[0], "undeclared predicate " + q(rule.head.predicate));
    }
    rule.parameters = parse_variables(head.items, 1, symbols_storage_);
    if (rule.parameters.size() != *declared) {
      fail(head, "predicate " + q(rule.head.predicate) + " expects " +
                     plural(*declared, "argument") + ", got " +
                     std::to_string(rule.parameters.size()));
    }
    for (const TypedName& p : rule.parameters) rule.head.args.push_back(p.name);
    bind(rule.parameters);
    rule.body = parse_condition(section.items[2]);
    unbind(rule.parameters);
    return rule;
  }

  /// No effect may change a derived predicate, and the rules must be stratified (derived_strata).
  void check_derived_predicates() const {
    std::unordered_set<std::string> derived;
    for (const DerivedRule& rule : domain_.derived) derived.insert(rule.head.predicate);
    const auto check = [&](const Effect& effect, const auto& self) -> void {
      if ((effect.kind == Effect::Kind::Add || effect.kind == Effect::Kind::Delete) &&
          derived.count(effect.atom.predicate) != 0) {
        throw ParseError(effect.atom.loc, "derived predicate " + q(effect.atom.predicate) +
                                              " cannot be changed by an effect");
      }
      for (const Effect& child : effect.children) self(child, self);
    };
    for (const Action& action : domain_.actions) check(action.effect, check);
    derived_strata(domain_);  // throws ParseError (unsupported) for rules that are not stratified
  }

  Symbols symbols_storage_;
  Domain domain_;
};

// ---- problems -------------------------------------------------------------------------------

class ProblemParser : public Parser {
 public:
  ProblemParser(const std::string& file, const Domain& domain, const ParseOptions& options)
      : Parser(file, options), domain_(domain) {
    symbols_ = &symbols_storage_;
    symbols_storage_.object_word = "object";
    symbols_storage_.types.insert(kObjectType);
    for (const TypeDecl& t : domain.types) symbols_storage_.types.insert(t.name);
    for (const PredicateDecl& p : domain.predicates) {
      symbols_storage_.predicate_arity.emplace(p.name, p.parameters.size());
    }
    for (const FunctionDecl& f : domain.functions) {
      symbols_storage_.function_arity.emplace(f.name, f.parameters.size());
    }
    for (const TypedName& c : domain.constants) symbols_storage_.objects.insert(c.name);
    for (const DerivedRule& rule : domain.derived) derived_.insert(rule.head.predicate);
  }

  Problem parse(std::string_view text) {
    const detail::Document root = detail::read_document(text, file_, options_);
    problem_.file = file_;
    problem_.name = parse_define_header(root, "problem");

    std::map<int, const Node*> sections;
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const Node& section = root.items[i];
      const std::string& keyword = section_keyword(section);
      reject_unsupported_section(section, keyword);
      const int rank = section_rank(keyword);
      if (rank < 0) fail(section, "unknown problem section " + q(keyword));
      if (options_.strict) {  // the message is built only when it may be needed
        strict_check(sections.empty() || rank > sections.rbegin()->first, section,
                     "section " + q(keyword) + " out of order");
      }
      if (!sections.emplace(rank, &section).second) {
        fail(section, "duplicate " + keyword + " section");
      }
    }
    if (sections.count(kDomain) == 0) fail(root, "missing (:domain NAME)");
    if (sections.count(kGoal) == 0) fail(root, "missing (:goal ...)");
    for (const auto& [rank, section] : sections) {
      switch (rank) {
        case kDomain: parse_domain_name(*section); break;
        case kRequirements: problem_.requirements = parse_requirements(*section); break;
        case kObjects: parse_objects(*section); break;
        case kInit: parse_init(*section); break;
        case kGoal: parse_goal(*section); break;
        case kMetric: parse_metric(*section); break;
        default: break;
      }
    }
    return std::move(problem_);
  }

 private:
  enum SectionRank { kDomain, kRequirements, kObjects, kInit, kGoal, kMetric };

  static int section_rank(const std::string& keyword) {
    if (keyword == ":domain") return kDomain;
    if (keyword == ":requirements") return kRequirements;
    if (keyword == ":objects") return kObjects;
    if (keyword == ":init") return kInit;
    if (keyword == ":goal") return kGoal;
    if (keyword == ":metric") return kMetric;
    return -1;
  }

  void parse_domain_name(const Node& section) {
    if (section.items.size() != 2) fail(section, "expected (:domain NAME)");
    problem_.domain_name = expect_name(section.items[1], "a domain name");
    if (problem_.domain_name != domain_.name) {
      fail(section.items[1],
           "problem is for domain " + q(problem_.domain_name) + ", not " + q(domain_.name));
    }
  }

  void parse_objects(const Node& section) {
    for (TypedEntry& entry :
         parse_typed_list(section.items, 1, NameKind::Object, &symbols_storage_)) {
      if (!symbols_storage_.objects.insert(entry.name.name)) {
        throw ParseError(entry.name.loc, "duplicate object " + q(entry.name.name));
      }
      problem_.objects.push_back(std::move(entry.name));
    }
  }

  void parse_init(const Node& section) {
    std::set<std::pair<std::string, std::vector<std::string>>> valued;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const Node& item = section.items[i];
      if (!item.is_list || item.items.empty()) {
        fail(item, "expected a ground atom, got " + describe(item));
      }
      const Node& head = item.items[0];
      if (head.is_symbol("=")) {
        FunctionValue value = parse_function_value(item);
        if (!valued.emplace(value.term.predicate, value.term.args).second) {
          fail(item, "duplicate value for " + describe_term(value.term));
        }
        problem_.function_values.push_back(std::move(value));
        continue;
      }
      if (head.is_name("not")) fail(item, "negative literals are not allowed in :init");
      if (head.is_name("at") && item.items.size() == 3 && item.items[1].is_atom(AtomKind::Number)) {
        unsupported(item, "timed initial literals are not supported");
      }
      if (!head.is_atom(AtomKind::Name)) fail(head, "expected a predicate, got " + describe(head));
      problem_.init.push_back(parse_predicate_atom(item));
      if (derived_.count(problem_.init.back().predicate) != 0) {
        fail(item, "derived predicate " + q(problem_.init.back().predicate) +
                       " cannot be given in :init (it is computed from the rules)");
      }
    }
  }

  static std::string describe_term(const Atom& term) {
    std::string text = "(" + q(term.predicate);
    for (const std::string& arg : term.args) text += " " + q(arg);
    return detail::abbreviate(text + ")");
  }

  /// `(= (f o1 ... on) N)`.
  FunctionValue parse_function_value(const Node& item) {
    if (item.items.size() != 3 || !item.items[1].is_list || item.items[1].items.empty()) {
      fail(item, "expected (= (FUNCTION OBJECTS...) VALUE)");
    }
    FunctionValue value;
    value.term = parse_function_term(item.items[1]);
    value.value = parse_cost_value(item.items[2]);
    value.loc = loc(item);
    return value;
  }

  void parse_goal(const Node& section) {
    if (section.items.size() != 2) fail(section, "expected (:goal CONDITION)");
    problem_.goal = parse_condition(section.items[1]);
  }

  void parse_metric(const Node& section) {
    const detail::NodeList& items = section.items;
    if (items.size() != 3 || !items[1].is_name("minimize") || !items[2].is_list ||
        items[2].items.size() != 1 || !items[2].items[0].is_name(kTotalCost)) {
      unsupported(section, kMetricError);
    }
    if (symbols_storage_.function_arity.count(kTotalCost) == 0) {
      fail(items[2], "undeclared function total-cost");
    }
    problem_.metric_minimize_total_cost = true;
  }

  const Domain& domain_;
  Symbols symbols_storage_;
  Problem problem_;
  std::unordered_set<std::string> derived_;  ///< the domain's derived predicates
};

/// The whole file, or ParseError "PATH: cannot read: REASON" with the operating system's
/// reason ("No such file or directory", "Is a directory", "Permission denied").
std::string read_file(const std::filesystem::path& path) {
  try {
    return common::read_text_file(path);
  } catch (const common::FileReadError& e) {
    throw ParseError(SourceLocation{path.string(), 0, 0}, "cannot read: " + e.reason());
  }
}

}  // namespace

Domain parse_domain(std::string_view text, const std::string& file, const ParseOptions& options) {
  return DomainParser(file, options).parse(text);
}

Problem parse_problem(std::string_view text, const Domain& domain, const std::string& file,
                      const ParseOptions& options) {
  return ProblemParser(file, domain, options).parse(text);
}

Domain read_domain_file(const std::filesystem::path& path, const ParseOptions& options) {
  return parse_domain(read_file(path), path.string(), options);
}

Problem read_problem_file(const std::filesystem::path& path, const Domain& domain,
                          const ParseOptions& options) {
  return parse_problem(read_file(path), domain, path.string(), options);
}

}  // namespace tabula::pddl

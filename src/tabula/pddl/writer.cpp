#include "tabula/pddl/writer.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace tabula::pddl {
namespace {

/// Lines are broken so that they stay within this many columns where possible.
constexpr std::size_t kLineWidth = 100;
/// Nested lists indent by this much ...
constexpr std::size_t kIndentStep = 2;
/// ... up to this column, so that deeply nested formulas do not grow quadratically in size.
constexpr std::size_t kMaxIndent = 60;

/// A formula laid out as a tree: either a leaf (finished text such as "(on ?x ?y)") or a list
/// "(head child child ...)" that may be broken over several lines.
struct Doc {
  bool is_leaf = true;
  std::string text;  ///< leaf text, or the list's head ("and", "forall (?x - t)")
  std::vector<Doc> children;
  std::size_t flat_width = 0;  ///< length of the one-line form

  static Doc leaf(std::string text) {
    Doc doc;
    doc.flat_width = text.size();
    doc.text = std::move(text);
    return doc;
  }

  static Doc list(std::string head, std::vector<Doc> children) {
    Doc doc;
    doc.is_leaf = false;
    doc.text = std::move(head);
    doc.children = std::move(children);
    doc.flat_width = doc.text.size() + 2;  // parentheses
    for (const Doc& child : doc.children) doc.flat_width += 1 + child.flat_width;
    return doc;
  }
};

void render_flat(const Doc& doc, std::string& out) {
  if (doc.is_leaf) {
    out += doc.text;
    return;
  }
  out += '(';
  out += doc.text;
  for (const Doc& child : doc.children) {
    out += ' ';
    render_flat(child, out);
  }
  out += ')';
}

/// Renders `doc` starting at `column` on a line indented by `indent`: on one line if it fits,
/// otherwise one child per line, indented one step deeper.
void render(const Doc& doc, std::size_t column, std::size_t indent, std::string& out) {
  if (doc.is_leaf || column + doc.flat_width <= kLineWidth) {
    render_flat(doc, out);
    return;
  }
  out += '(';
  out += doc.text;
  const std::size_t child_indent = std::min(indent + kIndentStep, kMaxIndent);
  for (const Doc& child : doc.children) {
    out += '\n';
    out.append(child_indent, ' ');
    render(child, child_indent, child_indent, out);
  }
  out += ')';
}

/// `a b - t c - u d`: runs of equal type share one "- type"; a last run of type object is written
/// untyped (an untyped name is an object), earlier ones say "- object" so they stay objects.
std::vector<std::string> typed_groups(const std::vector<TypedName>& names) {
  std::vector<std::string> groups;
  for (std::size_t i = 0; i < names.size();) {
    std::size_t end = i;
    std::string group;
    while (end < names.size() && names[end].type == names[i].type) {
      if (!group.empty()) group += ' ';
      group += names[end].name;
      ++end;
    }
    if (end < names.size() || names[i].type != "object") group += " - " + names[i].type;
    groups.push_back(std::move(group));
    i = end;
  }
  return groups;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += ' ';
    out += part;
  }
  return out;
}

std::string typed_list(const std::vector<TypedName>& names) { return join(typed_groups(names)); }

std::string signature(const std::string& name, const std::vector<TypedName>& parameters) {
  std::string out = "(" + name;
  if (!parameters.empty()) out += " " + typed_list(parameters);
  return out + ")";
}

Doc condition_doc(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::True: return Doc::leaf("(and)");
    case Condition::Kind::Atom: return Doc::leaf(write_atom(c.atom));
    case Condition::Kind::Not:
    case Condition::Kind::And:
    case Condition::Kind::Or:
    case Condition::Kind::Imply: {
      const char* head = c.kind == Condition::Kind::Not   ? "not"
                         : c.kind == Condition::Kind::And ? "and"
                         : c.kind == Condition::Kind::Or  ? "or"
                                                          : "imply";
      std::vector<Doc> children;
      for (const Condition& child : c.children) children.push_back(condition_doc(child));
      return Doc::list(head, std::move(children));
    }
    case Condition::Kind::Exists:
    case Condition::Kind::Forall: {
      std::string head = c.kind == Condition::Kind::Exists ? "exists (" : "forall (";
      head += typed_list(c.variables) + ")";
      std::vector<Doc> children;
      for (const Condition& child : c.children) children.push_back(condition_doc(child));
      return Doc::list(std::move(head), std::move(children));
    }
  }
  return Doc::leaf("(and)");
}

std::string cost_text(const CostExpression& cost) {
  const std::string amount = cost.kind == CostExpression::Kind::Constant
                                 ? std::to_string(cost.value)
                                 : write_atom(cost.function);
  return "(increase (total-cost) " + amount + ")";
}

Doc effect_doc(const Effect& e);
void append_when(const Condition& condition, const std::vector<Effect>& body,
                 std::vector<Doc>& out);

/// Appends `e` to an effect conjunction, splicing in the children of a nested `and`: the grammar's
/// effect conjunction holds c-effects (literals, forall, when, cost increases), not conjunctions.
void append_flattened(const Effect& e, std::vector<Doc>& out) {
  if (e.kind == Effect::Kind::And) {
    for (const Effect& child : e.children) append_flattened(child, out);
  } else if (e.kind == Effect::Kind::When) {
    append_when(*e.condition, e.children, out);
  } else {
    out.push_back(effect_doc(e));
  }
}

/// One effect, or the conjunction of several.
Doc conjunction_of(std::vector<Doc> docs) {
  if (docs.size() == 1) return std::move(docs.front());
  if (docs.empty()) return Doc::leaf("(and)");
  return Doc::list("and", std::move(docs));
}

/// The body of a forall: the one effect, or the flattened conjunction of several.
Doc effect_body(const std::vector<Effect>& children) {
  std::vector<Doc> docs;
  for (const Effect& child : children) append_flattened(child, docs);
  return conjunction_of(std::move(docs));
}

bool mentions(const Condition& c, const std::string& variable) {
  for (const std::string& arg : c.atom.args) {
    if (arg == variable) return true;
  }
  for (const TypedName& v : c.variables) {
    if (v.name == variable) return false;  // bound here: a different variable inside
  }
  for (const Condition& child : c.children) {
    if (mentions(child, variable)) return true;
  }
  return false;
}

/// `(when CONDITION BODY...)` as grammatical effects: the grammar allows only literals and cost
/// increases inside a when, so a nested `(when c2 e)` becomes `(when (and CONDITION c2) e)` and a
/// nested `(forall (?x) e)` becomes `(forall (?x) (when CONDITION e))` (the same meaning, as
/// CONDITION does not depend on ?x; when it mentions a variable of that name, the forall stays
/// where it is).
void append_when(const Condition& condition, const std::vector<Effect>& body,
                 std::vector<Doc>& out) {
  std::vector<const Effect*> items;
  std::vector<const Effect*> pending{};
  for (auto it = body.rbegin(); it != body.rend(); ++it) pending.push_back(&*it);
  while (!pending.empty()) {  // depth-first, in order, through nested conjunctions
    const Effect* e = pending.back();
    pending.pop_back();
    if (e->kind == Effect::Kind::And) {
      for (auto it = e->children.rbegin(); it != e->children.rend(); ++it) pending.push_back(&*it);
    } else {
      items.push_back(e);
    }
  }
  std::vector<Doc> primitives;
  std::vector<Doc> lifted;
  for (const Effect* e : items) {
    if (e->kind == Effect::Kind::When) {
      Condition both;
      both.kind = Condition::Kind::And;
      both.children = {condition, *e->condition};
      append_when(both, e->children, lifted);
      continue;
    }
    if (e->kind == Effect::Kind::Forall &&
        std::none_of(e->variables.begin(), e->variables.end(),
                     [&](const TypedName& v) { return mentions(condition, v.name); })) {
      std::vector<Doc> inner;
      append_when(condition, e->children, inner);
      lifted.push_back(Doc::list("forall (" + typed_list(e->variables) + ")",
                                 {conjunction_of(std::move(inner))}));
      continue;
    }
    primitives.push_back(effect_doc(*e));
  }
  if (!primitives.empty() || lifted.empty()) {
    out.push_back(
        Doc::list("when", {condition_doc(condition), conjunction_of(std::move(primitives))}));
  }
  for (Doc& d : lifted) out.push_back(std::move(d));
}

Doc effect_doc(const Effect& e) {
  switch (e.kind) {
    case Effect::Kind::And: {
      std::vector<Doc> children;
      append_flattened(e, children);
      if (children.empty()) return Doc::leaf("(and)");
      return Doc::list("and", std::move(children));
    }
    case Effect::Kind::Add: return Doc::leaf(write_atom(e.atom));
    case Effect::Kind::Delete: return Doc::leaf("(not " + write_atom(e.atom) + ")");
    case Effect::Kind::Forall: {
      std::vector<Doc> children;
      children.push_back(effect_body(e.children));
      return Doc::list("forall (" + typed_list(e.variables) + ")", std::move(children));
    }
    case Effect::Kind::When: {
      std::vector<Doc> docs;
      append_when(*e.condition, e.children, docs);
      return conjunction_of(std::move(docs));
    }
    case Effect::Kind::IncreaseCost: return Doc::leaf(cost_text(*e.cost));
  }
  return Doc::leaf("(and)");
}

std::string flat(const Doc& doc) {
  std::string out;
  render_flat(doc, out);
  return out;
}

/// "  (:keyword item item ...)" on one line if it fits, else one item per line.
void write_section(const std::string& keyword, const std::vector<std::string>& items,
                   std::string& out) {
  constexpr std::size_t kSectionIndent = 2;
  constexpr std::size_t kItemIndent = 4;
  std::size_t width = kSectionIndent + 1 + keyword.size() + 1;
  for (const std::string& item : items) width += 1 + item.size();
  out.append(kSectionIndent, ' ');
  out += "(" + keyword;
  const bool one_line = width <= kLineWidth;
  for (const std::string& item : items) {
    if (one_line) {
      out += ' ';
    } else {
      out += '\n';
      out.append(kItemIndent, ' ');
    }
    out += item;
  }
  out += ")\n";
}

void write_action(const Action& action, std::string& out) {
  constexpr std::size_t kFieldIndent = 4;
  out += "  (:action " + action.name + "\n";
  out.append(kFieldIndent, ' ');
  out += ":parameters (" + typed_list(action.parameters) + ")";
  if (action.precondition.kind != Condition::Kind::True) {
    const std::string key = ":precondition ";
    out += '\n';
    out.append(kFieldIndent, ' ');
    out += key;
    render(condition_doc(action.precondition), kFieldIndent + key.size(), kFieldIndent, out);
  }
  const std::string key = ":effect ";
  out += '\n';
  out.append(kFieldIndent, ' ');
  out += key;
  render(effect_doc(action.effect), kFieldIndent + key.size(), kFieldIndent, out);
  out += ")\n";
}

/// `(:derived (p ?x - t) BODY)`: derived rules come before the actions (the PDDL 2.2 grammar
/// allows structure definitions in any order; Fast Downward and VAL read either).
void write_derived(const DerivedRule& rule, std::string& out) {
  constexpr std::size_t kBodyIndent = 4;
  out += "  (:derived " + signature(rule.head.predicate, rule.parameters) + "\n";
  out.append(kBodyIndent, ' ');
  render(condition_doc(rule.body), kBodyIndent, kBodyIndent, out);
  out += ")\n";
}

}  // namespace

std::string write_atom(const Atom& atom) {
  std::string out = "(" + atom.predicate;
  for (const std::string& arg : atom.args) out += " " + arg;
  return out + ")";
}

std::string write_condition(const Condition& condition) { return flat(condition_doc(condition)); }

std::string write_effect(const Effect& effect) { return flat(effect_doc(effect)); }

std::string write_domain(const Domain& domain) {
  std::string out = "(define (domain " + domain.name + ")\n";
  if (!domain.requirements.empty()) write_section(":requirements", domain.requirements, out);
  if (!domain.types.empty()) {
    std::vector<TypedName> types;
    for (const TypeDecl& t : domain.types) types.push_back(TypedName{t.name, t.parent, t.loc});
    write_section(":types", typed_groups(types), out);
  }
  if (!domain.constants.empty()) write_section(":constants", typed_groups(domain.constants), out);
  if (!domain.predicates.empty()) {
    std::vector<std::string> items;
    for (const PredicateDecl& p : domain.predicates) {
      items.push_back(signature(p.name, p.parameters));
    }
    write_section(":predicates", items, out);
  }
  if (!domain.functions.empty()) {
    std::vector<std::string> items;
    for (const FunctionDecl& f : domain.functions) {
      items.push_back(signature(f.name, f.parameters) + " - number");
    }
    write_section(":functions", items, out);
  }
  for (const DerivedRule& rule : domain.derived) write_derived(rule, out);
  for (const Action& action : domain.actions) write_action(action, out);
  out += ")\n";
  return out;
}

std::string write_problem(const Problem& problem) {
  std::string out = "(define (problem " + problem.name + ")\n";
  out += "  (:domain " + problem.domain_name + ")\n";
  if (!problem.requirements.empty()) write_section(":requirements", problem.requirements, out);
  if (!problem.objects.empty()) write_section(":objects", typed_groups(problem.objects), out);
  std::vector<std::string> init;
  for (const Atom& atom : problem.init) init.push_back(write_atom(atom));
  for (const FunctionValue& value : problem.function_values) {
    init.push_back("(= " + write_atom(value.term) + " " + std::to_string(value.value) + ")");
  }
  write_section(":init", init, out);
  const std::string goal_key = "  (:goal ";
  out += goal_key;
  render(condition_doc(problem.goal), goal_key.size(), 2, out);
  out += ")\n";
  if (problem.metric_minimize_total_cost) out += "  (:metric minimize (total-cost))\n";
  out += ")\n";
  return out;
}

}  // namespace tabula::pddl

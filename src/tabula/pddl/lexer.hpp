// tabula::pddl (internal) — the PDDL lexer and S-expression reader.
//
// Tokens: '(' ')', names ([a-z][a-z0-9_-]*), variables (?name), keywords (:name), numbers
// (-?digits[.digits]) and the symbols = < > <= >= + - * /. Identifiers are lower-cased (PDDL is
// case-insensitive). ';' starts a comment to the end of the line. Lines and columns are 1-based;
// a tab counts as one column. Lists nest at most kMaxNestingDepth deep, so that neither this
// reader nor the recursive parser above it can overflow the stack.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tabula::pddl::detail {

/// Deepest list nesting accepted ("nesting too deep" beyond).
inline constexpr int kMaxNestingDepth = 1000;

enum class AtomKind { Name, Variable, Keyword, Number, Symbol };

/// One S-expression: a list of nodes or a single token.
struct Node {
  bool is_list = false;
  AtomKind kind = AtomKind::Name;  ///< when !is_list
  std::string text;                ///< when !is_list; lower-cased
  std::vector<Node> items;         ///< when is_list
  int line = 0;                    ///< of the token, or of a list's '('
  int column = 0;

  bool is_atom(AtomKind k) const { return !is_list && kind == k; }
  bool is_name(std::string_view name) const { return is_atom(AtomKind::Name) && text == name; }
  bool is_symbol(std::string_view symbol) const {
    return is_atom(AtomKind::Symbol) && text == symbol;
  }
};

/// Reads a text that holds exactly one list (a PDDL definition). Throws ParseError (naming
/// `file`) on a stray character, a malformed token, an unbalanced parenthesis, nesting deeper than
/// kMaxNestingDepth, an empty text or text after the list.
Node read_document(std::string_view text, const std::string& file);

/// `text` shortened for an error message: at most 40 bytes (never splitting a UTF-8 character),
/// then "…" when cut.
std::string abbreviate(std::string_view text);

}  // namespace tabula::pddl::detail

// tabula::pddl (internal) — the PDDL lexer and S-expression reader.
//
// Tokens: '(' ')', names ([a-z][a-z0-9_-]*), variables (?name), keywords (:name), numbers
// (-?digits[.digits]) and the symbols = < > <= >= + - * /. Identifiers are lower-cased (PDDL is
// case-insensitive). ';' starts a comment to the end of the line. Lines and columns are 1-based;
// a tab counts as one column (columns count bytes). Lists nest at most kMaxNestingDepth deep, so
// that neither this reader nor the recursive parser above it can overflow the stack.
//
// The reader makes one pass over the bytes. It allocates no string per token: a token's text is a
// view of the text read (or, for a word with upper-case letters, of its lower-cased copy), and a
// list's items are a view of a block of nodes. The root node owns the nodes and the copies (the
// tree lives as long as the root, or a copy of it); the text read must outlive the tree.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace tabula::pddl {
struct ParseOptions;
}

namespace tabula::pddl::detail {

/// Deepest list nesting accepted ("nesting too deep" beyond).
inline constexpr int kMaxNestingDepth = 1000;

enum class AtomKind { Name, Variable, Keyword, Number, Symbol };

struct Node;

/// Whether two words are the same: a byte loop, cheaper than memcmp for the few bytes of a name
/// (the parser compares a word with a keyword or a table's name at every atom).
inline bool same_text(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

/// The items of a list: a read-only view of consecutive nodes of the tree (like std::span, which
/// cannot be a member of the type it holds).
class NodeList {
 public:
  NodeList() = default;
  NodeList(const Node* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Node& operator[](std::size_t i) const;
  const Node* begin() const { return data_; }
  const Node* end() const;

 private:
  const Node* data_ = nullptr;
  std::size_t size_ = 0;
};

/// One S-expression: a list of nodes or a single token.
struct Node {
  bool is_list = false;
  AtomKind kind = AtomKind::Name;  ///< when !is_list
  std::string_view text;           ///< when !is_list; lower-cased; a view into the text or tree
  NodeList items;                  ///< when is_list
  int line = 0;                    ///< of the token, or of a list's '('
  int column = 0;

  bool is_atom(AtomKind k) const { return !is_list && kind == k; }
  bool is_name(std::string_view name) const {
    return is_atom(AtomKind::Name) && same_text(text, name);
  }
  bool is_symbol(std::string_view symbol) const {
    return is_atom(AtomKind::Symbol) && same_text(text, symbol);
  }
};

inline const Node& NodeList::operator[](std::size_t i) const { return data_[i]; }
inline const Node* NodeList::end() const { return data_ + size_; }

/// The root of a tree, with the tree's storage (the words' text and the nodes), shared by its
/// copies: the nodes inside carry no handle of their own (a node is 48 bytes, not 64, and is
/// copied once with no reference count). Keep a Document (not a Node sliced from it) for as
/// long as the tree is read.
struct Document : Node {
  std::shared_ptr<const void> storage;
};

/// Reads a text that holds exactly one list (a PDDL definition); the tree refers to `text`, which
/// must outlive it. Throws ParseError (naming
/// `file`) on a stray character, a malformed token, an unbalanced parenthesis, nesting deeper than
/// kMaxNestingDepth, an empty text or text after the list. Throws ParseLimitExceeded once the
/// steady clock passes `options.deadline` or the text and the tree's storage pass
/// `options.memory_limit_bytes` (checked every kLimitCheckInterval tokens).
Document read_document(std::string_view text, const std::string& file);
Document read_document(std::string_view text, const std::string& file,
                       const ParseOptions& options);

/// Frees the nodes below `root.items[index]` (the item itself stays readable, its items no
/// longer): for a parser that is done with one section, so that the AST it builds next reuses
/// that memory. `root` must be the root read_document returned (or a copy of it).
void release_items(const Document& root, std::size_t index);

/// How many tokens the reader reads between two looks at the clock and its memory: a token takes
/// a few nanoseconds, so the limits are overrun by well under a millisecond.
inline constexpr int kLimitCheckInterval = 4096;

/// `text` shortened for an error message: at most 40 bytes (never splitting a UTF-8 character),
/// then "…" when cut.
std::string abbreviate(std::string_view text);

}  // namespace tabula::pddl::detail

#include "tabula/pddl/lexer.hpp"

#include "tabula/common/text.hpp"

#include <array>
#include <cstdio>
#include <utility>

#include "tabula/pddl/parser.hpp"

namespace tabula::pddl::detail {
namespace {

/// Longest token text quoted in an error message.
/// What replaces the rest of a cut token: U+2026 HORIZONTAL ELLIPSIS in UTF-8.

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_name_char(char c) { return is_letter(c) || is_digit(c) || c == '-' || c == '_'; }

/// Characters that may be part of a word (name, variable, keyword, number or symbol); which
/// arrangements are valid is decided once the whole word is read.
bool is_word_char(char c) {
  switch (c) {
    case '?':
    case ':':
    case '.':
    case '=':
    case '<':
    case '>':
    case '+':
    case '*':
    case '/': return true;
    default: return is_name_char(c);
  }
}

char to_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool is_plain_name(std::string_view word) {
  if (word.empty() || !is_letter(word[0])) return false;
  for (char c : word) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

bool is_number(std::string_view word) {
  std::size_t i = 0;
  if (i < word.size() && word[i] == '-') ++i;
  const std::size_t integer_start = i;
  while (i < word.size() && is_digit(word[i])) ++i;
  if (i == integer_start) return false;
  if (i == word.size()) return true;
  if (word[i] != '.') return false;
  ++i;
  const std::size_t fraction_start = i;
  while (i < word.size() && is_digit(word[i])) ++i;
  return i > fraction_start && i == word.size();
}

bool is_symbol(std::string_view word) {
  static constexpr std::array<std::string_view, 9> kSymbols = {
      "=", "<", ">", "<=", ">=", "+", "-", "*", "/"};
  for (std::string_view s : kSymbols) {
    if (word == s) return true;
  }
  return false;
}

std::string describe_char(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= ' ' && byte < 0x7f) return std::string("'") + c + "'";
  std::array<char, 8> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "0x%02x", static_cast<unsigned>(byte));
  return buffer.data();
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  Node read() {
    // An explicit stack of open lists instead of recursion: the depth is bounded anyway, but this
    // keeps the reader's own stack use constant.
    std::vector<Node> open;
    bool have_document = false;
    Node document;
    for (;;) {
      skip_space_and_comments();
      if (pos_ >= text_.size()) break;
      const char c = text_[pos_];
      const int line = line_;
      const int column = column_;
      if (have_document && open.empty()) fail(line, column, "unexpected text after the definition");
      if (c == '(') {
        if (static_cast<int>(open.size()) >= kMaxNestingDepth) {
          fail(line, column, "nesting too deep");
        }
        advance();
        Node list;
        list.is_list = true;
        list.line = line;
        list.column = column;
        open.push_back(std::move(list));
      } else if (c == ')') {
        if (open.empty()) fail(line, column, "unexpected ')'");
        advance();
        Node finished = std::move(open.back());
        open.pop_back();
        if (open.empty()) {
          document = std::move(finished);
          have_document = true;
        } else {
          open.back().items.push_back(std::move(finished));
        }
      } else if (is_word_char(c)) {
        Node word = read_word();
        if (open.empty()) fail(line, column, "expected '(', got " + quote(word.text));
        open.back().items.push_back(std::move(word));
      } else {
        fail(line, column, "unexpected character " + describe_char(c));
      }
    }
    if (!open.empty()) fail(open.back().line, open.back().column, "unclosed '('");
    if (!have_document) fail(line_, column_, "expected a definition, got end of file");
    return document;
  }

 private:
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_space(c)) {
        advance();
      } else if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else {
        return;
      }
    }
  }

  Node read_word() {
    Node node;
    node.line = line_;
    node.column = column_;
    const std::size_t start = pos_;
    // A '?' inside a word starts the next one: "(aircraft?a)" is "aircraft" and "?a", as Fast
    // Downward reads it (IPC's zenotravel writes it so); no name can hold a '?'.
    while (pos_ < text_.size() && is_word_char(text_[pos_]) &&
           (pos_ == start || text_[pos_] != '?')) {
      advance();
    }
    std::string word(text_.substr(start, pos_ - start));
    for (char& c : word) c = to_lower(c);
    const std::string_view view(word);
    if (is_number(view)) {
      node.kind = AtomKind::Number;
    } else if (is_symbol(view)) {
      node.kind = AtomKind::Symbol;
    } else if (view[0] == '?' && is_plain_name(view.substr(1))) {
      node.kind = AtomKind::Variable;
    } else if (view[0] == ':' && is_plain_name(view.substr(1))) {
      node.kind = AtomKind::Keyword;
    } else if (is_plain_name(view)) {
      node.kind = AtomKind::Name;
    } else {
      fail(node.line, node.column,
           std::string(is_digit(view[0]) ? "invalid number " : "invalid name ") + quote(word));
    }
    node.text = std::move(word);
    return node;
  }

  static std::string quote(std::string_view text) { return "'" + abbreviate(text) + "'"; }

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError(SourceLocation{file_, line, column}, message);
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::string abbreviate(std::string_view text) { return common::cut_token(text); }

Node read_document(std::string_view text, const std::string& file) {
  return Reader(text, file).read();
}

}  // namespace tabula::pddl::detail

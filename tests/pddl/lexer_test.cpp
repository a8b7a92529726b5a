// The S-expression reader: token kinds, lower-casing, positions, comments.
#include "tabula/pddl/lexer.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tabula/pddl/parser.hpp"

namespace tabula::pddl::detail {
namespace {

TEST(Lexer, TokenKindsAndLowerCase) {
  const Document root =
      read_document("(Define ?X :Keyword 42 -3 1.50 = <= >= < > + - * / a_b-C9)", "f");
  ASSERT_TRUE(root.is_list);
  ASSERT_EQ(root.items.size(), 16u);
  const std::vector<std::pair<AtomKind, std::string>> expected = {
      {AtomKind::Name, "define"}, {AtomKind::Variable, "?x"}, {AtomKind::Keyword, ":keyword"},
      {AtomKind::Number, "42"},   {AtomKind::Number, "-3"},   {AtomKind::Number, "1.50"},
      {AtomKind::Symbol, "="},    {AtomKind::Symbol, "<="},   {AtomKind::Symbol, ">="},
      {AtomKind::Symbol, "<"},    {AtomKind::Symbol, ">"},    {AtomKind::Symbol, "+"},
      {AtomKind::Symbol, "-"},    {AtomKind::Symbol, "*"},    {AtomKind::Symbol, "/"},
      {AtomKind::Name, "a_b-c9"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_FALSE(root.items[i].is_list);
    EXPECT_EQ(root.items[i].kind, expected[i].first);
    EXPECT_EQ(root.items[i].text, expected[i].second);
  }
}

TEST(Lexer, PositionsAreOneBasedAndCommentsSkipped) {
  const Document root = read_document("; comment (with parens\n\t(a ;; more\n  (b c)\r\n d)", "f");
  EXPECT_EQ(root.line, 2);
  EXPECT_EQ(root.column, 2);
  ASSERT_EQ(root.items.size(), 3u);
  EXPECT_EQ(root.items[0].line, 2);
  EXPECT_EQ(root.items[0].column, 3);
  const Node& inner = root.items[1];
  EXPECT_TRUE(inner.is_list);
  EXPECT_EQ(inner.line, 3);
  EXPECT_EQ(inner.column, 3);
  EXPECT_EQ(inner.items[1].text, "c");
  EXPECT_EQ(inner.items[1].column, 6);
  EXPECT_EQ(root.items[2].line, 4);
  EXPECT_EQ(root.items[2].column, 2);
}

TEST(Lexer, ParenthesesDelimitWords) {
  const Document root = read_document("(a(b)c)", "f");
  ASSERT_EQ(root.items.size(), 3u);
  EXPECT_EQ(root.items[0].text, "a");
  EXPECT_TRUE(root.items[1].is_list);
  EXPECT_EQ(root.items[2].text, "c");
  EXPECT_EQ(root.items[2].column, 6);
}

TEST(Lexer, EmptyListsAndTrailingComment) {
  const Document root = read_document("(() ()) ; the end", "f");
  ASSERT_EQ(root.items.size(), 2u);
  EXPECT_TRUE(root.items[0].items.empty());
}

TEST(Lexer, ErrorsNameTheFile) {
  try {
    read_document("(a\n  b @)", "some/file.pddl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "some/file.pddl:2:5: unexpected character '@'");
  }
}

TEST(Lexer, LongTokensAreAbbreviatedInMessages) {
  const std::string long_name = "9" + std::string(100, 'x');
  try {
    read_document("(" + long_name + ")", "f");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.message(), "invalid number '9" + std::string(39, 'x') + "\u2026'");
  }
}

TEST(Lexer, DepthLimitIsExact) {
  std::string ok = std::string(kMaxNestingDepth, '(') + std::string(kMaxNestingDepth, ')');
  const Document root = read_document(ok, "f");
  int depth = 1;
  const Node* n = &root;
  while (!n->items.empty()) {
    n = &n->items[0];
    ++depth;
  }
  EXPECT_EQ(depth, kMaxNestingDepth);
}

}  // namespace
}  // namespace tabula::pddl::detail

// Limits while parsing (ParseOptions::deadline, memory_limit_bytes), the reader's tree on long
// lists, and locations sharing one file name.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tabula/pddl/lexer.hpp"
#include "tabula/pddl/parser.hpp"

namespace tabula::pddl {
namespace {

/// A valid grounded-style domain of `actions` parameter-less actions over 50 constants: about
/// 150 bytes an action (15000 actions: 2.2 MB).
std::string big_domain(int actions) {
  constexpr int kConstants = 50;
  std::string text = "(define (domain big)\n  (:requirements :strips :negative-preconditions)\n"
                     "  (:constants";
  for (int c = 0; c < kConstants; ++c) text += " o" + std::to_string(c);
  text += ")\n  (:predicates (p ?x) (q ?x ?y))\n";
  for (int a = 0; a < actions; ++a) {
    const std::string x = "o" + std::to_string(a % kConstants);
    const std::string y = "o" + std::to_string((a * 7 + 3) % kConstants);
    text += "  (:action act-" + std::to_string(a) + "\n    :parameters ()\n" +
            "    :precondition (and (p " + x + ") (not (q " + x + " " + y + ")) (not (p " + y +
            ")))\n    :effect (and (q " + x + " " + y + ") (not (p " + x + "))))\n";
  }
  return text + ")\n";
}

constexpr int kBigActions = 15000;

/// The deadline of a 0-second limit: already passed when the parse begins.
std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }

TEST(ParseLimits, WithoutLimitsTheBigDomainParses) {
  const std::string text = big_domain(kBigActions);
  ASSERT_GT(text.size(), 2'000'000u);  // multi-MB, so that the limits are checked many times
  const Domain d = parse_domain(text, "big.pddl");
  EXPECT_EQ(d.actions.size(), static_cast<std::size_t>(kBigActions));
  EXPECT_EQ(d.actions.back().name, "act-14999");
}

TEST(ParseLimits, ZeroSecondLimitStopsTheDomainWithTheTypedError) {
  ParseOptions options;
  options.deadline = now();
  try {
    parse_domain(big_domain(kBigActions), "big.pddl", options);
    FAIL() << "no error";
  } catch (const ParseLimitExceeded& e) {
    EXPECT_EQ(e.limit(), ParseLimitExceeded::Limit::Time);
    EXPECT_EQ(e.file(), "big.pddl");
    EXPECT_STREQ(e.what(), "out of time while parsing big.pddl");
  }
}

TEST(ParseLimits, TinyMemoryLimitStopsTheDomainWithTheTypedError) {
  ParseOptions options;
  options.memory_limit_bytes = 1'000'000;  // below the 2 MB text alone
  try {
    parse_domain(big_domain(kBigActions), "big.pddl", options);
    FAIL() << "no error";
  } catch (const ParseLimitExceeded& e) {
    EXPECT_EQ(e.limit(), ParseLimitExceeded::Limit::Memory);
    EXPECT_STREQ(e.what(), "out of memory while parsing big.pddl");
  }
}

TEST(ParseLimits, AGenerousMemoryLimitDoesNotStopIt) {
  ParseOptions options;
  options.memory_limit_bytes = 1'000'000'000;
  EXPECT_EQ(parse_domain(big_domain(kBigActions), "big.pddl", options).actions.size(),
            static_cast<std::size_t>(kBigActions));
}

TEST(ParseLimits, ZeroSecondLimitStopsAProblemWithTheTypedError) {
  const Domain d = parse_domain(big_domain(1), "big.pddl");
  std::string text = "(define (problem p) (:domain big) (:init";
  constexpr int kFacts = 200000;  // ~2.4 MB
  for (int i = 0; i < kFacts; ++i) {
    text += " (q o" + std::to_string(i % 50) + " o" + std::to_string(i / 50 % 50) + ")";
  }
  text += ") (:goal (p o1)))";
  ParseOptions options;
  options.deadline = now();
  try {
    parse_problem(text, d, "p.pddl", options);
    FAIL() << "no error";
  } catch (const ParseLimitExceeded& e) {
    EXPECT_EQ(e.limit(), ParseLimitExceeded::Limit::Time);
    EXPECT_STREQ(e.what(), "out of time while parsing p.pddl");
  }
}

TEST(ParseLimits, LimitErrorsAreNotParseErrors) {
  // The CLI maps ParseError to 31/32 and ParseLimitExceeded to 23/22: neither may catch the other.
  ParseOptions options;
  options.deadline = now();
  bool parse_error = false;
  bool limit_error = false;
  try {
    parse_domain(big_domain(kBigActions), "big.pddl", options);
  } catch (const ParseError&) {
    parse_error = true;
  } catch (const ParseLimitExceeded&) {
    limit_error = true;
  }
  EXPECT_FALSE(parse_error);
  EXPECT_TRUE(limit_error);
}

TEST(ParseLimits, EveryLocationSharesOneFileName) {
  const Domain d = parse_domain(big_domain(3), "some/dir/big.pddl");
  ASSERT_EQ(d.actions.size(), 3u);
  EXPECT_EQ(d.actions[0].loc.file, "some/dir/big.pddl");
  EXPECT_EQ(&d.actions[0].loc.file.str(), &d.actions[2].precondition.children[1].loc.file.str());
  EXPECT_EQ(d.actions[2].precondition.children[1].loc.line, 15);
  EXPECT_EQ(d.actions[2].precondition.children[1].loc.column, 31);
  EXPECT_TRUE(SourceLocation{}.file.empty());
  EXPECT_EQ(SourceLocation{}.file.str(), "");
  const SourceLocation a{"a.pddl", 1, 2};
  EXPECT_EQ(a.file + ":", "a.pddl:");
}

TEST(ReaderTree, LongListsAndTheListsAfterThemKeepTheirItems) {
  // A list longer than any block, then short lists: each list's items must stay where they were.
  constexpr int kItems = 200000;
  std::string text = "(";
  for (int i = 0; i < kItems; ++i) text += "a" + std::to_string(i) + " ";
  text += "(b (c d)) (e))";
  detail::Document copy;
  {
    const detail::Document root = detail::read_document(text, "f");
    copy = root;  // the copy keeps the tree alive
  }
  ASSERT_EQ(copy.items.size(), static_cast<std::size_t>(kItems + 2));
  EXPECT_EQ(copy.items[0].text, "a0");
  EXPECT_EQ(copy.items[kItems - 1].text, "a199999");
  const detail::Node& b = copy.items[kItems];
  ASSERT_EQ(b.items.size(), 2u);
  EXPECT_EQ(b.items[0].text, "b");
  EXPECT_EQ(b.items[1].items[1].text, "d");
  EXPECT_EQ(copy.items[kItems + 1].items[0].text, "e");
  EXPECT_EQ(copy.items[kItems + 1].column, static_cast<int>(text.size()) - 3);
}

TEST(ReaderTree, ReleasingOneItemOfTheRootKeepsTheOthers) {
  const std::string text = "(define (a (b c) d) (e (f (g h))) x (i j))";
  const detail::Document root = detail::read_document(text, "f");
  ASSERT_EQ(root.items.size(), 5u);
  detail::release_items(root, 1);  // (a (b c) d)
  detail::release_items(root, 3);  // x: a word, nothing below it
  detail::release_items(root, 9);  // beyond the items: nothing
  EXPECT_EQ(root.items[0].text, "define");
  EXPECT_EQ(root.items[1].line, 1);
  EXPECT_EQ(root.items[1].column, 9);
  EXPECT_EQ(root.items[2].items[1].items[1].items[1].text, "h");
  EXPECT_EQ(root.items[3].text, "x");
  EXPECT_EQ(root.items[4].items[1].text, "j");
}

TEST(ReaderTree, ReleasingALaterItemKeepsAnEarlierOneThatSharesItsBlock) {
  // Both items' nodes go into the same block; the first is never released (as a section parsed
  // after the actions would be).
  std::string text = "(define (first (a b) c)";
  for (int i = 0; i < 50; ++i) text += " (long" + std::string(40, 'x') + " ?v)";  // a long list
  text += " (second (d e)))";
  const detail::Document root = detail::read_document(text, "f");
  ASSERT_EQ(root.items.size(), 53u);
  for (std::size_t i = 2; i < root.items.size(); ++i) detail::release_items(root, i);
  EXPECT_EQ(root.items[1].items[0].text, "first");
  EXPECT_EQ(root.items[1].items[1].items[1].text, "b");
  EXPECT_EQ(root.items[1].items[2].text, "c");
}

}  // namespace
}  // namespace tabula::pddl

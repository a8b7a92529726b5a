// Derived predicates (:derived rules) in the parser, the writer and the stratification check.
#include "tabula/pddl/derived.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/pddl_files.hpp"
#include "tabula/pddl/ast_equal.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"

namespace tabula::pddl {
namespace {

std::string domain_error(const std::string& text, bool* unsupported = nullptr) {
  try {
    parse_domain(text);
  } catch (const ParseError& e) {
    if (unsupported != nullptr) *unsupported = e.unsupported();
    return e.what();
  }
  return "no error";
}

/// A domain with predicates (p ?x) (q ?x) (r) and the given sections.
std::string domain_with(const std::string& sections) {
  return "(define (domain d) (:requirements :derived-predicates)\n"
         "  (:predicates (p ?x) (q ?x) (r))\n" + sections + ")";
}

TEST(Derived, RulesAreParsedWithTheirParametersAndBody) {
  const Domain d = read_domain_file(test::data_path("pddl/derived/reach/domain.pddl"));
  ASSERT_EQ(d.derived.size(), 1u);
  const DerivedRule& rule = d.derived[0];
  EXPECT_EQ(rule.head.predicate, "reachable");
  ASSERT_EQ(rule.head.args.size(), 1u);
  EXPECT_EQ(rule.head.args[0], "?x");
  ASSERT_EQ(rule.parameters.size(), 1u);
  EXPECT_EQ(rule.parameters[0].type, "node");
  EXPECT_EQ(rule.body.kind, Condition::Kind::Or);
  ASSERT_EQ(rule.body.children.size(), 2u);
  EXPECT_EQ(rule.body.children[1].kind, Condition::Kind::Exists);
  EXPECT_EQ(rule.loc.line, 8);
  EXPECT_EQ(rule.loc.column, 3);
}

TEST(Derived, SeveralRulesMayDefineOnePredicate) {
  const Domain d = parse_domain(domain_with("  (:derived (p ?x) (q ?x))\n  (:derived (p ?y) (r))"));
  ASSERT_EQ(d.derived.size(), 2u);
  EXPECT_EQ(d.derived[1].head.args[0], "?y");
}

TEST(Derived, WriterRoundTripsRules) {
  for (const char* file : {"reach/domain.pddl", "fire/domain.pddl", "colours/domain.pddl"}) {
    SCOPED_TRACE(file);
    const Domain d = read_domain_file(test::data_path(std::string("pddl/derived/") + file));
    const std::string text = write_domain(d);
    const Domain again = parse_domain(text, "written.pddl", ParseOptions{true});
    EXPECT_EQ(testing::first_difference(d, again), "") << text;
    if (!d.derived.empty()) {
      EXPECT_NE(text.find("(:derived ("), std::string::npos) << text;
    }
  }
}

TEST(Derived, StrataPutNegatedPredicatesBelow) {
  const Domain d = read_domain_file(test::data_path("pddl/derived/fire/domain.pddl"));
  const auto strata = derived_strata(d);
  ASSERT_EQ(strata.size(), 2u);
  EXPECT_EQ(strata.at("danger"), 0);
  EXPECT_EQ(strata.at("safe"), 1);
  // Positive recursion stays in one stratum.
  const Domain reach = read_domain_file(test::data_path("pddl/derived/reach/domain.pddl"));
  EXPECT_EQ(derived_strata(reach).at("reachable"), 0);
}

TEST(Derived, ImplyNegatesItsCondition) {
  // (imply (q ?x) ...) reads q negatively: p must lie above q.
  const Domain d = parse_domain(domain_with(
      "  (:derived (q ?x) (r))\n  (:derived (p ?x) (imply (q ?x) (r)))"));
  EXPECT_EQ(derived_strata(d).at("p"), 1);
}

TEST(Derived, RulesThatAreNotStratifiedAreUnsupported) {
  bool unsupported = false;
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x) (not (q ?x)))\n"
                                     "  (:derived (q ?x) (p ?x))"),
                         &unsupported),
            "domain.pddl:3:3: derived predicate p depends on its own negation (the :derived rules "
            "are not stratified; not supported)");
  EXPECT_TRUE(unsupported);
  // Directly: p ← not p.
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x) (and (q ?x) (not (p ?x))))"), &unsupported),
            "domain.pddl:3:3: derived predicate p depends on its own negation (the :derived rules "
            "are not stratified; not supported)");
  EXPECT_TRUE(unsupported);
}

TEST(Derived, MalformedRulesAreBadInput) {
  bool unsupported = true;
  EXPECT_EQ(domain_error(domain_with("  (:derived (s ?x) (q ?x))"), &unsupported),
            "domain.pddl:3:14: undeclared predicate s");
  EXPECT_FALSE(unsupported);
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x ?y) (q ?x))")),
            "domain.pddl:3:13: predicate p expects 1 argument, got 2");
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x) (q ?z))")),
            "domain.pddl:3:23: unbound variable ?z");
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x))")),
            "domain.pddl:3:3: expected (:derived (PREDICATE ?x ...) CONDITION)");
  EXPECT_EQ(domain_error(domain_with("  (:derived (p ?x) (q ?x))\n"
                                     "  (:action a :parameters (?x) :effect (p ?x))")),
            "domain.pddl:4:39: derived predicate p cannot be changed by an effect");
}

TEST(Derived, ProblemsCannotGiveDerivedAtomsInInit) {
  const Domain d = parse_domain(domain_with("  (:derived (p ?x) (q ?x))"));
  try {
    parse_problem("(define (problem x) (:domain d) (:objects o) (:init (p o)) (:goal (p o)))", d);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_FALSE(e.unsupported());
    EXPECT_STREQ(e.what(),
                 "problem.pddl:1:53: derived predicate p cannot be given in :init (it is computed "
                 "from the rules)");
  }
}

}  // namespace
}  // namespace tabula::pddl

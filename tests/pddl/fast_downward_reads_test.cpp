// What Fast Downward's translator reads in IPC domains, tabula reads the same way (issue 12's
// conformance corpus: storage, zenotravel, logistics00).
#include <gtest/gtest.h>

#include <string>

#include "tabula/pddl/parser.hpp"

namespace {

using tabula::pddl::Domain;
using tabula::pddl::parse_domain;
using tabula::pddl::parse_problem;

const tabula::pddl::TypeDecl& type_named(const Domain& domain, const std::string& name) {
  for (const auto& t : domain.types) {
    if (t.name == name) return t;
  }
  ADD_FAILURE() << "no type " << name;
  return domain.types.front();
}

// storage: "area - object" and later "area crate - surface": area is a surface.
TEST(FastDownwardReads, ATypeDeclaredAgainGetsItsMoreSpecificParent) {
  const Domain d = parse_domain(
      "(define (domain storage) (:requirements :typing)\n"
      " (:types hoist surface place area - object container depot - place\n"
      "   storearea transitarea - area area crate - surface)\n"
      " (:predicates (on ?c - crate ?s - storearea)))");
  EXPECT_EQ(type_named(d, "area").parent, "surface");
  EXPECT_EQ(type_named(d, "storearea").parent, "area");
  int areas = 0;
  for (const auto& t : d.types) areas += t.name == "area" ? 1 : 0;
  EXPECT_EQ(areas, 1);
  // The same parent twice, or object after a parent, changes nothing.
  const Domain again = parse_domain("(define (domain d) (:types b - object a - b a - b c a))");
  EXPECT_EQ(type_named(again, "a").parent, "b");
  EXPECT_EQ(again.types.size(), 3u);
}

// zenotravel: "(aircraft?a)" is the atom (aircraft ?a).
TEST(FastDownwardReads, AVariableRightAfterANameIsItsOwnToken) {
  const Domain d = parse_domain(
      "(define (domain z) (:predicates (aircraft ?x) (at ?x ?y))\n"
      " (:action fly :parameters (?a ?c) :precondition (and (aircraft?a) (at ?a ?c))\n"
      "  :effect (not (at ?a ?c))))");
  ASSERT_EQ(d.actions.size(), 1u);
  const tabula::pddl::Domain reparsed = parse_domain(
      "(define (domain z) (:predicates (aircraft ?x) (at ?x ?y))\n"
      " (:action fly :parameters (?a ?c) :precondition (and (aircraft ?a) (at ?a ?c))\n"
      "  :effect (not (at ?a ?c))))");
  EXPECT_EQ(d.actions[0].parameters.size(), reparsed.actions[0].parameters.size());
  // A '?' inside a name still splits it: "(p a?b)" is (p a ?b), and ?b is unbound here.
  EXPECT_THROW(parse_domain("(define (domain z) (:constants a) (:predicates (p ?x ?y))\n"
                            " (:action x :effect (p a?b)))"),
               tabula::pddl::ParseError);
}

// logistics00: "(in ?obj ?obj)" declares a binary predicate (the names are placeholders).
TEST(FastDownwardReads, APredicateDeclarationMayRepeatAVariableName) {
  const Domain d = parse_domain(
      "(define (domain l) (:predicates (in ?obj ?obj) (at ?x ?y))\n"
      " (:action load :parameters (?p ?t) :precondition (at ?p ?t) :effect (in ?p ?t)))");
  ASSERT_EQ(d.predicates.size(), 2u);
  EXPECT_EQ(d.predicates[0].parameters.size(), 2u);
  const auto problem = parse_problem(
      "(define (problem p) (:domain l) (:objects a b) (:init (at a b)) (:goal (in a b)))", d);
  EXPECT_EQ(problem.objects.size(), 2u);
}

// storage: "(in ?x - (either storearea crate) ?p - place)": in a declaration a union type reads
// as its members' nearest common ancestor (nothing is grounded over declared predicate types).
TEST(FastDownwardReads, AnEitherTypeInAPredicateDeclarationIsItsMembersCommonAncestor) {
  const Domain d = parse_domain(
      "(define (domain storage) (:requirements :typing)\n"
      " (:types hoist surface place area - object container depot - place\n"
      "   storearea transitarea - area area crate - surface)\n"
      " (:predicates (in ?x - (either storearea crate) ?p - place)\n"
      "   (apart ?x - (either crate hoist)) (one ?x - (either depot)) (two ?x - (either area storearea)))\n"
      " (:functions (weight ?x - (either container depot))))");
  ASSERT_EQ(d.predicates.size(), 4u);
  EXPECT_EQ(d.predicates[0].parameters[0].type, "surface");  // storearea < area < surface > crate
  EXPECT_EQ(d.predicates[0].parameters[1].type, "place");
  EXPECT_EQ(d.predicates[1].parameters[0].type, "object");   // unrelated roots
  EXPECT_EQ(d.predicates[2].parameters[0].type, "depot");    // one member: itself
  EXPECT_EQ(d.predicates[3].parameters[0].type, "area");     // a member above the other
  ASSERT_EQ(d.functions.size(), 1u);
  EXPECT_EQ(d.functions[0].parameters[0].type, "place");
  // Its members must be declared types.
  try {
    parse_domain("(define (domain d) (:types t) (:predicates (p ?x - (either t nope))))");
    FAIL() << "expected a ParseError";
  } catch (const tabula::pddl::ParseError& e) {
    EXPECT_FALSE(e.unsupported());
    EXPECT_NE(std::string(e.what()).find("undeclared type nope"), std::string::npos) << e.what();
  }
}

}  // namespace

// Long conjunctions (the preconditions of grounded domains: hundreds of literals, nested ands,
// repeated literals, sometimes p and (not p)) are grounded by merging the single-disjunct
// children in batches. The result must be what the child-by-child merge gives: here the same
// precondition behind a two-way disjunction (which takes the child-by-child path, the
// accumulated DNF having two disjuncts) is the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"

namespace tabula::planner {
namespace {

constexpr int kAtoms = 40;           // few atoms for many literals: repeats are frequent
constexpr int kMaxLiterals = 300;    // beyond the batch size of the merge, several batches
constexpr int kTrials = 60;

struct Literal {
  int atom = 0;
  bool negated = false;
};

std::string text(const Literal& l) {
  const std::string atom = "(p" + std::to_string(l.atom) + ")";
  return l.negated ? "(not " + atom + ")" : atom;
}

/// The literals as nested conjunctions: groups of 1–3 literals, some wrapped in (and …).
std::string conjunction(const std::vector<Literal>& literals, std::mt19937& random) {
  std::string out = "(and";
  std::size_t i = 0;
  while (i < literals.size()) {
    const std::size_t group = std::min<std::size_t>(1 + random() % 3, literals.size() - i);
    if (group == 1) {
      out += " " + text(literals[i]);
    } else {
      out += " (and";
      for (std::size_t k = 0; k < group; ++k) out += " " + text(literals[i + k]);
      out += ")";
    }
    i += group;
  }
  return out + ")";
}

std::string domain_text(const std::string& precondition) {
  std::string predicates;
  std::string all_atoms;
  for (int a = 0; a < kAtoms; ++a) {
    predicates += " (p" + std::to_string(a) + ")";
    all_atoms += " (p" + std::to_string(a) + ")";
  }
  return "(define (domain d) (:requirements :strips :negative-preconditions "
         ":disjunctive-preconditions)\n (:predicates" + predicates + " (a) (b) (done))\n"
         " (:action reset :parameters () :precondition (and) :effect (and (a) (b)" + all_atoms +
         "))\n (:action act :parameters () :precondition " + precondition +
         " :effect (done)))\n";
}

std::string problem_text() {
  // Nothing true initially: every literal can hold (reset adds them all), none always does.
  return "(define (problem q) (:domain d) (:init) (:goal (done)))\n";
}

/// The precondition of every operator named `act`, as sets of fact names.
std::set<std::set<std::string>> act_preconditions(const std::string& precondition) {
  const pddl::Domain domain = pddl::parse_domain(domain_text(precondition), "d.pddl");
  const pddl::Problem problem = pddl::parse_problem(problem_text(), domain, "q.pddl");
  const Task task = ground(domain, problem);
  std::set<std::set<std::string>> out;
  for (const Operator& op : task.operators) {
    if (op.name != "act") continue;
    std::set<std::string> names;
    for (FactId f : op.pre) names.insert(task.facts[static_cast<std::size_t>(f)].name);
    out.insert(names);
  }
  return out;
}

TEST(LongConjunction, SameAsTheChildByChildMerge) {
  std::mt19937 random(12);
  int contradictory = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const int n = 1 + static_cast<int>(random() % kMaxLiterals);
    std::vector<bool> polarity(kAtoms);
    for (int a = 0; a < kAtoms; ++a) polarity[static_cast<std::size_t>(a)] = random() % 2 == 0;
    std::vector<Literal> literals;
    for (int i = 0; i < n; ++i) {
      const int atom = static_cast<int>(random() % kAtoms);
      literals.push_back({atom, polarity[static_cast<std::size_t>(atom)]});
    }
    // A third of the trials contain p and (not p) somewhere.
    const bool contradiction = trial % 3 == 0;
    if (contradiction) {
      Literal flipped = literals[random() % literals.size()];
      flipped.negated = !flipped.negated;
      literals.insert(literals.begin() + static_cast<std::ptrdiff_t>(random() % literals.size()),
                      flipped);
    }
    const std::string flat = conjunction(literals, random);
    const auto fast = act_preconditions(flat);
    const auto reference = act_preconditions("(and (or (a) (b)) " + flat + ")");
    if (contradiction) {
      ++contradictory;
      EXPECT_TRUE(fast.empty()) << flat;
      EXPECT_TRUE(reference.empty()) << flat;
      continue;
    }
    ASSERT_EQ(fast.size(), 1u) << flat;
    ASSERT_EQ(reference.size(), 2u) << flat;
    std::set<std::set<std::string>> expected;
    for (const std::string extra : {"(a)", "(b)"}) {
      std::set<std::string> names = *fast.begin();
      names.insert(extra);
      expected.insert(names);
    }
    EXPECT_EQ(reference, expected) << flat;
    // Every distinct literal is there once.
    std::set<std::string> distinct;
    for (const Literal& l : literals) distinct.insert(text(l));
    EXPECT_EQ(fast.begin()->size(), distinct.size()) << flat;
  }
  EXPECT_EQ(contradictory, kTrials / 3);
}

TEST(LongConjunction, ForallOverManyObjectsIsTheExplicitConjunction) {
  constexpr int kObjects = 150;
  std::string objects;
  std::string explicit_literals;
  for (int o = 0; o < kObjects; ++o) {
    objects += " o" + std::to_string(o);
    explicit_literals += " (not (q o" + std::to_string(o) + ")) (r o" + std::to_string(o % 7) + ")";
  }
  auto preconditions = [&](const std::string& precondition) {
    // The objects are the domain's constants, so that an action may name them.
    const std::string domain_text =
        "(define (domain d) (:requirements :strips :typing :negative-preconditions "
        ":universal-preconditions) (:types obj) (:constants" + objects + " - obj)\n"
        " (:predicates (q ?x - obj) (r ?x - obj) (done))\n"
        " (:action mark :parameters (?x - obj) :precondition (and) :effect (and (q ?x) (r ?x)))\n"
        " (:action act :parameters () :precondition " + precondition + " :effect (done)))\n";
    const pddl::Domain domain = pddl::parse_domain(domain_text, "d.pddl");
    const pddl::Problem problem = pddl::parse_problem(
        "(define (problem q) (:domain d) (:init) (:goal (done)))\n",
        domain, "q.pddl");
    const Task task = ground(domain, problem);
    std::vector<std::set<std::string>> out;
    for (const Operator& op : task.operators) {
      if (op.name != "act") continue;
      std::set<std::string> names;
      for (FactId f : op.pre) names.insert(task.facts[static_cast<std::size_t>(f)].name);
      out.push_back(names);
    }
    return out;
  };
  const auto quantified = preconditions(
      "(forall (?o - obj) (and (not (q ?o)) (r o" + std::string("0") + ")))");
  ASSERT_EQ(quantified.size(), 1u);
  EXPECT_EQ(quantified[0].size(), static_cast<std::size_t>(kObjects) + 1);
  EXPECT_TRUE(quantified[0].count("(not (q o149))"));
  EXPECT_TRUE(quantified[0].count("(r o0)"));
  const auto listed = preconditions("(and" + explicit_literals + ")");
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].size(), static_cast<std::size_t>(kObjects) + 7);
  // With a contradiction inside the quantifier's expansion, the operator is dropped.
  EXPECT_TRUE(preconditions("(forall (?o - obj) (and (not (q ?o)) (q o77)))").empty());
}

}  // namespace
}  // namespace tabula::planner

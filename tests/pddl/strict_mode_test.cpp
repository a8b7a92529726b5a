// Strict mode (ParseOptions::strict): what the PDDL 3.1 grammar does not allow is rejected, the
// lenient default still accepts it, and what the writer prints is always strict PDDL, for every
// bundled file and for the grounded twin of the table-clearing domain (VAL rejects nested effect
// conjunctions, which the grounded writer used to produce).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/pddl_files.hpp"
#include "tabula/pddl/instantiate.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"

namespace tabula::pddl {
namespace {

const ParseOptions kStrict{.strict = true};

/// The message of parsing `text` as a domain, "" when it parses.
std::string domain_error(const std::string& text, const ParseOptions& options) {
  try {
    parse_domain(text, "domain.pddl", options);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

/// A domain with one action whose effect is EFF (line 4, column 12).
std::string with_effect(const std::string& eff) {
  return "(define (domain d)\n"
         "  (:predicates (p) (q) (r ?x))\n"
         "  (:action a :parameters ()\n"
         "   :effect " + eff + "))\n";
}

const std::string kSuffix = " (strict mode: not in the PDDL 3.1 grammar)";

TEST(StrictMode, RejectsNestedEffectConjunctions) {
  const std::string text = with_effect("(and (p) (and (q) (not (p))))");
  EXPECT_EQ(domain_error(text, {}), "");
  EXPECT_EQ(domain_error(text, kStrict),
            "domain.pddl:4:21: an effect conjunction (and ...) inside an effect conjunction" +
                kSuffix);
}

TEST(StrictMode, RejectsForallWhenAndNestedAndInsideWhen) {
  EXPECT_EQ(domain_error(with_effect("(when (p) (and (q) (not (p))))"), kStrict), "");
  EXPECT_EQ(domain_error(with_effect("(when (p) (q))"), kStrict), "");
  const std::string forall = with_effect("(when (p) (forall (?x) (r ?x)))");
  EXPECT_EQ(domain_error(forall, {}), "");
  EXPECT_EQ(domain_error(forall, kStrict),
            "domain.pddl:4:22: (forall ...) inside the effect of a when" + kSuffix);
  EXPECT_EQ(domain_error(with_effect("(when (p) (and (when (q) (p))))"), kStrict),
            "domain.pddl:4:27: (when ...) inside the effect of a when" + kSuffix);
  EXPECT_EQ(domain_error(with_effect("(when (p) (and (and (q))))"), kStrict),
            "domain.pddl:4:27: (and ...) inside the effect of a when" + kSuffix);
}

TEST(StrictMode, EmptyListOnlyAsTheWholePreconditionOrEffect) {
  EXPECT_EQ(domain_error(with_effect("()"), kStrict), "");
  const std::string nested = with_effect("(and (p) ())");
  EXPECT_EQ(domain_error(nested, {}), "");
  EXPECT_EQ(domain_error(nested, kStrict), "domain.pddl:4:21: empty effect ()" + kSuffix);
  const std::string text =
      "(define (domain d) (:predicates (p))\n"
      "  (:action a :parameters () :precondition (and (p) ()) :effect (p)))";
  EXPECT_EQ(domain_error(text, {}), "");
  EXPECT_EQ(domain_error(text, kStrict), "domain.pddl:2:52: empty condition ()" + kSuffix);
}

TEST(StrictMode, SectionAndFieldOrder) {
  const std::string sections = "(define (domain d) (:predicates (p)) (:requirements :strips))";
  EXPECT_EQ(domain_error(sections, {}), "");
  EXPECT_EQ(domain_error(sections, kStrict),
            "domain.pddl:1:38: section :requirements out of order" + kSuffix);
  const std::string after_action =
      "(define (domain d) (:action a :parameters () :effect (and)) (:predicates (p)))";
  EXPECT_EQ(domain_error(after_action, {}), "");
  EXPECT_EQ(domain_error(after_action, kStrict),
            "domain.pddl:1:61: section :predicates out of order" + kSuffix);
  const std::string fields =
      "(define (domain d) (:predicates (p)) (:action a :effect (p) :parameters ()))";
  EXPECT_EQ(domain_error(fields, {}), "");
  EXPECT_EQ(domain_error(fields, kStrict),
            "domain.pddl:1:61: action field :parameters out of order" + kSuffix);
  const std::string no_parameters = "(define (domain d) (:predicates (p)) (:action a :effect (p)))";
  EXPECT_EQ(domain_error(no_parameters, {}), "");
  EXPECT_EQ(domain_error(no_parameters, kStrict),
            "domain.pddl:1:38: action a without :parameters" + kSuffix);

  const Domain domain = parse_domain(with_effect("(p)"));
  const std::string problem = "(define (problem x) (:domain d) (:goal (p)) (:init))";
  EXPECT_NO_THROW(parse_problem(problem, domain));
  try {
    parse_problem(problem, domain, "problem.pddl", kStrict);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), ("problem.pddl:1:45: section :init out of order" + kSuffix).c_str());
    EXPECT_FALSE(e.unsupported());
  }
}

TEST(Writer, FlattensNestedEffectConjunctions) {
  Effect inner;  // (and (q) (and))
  inner.children.resize(2);
  inner.children[0].kind = Effect::Kind::Add;
  inner.children[0].atom.predicate = "q";
  Effect when;
  when.kind = Effect::Kind::When;
  when.condition->kind = Condition::Kind::Atom;
  when.condition->atom.predicate = "p";
  when.children = {inner};
  Effect top;  // (and (p) (and (q) (and)) (when (p) (and (q) (and))))
  top.children.resize(1);
  top.children[0].kind = Effect::Kind::Add;
  top.children[0].atom.predicate = "p";
  top.children.push_back(inner);
  top.children.push_back(when);
  EXPECT_EQ(write_effect(top), "(and (p) (q) (when (p) (q)))");
  Effect forall;
  forall.kind = Effect::Kind::Forall;
  forall.variables = {TypedName{"?x", "object", {}}};
  forall.children = {top.children[0], inner};
  EXPECT_EQ(write_effect(forall), "(forall (?x) (and (p) (q)))");
}

TEST(Writer, LiftsForallAndWhenOutOfWhen) {
  const Domain domain = parse_domain(
      "(define (domain d) (:predicates (p) (q) (r ?x))\n"
      "  (:action a :parameters ()\n"
      "   :effect (when (p) (and (q) (forall (?x) (r ?x)) (when (q) (and (not (p))))))))");
  const std::string effect = write_effect(domain.actions[0].effect);
  EXPECT_EQ(effect,
            "(and (when (p) (q)) (forall (?x) (when (p) (r ?x))) (when (and (p) (q)) (not (p))))");
  const Domain strict = parse_domain(write_domain(domain), "written", kStrict);
  EXPECT_EQ(write_effect(strict.actions[0].effect), effect);
}

/// Every bundled file: parse (lenient), write, and parse the output in strict mode, which must
/// give the same number of actions, objects and init atoms.
TEST(Writer, OutputOfEveryBundledFileIsStrictPddl) {
  namespace fs = std::filesystem;
  std::map<fs::path, std::vector<fs::path>> files_by_dir;
  for (const auto& entry :
       fs::recursive_directory_iterator(std::string(TABULA_TEST_DATA_DIR) + "/pddl")) {
    if (entry.is_regular_file() && entry.path().extension() == ".pddl") {
      files_by_dir[entry.path().parent_path()].push_back(entry.path());
    }
  }
  int domains = 0;
  int problems = 0;
  for (const auto& [dir, files] : files_by_dir) {
    for (const fs::path& problem_path : files) {
      const std::string stem = problem_path.stem().string();
      if (stem == "domain" || stem.ends_with("-domain")) continue;
      const fs::path own = dir / (stem + "-domain.pddl");
      const fs::path domain_path = fs::exists(own) ? own : dir / "domain.pddl";
      SCOPED_TRACE(problem_path.string());
      const Domain domain = read_domain_file(domain_path);
      const Problem problem = read_problem_file(problem_path, domain);
      const Domain strict_domain = parse_domain(write_domain(domain), "written", kStrict);
      const Problem strict_problem =
          parse_problem(write_problem(problem), strict_domain, "written", kStrict);
      EXPECT_EQ(strict_domain.actions.size(), domain.actions.size());
      EXPECT_EQ(strict_problem.objects.size(), problem.objects.size());
      EXPECT_EQ(strict_problem.init.size(), problem.init.size());
      ++problems;
      domains += domain_path == own ? 1 : 0;
    }
  }
  EXPECT_GE(problems, 30);  // the bundled set: 50 files, a few of them domains
  EXPECT_GE(domains, 6);    // the grounded table-clearing domains
}

TEST(Writer, GroundedTableClearingTwinIsStrictPddl) {
  for (const char* problem_file : {"n5-s1.pddl", "n7-s2.pddl"}) {
    SCOPED_TRACE(problem_file);
    const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                              std::string("pddl/table-clearing/lifted/") + problem_file);
    const GroundedPddl g = ground_to_parameterless(p.domain, p.problem);
    const std::string domain_text = write_domain(g.domain);
    EXPECT_EQ(domain_text.find("(and (and"), std::string::npos);
    const Domain d = parse_domain(domain_text, "grounded-domain.pddl", kStrict);
    const Problem q = parse_problem(write_problem(g.problem), d, "grounded-problem.pddl", kStrict);
    EXPECT_EQ(d.actions.size(), g.domain.actions.size());
    EXPECT_EQ(q.init.size(), g.problem.init.size());
  }
}

}  // namespace
}  // namespace tabula::pddl

// The smallest program using tabula as a library: read a PDDL domain and problem, find a
// cost-optimal plan (A* with LM-cut), print it.
//
//   solve_pddl DOMAIN.pddl PROBLEM.pddl
#include <iostream>

#include "tabula/pddl/parser.hpp"
#include "tabula/planner/planner.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: solve_pddl DOMAIN.pddl PROBLEM.pddl\n";
    return 2;
  }
  try {
    const auto domain = tabula::pddl::read_domain_file(argv[1]);
    const auto problem = tabula::pddl::read_problem_file(argv[2], domain);
    const tabula::planner::PlannerResult r = tabula::planner::plan(domain, problem);
    if (r.status != tabula::planner::SearchStatus::Solved) {
      std::cout << "no plan: " << tabula::planner::to_string(r.status) << "\n";
      return 1;
    }
    for (const auto& step : r.plan) std::cout << tabula::planner::format_step(step) << "\n";
    std::cout << "; cost = " << r.cost << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}

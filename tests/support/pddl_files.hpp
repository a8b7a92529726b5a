// Test support: reading the bundled benchmark files under tests/data/pddl.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tabula/pddl/parser.hpp"

namespace tabula::test {

inline std::string data_path(const std::string& relative) {
  return std::string(TABULA_TEST_DATA_DIR) + "/" + relative;
}

struct LoadedProblem {
  pddl::Domain domain;
  pddl::Problem problem;
};

inline LoadedProblem load(const std::string& domain_rel, const std::string& problem_rel) {
  LoadedProblem p;
  p.domain = pddl::read_domain_file(data_path(domain_rel));
  p.problem = pddl::read_problem_file(data_path(problem_rel), p.domain);
  return p;
}

/// Rows of a tab-separated file with a header line, as maps from column name to value.
inline std::vector<std::map<std::string, std::string>> read_tsv(const std::string& relative) {
  std::ifstream in(data_path(relative));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, '\t')) out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace tabula::test

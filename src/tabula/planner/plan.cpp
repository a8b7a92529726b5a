#include "tabula/planner/plan.hpp"

#include <cctype>
#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include "tabula/pddl/lexer.hpp"

namespace tabula::planner {
namespace {

using pddl::detail::abbreviate;

constexpr char kCommentStart = ';';
constexpr std::string_view kCostKeyword = "cost";
constexpr std::string_view kWhitespace = " \t\r\f\v";

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(kWhitespace);
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(kWhitespace);
  return s.substr(first, last - first + 1);
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& message) {
  throw PlanParseError(file + ":" + std::to_string(line) + ": " + message);
}

/// Splits on runs of whitespace.
std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) words.emplace_back(s.substr(start, i - start));
  }
  return words;
}

/// A comment "; cost = N ..." (any case, any spacing) sets *cost. Other comments are ignored,
/// but a comment that starts like a cost statement must carry a valid cost.
void read_cost_comment(std::string_view comment, const std::string& file, int line,
                       std::optional<Cost>* cost) {
  std::string_view rest = trim(comment.substr(1));
  if (rest.size() < kCostKeyword.size() ||
      to_lower(rest.substr(0, kCostKeyword.size())) != kCostKeyword) {
    return;
  }
  rest = trim(rest.substr(kCostKeyword.size()));
  if (rest.empty() || rest.front() != '=') return;  // e.g. "; costs are unit" is just a comment
  rest = trim(rest.substr(1));
  Cost value = 0;
  const char* begin = rest.data();
  const char* end = rest.data() + rest.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    const std::string_view digits = rest.substr(0, static_cast<std::size_t>(ptr - begin));
    fail(file, line,
         "stated cost " + abbreviate(digits) + " is beyond the 64-bit integer range (9.2e18)");
  }
  if (ec != std::errc() || ptr == begin || rest.front() == '-' || (ptr != end && !is_space(*ptr))) {
    fail(file, line, "expected a non-negative integer after '; cost ='");
  }
  if (cost != nullptr) *cost = value;
}

}  // namespace

std::string format_step(const PlanStep& step) {
  std::string out = "(" + step.action;
  for (const std::string& arg : step.args) out += " " + arg;
  out += ")";
  return out;
}

std::string format_ipc_plan(const std::vector<PlanStep>& steps, Cost cost, bool uses_action_costs) {
  std::string out;
  for (const PlanStep& step : steps) out += format_step(step) + "\n";
  out += "; cost = " + std::to_string(cost) +
         (uses_action_costs ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

std::vector<PlanStep> parse_ipc_plan(std::string_view text, const std::string& file,
                                     std::optional<Cost>* stated_cost) {
  std::vector<PlanStep> steps;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t newline = text.find('\n', pos);
    const std::size_t line_end = newline == std::string_view::npos ? text.size() : newline;
    const std::string_view line = trim(text.substr(pos, line_end - pos));
    pos = line_end + 1;
    ++line_number;

    if (line.empty()) continue;
    if (line.front() == kCommentStart) {
      read_cost_comment(line, file, line_number, stated_cost);
      continue;
    }
    if (line.front() != '(') fail(file, line_number, "expected '(action arg ...)'");
    const std::size_t close = line.find(')');
    if (close == std::string_view::npos) fail(file, line_number, "missing ')'");
    const std::string_view inside = line.substr(1, close - 1);
    if (inside.find('(') != std::string_view::npos) {
      fail(file, line_number, "unexpected '(' inside a step");
    }
    const std::string_view after = trim(line.substr(close + 1));
    if (!after.empty() && after.front() != kCommentStart) {
      fail(file, line_number, "unexpected text after ')'");
    }
    std::vector<std::string> words = split_words(to_lower(inside));
    if (words.empty()) fail(file, line_number, "empty step '()'");
    PlanStep step;
    step.action = std::move(words.front());
    step.args.assign(std::make_move_iterator(words.begin() + 1),
                     std::make_move_iterator(words.end()));
    steps.push_back(std::move(step));
  }
  return steps;
}

std::vector<PlanStep> plan_steps(const Task& task, const std::vector<OperatorId>& operators) {
  std::vector<PlanStep> steps;
  for (const OperatorId id : operators) {
    const Operator& op = task.operators.at(static_cast<std::size_t>(id));
    if (op.artificial) continue;
    std::vector<std::string> words = split_words(op.name);
    if (words.empty()) {
      throw std::invalid_argument("plan_steps: operator " + std::to_string(id) + " has no name");
    }
    PlanStep step;
    step.action = std::move(words.front());
    step.args.assign(std::make_move_iterator(words.begin() + 1),
                     std::make_move_iterator(words.end()));
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace tabula::planner

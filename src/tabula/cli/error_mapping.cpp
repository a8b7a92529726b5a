#include "error_mapping.hpp"

#include <cstdio>
#include <iostream>
#include <new>
#include <stdexcept>

#include "exit_codes.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/plan.hpp"

namespace tabula::cli {
namespace {

MappedError map_exception(const std::exception_ptr& error, StageErrors stage_errors) {
  if (stage_errors != nullptr) {
    if (std::optional<MappedError> mapped = stage_errors(error)) return *std::move(mapped);
  }
  try {
    std::rethrow_exception(error);
  } catch (const common::OutputError& e) {
    return {kOutputError, e.what()};
  } catch (const pddl::ParseError& e) {
    return {e.unsupported() ? kUnsupported : kInputError, e.what()};
  } catch (const planner::PlanParseError& e) {
    return {kInputError, e.what()};
  } catch (const planner::GroundingError& e) {
    return {e.unsupported() ? kUnsupported : kInputError, e.what()};
  } catch (const pddl::ParseLimitExceeded& e) {
    return {e.limit() == pddl::ParseLimitExceeded::Limit::Time ? kOutOfTime : kOutOfMemory,
            e.what()};
  } catch (const planner::GroundingLimitExceeded& e) {
    return {e.limit() == planner::GroundingLimitExceeded::Limit::Time ? kOutOfTime : kOutOfMemory,
            e.what()};
  } catch (const planner::UnsupportedTask& e) {
    return {kUnsupported, e.what()};
  } catch (const std::bad_alloc&) {
    return {kOutOfMemory, "out of memory"};
  } catch (const std::length_error& e) {
    // A size beyond what a container can hold: memory, not a malformed file.
    return {kOutOfMemory, std::string("out of memory (") + e.what() + ")"};
  } catch (const std::exception& e) {
    return {kInternalError, std::string("internal error (please report it): ") + e.what()};
  } catch (...) {
    return {kInternalError, "internal error (please report it): an unknown exception"};
  }
}

}  // namespace

std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

int report_exception(const std::string& command, const std::exception_ptr& error,
                     StageErrors stage_errors) {
  const MappedError mapped = map_exception(error, stage_errors);
  std::cerr << "tabula " << command << ": " << one_line(mapped.message) << "\n";
  return mapped.code;
}

}  // namespace tabula::cli

#include "tabula/pddl/ast.hpp"

#include <mutex>
#include <ostream>
#include <unordered_set>

namespace tabula::pddl {
namespace {

/// The interned names: set nodes never move, so pointers to their strings stay valid. Never
/// destroyed, so that a FileName held by a static object stays valid at exit too.
struct Names {
  std::mutex mutex;
  std::unordered_set<std::string> set;
};

Names& names() {
  static Names* const instance = new Names();  // NOLINT(cppcoreguidelines-owning-memory)
  return *instance;
}

const std::string* intern(std::string_view name) {
  if (name.empty()) return nullptr;
  Names& n = names();
  const std::lock_guard<std::mutex> lock(n.mutex);
  return &*n.set.emplace(name).first;
}

}  // namespace

const std::string& FileName::empty_name() {
  static const std::string* const empty = new std::string();  // NOLINT: never destroyed
  return *empty;
}

FileName::FileName(const std::string& name) : name_(intern(name)) {}
FileName::FileName(std::string_view name) : name_(intern(name)) {}
FileName::FileName(const char* name) : name_(intern(name)) {}

std::ostream& operator<<(std::ostream& out, const FileName& name) { return out << name.str(); }

}  // namespace tabula::pddl

// Loading the PCL module (pcl_module.hpp) on first use: dlopen, once, never unloaded.
#include "tabula/perception/pcl_module.hpp"

#include <dlfcn.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <system_error>

namespace tabula::perception::pcl_module {
namespace {

namespace fs = std::filesystem;

// Set by CMake (src/tabula/perception/CMakeLists.txt): the module's file name, the directory
// it is installed in relative to the programs' (bin/ → libexec/tabula/) and absolute.
constexpr const char* kModuleName = TABULA_PCL_MODULE_NAME;
constexpr const char* kModuleDirFromPrograms = TABULA_PCL_MODULE_DIR_FROM_PROGRAMS;
constexpr const char* kInstalledModuleDir = TABULA_PCL_MODULE_INSTALLED_DIR;

std::atomic<bool> g_loaded{false};

std::vector<fs::path> candidate_paths() {
  std::vector<fs::path> paths;
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = program.parent_path();
    paths.push_back(dir / kModuleName);
    paths.push_back((dir / kModuleDirFromPrograms / kModuleName).lexically_normal());
  }
  paths.push_back(fs::path(kInstalledModuleDir) / kModuleName);
  return paths;
}

const Functions& load() {
  std::string tried;
  for (const fs::path& path : candidate_paths()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path.string();
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      throw PclModuleError("cannot load tabula's PCL module " + path.string() + ": " +
                               (why != nullptr ? why : "unknown reason"));
    }
    using Entry = const Functions* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kEntryPoint));
    const Functions* functions = entry != nullptr ? entry() : nullptr;
    if (functions == nullptr || functions->abi_version != kAbiVersion) {
      throw PclModuleError(path.string() + " is not this version of tabula's PCL module");
    }
    g_loaded = true;
    return *functions;
  }
  throw PclModuleError("perception needs tabula's PCL module (" + std::string(kModuleName) +
                           "), not found in " + tried);
}

}  // namespace

const Functions& functions() {
  static const Functions& loaded_functions = load();  // thread-safe, once
  return loaded_functions;
}

bool loaded() { return g_loaded; }

}  // namespace tabula::perception::pcl_module

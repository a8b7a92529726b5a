// Loading the PCL module (pcl_module.hpp) on first use: dlopen, once, never unloaded.
#include "tabula/perception/pcl_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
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
/// The environment variable naming the module's file, ahead of every other place.
constexpr const char* kModuleVariable = "TABULA_PCL_MODULE";

std::atomic<bool> g_loaded{false};

/// The environment's override, then beside the program, then <libexec>/tabula relative to the
/// program's directory, then the configured prefix; each path once.
std::vector<fs::path> candidate_paths() {
  std::vector<fs::path> paths;
  const auto add = [&paths](const fs::path& path) {
    const fs::path normal = path.lexically_normal();
    if (std::find(paths.begin(), paths.end(), normal) == paths.end()) paths.push_back(normal);
  };
  if (const char* chosen = std::getenv(kModuleVariable); chosen != nullptr && *chosen != '\0') {
    add(chosen);
  }
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = program.parent_path();
    add(dir / kModuleName);
    add(dir / kModuleDirFromPrograms / kModuleName);
  }
  add(fs::path(kInstalledModuleDir) / kModuleName);
  return paths;
}

/// The module's functions at `path`, or why not.
const Functions* try_load(const fs::path& path, std::string& why) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    why = "no such file";
    return nullptr;
  }
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = ::dlerror();
    why = error != nullptr ? error : "cannot be loaded";
    return nullptr;
  }
  using Entry = const Functions* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kEntryPoint));
  const Functions* functions = entry != nullptr ? entry() : nullptr;
  if (functions == nullptr || functions->abi_version != kAbiVersion ||
      functions->point_cloud_bytes != sizeof(PointCloud) ||
      functions->plane_request_bytes != sizeof(PlaneRequest)) {
    why = "not this version of tabula's PCL module";
    ::dlclose(handle);
    return nullptr;
  }
  return functions;  // never unloaded
}

const Functions& load() {
  std::string tried;
  for (const fs::path& path : candidate_paths()) {
    std::string why;
    if (const Functions* functions = try_load(path, why)) {
      g_loaded = true;
      return *functions;
    }
    tried += (tried.empty() ? "" : "; ") + path.string() + " (" + why + ")";
  }
  throw PclModuleError("perception needs tabula's PCL module (" + std::string(kModuleName) +
                       "): tried " + tried);
}

}  // namespace

const Functions& functions() {
  static const Functions& loaded_functions = load();  // thread-safe, once
  return loaded_functions;
}

bool loaded() { return g_loaded; }

}  // namespace tabula::perception::pcl_module

cmake_minimum_required(VERSION 3.22)
project(tabula VERSION 0.1.0 DESCRIPTION "Planning pushes and grasps to clear a cluttered table"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TABULA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TABULA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TABULA_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(TABULA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TABULA_WERROR "Treat warnings as errors" OFF)
option(TABULA_STATIC_CORE "Link the core tabula program (solve) statically (src/tabula/cli)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings for our own targets only (not for imported headers).
add_library(tabula_warnings INTERFACE)
target_compile_options(tabula_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# GCC 12 at -O2/-O3 reports false positives inside libstdc++: -Wrestrict for
# `"literal" + std::string` (GCC bug 105329) and -Wmaybe-uninitialized for a default-constructed
# std::function member of a temporary (seen with PlannerOptions{}). They are not about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tabula_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(TABULA_WERROR)
  target_compile_options(tabula_warnings INTERFACE -Werror)
endif()
# Under ASan, Eigen stops assuming that malloc is aligned and pairs its own aligned allocation
# with its own free; Debian's prebuilt KDL frees Eigen memory our code allocated (through inline
# Eigen functions) with plain free. Telling our Eigen what glibc guarantees keeps them paired.
if(TABULA_BUILD_FUZZERS OR TABULA_SANITIZE)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(TABULA_BUILD_FUZZERS)
  # Coverage instrumentation and sanitizers for the libraries too, not just the fuzz drivers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TABULA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/TabulaLibrary.cmake)
# The programs' helpers (the full program, the PCL module) live in <libexec>/tabula/; the build
# tree mirrors the installed layout (build/bin/, build/libexec/tabula/), so a program finds them
# the same way, relative to its own directory, in both.
set(TABULA_LIBEXEC_DIR ${CMAKE_INSTALL_LIBEXECDIR}/tabula)
file(RELATIVE_PATH TABULA_LIBEXEC_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBEXECDIR}/tabula)
cmake_path(SET TABULA_LIBEXEC_BUILD_DIR NORMALIZE
           "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${TABULA_LIBEXEC_FROM_BIN}")
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.6 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(Threads REQUIRED)  # the planner frees a stopped grounding on a detached thread

# Two strands (see the README): symbolic (pddl → planner) and geometric (geometry → scene →
# predicates, kinematics → reachability, sim); clearing and the cli join them.
add_subdirectory(src/tabula/common)
add_subdirectory(src/tabula/pddl)
add_subdirectory(src/tabula/planner)
add_subdirectory(src/tabula/geometry)
add_subdirectory(src/tabula/scene)
add_subdirectory(src/tabula/predicates)
add_subdirectory(src/tabula/kinematics)
add_subdirectory(src/tabula/reachability)
add_subdirectory(src/tabula/sim)
add_subdirectory(src/tabula/clearing)
add_subdirectory(src/tabula/viz)
add_subdirectory(src/tabula/perception)  # PCL: the full program only
add_subdirectory(src/tabula/cli)

if(TABULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TABULA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TABULA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- install: find_package(tabula) gives tabula::pddl, tabula::planner -------------------------
install(DIRECTORY src/tabula DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "internal" EXCLUDE PATTERN "cli" EXCLUDE
        PATTERN "pcl" EXCLUDE PATTERN "pcl_module.hpp" EXCLUDE)  # the PCL module's: internal
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tabula)
install(TARGETS tabula_warnings EXPORT tabulaTargets)
install(EXPORT tabulaTargets NAMESPACE tabula:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tabula)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tabulaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tabulaConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tabula)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tabulaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tabulaConfig.cmake ${PROJECT_BINARY_DIR}/tabulaConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tabula)

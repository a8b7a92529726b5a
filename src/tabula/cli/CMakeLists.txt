# The command line, as two programs (README, "Start-up") and two libraries:
# - the core `tabula` (library tabula_cli_core: the command line's shared parts, the planning
#   part of the error mapping, `solve`) links only common, pddl, planner and CLI11, so that
#   `tabula solve` starts without loading FCL, octomap, KDL or urdfdom;
# - the full program `tabula-full` (library tabula_cli, which the option-parsing fuzz target and
#   the CLI tests link too: every command, the geometry part of the error mapping), which the
#   core runs (execv, same arguments) for every other command.
add_library(tabula_cli_core STATIC command_line.cpp core_command_line.cpp error_mapping.cpp
            option_checks.cpp solve_command.cpp)
target_include_directories(tabula_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tabula_cli_core PUBLIC tabula::planner tabula::common
                      nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE tabula_warnings)

add_library(tabula_cli STATIC full_command_line.cpp errors.cpp plan_command.cpp clear_command.cpp
            generate_command.cpp bench_command.cpp bench_merge_command.cpp clearing_options.cpp
            progress.cpp render_command.cpp perceive_command.cpp action_options.cpp
            reachable_region.cpp)
target_link_libraries(tabula_cli PUBLIC tabula_cli_core tabula::viz tabula::clearing tabula::sim
                      tabula::sim_mujoco tabula::kinematics tabula::scene tabula::perception
                      PRIVATE tabula_warnings)

# Where the core finds the full program, relative to its own directory: the installed layout
# (bin/tabula and libexec/tabula/tabula-full by default), which the build tree mirrors.
set(TABULA_FULL_PROGRAM_NAME tabula-full)
target_compile_definitions(tabula_cli_core PRIVATE
                           TABULA_FULL_PROGRAM="${TABULA_LIBEXEC_FROM_BIN}/${TABULA_FULL_PROGRAM_NAME}")

add_executable(tabula_full full_main.cpp)
target_link_libraries(tabula_full PRIVATE tabula_cli tabula_warnings)
set_target_properties(tabula_full PROPERTIES OUTPUT_NAME ${TABULA_FULL_PROGRAM_NAME}
                      RUNTIME_OUTPUT_DIRECTORY ${TABULA_LIBEXEC_BUILD_DIR})

add_executable(tabula main.cpp)
target_link_libraries(tabula PRIVATE tabula_cli_core tabula_warnings)
add_dependencies(tabula tabula_full)  # building `tabula` builds a program that runs every command
# The core linked statically: with no shared library to load and bind, `tabula solve` starts
# in about the time of /bin/true (README, "Start-up"); -static-libstdc++ alone where a static link
# is not possible. Not under the sanitizers, whose runtimes are shared libraries (option
# TABULA_STATIC_CORE, on by default). Not position-independent by default: a static-pie
# relocates itself at every start (5,000 relocations, their pages copied on write), 0.2 ms of
# the 2 ms budget of an empty problem; the stack, heap and mappings are still randomised, only
# the program's own addresses are fixed. -DTABULA_CORE_PIE=ON links it -static-pie instead.
option(TABULA_CORE_PIE "Link the static core position-independent (-static-pie)" OFF)
if(TABULA_STATIC_CORE AND NOT TABULA_SANITIZE AND NOT TABULA_BUILD_FUZZERS)
  include(CheckLinkerFlag)
  if(TABULA_CORE_PIE)
    check_linker_flag(CXX -static-pie TABULA_HAVE_STATIC_PIE)
    set(tabula_static_link -static-pie)
    set(tabula_static_link_works ${TABULA_HAVE_STATIC_PIE})
  else()
    check_linker_flag(CXX "-static;-no-pie" TABULA_HAVE_STATIC_NO_PIE)
    set(tabula_static_link -static -no-pie)
    set(tabula_static_link_works ${TABULA_HAVE_STATIC_NO_PIE})
  endif()
  if(tabula_static_link_works)
    target_link_options(tabula PRIVATE ${tabula_static_link})
  else()
    target_link_options(tabula PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endif()

install(TARGETS tabula RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tabula_full RUNTIME DESTINATION ${TABULA_LIBEXEC_DIR})
# Issue 9: `tabula bench perception`.
target_sources(tabula_cli PRIVATE bench_perception_command.cpp)

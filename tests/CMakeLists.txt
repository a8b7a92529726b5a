find_package(GTest REQUIRED)
include(GoogleTest)
# Test data: the bundled copies of the planning benchmarks, and the CLI binaries for system tests
# (the core `tabula`, and the full program it runs for every command but solve).
set(TABULA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Every tests/<stage>/<name>_test.cpp is one executable, labelled "unit" (or "system" for
# tests/cli, "slow" when the name ends in _slow_test).
function(tabula_add_tests stage)
  cmake_parse_arguments(ARG "" "LABEL" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(label ${ARG_LABEL})
    if(name MATCHES "_slow_test$")
      set(label slow)
    endif()
    add_executable(${stage}_${name} ${source})
    target_include_directories(${stage}_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${stage}_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main tabula_warnings)
    target_compile_definitions(${stage}_${name} PRIVATE
      TABULA_TEST_DATA_DIR="${TABULA_TEST_DATA_DIR}"
      TABULA_BIN="$<TARGET_FILE:tabula>"
      TABULA_FULL_BIN="$<TARGET_FILE:tabula_full>"
      $<$<BOOL:${TABULA_SANITIZE}>:TABULA_SANITIZED_BUILD>)  # support/sanitized_build.hpp
    set_target_properties(${stage}_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    # The reachability map's disk cache (generate --region reachable) in the build tree, never
    # the user's ~/.cache: built once per build tree, shared by the tests.
    if(label STREQUAL "unit")
      set_property(GLOBAL APPEND PROPERTY TABULA_UNIT_TEST_TARGETS ${stage}_${name})
    endif()
    gtest_discover_tests(${stage}_${name} PROPERTIES LABELS "${label}"
                         ENVIRONMENT "XDG_CACHE_HOME=${PROJECT_BINARY_DIR}/tests/cache"
                         DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

tabula_add_tests(common LABEL unit DEPS tabula::common)
tabula_add_tests(pddl LABEL unit DEPS tabula::pddl)
tabula_add_tests(planner LABEL unit DEPS tabula::planner)
tabula_add_tests(geometry LABEL unit DEPS tabula::geometry)
tabula_add_tests(scene LABEL unit DEPS tabula::scene nlohmann_json::nlohmann_json)
tabula_add_tests(predicates LABEL unit DEPS tabula::predicates)
tabula_add_tests(kinematics LABEL unit DEPS tabula::kinematics orocos-kdl)
tabula_add_tests(reachability LABEL unit DEPS tabula::reachability tabula::scene)
tabula_add_tests(sim LABEL unit DEPS tabula::sim tabula::sim_mujoco tabula::scene)
tabula_add_tests(clearing LABEL unit DEPS tabula::clearing tabula::viz tabula::sim)
tabula_add_tests(viz LABEL unit DEPS tabula::viz tabula::predicates tabula::scene)
tabula_add_tests(cli LABEL system DEPS tabula_cli tabula::planner nlohmann_json::nlohmann_json)
tabula_add_tests(perception LABEL unit DEPS tabula::perception tabula::scene)
# The cloud reading tests write PCL's own flavours (binary_compressed, packed rgb) with PCL.
target_link_libraries(perception_cloud_io_test PRIVATE tabula_pcl)

# `tabula_unit_tests`: only what `ctest -L unit` runs (the unit tests, and the core program,
# which scene_planner_test calls as an external planner). The sanitizer build of
# scripts/test.sh builds just this target: the system tests and the full program, which it
# does not run, were a third of its build time. Tests of executables not built are listed by
# ctest as *_NOT_BUILT without a label, so `-L unit` leaves them out.
get_property(tabula_unit_test_targets GLOBAL PROPERTY TABULA_UNIT_TEST_TARGETS)
add_custom_target(tabula_unit_tests)
add_dependencies(tabula_unit_tests ${tabula_unit_test_targets} tabula)

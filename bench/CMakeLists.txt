find_package(benchmark REQUIRED)
add_executable(tabula_bench_planner planner_bench.cpp)
target_link_libraries(tabula_bench_planner PRIVATE tabula::planner benchmark::benchmark tabula_warnings)
target_compile_definitions(tabula_bench_planner PRIVATE
  TABULA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(tabula_bench_scene scene_bench.cpp)
target_link_libraries(tabula_bench_scene PRIVATE tabula::clearing tabula::scene tabula::common
                      benchmark::benchmark tabula_warnings)

add_executable(tabula_bench_clear clearing_bench.cpp)
target_link_libraries(tabula_bench_clear PRIVATE tabula::clearing tabula::sim tabula::scene
                      tabula::common benchmark::benchmark tabula_warnings)

add_executable(tabula_bench_kinematics kinematics_bench.cpp)
target_link_libraries(tabula_bench_kinematics PRIVATE tabula::kinematics benchmark::benchmark
                      tabula_warnings)

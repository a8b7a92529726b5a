# Builds the examples against an installed tabula:
#   cmake --install build --prefix /tmp/tabula-install
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/tmp/tabula-install && cmake --build build-examples
cmake_minimum_required(VERSION 3.22)
project(tabula_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tabula REQUIRED)
add_executable(solve_pddl solve_pddl.cpp)
target_link_libraries(solve_pddl PRIVATE tabula::planner)
add_executable(plan_scene plan_scene.cpp)
target_link_libraries(plan_scene PRIVATE tabula::clearing)
add_executable(clear_scene clear_scene.cpp)
target_link_libraries(clear_scene PRIVATE tabula::clearing tabula::sim)

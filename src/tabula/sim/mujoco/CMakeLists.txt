# MuJoCo 2.2 (Debian libmujoco-dev): the physics executor, --settle, and the executor factory.
# Not exported with find_package(tabula): only the full program and the tests link it.
find_package(mujoco 2.2 REQUIRED)
add_library(tabula_sim_mujoco STATIC mujoco_world.cpp mujoco_executor.cpp settle.cpp
            ../executor_factory.cpp)
add_library(tabula::sim_mujoco ALIAS tabula_sim_mujoco)
target_include_directories(tabula_sim_mujoco PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tabula_sim_mujoco PUBLIC tabula::sim tabula::scene
                      PRIVATE tabula::predicates tabula::kinematics mujoco::mujoco tabula_warnings)

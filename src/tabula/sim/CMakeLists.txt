tabula_add_library(sim SOURCES kinematic_executor.cpp executor.cpp action_target.cpp DEPS tabula::scene tabula::geometry)
# The MuJoCo world and executor, the executor factory and --settle (sim/mujoco/): a library of
# its own, linked into the full program (and its tests) only; MuJoCo's headers only in its .cpp.
add_subdirectory(mujoco)

tabula_add_library(clearing SOURCES pddl_problem.cpp scene_planner.cpp removability.cpp subgoal.cpp clearing_loop.cpp
  bench.cpp
  DEPS tabula::predicates tabula::planner tabula::pddl tabula::reachability tabula::sim
  PRIVATE_DEPS tabula::common Threads::Threads)

tabula_add_library(clearing SOURCES pddl_problem.cpp scene_planner.cpp
  DEPS tabula::predicates tabula::planner tabula::pddl PRIVATE_DEPS tabula::common)

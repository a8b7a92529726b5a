tabula_add_library(reachability SOURCES action_reachability.cpp
  DEPS tabula::kinematics tabula::predicates)

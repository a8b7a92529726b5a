tabula_add_library(reachability SOURCES action_reachability.cpp workspace_map.cpp
  DEPS tabula::kinematics tabula::predicates PRIVATE_DEPS tabula::common)

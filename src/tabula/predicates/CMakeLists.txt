tabula_add_library(predicates SOURCES predicates.cpp object_model.cpp gripper.cpp grasp.cpp push.cpp
  room_push.cpp
  DEPS tabula::scene)

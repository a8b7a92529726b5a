tabula_add_library(kinematics SOURCES robot_model.cpp inverse_kinematics.cpp
  DEPS tabula::geometry Eigen3::Eigen PRIVATE_DEPS tabula::common orocos-kdl urdfdom::urdfdom_model)

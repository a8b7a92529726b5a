tabula_add_library(geometry SOURCES pose.cpp convex_solid.cpp polygon.cpp spatial_grid.cpp
  DEPS Eigen3::Eigen PRIVATE_DEPS fcl)

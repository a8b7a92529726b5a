tabula_add_library(sim SOURCES kinematic_executor.cpp DEPS tabula::scene tabula::geometry)

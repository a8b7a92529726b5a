tabula_add_library(viz SOURCES scene_svg.cpp DEPS tabula::clearing)

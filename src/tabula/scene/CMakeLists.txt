tabula_add_library(scene SOURCES scene.cpp parameters.cpp scene_io.cpp generate.cpp world_state.cpp
  DEPS tabula::geometry PRIVATE_DEPS tabula::common nlohmann_json::nlohmann_json)

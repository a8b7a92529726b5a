tabula_add_library(common SOURCES data_path.cpp input_file.cpp output_file.cpp)
target_compile_definitions(tabula_common PRIVATE
  TABULA_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  TABULA_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/tabula")

# Perception (issue 9): clouds in and out, the virtual depth camera, segmentation and object
# models. PCL is used in a few .cpp files only (its headers cost 15-40 s a translation unit), all
# in the PCL module below; the public headers use our own types. Linked into the full program.
#
# Not find_package(PCL): Debian's PCLConfig.cmake looks for VTK, whose Debian config fails
# without MPI ("VTK::mpi contains MPI::MPI_C but the target was not found"); we need none of
# PCL's visualisation. The headers and the few libraries we use are found directly instead, as
# one imported target (tabula_pcl) that the PCL module and the cloud reading test link.
find_package(Boost REQUIRED)  # PCL's public headers include Boost (no compiled Boost library)
find_path(TABULA_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 REQUIRED)
add_library(tabula_pcl INTERFACE IMPORTED GLOBAL)
target_include_directories(tabula_pcl SYSTEM INTERFACE ${TABULA_PCL_INCLUDE_DIR})
foreach(component io io_ply segmentation sample_consensus search kdtree octree features filters
                  common)
  find_library(TABULA_PCL_${component}_LIBRARY pcl_${component} REQUIRED)
  target_link_libraries(tabula_pcl INTERFACE ${TABULA_PCL_${component}_LIBRARY})
endforeach()
target_link_libraries(tabula_pcl INTERFACE Boost::headers Eigen3::Eigen)

# PCL is loaded only by the programs that read or segment a cloud: the PCL calls are a module
# (tabula-pcl.so, sources in pcl/) that the stage dlopens on first use (pcl_module.hpp), so that
# `tabula plan scene.json` and every other command without a cloud start without PCL and VTK
# (~100 ms of loading and binding). The module links PCL and nothing of tabula's.
set(TABULA_PCL_MODULE_NAME tabula-pcl.so)
add_library(tabula_pcl_module MODULE pcl/entry.cpp pcl/cloud_io.cpp pcl/plane_and_clusters.cpp
            pcl/lccp.cpp)
target_include_directories(tabula_pcl_module PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tabula_pcl_module PRIVATE tabula_pcl tabula_warnings)
set_target_properties(tabula_pcl_module PROPERTIES OUTPUT_NAME tabula-pcl PREFIX "" SUFFIX .so
                      LIBRARY_OUTPUT_DIRECTORY ${TABULA_LIBEXEC_BUILD_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Everything resolved within the module (the sanitizers' runtimes come with the program).
if(NOT TABULA_SANITIZE AND NOT TABULA_BUILD_FUZZERS)
  target_link_options(tabula_pcl_module PRIVATE -Wl,--no-undefined)
endif()
install(TARGETS tabula_pcl_module LIBRARY DESTINATION ${TABULA_LIBEXEC_DIR})

tabula_add_library(perception SOURCES point_cloud.cpp pcl_module.cpp depth_camera.cpp
  segmentation.cpp perceive.cpp object_tracker.cpp perceiving_executor.cpp
  DEPS tabula::scene tabula::geometry tabula::common tabula::sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(tabula_perception PRIVATE
  TABULA_PCL_MODULE_NAME="${TABULA_PCL_MODULE_NAME}"
  TABULA_PCL_MODULE_DIR_FROM_PROGRAMS="${TABULA_LIBEXEC_FROM_BIN}"
  TABULA_PCL_MODULE_INSTALLED_DIR="${CMAKE_INSTALL_FULL_LIBEXECDIR}/tabula")
add_dependencies(tabula_perception tabula_pcl_module)  # whatever links perception can load it
# Issue 9: touching objects and stacks (the concave-crease split), segmentation scores.
target_sources(tabula_perception PRIVATE crease_split.cpp segmentation_score.cpp)

# Perception (issue 9): clouds in and out, the virtual depth camera, segmentation and object
# models. PCL is a private dependency used in a few .cpp files only (its headers cost 15-40 s a
# translation unit); the public headers use our own types. Linked into the full program only.
#
# Not find_package(PCL): Debian's PCLConfig.cmake looks for VTK, whose Debian config fails
# without MPI ("VTK::mpi contains MPI::MPI_C but the target was not found"); we need none of
# PCL's visualisation. The headers and the few libraries we use are found directly instead, as
# one imported target (tabula_pcl) that the perception stage and its tests link.
find_package(Boost REQUIRED)  # PCL's public headers include Boost (no compiled Boost library)
find_path(TABULA_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 REQUIRED)
add_library(tabula_pcl INTERFACE IMPORTED GLOBAL)
target_include_directories(tabula_pcl SYSTEM INTERFACE ${TABULA_PCL_INCLUDE_DIR})
set(tabula_pcl_libraries)
foreach(component io io_ply segmentation sample_consensus search kdtree octree features filters
                  common)
  find_library(TABULA_PCL_${component}_LIBRARY pcl_${component} REQUIRED)
  target_link_libraries(tabula_pcl INTERFACE ${TABULA_PCL_${component}_LIBRARY})
  list(APPEND tabula_pcl_libraries ${TABULA_PCL_${component}_LIBRARY})
endforeach()
target_link_libraries(tabula_pcl INTERFACE Boost::headers Eigen3::Eigen)

tabula_add_library(perception SOURCES point_cloud.cpp cloud_io.cpp depth_camera.cpp
  segmentation.cpp lccp.cpp perceive.cpp object_tracker.cpp perceiving_executor.cpp
  DEPS tabula::scene tabula::geometry tabula::common tabula::sim
  PRIVATE_DEPS $<BUILD_INTERFACE:tabula_pcl> nlohmann_json::nlohmann_json)
if(NOT BUILD_SHARED_LIBS)  # an installed static library's users link PCL too
  foreach(library ${tabula_pcl_libraries})
    target_link_libraries(tabula_perception INTERFACE $<INSTALL_INTERFACE:${library}>)
  endforeach()
endif()
# Issue 9: touching objects and stacks (the concave-crease split), segmentation scores.
target_sources(tabula_perception PRIVATE crease_split.cpp segmentation_score.cpp)

# tabula_add_library(<stage> SOURCES ... [DEPS ...]): one library per stage, target tabula_<stage>,
# alias tabula::<stage>, exported for find_package(tabula).
function(tabula_add_library stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tabula_${stage} ${ARG_SOURCES})
  add_library(tabula::${stage} ALIAS tabula_${stage})
  set_target_properties(tabula_${stage} PROPERTIES EXPORT_NAME ${stage} OUTPUT_NAME tabula_${stage})
  target_include_directories(tabula_${stage} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tabula_${stage} PUBLIC ${ARG_DEPS} PRIVATE tabula_warnings ${ARG_PRIVATE_DEPS})
  install(TARGETS tabula_${stage} EXPORT tabulaTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

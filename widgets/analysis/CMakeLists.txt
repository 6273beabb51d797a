# flexdyn_analysis_widgets: the analysis panels' plots (frequency response, root locus, s-plane).
# They draw what core/linear computed (FrequencyResponse, Margins, RootLocus, modes) and compute
# no analysis themselves.
file(GLOB FLEXDYN_ANALYSIS_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(NOT FLEXDYN_ANALYSIS_WIDGETS_SOURCES)
  return()
endif()
add_library(flexdyn_analysis_widgets STATIC ${FLEXDYN_ANALYSIS_WIDGETS_SOURCES})
set_target_properties(flexdyn_analysis_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(flexdyn_analysis_widgets PUBLIC flexdyn_widgets)

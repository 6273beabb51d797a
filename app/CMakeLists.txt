# The linear-analysis source options and loading, shared by flexdyn-cli and flexdyn-plot.
add_subdirectory(linear_source)

find_package(CLI11 CONFIG QUIET)
file(GLOB FLEXDYN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(flexdyn-cli ${FLEXDYN_CLI_SOURCES})
target_link_libraries(flexdyn-cli PRIVATE flexdyn_linear_source flexdyn_core)
if(TARGET CLI11::CLI11)
  target_link_libraries(flexdyn-cli PRIVATE CLI11::CLI11)
endif()

if(FLEXDYN_HAVE_QT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plot/CMakeLists.txt)
  add_subdirectory(plot)
endif()

if(TARGET flexdyn_view3d AND TARGET flexdyn_analysis_widgets)
  add_subdirectory(workbench)
elseif(FLEXDYN_HAVE_QT)
  message(STATUS "VTK 9.1 (libvtk9-qt-dev) not found: the flexdyn workbench is not built")
endif()

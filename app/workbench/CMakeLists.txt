# flexdyn: the desktop workbench. The window, document and controllers form a small library so
# that tests/gui drives the same classes as the executable.
find_package(Qt5 5.15 REQUIRED COMPONENTS Concurrent)
file(GLOB FLEXDYN_WORKBENCH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM FLEXDYN_WORKBENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(flexdyn_workbench STATIC ${FLEXDYN_WORKBENCH_SOURCES})
set_target_properties(flexdyn_workbench PROPERTIES AUTOMOC ON)
# The 3-D view (widgets/view3d, VTK) and the analysis plots (widgets/analysis) are part of it.
target_link_libraries(flexdyn_workbench PUBLIC flexdyn_view3d flexdyn_analysis_widgets flexdyn_widgets
                      flexdyn_core Qt5::Concurrent)

add_executable(flexdyn main.cc ${PROJECT_SOURCE_DIR}/resources/flexdyn.qrc)
set_target_properties(flexdyn PROPERTIES AUTORCC ON)
target_compile_definitions(flexdyn PRIVATE FLEXDYN_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(flexdyn PRIVATE flexdyn_workbench)
# Beside flexdyn-cli, where app/scripts/run-sample.sh looks for it.
set_target_properties(flexdyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)

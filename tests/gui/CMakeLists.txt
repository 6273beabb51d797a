# QtTest GUI tests (ctest label `gui`). They pick the offscreen platform themselves when there is
# no display, and use X when run under `xvfb-run -a` (tests/run-all.sh does that when it can).
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)

set(gui_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)

# One executable per test file; each registers one ctest test.
function(flexdyn_add_gui_test name)
  add_executable(${name} ${name}.cc)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE Qt5::Test ${ARGN})
  target_compile_definitions(${name} PRIVATE FLEXDYN_GUI_SCRATCH_DIR="${gui_scratch}")
  add_test(NAME gui.${name} COMMAND ${name})
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 120)
endfunction()

flexdyn_add_gui_test(time_history_plot_test flexdyn_widgets)

if(TARGET flexdyn-plot)
  flexdyn_add_gui_test(plot_figures_test flexdyn_plot_figures)
  target_compile_definitions(plot_figures_test PRIVATE
    FLEXDYN_PLOT_PATH="$<TARGET_FILE:flexdyn-plot>")
  add_dependencies(plot_figures_test flexdyn-plot)
endif()

# The workbench (app/workbench): real widgets driven by QTest events.
if(TARGET flexdyn_workbench)
  foreach(t workbench_edit_test workbench_graph_test workbench_files_test workbench_build_model_test
            workbench_run_test workbench_analysis_test)
    flexdyn_add_gui_test(${t} flexdyn_workbench)
    target_compile_definitions(${t} PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  endforeach()
  target_compile_definitions(workbench_files_test PRIVATE FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
  add_dependencies(workbench_files_test flexdyn-cli)
  target_compile_definitions(workbench_run_test PRIVATE FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
  add_dependencies(workbench_run_test flexdyn-cli)
  target_compile_definitions(workbench_analysis_test PRIVATE FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
  add_dependencies(workbench_analysis_test flexdyn-cli)
endif()

# `flexdyn --headless` run as a program (the CI's headless mode).
if(TARGET flexdyn)
  flexdyn_add_gui_test(workbench_headless_test Qt5::Gui)
  target_compile_definitions(workbench_headless_test PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXDYN_WORKBENCH_PATH="$<TARGET_FILE:flexdyn>" FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
  add_dependencies(workbench_headless_test flexdyn flexdyn-cli)
endif()

# The function-of-time editor (widgets/time_function_editor.h) in the workbench's property form.
if(TARGET flexdyn_workbench)
  flexdyn_add_gui_test(time_function_editor_test flexdyn_workbench)
  target_compile_definitions(time_function_editor_test PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(time_function_editor_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# Live monitors and the channel browser (widgets/monitor_*, widgets/channel_*).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/monitor_panel_test.cc)
  flexdyn_add_gui_test(monitor_panel_test flexdyn_widgets)
  target_compile_definitions(monitor_panel_test PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The VTK 3-D view (widgets/view3d). Needs a GL context: xvfb-run (Mesa llvmpipe).
if(TARGET flexdyn_view3d AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/view3d_test.cc)
  flexdyn_add_gui_test(view3d_test flexdyn_view3d)
  target_compile_definitions(view3d_test PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The analysis panels' plots (widgets/analysis): one test per tests/gui/analysis_*_test.cc.
if(TARGET flexdyn_analysis_widgets)
  file(GLOB analysis_gui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis_*_test.cc)
  foreach(source ${analysis_gui_tests})
    get_filename_component(name ${source} NAME_WE)
    flexdyn_add_gui_test(${name} flexdyn_analysis_widgets)
    target_compile_definitions(${name} PRIVATE FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
    add_dependencies(${name} flexdyn-cli)
  endforeach()
endif()

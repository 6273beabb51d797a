# Example control plugins (core/control/plugin_abi.h), built as shared libraries into
# <build>/plugins/ so that models can find them through FLEXDYN_PLUGIN_PATH=<build>/plugins.
set(FLEXDYN_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/plugins)

function(flexdyn_add_control_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib" SUFFIX ".so"
    C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${FLEXDYN_PLUGIN_OUTPUT_DIR})
  if(NOT MSVC)
    target_link_libraries(${target} PRIVATE m)
  endif()
endfunction()

flexdyn_add_control_plugin(flexdyn_quaternion_feedback quaternion_feedback.c)
flexdyn_add_control_plugin(flexdyn_thermal_lag thermal_lag.c)

# Deliberately broken plugins for tests/unit/control/plugin_test.cc (wrong ABI version, missing
# entry point); the unit tests load them, so they are built with the test executable.
if(TARGET flexdyn_unit_tests)
  flexdyn_add_control_plugin(flexdyn_test_plugin_wrong_abi
    ${PROJECT_SOURCE_DIR}/tests/unit/control/fixtures/wrong_abi_plugin.c)
  flexdyn_add_control_plugin(flexdyn_test_plugin_no_entry
    ${PROJECT_SOURCE_DIR}/tests/unit/control/fixtures/no_entry_plugin.c)
  add_dependencies(flexdyn_unit_tests flexdyn_quaternion_feedback
    flexdyn_test_plugin_wrong_abi flexdyn_test_plugin_no_entry)
endif()

# The validation tests run a model with the example plugin.
if(TARGET flexdyn_validation_tests)
  add_dependencies(flexdyn_validation_tests flexdyn_quaternion_feedback flexdyn_thermal_lag)
endif()

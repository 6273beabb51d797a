# flexdyn_linear_source: the linear-analysis commands' model/state-space loading (MODEL with an
# operating point, or --ss/--mat/--json, then a SISO channel or a typed transfer function), shared
# by flexdyn-cli and flexdyn-plot so that both take the same options and load the same system.
find_package(CLI11 CONFIG QUIET)
add_library(flexdyn_linear_source STATIC linear_source.cc linear_source.h option_values.cc
            option_values.h)
target_link_libraries(flexdyn_linear_source PUBLIC flexdyn_core)
if(TARGET CLI11::CLI11)
  target_link_libraries(flexdyn_linear_source PUBLIC CLI11::CLI11)
endif()

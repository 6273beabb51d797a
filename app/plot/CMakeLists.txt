# flexdyn-plot: headless report figures from a `flexdyn-cli simulate` results CSV, and the
# linear-analysis figures (bode, nichols, nyquist, rlocus, eig, step) from the CLI's model sources.
# The figure definitions are a small library so tests/gui can check them without the executable.
add_library(flexdyn_plot_figures STATIC figures.cc figures.h analysis_data.cc analysis_data.h
                                        analysis_figures.cc analysis_figures.h)
target_link_libraries(flexdyn_plot_figures PUBLIC flexdyn_analysis_widgets flexdyn_widgets flexdyn_core)

add_executable(flexdyn-plot main.cc analysis_command.cc analysis_command.h)
target_link_libraries(flexdyn-plot PRIVATE flexdyn_plot_figures flexdyn_linear_source)

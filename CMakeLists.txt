cmake_minimum_required(VERSION 3.22)
# C is needed by VTK's Debian CMake config (its MPI C component).
project(FlexDyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXDYN_BUILD_TESTS "Build the unit and validation tests" ON)
option(FLEXDYN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FLEXDYN_BUILD_QT "Build the Qt widgets and tools (needs Qt 5.15 + Qwt 6.1)" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_subdirectory(core)

if(FLEXDYN_BUILD_QT)
  find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets Svg PrintSupport)
  find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt qwt-qt5)
  find_library(QWT_LIBRARY NAMES qwt-qt5 qwt)
  if(Qt5_FOUND AND QWT_INCLUDE_DIR AND QWT_LIBRARY)
    set(FLEXDYN_HAVE_QT ON)
  else()
    message(STATUS "Qt 5.15 / Qwt not found: widgets and plot tools are skipped")
  endif()
endif()
if(FLEXDYN_HAVE_QT)
  # The workbench's 3-D view: VTK 9.1 with its Qt module (Debian: libvtk9-qt-dev). Debian's VTK
  # config looks for MPI's C bindings, so MPI is found first.
  find_package(MPI QUIET COMPONENTS C)
  find_package(VTK 9.1 QUIET COMPONENTS
    CommonCore CommonDataModel CommonTransforms FiltersSources FiltersCore
    RenderingCore RenderingOpenGL2 RenderingAnnotation InteractionStyle IOGeometry IOImage
    GUISupportQt)
  if(VTK_FOUND)
    set(FLEXDYN_HAVE_VTK ON)
  else()
    message(STATUS "VTK 9.1 (libvtk9-qt-dev) not found: the workbench is built without its 3-D view")
  endif()
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(FLEXDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(samples/plugins)  # example control plugins (after tests: adds test dependencies)

# flexdyn_core: the Qt-free engine. Sources are picked up per stage directory.
file(GLOB FLEXDYN_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/linear/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc)
add_library(flexdyn_core STATIC ${FLEXDYN_CORE_SOURCES})
# MAT-files (core/io/mat_file.cc): matio (Debian libmatio-dev, built with HDF5 for v7.3; its
# pkg-config flags carry HDF5's include directory and library, which the v7.3 header scan calls
# directly) and zlib (the Level 5 header scan inflates compressed variables).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
find_package(ZLIB REQUIRED)
target_include_directories(flexdyn_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexdyn_core PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared yaml-cpp PkgConfig::MATIO ZLIB::ZLIB ${CMAKE_DL_LIBS})
set_target_properties(flexdyn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

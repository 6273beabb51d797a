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
target_include_directories(flexdyn_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexdyn_core PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared yaml-cpp ${CMAKE_DL_LIBS})
set_target_properties(flexdyn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

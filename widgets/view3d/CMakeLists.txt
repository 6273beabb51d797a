# flexdyn_view3d: QVTKOpenGLNativeWidget-based 3-D view of a run. It maps the core's poses
# (core/dynamics/system_pose.h) to VTK actors and computes no kinematics itself.
file(GLOB FLEXDYN_VIEW3D_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(NOT FLEXDYN_VIEW3D_SOURCES)
  return()
endif()
add_library(flexdyn_view3d STATIC ${FLEXDYN_VIEW3D_SOURCES})
set_target_properties(flexdyn_view3d PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(flexdyn_view3d PUBLIC flexdyn_widgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS flexdyn_view3d MODULES ${VTK_LIBRARIES})

# flexdyn_widgets: Qt 5.15 + Qwt 6.1 display/edit widgets. They plot what the core computed and
# compute nothing themselves. Written Qt-6-clean: deprecated Qt API is compiled out.
# Caveat: Qwt 6.1's qwt_plot_layout.h does not compile with QT_DISABLE_DEPRECATED_BEFORE=0x050F00
# (a `QFlags = 0x00` default argument needs the QFlags(Zero) constructor deprecated in 5.15), so no
# FlexDyn file includes it; every other Qwt header used so far is fine.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport)

file(GLOB FLEXDYN_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(flexdyn_widgets STATIC ${FLEXDYN_WIDGETS_SOURCES})
set_target_properties(flexdyn_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(flexdyn_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(flexdyn_widgets SYSTEM PUBLIC ${QWT_INCLUDE_DIR})
target_compile_definitions(flexdyn_widgets PUBLIC
  QT_DISABLE_DEPRECATED_BEFORE=0x050F00)
target_link_libraries(flexdyn_widgets PUBLIC
  flexdyn_core Qt5::Core Qt5::Gui Qt5::Widgets Qt5::Svg Qt5::PrintSupport ${QWT_LIBRARY})

add_subdirectory(analysis)

# flexdyn_view3d: the VTK 3-D view (bodies, deformed FE meshes, frames, playback rendering). A
# library of its own so that the rest of the widgets build without VTK.
if(FLEXDYN_HAVE_VTK)
  add_subdirectory(view3d)
endif()

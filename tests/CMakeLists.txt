find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test kind keeps the link count (and CI time) low.
function(flexdyn_add_test_kind kind)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  set(exe flexdyn_${kind}_tests)
  add_executable(${exe} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cc)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE flexdyn_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${exe} PRIVATE
    FLEXDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXDYN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FLEXDYN_CLI_PATH="$<TARGET_FILE:flexdyn-cli>")
  add_dependencies(${exe} flexdyn-cli)
  gtest_discover_tests(${exe} PROPERTIES LABELS ${kind} DISCOVERY_TIMEOUT 60)
endfunction()

flexdyn_add_test_kind(unit)
flexdyn_add_test_kind(validation)

if(FLEXDYN_BUILD_BENCH)
  find_package(benchmark QUIET)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cc)
  # The Simbody peer benchmark is optional (CI has no Simbody): its own executable, own main().
  set(simbody_bench_source ${CMAKE_CURRENT_SOURCE_DIR}/bench/simbody_chain_bench.cc)
  list(REMOVE_ITEM bench_sources ${simbody_bench_source})
  # The workbench benchmark needs Qt and its own main() (a QApplication).
  set(workbench_bench_source ${CMAKE_CURRENT_SOURCE_DIR}/bench/workbench_bench.cc)
  list(REMOVE_ITEM bench_sources ${workbench_bench_source})
  if(benchmark_FOUND AND TARGET flexdyn_workbench)
    add_executable(flexdyn_workbench_bench ${workbench_bench_source})
    target_link_libraries(flexdyn_workbench_bench PRIVATE flexdyn_workbench benchmark::benchmark)
  endif()
  # The 3-D view and monitor benchmarks render with Qt/VTK and have their own main()s.
  set(view3d_bench_source ${CMAKE_CURRENT_SOURCE_DIR}/bench/view3d_bench.cc)
  set(monitor_bench_source ${CMAKE_CURRENT_SOURCE_DIR}/bench/monitor_bench.cc)
  list(REMOVE_ITEM bench_sources ${view3d_bench_source} ${monitor_bench_source})
  if(benchmark_FOUND AND TARGET flexdyn_view3d AND EXISTS ${view3d_bench_source})
    add_executable(flexdyn_view3d_bench ${view3d_bench_source})
    target_link_libraries(flexdyn_view3d_bench PRIVATE flexdyn_view3d benchmark::benchmark)
  endif()
  if(benchmark_FOUND AND TARGET flexdyn_widgets AND EXISTS ${monitor_bench_source})
    add_executable(flexdyn_monitor_bench ${monitor_bench_source})
    target_link_libraries(flexdyn_monitor_bench PRIVATE flexdyn_widgets benchmark::benchmark)
  endif()
  if(benchmark_FOUND AND bench_sources)
    add_executable(flexdyn_bench ${bench_sources})
    target_link_libraries(flexdyn_bench PRIVATE flexdyn_core benchmark::benchmark benchmark::benchmark_main)
  endif()
  find_package(Simbody QUIET)
  if(benchmark_FOUND AND Simbody_FOUND AND EXISTS ${simbody_bench_source})
    add_executable(flexdyn_simbody_bench ${simbody_bench_source})
    target_include_directories(flexdyn_simbody_bench SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
    target_link_libraries(flexdyn_simbody_bench PRIVATE flexdyn_core ${Simbody_LIBRARIES}
                          benchmark::benchmark)
    # SimTK class layouts depend on NDEBUG (CacheEntryInfo in SimTKcommon/internal/StateImpl.h), so
    # this file must match the library: Debian's libsimbody3.7 is built without NDEBUG (its
    # libSimTKcommon exports CacheEntryInfo::validatePrerequisiteVersions); a mismatch crashes in
    # realizeTopology(). Turn ON for an upstream CMAKE_BUILD_TYPE=Release Simbody.
    option(FLEXDYN_SIMBODY_NDEBUG "The Simbody found was built with -DNDEBUG" OFF)
    if(NOT FLEXDYN_SIMBODY_NDEBUG)
      target_compile_options(flexdyn_simbody_bench PRIVATE -UNDEBUG)
    endif()
  endif()
endif()

if(FLEXDYN_HAVE_QT)
  file(GLOB gui_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
    add_subdirectory(gui)
  endif()
endif()

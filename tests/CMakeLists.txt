# Tests: one GoogleTest program per folder (tests/<area>/*.cpp -> test_<area>), so a module's tests
# build as one unit and CI's two cores are not spent linking dozens of executables.
# Benchmarks: tests/bench/*.cpp -> one Google Benchmark program per file (bench_<name>).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB MVSKEL_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area_dir ${MVSKEL_TEST_AREAS})
  get_filename_component(area ${area_dir} NAME)
  if(NOT IS_DIRECTORY ${area_dir} OR area STREQUAL "bench" OR area STREQUAL "fixtures")
    continue()
  endif()
  file(GLOB area_sources CONFIGURE_DEPENDS ${area_dir}/*.cpp)
  if(NOT area_sources)
    continue()
  endif()
  add_executable(test_${area} ${area_sources})
  target_link_libraries(test_${area} PRIVATE mvskel_pipeline mvskel_sim mvskel_tracker mvskel_warnings
                        GTest::gtest GTest::gtest_main GTest::gmock opencv_imgcodecs opencv_imgproc)
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/sim/src
                             ${CMAKE_SOURCE_DIR}/tracker/src)
  target_compile_definitions(test_${area} PRIVATE MVSKEL_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
                             MVSKEL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  mvskel_use_pch(test_${area} <gtest/gtest.h>)
  gtest_discover_tests(test_${area} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${area})
endforeach()

if(MVSKEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_link_libraries(bench_${name} PRIVATE mvskel_pipeline mvskel_sim mvskel_tracker benchmark::benchmark
                          opencv_imgproc)
    target_include_directories(bench_${name} PRIVATE ${CMAKE_SOURCE_DIR}/sim/src ${CMAKE_SOURCE_DIR}/tracker/src)
    set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  endforeach()
endif()

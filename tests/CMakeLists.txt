# Tests follow the libraries: tests/<library>/<concern>/ holds the tests of that library's concern,
# one GoogleTest program per folder (tests/sim/humans/*_test.cpp -> test_sim_humans), so a concern's
# tests build as one unit and CI's two cores are not spent linking dozens of executables.
#
# Each program links only the library its folder names (tests/tracker/... -> mvskel_tracker), so the
# layering is enforced here too: a tracker test that included a simulator header would not compile.
# tests/pipeline/ (end to end) and tests/tools/ (the mvskel program, run as a child process) link the
# whole pipeline.
#
# Benchmarks sit beside the tests of what they measure: each *_bench.cpp is one Google Benchmark
# program (bench_<name>, in <build>/bench/), linked like its folder's tests; `make bench` runs them.
find_package(GTest REQUIRED)
include(GoogleTest)
if(MVSKEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# tests/support/: helpers shared by the tests of several libraries, on core types only (synthetic
# detections; a heap-allocation counter that replaces operator new in the programs that pin
# "no allocation after warm-up").
add_library(mvskel_test_alloc_counter OBJECT support/alloc_counter.cpp)
target_include_directories(mvskel_test_alloc_counter PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(MVSKEL_TESTS_COUNTING_ALLOCATIONS core tracker_fusion)

set(MVSKEL_TEST_LIBRARY_core mvskel_core)
set(MVSKEL_TEST_LIBRARY_sim mvskel_sim)
set(MVSKEL_TEST_LIBRARY_tracker mvskel_tracker)
set(MVSKEL_TEST_LIBRARY_eval mvskel_eval)
set(MVSKEL_TEST_LIBRARY_network mvskel_network)
set(MVSKEL_TEST_LIBRARY_pipeline mvskel_pipeline)
set(MVSKEL_TEST_LIBRARY_tools mvskel_pipeline)

# What every test and benchmark program of folder `dir` (relative to tests/) gets.
function(mvskel_test_target target dir)
  string(REGEX MATCH "^[a-z]+" library_folder ${dir})
  set(library ${MVSKEL_TEST_LIBRARY_${library_folder}})
  if(NOT library)
    message(FATAL_ERROR "tests/${dir}: no library is tested from tests/${library_folder}/")
  endif()
  target_link_libraries(${target} PRIVATE ${library} mvskel_warnings opencv_imgcodecs opencv_imgproc)
  # Test helpers are found from the tests/ root ("sim/scene/scene_test_util.hpp"); a library's own
  # private headers from its src/ (the tests of a concern may test its internal parts).
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  if(EXISTS ${CMAKE_SOURCE_DIR}/${library_folder}/src)
    target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/${library_folder}/src)
  endif()
  target_compile_definitions(${target} PRIVATE MVSKEL_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
                             MVSKEL_BINARY_DIR="${CMAKE_BINARY_DIR}" MVSKEL_SOURCE_DIR="${MVSKEL_SOURCE_DIR}"
                             MVSKEL_ASSIMP_MODELS_DIR="${MVSKEL_ASSIMP_MODELS_DIR}")
  # The simulator draws in renderer processes (sim/CMakeLists.txt); the tests of the program and
  # of the pipeline (sweeps, the network's nodes) run the mvskel program itself.
  add_dependencies(${target} mvskel-render-worker)
  if(library_folder STREQUAL "tools" OR library_folder STREQUAL "pipeline")
    add_dependencies(${target} mvskel)
  endif()
endfunction()

file(GLOB_RECURSE MVSKEL_TEST_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(MVSKEL_TEST_DIRS "")
foreach(file ${MVSKEL_TEST_FILES})
  get_filename_component(dir ${file} DIRECTORY)
  if(dir MATCHES "^(fixtures|support)")
    continue()
  endif()
  list(APPEND MVSKEL_TEST_DIRS ${dir})
endforeach()
list(REMOVE_DUPLICATES MVSKEL_TEST_DIRS)

foreach(dir ${MVSKEL_TEST_DIRS})
  string(REPLACE "/" "_" name ${dir})
  file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  set(test_sources "")
  set(bench_sources "")
  foreach(src ${dir_sources})
    if(src MATCHES "_bench\\.cpp$")
      list(APPEND bench_sources ${src})
    else()
      list(APPEND test_sources ${src})
    endif()
  endforeach()
  if(test_sources)
    add_executable(test_${name} ${test_sources})
    mvskel_test_target(test_${name} ${dir})
    target_link_libraries(test_${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock)
    if(name IN_LIST MVSKEL_TESTS_COUNTING_ALLOCATIONS)
      target_link_libraries(test_${name} PRIVATE mvskel_test_alloc_counter)
    endif()
    mvskel_use_pch(test_${name} <gtest/gtest.h>)
    gtest_discover_tests(test_${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${name})
  endif()
  if(MVSKEL_BUILD_BENCHMARKS)
    foreach(src ${bench_sources})
      get_filename_component(bench ${src} NAME_WE)
      string(REGEX REPLACE "_bench$" "" bench ${bench})
      add_executable(bench_${bench} ${src})
      mvskel_test_target(bench_${bench} ${dir})
      target_link_libraries(bench_${bench} PRIVATE benchmark::benchmark)
      set_target_properties(bench_${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    endforeach()
  endif()
endforeach()

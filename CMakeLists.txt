cmake_minimum_required(VERSION 3.25)
project(mvskel VERSION 0.1.0 LANGUAGES CXX C)

# mvskel: multi-view, multi-person 3D body-pose tracking for RGB-D camera networks, and the
# Kinect v2 network simulator that tests it. One library per layer (docs/design.md draws them):
#   mvskel_core      core/       the shared vocabulary: camera, transform, rig, joints, frame, ground
#                                truth, detections, tracks, errors, random numbers, YAML / calibration /
#                                JSON-lines I/O, atomic files
#   mvskel_sim       sim/        scenes, humans, renderer, sensor model, clocks, ground truth   (core)
#   mvskel_tracker   tracker/    the paper's system: detector and fusion                        (core)
#   mvskel_eval      eval/       metrics against ground truth, MOT, reports, plots               (core)
#   mvskel_network   network/    the camera network's transport: Cyclone DDS, ROS 2 messages     (core)
#   mvskel_pipeline  pipeline/   wiring: the bench, sweeps, the network's nodes
#                                                           (sim, tracker, eval, network)
#   mvskel program   tools/      one file per subcommand                                    (pipeline)
# Each library links only the ones named after it, so the build itself enforces the layering:
# nothing in sim can include a tracker header, the tracker never sees eval or sim.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release keeps CMake's own -O3 -DNDEBUG (every figure in docs/ was measured with it; -O2 was once
# set here, after project(), where it had no effect).

option(MVSKEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MVSKEL_BUILD_TESTS "Build the unit and integration tests" ON)
option(MVSKEL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MVSKEL_FUZZ "Build the libFuzzer targets of fuzz/ (clang; every object with ASan and UBSan)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d dnn)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenGL REQUIRED COMPONENTS EGL)  # headless EGL contexts (sim/src/render/egl_context.cpp)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)
find_path(MESHOPTIMIZER_INCLUDE_DIR meshoptimizer.h REQUIRED)

# Warnings: clean under -Wall -Wextra -Wpedantic for our own code.
add_library(mvskel_warnings INTERFACE)
target_compile_options(mvskel_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 at -O2/-O3 reports impossible memcpy bounds inside std::string's operator+ (GCC bug
# 105329, a false positive in libstdc++'s own code, not ours), as -Wstringop-overflow and, for
# `"literal" + std::string`, as -Warray-bounds and -Wrestrict (GCC bug 105651): silence those
# three diagnostics on GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mvskel_warnings INTERFACE -Wno-stringop-overflow -Wno-array-bounds -Wno-restrict)
endif()
if(MVSKEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MVSKEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MVSKEL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 (fuzz/run.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Precompiled headers: Eigen, OpenCV, yaml-cpp and nlohmann-json are in almost every file, and
# parsing them dominates the build on two cores. Every target of ours takes this set.
set(MVSKEL_PCH_HEADERS <vector> <string> <memory> <functional> <map> <optional> <Eigen/Core>
    <Eigen/Geometry> <opencv2/core.hpp> <nlohmann/json.hpp> <yaml-cpp/yaml.h>)
function(mvskel_use_pch target)
  target_precompile_headers(${target} PRIVATE ${MVSKEL_PCH_HEADERS} ${ARGN})
endfunction()

# Where shipped data lives, so programs and tests find scenes and rig files from any directory.
set(MVSKEL_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(MVSKEL_ASSIMP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels data")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(tracker)
add_subdirectory(eval)
add_subdirectory(network)
add_subdirectory(pipeline)
add_subdirectory(tools)
if(MVSKEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MVSKEL_FUZZ)
  add_subdirectory(fuzz)
endif()

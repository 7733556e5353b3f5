# mvskel_sim: the simulated Kinect v2 network. Scene files (scene/), animated humans (humans/), the
# OpenGL renderer through OSMesa or EGL (render/), the Kinect v2 sensor model and clocks (sensor/),
# exact ground truth (truth/), rendered folders on disk (io/), and the Simulator that streams
# captures from a scene (simulator.hpp). It links core only: it produces frames and truth, it never
# sees the tracker.
file(GLOB_RECURSE MVSKEL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# libdeflate: the ZIP blocks of depth EXRs (src/io/exr_zip_writer.hpp).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
add_library(mvskel_sim STATIC ${MVSKEL_SIM_SOURCES})
add_library(mvskel::sim ALIAS mvskel_sim)
target_include_directories(mvskel_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GLM_INCLUDE_DIR}
                                              ${MESHOPTIMIZER_INCLUDE_DIR})
target_link_libraries(mvskel_sim
  PUBLIC mvskel_core
  PRIVATE mvskel_warnings assimp::assimp PkgConfig::OSMESA OpenGL::EGL ${MESHOPTIMIZER_LIBRARY}
          opencv_imgproc opencv_imgcodecs OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::LIBDEFLATE
          Threads::Threads)
# Shipped rig maps (scenes/rigs/) and the assimp-testmodels folder that `assimp:` paths name.
# MVSKEL_BINARY_DIR: where the build tree's mvskel-render-worker is (render_worker_path()).
target_compile_definitions(mvskel_sim PRIVATE MVSKEL_SOURCE_DIR="${MVSKEL_SOURCE_DIR}"
                                              MVSKEL_ASSIMP_MODELS_DIR="${MVSKEL_ASSIMP_MODELS_DIR}"
                                              MVSKEL_BINARY_DIR="${CMAKE_BINARY_DIR}")
mvskel_use_pch(mvskel_sim)

# The renderer process's program (render/renderer_process.hpp), beside `mvskel` in bin/. Every
# program that runs the simulator needs it: tools/CMakeLists.txt makes `mvskel` depend on it, and
# the tests and benchmarks depend on `mvskel`.
add_executable(mvskel-render-worker worker/render_worker_main.cpp)
target_link_libraries(mvskel-render-worker PRIVATE mvskel_sim mvskel_warnings)
set_target_properties(mvskel-render-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# mvskel_core: geometry, joint sets, calibration files, errors and the plain data types that the
# simulator and the tracker exchange. It depends on Eigen, OpenCV core and yaml-cpp only.
file(GLOB_RECURSE MVSKEL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_core STATIC ${MVSKEL_CORE_SOURCES})
add_library(mvskel::core ALIAS mvskel_core)
target_include_directories(mvskel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_core
  PUBLIC Eigen3::Eigen opencv_core yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE mvskel_warnings opencv_imgproc opencv_calib3d)
target_compile_definitions(mvskel_core PUBLIC MVSKEL_SOURCE_DIR="${MVSKEL_SOURCE_DIR}"
                                              MVSKEL_ASSIMP_MODELS_DIR="${MVSKEL_ASSIMP_MODELS_DIR}")
mvskel_use_pch(mvskel_core)

# mvskel_core: the vocabulary every other layer speaks (camera, transform, rig, joints, frame, ground
# truth, detections, tracks, errors, random numbers) and the file formats of those types (iai_kinect2
# calibration, rig files, JSON lines, the strict YAML reader, atomic files). It depends on Eigen,
# OpenCV core and the YAML / JSON parsers only (and, privately, libpng and zlib for write_png).
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB_RECURSE MVSKEL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_core STATIC ${MVSKEL_CORE_SOURCES})
add_library(mvskel::core ALIAS mvskel_core)
target_include_directories(mvskel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_core
  PUBLIC Eigen3::Eigen opencv_core yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE mvskel_warnings opencv_imgproc opencv_imgcodecs opencv_calib3d PNG::PNG ZLIB::ZLIB)
mvskel_use_pch(mvskel_core)

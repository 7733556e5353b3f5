# mvskel_sim: scene files, animated humans, the OSMesa renderer, the Kinect v2 sensor model,
# clocks and ground truth. Sources are picked up from src/ (one file per thing).
file(GLOB_RECURSE MVSKEL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_sim STATIC ${MVSKEL_SIM_SOURCES})
add_library(mvskel::sim ALIAS mvskel_sim)
target_include_directories(mvskel_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GLM_INCLUDE_DIR}
                                              ${MESHOPTIMIZER_INCLUDE_DIR})
target_link_libraries(mvskel_sim
  PUBLIC mvskel_core
  PRIVATE mvskel_warnings assimp::assimp PkgConfig::OSMESA ${MESHOPTIMIZER_LIBRARY}
          opencv_imgproc opencv_imgcodecs OpenEXR::OpenEXR Threads::Threads)
mvskel_use_pch(mvskel_sim)

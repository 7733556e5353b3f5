# mvskel_tracker: the paper's system and nothing else. The single-view detector (2D backends and
# lifting, section III-B: include/mvskel/tracker/detector/) and the multi-view fusion (association,
# Hungarian, per-joint UKF, track life cycle, the MAF baselines, section III-C and IV:
# include/mvskel/tracker/fusion/). It links core only: no simulator, no evaluation.
file(GLOB_RECURSE MVSKEL_TRACKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_tracker STATIC ${MVSKEL_TRACKER_SOURCES})
add_library(mvskel::tracker ALIAS mvskel_tracker)
target_include_directories(mvskel_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_tracker
  PUBLIC mvskel_core
  PRIVATE mvskel_warnings opencv_imgproc opencv_imgcodecs opencv_dnn opencv_calib3d Threads::Threads)
mvskel_use_pch(mvskel_tracker)

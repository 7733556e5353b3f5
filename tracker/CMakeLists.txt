# mvskel_tracker: the paper's system. Single-view detector (2D backends + lifting, section III-B),
# multi-view fusion (association, Hungarian, per-joint UKF, track life cycle, section III-C),
# baselines (moving-average filters) and evaluation (metrics against ground truth).
file(GLOB_RECURSE MVSKEL_TRACKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_tracker STATIC ${MVSKEL_TRACKER_SOURCES})
add_library(mvskel::tracker ALIAS mvskel_tracker)
target_include_directories(mvskel_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_tracker
  PUBLIC mvskel_core
  PRIVATE mvskel_warnings opencv_imgproc opencv_imgcodecs opencv_dnn opencv_calib3d Threads::Threads)
mvskel_use_pch(mvskel_tracker)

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

# The measurement model's fitted defaults (docs/fusion.md section 2): the files that
# `mvskel calibrate-noise` wrote on the training scene, one per detector backend (and per preset of
# the simulated one), compiled in as
# text so the tracker reads no file at run time. Rerunning the command and rebuilding refits them.
set(MVSKEL_CALIBRATION_BACKENDS simulated simulated_perfect simulated_harsh movenet movenet_full_frame)
set(MVSKEL_CALIBRATION_ENTRIES "")
foreach(backend IN LISTS MVSKEL_CALIBRATION_BACKENDS)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/calibration/${backend}.yaml)
  file(READ ${file} text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  string(APPEND MVSKEL_CALIBRATION_ENTRIES "    {\"${backend}\", R\"mvskel_yaml(${text})mvskel_yaml\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/calibration/fitted_calibration.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/fitted_calibration.cpp @ONLY)
target_sources(mvskel_tracker PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/fitted_calibration.cpp)
target_include_directories(mvskel_tracker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

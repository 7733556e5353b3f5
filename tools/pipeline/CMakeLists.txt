# mvskel_pipeline: the end-to-end run that chains simulator -> detectors -> fusion -> evaluation
# in memory (mvskel bench, paper-table, sweep and the integration tests share it).
file(GLOB MVSKEL_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_pipeline STATIC ${MVSKEL_PIPELINE_SOURCES})
target_include_directories(mvskel_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mvskel_pipeline PUBLIC mvskel_sim mvskel_tracker PRIVATE mvskel_warnings)
mvskel_use_pch(mvskel_pipeline)

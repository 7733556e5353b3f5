# mvskel_pipeline: wiring only. The end-to-end run that chains simulator -> detectors -> fusion ->
# evaluation in memory (mvskel bench, paper-table, the integration tests) and parameter sweeps over
# it (mvskel sweep).
file(GLOB_RECURSE MVSKEL_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_pipeline STATIC ${MVSKEL_PIPELINE_SOURCES})
add_library(mvskel::pipeline ALIAS mvskel_pipeline)
target_include_directories(mvskel_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_pipeline PUBLIC mvskel_sim mvskel_tracker mvskel_eval mvskel_network PRIVATE mvskel_warnings)
mvskel_use_pch(mvskel_pipeline)

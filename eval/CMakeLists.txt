# mvskel_eval: scoring against exact ground truth, which the paper's system never sees. Metrics
# (include/mvskel/eval/metrics/: the paper's reprojection error, MPJPE, PA-MPJPE, PCK, CLEAR MOT,
# IDF1) and reports (include/mvskel/eval/report/: JSON, CSV, Markdown, plots, Table I). It links
# core only: it scores the plain track and ground-truth types, whoever produced them.
file(GLOB_RECURSE MVSKEL_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mvskel_eval STATIC ${MVSKEL_EVAL_SOURCES})
add_library(mvskel::eval ALIAS mvskel_eval)
target_include_directories(mvskel_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mvskel_eval
  PUBLIC mvskel_core
  PRIVATE mvskel_warnings)
mvskel_use_pch(mvskel_eval)

# report.html's own page (HTML, CSS, JS), compiled in as one string (report_html.cpp); editing
# the page re-runs CMake.
set(MVSKEL_REPORT_PAGE_FILE ${PROJECT_SOURCE_DIR}/tools/report-web/report.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MVSKEL_REPORT_PAGE_FILE})
file(READ ${MVSKEL_REPORT_PAGE_FILE} MVSKEL_REPORT_PAGE)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/report/report_page.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/report/report_page.hpp @ONLY)
target_include_directories(mvskel_eval PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

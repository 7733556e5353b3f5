# The `mvskel` program: git-style subcommands, one file each (tools/mvskel/cmd_*.cpp). Each file
# registers its subcommand with a static Registration object (see subcommand.hpp), so adding a
# command means adding a file, with no central list to keep in step.
file(GLOB MVSKEL_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mvskel/*.cpp)
add_executable(mvskel ${MVSKEL_TOOL_SOURCES})
target_include_directories(mvskel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mvskel)
target_link_libraries(mvskel PRIVATE mvskel_pipeline mvskel_warnings CLI11::CLI11 spdlog::spdlog fmt::fmt
                                     opencv_imgcodecs opencv_imgproc Threads::Threads)
target_compile_definitions(mvskel PRIVATE MVSKEL_SOURCE_DIR="${MVSKEL_SOURCE_DIR}"
                                          MVSKEL_VERSION="${PROJECT_VERSION}")
set_target_properties(mvskel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
mvskel_use_pch(mvskel <CLI/CLI.hpp>)
# The simulator draws in renderer processes of this program (sim/CMakeLists.txt).
add_dependencies(mvskel mvskel-render-worker)

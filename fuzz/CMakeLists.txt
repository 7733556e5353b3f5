# libFuzzer targets for the readers of user files (fuzz/run.sh builds and runs them; `make fuzz`).
# Configured only with -DMVSKEL_FUZZ=ON and clang, which then builds every object with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); a target links only the
# library whose reader it feeds, and `mvskel_fuzz_targets` builds just these, so the fuzz build
# compiles core and sim and nothing of the tracker, eval, network or tools.
add_custom_target(mvskel_fuzz_targets)

function(mvskel_fuzz_target name library)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library} mvskel_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE MVSKEL_SOURCE_DIR="${MVSKEL_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(mvskel_fuzz_targets fuzz_${name})
endfunction()

mvskel_fuzz_target(scene mvskel_sim)
mvskel_fuzz_target(rig_file mvskel_core)
mvskel_fuzz_target(calibration mvskel_core)
mvskel_fuzz_target(jsonl mvskel_core)
mvskel_fuzz_target(bvh mvskel_sim)

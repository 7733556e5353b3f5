#pragma once
// Child processes of mvskel's own (a sweep's grid points, each a `mvskel sweep-run`), started
// with posix_spawn so that a parent with threads can start them safely.
#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

namespace mvskel::pipeline {

// Starts argv[0] (a path, not looked up on PATH) with the arguments argv[1..] and its stdout and
// stderr both into `log` (created or truncated). Returns the child's process id; the caller waits
// for it (waitpid). A program that cannot be started is a std::runtime_error naming it.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log);

}  // namespace mvskel::pipeline

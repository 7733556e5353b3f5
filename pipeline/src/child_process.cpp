#include "mvskel/pipeline/child_process.hpp"

#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>

extern char** environ;

namespace mvskel::pipeline {

pid_t spawn_logged(const std::vector<std::string>& argv_in, const std::filesystem::path& log) {
  if (argv_in.empty()) throw std::invalid_argument("spawn_logged: no program given");
  std::vector<char*> argv;
  for (const std::string& a : argv_in) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv_in[0] + ": " + std::strerror(rc));
  return pid;
}

}  // namespace mvskel::pipeline

#pragma once
// A child process a test owns: asked to stop (SIGTERM, then SIGKILL after a grace period) and
// reaped however the test ends.
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace mvskel::test {

struct OwnedProcess {
  pid_t pid = -1;
  ~OwnedProcess() { stop(); }
  // Sends `signal`, waits up to `grace` for the exit, then kills; returns waitpid's status.
  int stop(int signal = SIGTERM, std::chrono::seconds grace = std::chrono::seconds(5)) {
    if (pid <= 0) return -1;
    ::kill(pid, signal);
    return wait(grace);
  }
  // Waits up to `limit` for the process to end by itself, then kills it; returns waitpid's status.
  int wait(std::chrono::seconds limit) {
    if (pid <= 0) return -1;
    int status = 0;
    const auto end = std::chrono::steady_clock::now() + limit;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > end) {
        ::kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid = -1;
    return status;
  }
};

}  // namespace mvskel::test

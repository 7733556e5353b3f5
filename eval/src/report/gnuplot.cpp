// gnuplot as a child process (gnuplot.hpp): the script goes in on a pipe while its stderr comes
// back on another, both through one poll() loop, so neither side can fill a pipe and wait on the
// other.
#include "report/gnuplot.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mvskel::eval::report::gnuplot {

namespace {

// The last part of gnuplot's stderr worth quoting in an error (its message for a bad script is
// the offending line, a caret and one line of text).
constexpr std::size_t kKeptStderrBytes = 2000;

// A pipe's two ends, closed when it goes out of scope.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (::pipe2(fd, O_CLOEXEC) != 0) throw std::runtime_error(std::string("gnuplot: cannot create a pipe: ") + std::strerror(errno));
  }
  ~Pipe() {
    close_end(0);
    close_end(1);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  void close_end(int i) {
    if (fd[i] >= 0) ::close(fd[i]);
    fd[i] = -1;
  }
};

// Writing to a gnuplot that has already exited (a script error ends it early) raises SIGPIPE,
// whose default action ends this process. The signal is blocked on this thread while the script
// is written, and one that the writes raised is taken off the thread's pending set before the
// old mask returns, so the write just fails with EPIPE (the scheme of POSIX.1-2017, 2.4.1).
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_{}, old_{};
  bool was_pending_ = false;
};

// Waits for `pid`, retrying on EINTR; returns its wait status.
int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// gnuplot's stderr on one line: runs of white space (its messages span lines) become one space.
std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace

void run(const std::string& script, const std::string& program, double timeout_s) {
  Pipe in, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.fd[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err.fd[1], STDERR_FILENO);
  std::string arg0 = program, arg1 = "--default-settings";
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw std::runtime_error("gnuplot: cannot run '" + program + "': " + std::strerror(rc) +
                             (rc == ENOENT ? " (install it with tools/install-deps.sh: Debian package gnuplot-nox)" : ""));
  }
  in.close_end(0);
  err.close_end(1);
  ::fcntl(in.fd[1], F_SETFL, ::fcntl(in.fd[1], F_GETFL) | O_NONBLOCK);

  std::string stderr_text;
  std::size_t written = 0;
  bool timed_out = false;
  {
    SigpipeBlock sigpipe_blocked;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    if (script.empty()) in.close_end(1);
    while (err.fd[0] >= 0) {
      pollfd fds[2];
      nfds_t n = 0;
      fds[n++] = {err.fd[0], POLLIN, 0};
      if (in.fd[1] >= 0) fds[n++] = {in.fd[1], POLLOUT, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        timed_out = true;
        break;
      }
      const int ready = ::poll(fds, n, static_cast<int>(std::min<std::int64_t>(left.count(), 60'000)));
      if (ready < 0) {
        if (errno == EINTR) continue;
        ::kill(pid, SIGKILL);
        wait_for(pid);
        throw std::runtime_error(std::string("gnuplot: poll failed: ") + std::strerror(errno));
      }
      if (n == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
        const ssize_t w = ::write(in.fd[1], script.data() + written, script.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        // EPIPE: gnuplot stopped reading (it ended on an error); its status says why.
        if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == script.size()) in.close_end(1);
      }
      if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
        char buf[4096];
        const ssize_t r = ::read(err.fd[0], buf, sizeof buf);
        if (r > 0) {
          stderr_text.append(buf, static_cast<std::size_t>(r));
          if (stderr_text.size() > 2 * kKeptStderrBytes) stderr_text.erase(0, stderr_text.size() - kKeptStderrBytes);
        } else if (r == 0 || (errno != EINTR && errno != EAGAIN)) {
          err.close_end(0);  // end of gnuplot's stderr: it has exited or is about to
        }
      }
    }
    in.close_end(1);
  }
  if (timed_out) {
    ::kill(pid, SIGKILL);
    wait_for(pid);
    throw std::runtime_error("gnuplot: did not finish within " + number(timeout_s) + " s; killed");
  }
  const int status = wait_for(pid);
  if (stderr_text.size() > kKeptStderrBytes) stderr_text.erase(0, stderr_text.size() - kKeptStderrBytes);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                          : WIFSIGNALED(status) ? std::string("was killed by signal ") + std::to_string(WTERMSIG(status))
                                                : std::string("failed");
  const std::string said = one_line(stderr_text);
  throw std::runtime_error("gnuplot " + how + (said.empty() ? "" : ": " + said));
}

std::string quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace mvskel::eval::report::gnuplot

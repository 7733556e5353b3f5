#pragma once
// A terminal progress bar with ETA on stderr. On a terminal it redraws one line; otherwise (CI
// logs, pipes) it prints a line at every 10 %, so logs stay short.
#include <chrono>
#include <cstddef>
#include <string>

namespace mvskel::cli {

class ProgressBar {
 public:
  // rate_unit: when not empty, the bar also shows the mean rate so far, "12.3 <rate_unit>/s".
  ProgressBar(std::string label, std::size_t total, std::string rate_unit = {});
  void update(std::size_t done);
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  std::string rate_unit_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_draw_{};
  bool finished_ = false;
};

}  // namespace mvskel::cli

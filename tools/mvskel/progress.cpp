#include "progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace mvskel::cli {
namespace {
std::string format_seconds(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}
}  // namespace

ProgressBar::ProgressBar(std::string label, std::size_t total, std::string rate_unit)
    : label_(std::move(label)), total_(total), rate_unit_(std::move(rate_unit)), start_(std::chrono::steady_clock::now()), tty_(::isatty(2) != 0) {}

void ProgressBar::update(std::size_t done) {
  if (total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  const double eta = done > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  char rate[64] = "";
  if (!rate_unit_.empty() && elapsed > 0)
    std::snprintf(rate, sizeof rate, ", %.1f %s/s", static_cast<double>(done) / elapsed, rate_unit_.c_str());
  if (tty_) {
    if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %zu/%zu  %s elapsed, ETA %s%s   ", label_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), 100 * frac, done, total_,
                 format_seconds(elapsed).c_str(), format_seconds(eta).c_str(), rate);
  } else {
    const int decile = static_cast<int>(frac * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %3d%% %zu/%zu  %s elapsed, ETA %s%s\n", label_.c_str(), decile * 10, done, total_,
                 format_seconds(elapsed).c_str(), format_seconds(eta).c_str(), rate);
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace mvskel::cli

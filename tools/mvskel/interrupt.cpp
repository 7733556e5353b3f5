// Signal handling of the mvskel program (interrupt.hpp).
#include "interrupt.hpp"

#include <atomic>

#include <signal.h>

#include "mvskel/core/io/atomic_file.hpp"

namespace mvskel::cli {
namespace {

// Only lock-free atomics are touched from the handler (async-signal-safe, C++17 [support.signal]).
std::atomic<bool> g_defer{false};
std::atomic<int> g_requested{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void on_signal(int sig) {
  int none = 0;
  if (g_defer.load() && g_requested.compare_exchange_strong(none, sig)) return;  // the first one waits
  core::io::remove_pending_temporaries();
  // The default action, so the parent sees the process ended by `sig` (a shell script then stops
  // too, as after any program that Ctrl-C ended).
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART;  // reads and writes resume; the handler ends or defers, it never unwinds
  sigemptyset(&sa.sa_mask);
  for (int sig : kSignals) ::sigaction(sig, &sa, nullptr);
}

StopAtSafePoint::StopAtSafePoint() {
  g_requested.store(0);
  g_defer.store(true);
}

StopAtSafePoint::~StopAtSafePoint() { g_defer.store(false); }

int StopAtSafePoint::requested() const { return g_requested.load(); }

}  // namespace mvskel::cli

#pragma once
// Thread counts shared by the simulator, the recorder and the memory estimate.
#include <algorithm>
#include <cstddef>
#include <thread>

namespace mvskel::sim::detail {

// 0 = one per core (at least 1), otherwise the count asked for.
inline int resolve_thread_count(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Captures a simulator worker computes ahead of next(): enough to keep it busy while the caller
// consumes, few enough that the frames waiting (a few MB each at QHD) stay small.
inline constexpr std::size_t kCapturesAheadPerWorker = 2;
// Captures queued per recorder writer thread before write() blocks.
inline constexpr std::size_t kCapturesQueuedPerWriter = 2;

}  // namespace mvskel::sim::detail

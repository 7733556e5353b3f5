#pragma once
// How much memory a simulator run of a scene needs, from the buffers it allocates per distinct
// camera intrinsics (each worker's renderer keeps GL render targets, readback buffers and lens
// maps for every camera model it has drawn) and per capture in flight (the frames the workers
// compute ahead and the file writers hold). The per-pixel constants are the sizes of those
// buffers (renderer.cpp, lens_resampler.hpp, sensor_model.hpp); docs/renderer.md checks the
// estimate against measured peak RSS at QHD and at 8192x8192. `mvskel check` compares it with
// the machine's memory.
#include <cstdint>

#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim {

struct MemoryEstimate {
  std::uint64_t renderer_bytes = 0;   // one worker's renderer: every distinct view's buffers
  std::uint64_t capture_bytes = 0;    // one capture of the largest camera, as delivered
  int workers = 1;                    // renderers (simulator threads)
  int captures_in_flight = 1;         // captures alive at once (ahead of next() and being written)
  std::uint64_t base_bytes = 0;       // libraries, llvmpipe, meshes, clips: independent of the cameras
  std::uint64_t total_bytes() const {
    return base_bytes + static_cast<std::uint64_t>(workers) * renderer_bytes +
           static_cast<std::uint64_t>(captures_in_flight) * capture_bytes;
  }
};

// simulator_threads and writer_threads as SimulatorOptions::threads and
// RecorderOptions::writer_threads (0: one per core); writer_threads = -1 for a run that writes no
// files (bench). Throws std::invalid_argument for other negative counts.
MemoryEstimate estimate_memory(const scene::Scene& scene, int simulator_threads, int writer_threads);

// Physical memory of this machine in bytes (sysconf), 0 if it cannot be read.
std::uint64_t physical_memory_bytes();

}  // namespace mvskel::sim

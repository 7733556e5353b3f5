#pragma once
// Scoring a camera-network run as it happens: the monitor inside `mvskel launch`. It subscribes
// to the ground truth, every camera's skeletons and the fusion node's tracks, and scores them
// with the bench's own RunScorer: the raw skeletons of each capture in capture order, the tracks
// output after each applied detection in the order they come, each against the exact people at
// its stamp. In lockstep this is what `mvskel bench` computes, so the two reports agree.
//
// It also gathers the network's own figures: capture -> track latency on the wall clock,
// messages per second per topic, and each node's CPU time, memory and drops from its status.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/eval/metrics/running_stats.hpp"
#include "mvskel/network/dds.hpp"
#include "mvskel/pipeline/bench.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"
#include "mvskel/pipeline/run_scorer.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::pipeline::nodes {

class Monitor {
 public:
  // `cameras`: the scene cameras the run uses (empty: all). Its readers and status go up at once.
  Monitor(const sim::scene::Scene& scene, const BenchOptions& options, const std::string& backend,
          const network::DomainSettings& domain);
  ~Monitor();

  // Takes what arrived (waiting up to `wait` for the first) and scores what can be scored.
  void poll(std::chrono::milliseconds wait);
  // The monitor's readers are matched with their writers (the nodes may start sending).
  bool inputs_matched() const;
  // The fusion node is done and everything it sent is scored.
  bool finished() const;
  const StatusBoard& board() const;

  // The run's figures: the bench's (scores, fusion counters, capture counts) with the network's in
  // info["network"]. Call once finished().
  BenchResult result();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::pipeline::nodes

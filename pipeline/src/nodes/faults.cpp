#include "mvskel/pipeline/nodes/faults.hpp"

#include <cmath>
#include <sstream>

#include "mvskel/core/error.hpp"

namespace mvskel::pipeline::nodes {
namespace {

double number(const std::string& text, const std::string& spec, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw core::InputError("--fault '" + spec + "': " + what + " '" + text + "' is not a number");
  return v;
}

double non_negative(double v, const std::string& spec, const std::string& what) {
  if (v < 0.0) throw core::InputError("--fault '" + spec + "': " + what + " must be >= 0");
  return v;
}

// The shortest text that reads back as `v` (the options carry exact values).
std::string exact(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

bool FaultPlan::needs_pacing() const {
  if (!kills.empty()) return true;
  for (const auto& [name, f] : cameras)
    if (f.any_link_fault() || f.processing_s > 0.0) return true;
  return false;
}

void add_fault(FaultPlan& plan, const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos || colon == 0)
    throw core::InputError("--fault '" + spec + "': expected KIND:TARGET=VALUE or kill:NODE@T_S (docs/network.md)");
  const std::string kind = spec.substr(0, colon), rest = spec.substr(colon + 1);
  if (kind == "kill") {
    const auto at = rest.find('@');
    if (at == std::string::npos || at == 0) throw core::InputError("--fault '" + spec + "': expected kill:NODE@T_S[+R_S]");
    NodeKill k;
    k.node = rest.substr(0, at);
    std::string when = rest.substr(at + 1);
    if (const auto plus = when.find('+'); plus != std::string::npos) {
      k.restart_after_s = non_negative(number(when.substr(plus + 1), spec, "restart delay"), spec, "the restart delay");
      when = when.substr(0, plus);
    }
    k.at_s = non_negative(number(when, spec, "time"), spec, "the time");
    if (k.node != "fusion" && k.node.rfind("camera-", 0) != 0)
      throw core::InputError("--fault '" + spec + "': NODE is 'fusion' or 'camera-<CAM>', got '" + k.node + "'");
    plan.kills.push_back(k);
    return;
  }
  const auto eq = rest.find('=');
  if (eq == std::string::npos || eq == 0)
    throw core::InputError("--fault '" + spec + "': expected " + kind + ":CAM=VALUE");
  const std::string camera = rest.substr(0, eq);
  const std::string value = rest.substr(eq + 1);
  if (kind != "clock" && kind != "loss" && kind != "delay" && kind != "jitter" && kind != "slow")
    throw core::InputError("--fault '" + spec + "': unknown kind '" + kind + "' (clock, loss, delay, jitter, slow, kill)");
  CameraFaults f = plan.cameras.count(camera) ? plan.cameras.at(camera) : CameraFaults{};
  if (kind == "clock") {
    if (const auto at = value.find('@'); at != std::string::npos) {
      f.clock_jump_at_s = non_negative(number(value.substr(at + 1), spec, "time"), spec, "the time");
      f.clock_jump_s = number(value.substr(0, at), spec, "jump");
    } else {
      f.clock_offset_s = number(value, spec, "offset");
    }
  } else if (kind == "loss") {
    f.drop_probability = number(value, spec, "probability");
    if (!(f.drop_probability >= 0.0 && f.drop_probability <= 1.0))
      throw core::InputError("--fault '" + spec + "': the probability must be in [0, 1]");
  } else if (kind == "delay") {
    f.extra_latency_s = non_negative(number(value, spec, "delay"), spec, "the delay");
  } else if (kind == "jitter") {
    f.latency_jitter_s = non_negative(number(value, spec, "jitter"), spec, "the jitter");
  } else {
    f.processing_s = non_negative(number(value, spec, "processing time"), spec, "the processing time");
  }
  plan.cameras[camera] = f;
}

std::vector<std::string> camera_node_args(const CameraFaults& f) {
  std::vector<std::string> a;
  const auto add = [&](const char* option, double v) {
    if (v != 0.0) a.insert(a.end(), {option, exact(v)});
  };
  add("--clock-offset-s", f.clock_offset_s);
  add("--clock-jump-s", f.clock_jump_s);
  if (f.clock_jump_s != 0.0) add("--clock-jump-at-s", f.clock_jump_at_s);
  add("--drop-probability", f.drop_probability);
  add("--extra-latency-s", f.extra_latency_s);
  add("--latency-jitter-s", f.latency_jitter_s);
  add("--processing-s", f.processing_s);
  return a;
}

}  // namespace mvskel::pipeline::nodes

#pragma once
// The options every network subcommand shares: which DDS domain, over which interfaces.
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "mvskel/network/dds.hpp"

namespace mvskel::cli {

// --domain N (default $ROS_DOMAIN_ID, else 0) and --loopback.
inline void add_network_options(CLI::App& app, network::DomainSettings& d) {
  if (const char* env = std::getenv("ROS_DOMAIN_ID"); env && *env) d.domain_id = std::atoi(env);
  app.add_option("--domain", d.domain_id, "DDS domain id (ROS_DOMAIN_ID's meaning; default: $ROS_DOMAIN_ID or 0)")
      ->check(CLI::Range(0, 232));
  app.add_flag("--loopback", d.loopback_only,
               "Talk over the loopback interface only, with unicast discovery (one machine, no multicast). "
               "Otherwise Cyclone DDS's defaults or $CYCLONEDDS_URI (docs/network.md)");
}

}  // namespace mvskel::cli

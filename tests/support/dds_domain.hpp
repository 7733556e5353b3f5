#pragma once
// DDS domain ids for tests that start participants: every test has a slot of its own, so two
// tests running at once (ctest -j) never share a domain, and the process id picks one of ten
// groups of slots, so that two test runs on one machine seldom do. Ids 10-229, all of them valid
// ROS 2 domain ids.
#include <unistd.h>

namespace mvskel::test {

// The slots in use, one per test that joins a domain (add yours here).
enum DomainSlot : int {
  kSlotDdsPubSub = 0,
  kSlotDdsLargeImage,
  kSlotDdsWaitSet,
  kSlotNodesLockstep,
  kSlotNodesCnn,
  kSlotNodesBadInput,
  kSlotNodesPaced,
  kSlotNodesRigMismatch,
  kSlotFaultClockAhead,
  kSlotFaultClockJump,
  kSlotFaultClockBehind,
  kSlotFaultKillCamera,
  kSlotFaultKillFusion,
  kSlotFaultLink,
  kSlotFaultSlow,
  kSlotNodesDetectionsOnly,
  kSlotRawTopic,
  kSlotRecordReplay,
  kSlotNodesWallClockRelease,
  kSlotCount
};
static_assert(kSlotCount <= 22, "at most 22 slots per group");

inline int dds_domain_for(DomainSlot slot) {
  return 10 + 22 * static_cast<int>(::getpid() % 10) + static_cast<int>(slot);
}

}  // namespace mvskel::test

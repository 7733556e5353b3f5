#include "mvskel/network/dds.hpp"

#include <mutex>
#include <set>
#include <stdexcept>

namespace mvskel::network {
namespace {

// Loopback-only domains: the loopback interface alone (which turns multicast off), participant
// indices assigned automatically and every index on this machine probed as a unicast peer, so
// discovery works without multicast; and messages of up to 64 kB on the wire instead of the
// default 14.7 kB, so a 2 MB depth image travels in ~35 fragments rather than ~1,500 (loopback's
// MTU is 64 kB). MaxAutoParticipantIndex 100 keeps the ports of one domain (7400 + 250 d + 10 +
// 2 i) inside its own 250-port block.
std::string loopback_config() {
  return "<CycloneDDS><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast>"
         "<MaxMessageSize>65000B</MaxMessageSize><FragmentSize>64000B</FragmentSize></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

// A domain's configuration is set once per process (dds_create_domain); later participants of
// the same domain share it.
void ensure_loopback_domain(int domain_id) {
  static std::mutex mutex;
  static std::set<int> created;
  std::lock_guard<std::mutex> lock(mutex);
  if (created.count(domain_id)) return;
  const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain_id), loopback_config().c_str());
  if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET) detail::fail("dds_create_domain", d, "loopback");
  created.insert(domain_id);
}

}  // namespace

namespace detail {

void fail(const char* call, dds_return_t rc, const std::string& what) {
  throw std::runtime_error(std::string("DDS: ") + call + " failed for " + what + ": " + dds_strretcode(rc));
}

void delete_entity(dds_entity_t e) {
  if (e > 0) dds_delete(e);
}

dds_entity_t create_topic(const Participant& p, const dds_topic_descriptor_t* type, const std::string& name) {
  const dds_entity_t t = dds_create_topic(p.handle(), type, name.c_str(), nullptr, nullptr);
  if (t < 0) fail("dds_create_topic", t, name);
  return t;
}

dds_qos_t* make_qos(const Qos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  return qos;
}

}  // namespace detail

Participant::Participant(const DomainSettings& settings) : settings_(settings) {
  if (settings.domain_id < 0 || settings.domain_id > 232)
    throw std::invalid_argument("Participant: domain id " + std::to_string(settings.domain_id) + " is not in 0..232");
  if (settings.loopback_only) ensure_loopback_domain(settings.domain_id);
  handle_ = dds_create_participant(static_cast<dds_domainid_t>(settings.domain_id), nullptr, nullptr);
  if (handle_ < 0) detail::fail("dds_create_participant", handle_, "domain " + std::to_string(settings.domain_id));
}

Participant::~Participant() { detail::delete_entity(handle_); }

WaitSet::WaitSet(const Participant& participant) {
  waitset_ = dds_create_waitset(participant.handle());
  if (waitset_ < 0) detail::fail("dds_create_waitset", waitset_, "wait set");
  guard_ = dds_create_guardcondition(participant.handle());
  if (guard_ < 0) detail::fail("dds_create_guardcondition", guard_, "wait set");
  attach_condition(guard_);
}

WaitSet::~WaitSet() {
  detail::delete_entity(guard_);
  detail::delete_entity(waitset_);
}

void WaitSet::attach_condition(dds_entity_t condition) {
  const dds_return_t rc = dds_waitset_attach(waitset_, condition, condition);
  if (rc < 0) detail::fail("dds_waitset_attach", rc, "wait set");
}

bool WaitSet::wait(std::chrono::nanoseconds timeout) {
  dds_attach_t triggered[8];
  const dds_return_t n = dds_waitset_wait(waitset_, triggered, 8, timeout.count());
  if (n < 0) detail::fail("dds_waitset_wait", n, "wait set");
  bool woken = false;
  dds_take_guardcondition(guard_, &woken);
  return n > 0;
}

void WaitSet::wake() { dds_set_guardcondition(guard_, true); }

}  // namespace mvskel::network

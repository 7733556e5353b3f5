#pragma once
// A thin RAII layer over Cyclone DDS's C API (0.10): a participant in a domain, typed writers and
// readers of the IDL types in messages.hpp, and a wait set. It adds no protocol of its own:
// discovery, reliability and history are DDS's, so any DDS or ROS 2 node on the same domain sees
// the same topics (topics.hpp names them the ROS 2 way).
//
// Failures of DDS itself (no network interface, a port in use) are std::runtime_error naming the
// call; they are the machine's, not the input's. Everything here is safe to use from several
// threads, as the C API is.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <dds/dds.h>

namespace mvskel::network {

// Which DDS domain to join, and how to find the other nodes.
struct DomainSettings {
  int domain_id = 0;  // ROS_DOMAIN_ID's meaning: 0-232; nodes on different ids never see each other
  // True: talk over the loopback interface only, with unicast discovery of the other participants
  // on this machine (tests; one-PC networks). False: Cyclone's defaults, or the configuration in
  // $CYCLONEDDS_URI (a LAN with multicast, or a list of peers: docs/network.md).
  bool loopback_only = false;
};

// How a topic's samples travel (DDS QoS). ROS 2's profiles: sensor_data is best effort, keep last
// 5; the default is reliable, keep last 10.
struct Qos {
  bool reliable = true;
  int depth = 10;                 // KEEP_LAST depth, on writer and reader
  bool transient_local = false;   // late joiners get the last `depth` samples (tf_static, rig)
};

// A DDS participant: one per process is the norm. Not copyable; destroying it deletes every
// writer, reader and wait set made from it.
class Participant {
 public:
  explicit Participant(const DomainSettings& settings);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return handle_; }
  const DomainSettings& settings() const { return settings_; }

 private:
  DomainSettings settings_;
  dds_entity_t handle_ = 0;
};

// The DDS type of a message: specialised for each IDL type in messages.hpp.
template <class T>
struct TypeSupport;

namespace detail {
dds_entity_t create_topic(const Participant& p, const dds_topic_descriptor_t* type, const std::string& name);
dds_qos_t* make_qos(const Qos& q);
[[noreturn]] void fail(const char* call, dds_return_t rc, const std::string& what);
void delete_entity(dds_entity_t e);
}  // namespace detail

// Writes samples of T on one topic. write() serialises the sample (its sequences and strings may
// point into the caller's buffers: nothing is kept after the call).
template <class T>
class Writer {
 public:
  Writer(const Participant& participant, const std::string& topic, const Qos& qos) : topic_(topic) {
    const dds_entity_t t = detail::create_topic(participant, TypeSupport<T>::descriptor(), topic);
    dds_qos_t* q = detail::make_qos(qos);
    writer_ = dds_create_writer(participant.handle(), t, q, nullptr);
    dds_delete_qos(q);
    if (writer_ < 0) detail::fail("dds_create_writer", writer_, topic);
  }
  ~Writer() { detail::delete_entity(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void write(const T& sample) {
    const dds_return_t rc = dds_write(writer_, &sample);
    if (rc < 0) detail::fail("dds_write", rc, topic_);
  }
  // Readers currently matched (discovered, QoS compatible).
  int matched_readers() const {
    dds_publication_matched_status_t s{};
    return dds_get_publication_matched_status(writer_, &s) < 0 ? 0 : static_cast<int>(s.current_count);
  }
  const std::string& topic() const { return topic_; }
  dds_entity_t handle() const { return writer_; }

 private:
  std::string topic_;
  dds_entity_t writer_ = 0;
};

// Takes samples of T from one topic.
template <class T>
class Reader {
 public:
  Reader(const Participant& participant, const std::string& topic, const Qos& qos) : topic_(topic) {
    const dds_entity_t t = detail::create_topic(participant, TypeSupport<T>::descriptor(), topic);
    dds_qos_t* q = detail::make_qos(qos);
    reader_ = dds_create_reader(participant.handle(), t, q, nullptr);
    dds_delete_qos(q);
    if (reader_ < 0) detail::fail("dds_create_reader", reader_, topic);
    condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
    if (condition_ < 0) detail::fail("dds_create_readcondition", condition_, topic);
  }
  ~Reader() { detail::delete_entity(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Calls on_sample(const T&) for every sample waiting, oldest first, and returns how many. The
  // samples are DDS's loans, valid during the call only. If on_sample throws, the loan is
  // returned and the exception propagates (the rest stays waiting).
  template <class F>
  std::size_t take(F&& on_sample) {
    constexpr int kBatch = 16;
    std::size_t n_total = 0;
    for (;;) {
      void* samples[kBatch] = {nullptr};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(reader_, samples, infos, kBatch, kBatch);
      if (n < 0) detail::fail("dds_take", n, topic_);
      if (n == 0) break;
      struct Loan {
        dds_entity_t reader;
        void** samples;
        int n;
        ~Loan() { dds_return_loan(reader, samples, n); }
      } loan{reader_, samples, n};
      for (int i = 0; i < n; ++i)
        if (infos[i].valid_data) {
          ++n_total;
          on_sample(*static_cast<const T*>(samples[i]));
        }
      if (n < kBatch) break;
    }
    return n_total;
  }
  // Writers currently matched.
  int matched_writers() const {
    dds_subscription_matched_status_t s{};
    return dds_get_subscription_matched_status(reader_, &s) < 0 ? 0 : static_cast<int>(s.current_count);
  }
  const std::string& topic() const { return topic_; }
  dds_entity_t condition() const { return condition_; }

 private:
  std::string topic_;
  dds_entity_t reader_ = 0;
  dds_entity_t condition_ = 0;
};

// Blocks until one of its readers has data, it is woken, or a timeout passes.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  template <class T>
  void attach(const Reader<T>& reader) {
    attach_condition(reader.condition());
  }
  // True when data arrived or wake() was called; false on timeout.
  bool wait(std::chrono::nanoseconds timeout);
  // Ends a wait() in another thread now (a signal handler's or a timer's way to get attention).
  void wake();

 private:
  void attach_condition(dds_entity_t condition);
  dds_entity_t waitset_ = 0;
  dds_entity_t guard_ = 0;
};

}  // namespace mvskel::network

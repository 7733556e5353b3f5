#pragma once
// Samples of a topic as they travel on the wire: serialized CDR with its 4-byte encapsulation
// header (00 01 00 00: CDR, little-endian), as ROS 2's MCAP storage keeps them. The recorder takes
// them with dds_takecdr and never decodes them; the replayer publishes them back; decode() turns
// one into the network's IDL type (messages.hpp) for a reader of a recording.
//
// Raw readers and writers use dds.hpp's Participant and Qos and any IDL type's descriptor, so one
// recorder serves every topic of docs/network.md. Failures of DDS are std::runtime_error naming the
// call; bytes that are not a valid sample of the type are a CdrError (the caller names the file
// and record they came from).
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <dds/dds.h>

#include "mvskel/network/dds.hpp"

namespace mvskel::network {

// Bytes that are not a serialized sample of the expected type (too short, an encapsulation other
// than plain CDR, or a sequence or string that runs past the end).
struct CdrError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Checks `cdr` (header included) against `type` and decodes it into `sample` (zero-initialised
// storage of type->m_size bytes). The sample owns what it decodes: release it with
// free_decoded(). CdrError when the bytes are not a valid sample.
void decode_into(const dds_topic_descriptor_t* type, std::span<const std::uint8_t> cdr, void* sample);
void free_decoded(const dds_topic_descriptor_t* type, void* sample);

// A sample decoded from CDR, as its IDL struct T (TypeSupport<T> from messages.hpp).
template <class T>
class Decoded {
 public:
  explicit Decoded(std::span<const std::uint8_t> cdr) { decode_into(TypeSupport<T>::descriptor(), cdr, &sample_); }
  ~Decoded() { free_decoded(TypeSupport<T>::descriptor(), &sample_); }
  Decoded(const Decoded&) = delete;
  Decoded& operator=(const Decoded&) = delete;
  const T& operator*() const { return sample_; }
  const T* operator->() const { return &sample_; }

 private:
  T sample_{};
};

// One serialized sample taken from a topic.
struct RawSample {
  std::vector<std::uint8_t> cdr;     // encapsulation header included
  std::int64_t source_time_ns = 0;   // the writer's time stamp (DDS source timestamp, Unix epoch)
};

// Takes serialized samples from one topic of the given IDL type.
class RawReader {
 public:
  RawReader(const Participant& participant, const std::string& topic, const dds_topic_descriptor_t* type,
            const Qos& qos);
  ~RawReader();
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  // Appends every waiting sample to `out`, oldest first; returns how many.
  std::size_t take(std::vector<RawSample>& out);
  int matched_writers() const;
  const std::string& topic() const { return topic_; }
  dds_entity_t condition() const { return condition_; }

 private:
  std::string topic_;
  dds_entity_t reader_ = 0, condition_ = 0;
};

// Publishes serialized samples on one topic of the given IDL type. The bytes are checked against
// the type and sent as the same sample (Cyclone 0.10 offers no public way to hand a writer
// foreign serialized data of its own type, so they are decoded and written; for the final XCDR1
// types of network/idl/ the bytes on the wire are the recorded ones).
class RawWriter {
 public:
  RawWriter(const Participant& participant, const std::string& topic, const dds_topic_descriptor_t* type,
            const Qos& qos);
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  // CdrError when `cdr` is not a valid sample of the type; std::runtime_error when DDS fails.
  void write(std::span<const std::uint8_t> cdr);
  int matched_readers() const;
  // Blocks until every matched reader has acknowledged what was written, or `timeout` passes.
  void wait_for_acks(std::chrono::nanoseconds timeout);
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  const dds_topic_descriptor_t* type_;
  dds_entity_t writer_ = 0;
  std::vector<std::uint8_t> sample_;  // decoding storage, type->m_size bytes
};

// Blocks until one of several raw readers has data, or a timeout passes, or wake() is called.
class RawWaitSet {
 public:
  explicit RawWaitSet(const Participant& participant);
  ~RawWaitSet();
  RawWaitSet(const RawWaitSet&) = delete;
  RawWaitSet& operator=(const RawWaitSet&) = delete;
  void attach(const RawReader& reader);
  bool wait(std::chrono::nanoseconds timeout);  // true: data, or woken
  void wake();

 private:
  dds_entity_t waitset_ = 0, guard_ = 0;
};

}  // namespace mvskel::network

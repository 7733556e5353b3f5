#include "mvskel/network/raw_topic.hpp"

#include <cstring>

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/q_protocol.h>
#include <dds/ddsrt/endian.h>

namespace mvskel::network {
namespace {

// The encapsulation identifiers of plain CDR (the RTPS specification, 10.2: CDR_BE 0x0000,
// CDR_LE 0x0001, big-endian on the wire), the only ones XCDR1 final types travel in.
constexpr std::uint8_t kCdrBigEndian = 0x00, kCdrLittleEndian = 0x01;
constexpr std::size_t kEncapsulationHeader = 4;

}  // namespace

void decode_into(const dds_topic_descriptor_t* type, std::span<const std::uint8_t> cdr, void* sample) {
  if (cdr.size() < kEncapsulationHeader) throw CdrError("a sample of " + std::to_string(cdr.size()) + " bytes has no encapsulation header");
  if (cdr[0] != 0x00 || (cdr[1] != kCdrBigEndian && cdr[1] != kCdrLittleEndian))
    throw CdrError("encapsulation " + std::to_string(cdr[0]) + "," + std::to_string(cdr[1]) + " is not plain CDR");
  const std::size_t size = cdr.size() - kEncapsulationHeader;
  if (size > 0xFFFFFFF0u) throw CdrError("a sample of " + std::to_string(size) + " bytes is too large");
  // Normalising validates every length against the buffer (and swaps bytes when the writer's
  // order is not ours); it works in place, so on a copy.
  std::vector<std::uint8_t> body(cdr.begin() + kEncapsulationHeader, cdr.end());
  const bool little = cdr[1] == kCdrLittleEndian;
  const bool swap = little != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  std::uint32_t offset = 0;
  if (!dds_stream_normalize_data(reinterpret_cast<char*>(body.data()), &offset, static_cast<std::uint32_t>(body.size()), swap,
                                 CDR_ENC_VERSION_1, type->m_ops))
    throw CdrError("the bytes are not a valid " + std::string(type->m_typename));
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(body.size()), body.data(), CDR_ENC_VERSION_1);
  std::memset(sample, 0, type->m_size);
  dds_stream_read(&is, static_cast<char*>(sample), type->m_ops);
  dds_istream_fini(&is);
}

void free_decoded(const dds_topic_descriptor_t* type, void* sample) { dds_stream_free_sample(sample, type->m_ops); }

// ---- RawReader ----------------------------------------------------------------------------------

RawReader::RawReader(const Participant& participant, const std::string& topic, const dds_topic_descriptor_t* type,
                     const Qos& qos)
    : topic_(topic) {
  const dds_entity_t t = detail::create_topic(participant, type, topic);
  dds_qos_t* q = detail::make_qos(qos);
  reader_ = dds_create_reader(participant.handle(), t, q, nullptr);
  dds_delete_qos(q);
  if (reader_ < 0) detail::fail("dds_create_reader", reader_, topic);
  condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
  if (condition_ < 0) detail::fail("dds_create_readcondition", condition_, topic);
}

RawReader::~RawReader() { detail::delete_entity(reader_); }

std::size_t RawReader::take(std::vector<RawSample>& out) {
  constexpr int kBatch = 16;
  std::size_t n_total = 0;
  for (;;) {
    ddsi_serdata* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_takecdr(reader_, samples, kBatch, infos, DDS_ANY_STATE);
    if (n < 0) detail::fail("dds_takecdr", n, topic_);
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        RawSample s;
        // The serialized form of Cyclone's own samples starts with the encapsulation header.
        s.cdr.resize(ddsi_serdata_size(samples[i]));
        ddsi_serdata_to_ser(samples[i], 0, s.cdr.size(), s.cdr.data());
        s.source_time_ns = infos[i].source_timestamp;
        out.push_back(std::move(s));
        ++n_total;
      }
      ddsi_serdata_unref(samples[i]);
    }
    if (n < kBatch) break;
  }
  return n_total;
}

int RawReader::matched_writers() const {
  dds_subscription_matched_status_t s{};
  return dds_get_subscription_matched_status(reader_, &s) < 0 ? 0 : static_cast<int>(s.current_count);
}

// ---- RawWriter ----------------------------------------------------------------------------------

RawWriter::RawWriter(const Participant& participant, const std::string& topic, const dds_topic_descriptor_t* type,
                     const Qos& qos)
    : topic_(topic), type_(type), sample_(type->m_size) {
  const dds_entity_t t = detail::create_topic(participant, type, topic);
  dds_qos_t* q = detail::make_qos(qos);
  writer_ = dds_create_writer(participant.handle(), t, q, nullptr);
  dds_delete_qos(q);
  if (writer_ < 0) detail::fail("dds_create_writer", writer_, topic);
}

RawWriter::~RawWriter() { detail::delete_entity(writer_); }

void RawWriter::write(std::span<const std::uint8_t> cdr) {
  decode_into(type_, cdr, sample_.data());
  const dds_return_t rc = dds_write(writer_, sample_.data());
  free_decoded(type_, sample_.data());
  if (rc < 0) detail::fail("dds_write", rc, topic_);
}

int RawWriter::matched_readers() const {
  dds_publication_matched_status_t s{};
  return dds_get_publication_matched_status(writer_, &s) < 0 ? 0 : static_cast<int>(s.current_count);
}

void RawWriter::wait_for_acks(std::chrono::nanoseconds timeout) { dds_wait_for_acks(writer_, timeout.count()); }

// ---- RawWaitSet ---------------------------------------------------------------------------------

RawWaitSet::RawWaitSet(const Participant& participant) {
  waitset_ = dds_create_waitset(participant.handle());
  if (waitset_ < 0) detail::fail("dds_create_waitset", waitset_, "raw wait set");
  guard_ = dds_create_guardcondition(participant.handle());
  if (guard_ < 0) detail::fail("dds_create_guardcondition", guard_, "raw wait set");
  const dds_return_t rc = dds_waitset_attach(waitset_, guard_, guard_);
  if (rc < 0) detail::fail("dds_waitset_attach", rc, "raw wait set");
}

RawWaitSet::~RawWaitSet() {
  detail::delete_entity(guard_);
  detail::delete_entity(waitset_);
}

void RawWaitSet::attach(const RawReader& reader) {
  const dds_return_t rc = dds_waitset_attach(waitset_, reader.condition(), reader.condition());
  if (rc < 0) detail::fail("dds_waitset_attach", rc, reader.topic());
}

bool RawWaitSet::wait(std::chrono::nanoseconds timeout) {
  dds_attach_t triggered[8];
  const dds_return_t n = dds_waitset_wait(waitset_, triggered, 8, timeout.count());
  if (n < 0) detail::fail("dds_waitset_wait", n, "raw wait set");
  bool woken = false;
  dds_take_guardcondition(guard_, &woken);
  return n > 0;
}

void RawWaitSet::wake() { dds_set_guardcondition(guard_, true); }

}  // namespace mvskel::network

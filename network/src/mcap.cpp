#include "mvskel/network/mcap.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include <zstd.h>

#include "mcap_bytes.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"

namespace mvskel::network::mcap {
namespace {

namespace fs = std::filesystem;
using detail::Appender;
using detail::Malformed;
using detail::Parser;
using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t op(Opcode o) { return static_cast<std::uint8_t>(o); }

// Record framing: an opcode byte and a uint64 content length.
constexpr std::uint64_t kRecordPrefix = 9;
// The Footer's content: summary_start, summary_offset_start (uint64 each), summary_crc (uint32).
constexpr std::uint64_t kFooterContent = 20;
constexpr std::uint64_t kFooterRecord = kRecordPrefix + kFooterContent;

// The CRC-32 table of the reflected polynomial 0xEDB88320 (zlib's), built at compile time.
constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

// ---- records ----------------------------------------------------------------------------------

void append_header(Bytes& out, const Header& h) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::Header));
  a.string(h.profile);
  a.string(h.library);
  a.end_record(r);
}

void append_schema(Bytes& out, const Schema& s) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::Schema));
  a.u16(s.id);
  a.string(s.name);
  a.string(s.encoding);
  a.string(s.data);
  a.end_record(r);
}

void append_channel(Bytes& out, const Channel& c) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::Channel));
  a.u16(c.id);
  a.u16(c.schema_id);
  a.string(c.topic);
  a.string(c.message_encoding);
  a.string_map(c.metadata);
  a.end_record(r);
}

void append_message(Bytes& out, std::uint16_t channel, std::uint32_t sequence, Timestamp log_time,
                    Timestamp publish_time, std::span<const std::uint8_t> data) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::Message));
  a.u16(channel);
  a.u32(sequence);
  a.u64(log_time);
  a.u64(publish_time);
  a.bytes(data);
  a.end_record(r);
}

void append_chunk_index(Bytes& out, const ChunkIndex& c) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::ChunkIndex));
  a.u64(c.message_start_time);
  a.u64(c.message_end_time);
  a.u64(c.chunk_start_offset);
  a.u64(c.chunk_length);
  a.u16_u64_map(c.message_index_offsets);
  a.u64(c.message_index_length);
  a.string(c.compression);
  a.u64(c.compressed_size);
  a.u64(c.uncompressed_size);
  a.end_record(r);
}

void append_statistics(Bytes& out, const Statistics& s) {
  Appender a(out);
  const std::size_t r = a.begin_record(op(Opcode::Statistics));
  a.u64(s.message_count);
  a.u16(s.schema_count);
  a.u32(s.channel_count);
  a.u32(s.attachment_count);
  a.u32(s.metadata_count);
  a.u32(s.chunk_count);
  a.u64(s.message_start_time);
  a.u64(s.message_end_time);
  a.u16_u64_map(s.channel_message_counts);
  a.end_record(r);
}

Schema parse_schema(Parser& p) {
  Schema s;
  s.id = p.u16();
  s.name = p.string("Schema.name");
  s.encoding = p.string("Schema.encoding");
  s.data = p.string("Schema.data");
  return s;
}

Channel parse_channel(Parser& p) {
  Channel c;
  c.id = p.u16();
  c.schema_id = p.u16();
  c.topic = p.string("Channel.topic");
  c.message_encoding = p.string("Channel.message_encoding");
  c.metadata = p.string_map("Channel.metadata");
  return c;
}

ChunkIndex parse_chunk_index(Parser& p) {
  ChunkIndex c;
  c.message_start_time = p.u64();
  c.message_end_time = p.u64();
  c.chunk_start_offset = p.u64();
  c.chunk_length = p.u64();
  c.message_index_offsets = p.u16_u64_map("ChunkIndex.message_index_offsets");
  c.message_index_length = p.u64();
  c.compression = p.string("ChunkIndex.compression");
  c.compressed_size = p.u64();
  c.uncompressed_size = p.u64();
  return c;
}

Statistics parse_statistics(Parser& p) {
  Statistics s;
  s.message_count = p.u64();
  s.schema_count = p.u16();
  s.channel_count = p.u32();
  s.attachment_count = p.u32();
  s.metadata_count = p.u32();
  s.chunk_count = p.u32();
  s.message_start_time = p.u64();
  s.message_end_time = p.u64();
  s.channel_message_counts = p.u16_u64_map("Statistics.channel_message_counts");
  return s;
}

// A Chunk record's fields before its records.
struct ChunkHeader {
  Timestamp message_start_time = 0, message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::uint8_t> records;  // as stored (compressed or not)
};

ChunkHeader parse_chunk(Parser& p) {
  ChunkHeader c;
  c.message_start_time = p.u64();
  c.message_end_time = p.u64();
  c.uncompressed_size = p.u64();
  c.uncompressed_crc = p.u32();
  c.compression = p.string("Chunk.compression");
  c.records = p.bytes(p.u64(), "Chunk.records");
  return c;
}

// One Message record of a chunk (its data still in the chunk's buffer).
struct MessageRecord {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  Timestamp log_time = 0, publish_time = 0;
  std::span<const std::uint8_t> data;
};

MessageRecord parse_message(Parser& p) {
  MessageRecord m;
  m.channel_id = p.u16();
  m.sequence = p.u32();
  m.log_time = p.u64();
  m.publish_time = p.u64();
  m.data = p.rest();
  return m;
}

// Walks the records of a byte range: calls on(opcode, content, offset of the record in `bytes`).
template <class F>
void for_each_record(std::span<const std::uint8_t> bytes, F&& on) {
  Parser p(bytes);
  while (!p.done()) {
    const std::size_t at = p.position();
    const std::uint8_t opcode = p.u8();
    const std::uint64_t length = p.u64();
    const auto content = p.bytes(length, "record content");
    on(opcode, content, at);
  }
}

Bytes decompress(const ChunkHeader& c) {
  if (c.compression.empty()) return Bytes(c.records.begin(), c.records.end());
  if (c.compression == "zstd") {
    if (c.uncompressed_size > std::numeric_limits<std::size_t>::max() / 2)
      throw Malformed("Chunk.uncompressed_size " + std::to_string(c.uncompressed_size) + " is not plausible");
    Bytes out(static_cast<std::size_t>(c.uncompressed_size));
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), c.records.data(), c.records.size());
    if (ZSTD_isError(n)) throw Malformed(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  throw Malformed("compression '" + c.compression + "' is not supported by this reader (\"\" and \"zstd\" are)");
}

// The chunk's records, decompressed, their size and CRC checked.
Bytes chunk_records_of(const ChunkHeader& c) {
  Bytes records = decompress(c);
  if (records.size() != c.uncompressed_size)
    throw Malformed("records are " + std::to_string(records.size()) + " bytes uncompressed, the chunk says " +
                    std::to_string(c.uncompressed_size));
  if (c.uncompressed_crc != 0) {
    const std::uint32_t crc = crc32(records);
    if (crc != c.uncompressed_crc)
      throw Malformed("CRC of the records is " + std::to_string(crc) + ", the chunk says " +
                      std::to_string(c.uncompressed_crc));
  }
  return records;
}

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

}  // namespace

const char* opcode_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::Header: return "Header";
    case Opcode::Footer: return "Footer";
    case Opcode::Schema: return "Schema";
    case Opcode::Channel: return "Channel";
    case Opcode::Message: return "Message";
    case Opcode::Chunk: return "Chunk";
    case Opcode::MessageIndex: return "MessageIndex";
    case Opcode::ChunkIndex: return "ChunkIndex";
    case Opcode::Attachment: return "Attachment";
    case Opcode::AttachmentIndex: return "AttachmentIndex";
    case Opcode::Statistics: return "Statistics";
    case Opcode::Metadata: return "Metadata";
    case Opcode::MetadataIndex: return "MetadataIndex";
    case Opcode::SummaryOffset: return "SummaryOffset";
    case Opcode::DataEnd: return "DataEnd";
  }
  return "unknown record";
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (const std::uint8_t b : bytes) c = kCrcTable[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// ---- Writer ------------------------------------------------------------------------------------

struct Writer::OpenChunk {
  Bytes records;
  std::map<std::uint16_t, std::vector<std::pair<Timestamp, std::uint64_t>>> index;  // (log time, offset)
  Timestamp start = std::numeric_limits<Timestamp>::max(), end = 0;
};

Writer::Writer(const fs::path& path, const WriterOptions& options) : path_(path), options_(options) {
  if (options_.chunk_size == 0) throw std::invalid_argument("mcap::Writer: chunk_size must be > 0");
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw core::InputError({path.string()}, "cannot create the folder " + path.parent_path().string() + ": " + ec.message());
  }
  temp_ = core::io::atomic_temp_path(path);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw core::InputError({path.string()}, "cannot create " + temp_.string());
  put(kMagic);
  Bytes h;
  append_header(h, {options_.profile, options_.library});
  put(h);
}

Writer::~Writer() {
  if (closed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temp_, ec);
}

void Writer::put(std::span<const std::uint8_t> bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw core::InputError({path_.string()}, "write failed after " + std::to_string(position_) + " bytes (disk full?)");
  position_ += bytes.size();
  data_crc_ = crc32(bytes, data_crc_);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, std::string_view data) {
  if (closed_) throw std::invalid_argument("mcap::Writer::add_schema after close()");
  if (schemas_.size() >= 0xFFFFu) throw std::invalid_argument("mcap::Writer: more than 65535 schemas");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, std::string(data)};
  Bytes r;
  append_schema(r, s);
  put(r);
  schemas_.push_back(std::move(s));
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (closed_) throw std::invalid_argument("mcap::Writer::add_channel after close()");
  if (schema_id > schemas_.size())
    throw std::invalid_argument("mcap::Writer::add_channel: no schema " + std::to_string(schema_id));
  if (channels_.size() >= 0xFFFFu) throw std::invalid_argument("mcap::Writer: more than 65535 channels");
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  Bytes r;
  append_channel(r, c);
  put(r);
  channels_.push_back(std::move(c));
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  stats_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, Timestamp log_time, Timestamp publish_time,
                   std::span<const std::uint8_t> data) {
  if (closed_) throw std::invalid_argument("mcap::Writer::write after close()");
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("mcap::Writer::write: no channel " + std::to_string(channel_id));
  if (!chunk_) chunk_ = std::make_unique<OpenChunk>();
  OpenChunk& c = *chunk_;
  c.index[channel_id].emplace_back(log_time, c.records.size());
  append_message(c.records, channel_id, sequence, log_time, publish_time, data);
  c.start = std::min(c.start, log_time);
  c.end = std::max(c.end, log_time);
  stats_.message_start_time = stats_.message_count == 0 ? log_time : std::min(stats_.message_start_time, log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (c.records.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (!chunk_ || chunk_->index.empty()) return;
  const OpenChunk& c = *chunk_;
  Bytes compressed;
  std::string compression;
  std::span<const std::uint8_t> stored = c.records;
  if (options_.compression == Compression::Zstd) {
    compressed.resize(ZSTD_compressBound(c.records.size()));
    const std::size_t n =
        ZSTD_compress(compressed.data(), compressed.size(), c.records.data(), c.records.size(), options_.zstd_level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    compressed.resize(n);
    stored = compressed;
    compression = "zstd";
  }
  ChunkIndex ci;
  ci.message_start_time = c.start;
  ci.message_end_time = c.end;
  ci.chunk_start_offset = position_;
  ci.compression = compression;
  ci.compressed_size = stored.size();
  ci.uncompressed_size = c.records.size();
  // The record's fields, then its records, written without copying them into one buffer.
  Bytes head;
  Appender a(head);
  a.u8(op(Opcode::Chunk));
  a.u64(8 + 8 + 8 + 4 + 4 + compression.size() + 8 + stored.size());
  a.u64(c.start);
  a.u64(c.end);
  a.u64(c.records.size());
  a.u32(crc32(c.records));
  a.string(compression);
  a.u64(stored.size());
  put(head);
  put(stored);
  ci.chunk_length = position_ - ci.chunk_start_offset;
  const std::uint64_t index_start = position_;
  for (const auto& [channel, entries] : c.index) {
    Bytes r;
    Appender m(r);
    const std::size_t at = m.begin_record(op(Opcode::MessageIndex));
    m.u16(channel);
    m.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, offset] : entries) {
      m.u64(t);
      m.u64(offset);
    }
    m.end_record(at);
    ci.message_index_offsets[channel] = position_;
    put(r);
  }
  ci.message_index_length = position_ - index_start;
  chunk_indexes_.push_back(std::move(ci));
  stats_.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  chunk_.reset();
}

std::uint64_t Writer::bytes_written() const { return position_ + (chunk_ ? chunk_->records.size() : 0); }

void Writer::close() {
  if (closed_) return;
  flush_chunk();
  {
    // DataEnd carries the CRC of every byte before it.
    Bytes r;
    Appender a(r);
    const std::size_t at = a.begin_record(op(Opcode::DataEnd));
    a.u32(data_crc_);
    a.end_record(at);
    put(r);
  }
  // The summary, grouped by opcode, each group's place kept for its SummaryOffset.
  const std::uint64_t summary_start = position_;
  std::vector<SummaryOffset> groups;
  std::uint32_t summary_crc = 0;
  const auto put_summary = [&](const Bytes& bytes) {
    summary_crc = crc32(bytes, summary_crc);
    put(bytes);
  };
  const auto group = [&](Opcode opcode, const Bytes& records) {
    if (records.empty()) return;
    groups.push_back({op(opcode), position_, records.size()});
    put_summary(records);
  };
  Bytes schemas, channels, chunk_indexes, statistics;
  for (const Schema& s : schemas_) append_schema(schemas, s);
  for (const Channel& c : channels_) append_channel(channels, c);
  for (const ChunkIndex& c : chunk_indexes_) append_chunk_index(chunk_indexes, c);
  append_statistics(statistics, stats_);
  group(Opcode::Schema, schemas);
  group(Opcode::Channel, channels);
  group(Opcode::ChunkIndex, chunk_indexes);
  group(Opcode::Statistics, statistics);
  const std::uint64_t summary_offset_start = position_;
  for (const SummaryOffset& g : groups) {
    Bytes r;
    Appender a(r);
    const std::size_t at = a.begin_record(op(Opcode::SummaryOffset));
    a.u8(g.group_opcode);
    a.u64(g.group_start);
    a.u64(g.group_length);
    a.end_record(at);
    put_summary(r);
  }
  // The footer's CRC covers the summary and summary offsets and the footer up to the CRC itself.
  Bytes footer;
  Appender f(footer);
  f.u8(op(Opcode::Footer));
  f.u64(kFooterContent);
  f.u64(summary_start);
  f.u64(summary_offset_start);
  f.u32(crc32(footer, summary_crc));
  put(footer);
  put(kMagic);
  out_.close();
  if (!out_) throw core::InputError({path_.string()}, "write failed when closing the file");
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw core::InputError({path_.string()}, "cannot move the finished file into place: " + ec.message());
  closed_ = true;
}

// ---- Reader ------------------------------------------------------------------------------------

Reader::Reader(const fs::path& path) : path_(path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::InputError({path.string()}, "no such file");
  in_.open(path, std::ios::binary);
  if (!in_) throw core::InputError({path.string()}, "cannot open for reading");
  file_size_ = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot read its size: " + ec.message());
  const std::uint64_t smallest = 2 * sizeof kMagic + kRecordPrefix + 8 + kFooterRecord;
  if (file_size_ < smallest)
    throw core::InputError({path.string()}, "not an MCAP file: " + std::to_string(file_size_) + " bytes, the smallest is " +
                                                std::to_string(smallest));
  const Bytes head = read_bytes(0, sizeof kMagic);
  if (!std::equal(head.begin(), head.end(), std::begin(kMagic)))
    throw core::InputError({path.string()}, "not an MCAP file (its first 8 bytes are not the MCAP magic)");
  const Bytes tail = read_bytes(file_size_ - sizeof kMagic, sizeof kMagic);
  if (!std::equal(tail.begin(), tail.end(), std::begin(kMagic)))
    throw core::InputError({path.string()}, "truncated: the file does not end with the MCAP magic (an unfinished recording?)");
  {
    const Bytes prefix = read_bytes(sizeof kMagic, kRecordPrefix);
    Parser p(prefix);
    const std::uint8_t opcode = p.u8();
    if (opcode != op(Opcode::Header)) fail(sizeof kMagic, opcode, "the first record must be the Header");
    const std::uint64_t length = p.u64();
    if (length > file_size_) fail(sizeof kMagic, opcode, "its length " + std::to_string(length) + " exceeds the file");
    const Bytes content = read_bytes(sizeof kMagic + kRecordPrefix, length);
    try {
      Parser h(content);
      header_.profile = h.string("Header.profile");
      header_.library = h.string("Header.library");
    } catch (const Malformed& e) {
      fail(sizeof kMagic, opcode, e.what());
    }
  }
  const std::uint64_t footer_at = file_size_ - sizeof kMagic - kFooterRecord;
  const Bytes footer = read_bytes(footer_at, kFooterRecord);
  Parser p(footer);
  if (p.u8() != op(Opcode::Footer) || p.u64() != kFooterContent)
    fail(footer_at, footer[0], "the last record must be a Footer of 20 bytes");
  footer_.summary_start = p.u64();
  footer_.summary_offset_start = p.u64();
  footer_.summary_crc = p.u32();
  if (has_summary()) read_summary();
  else scan_data_section();
}

Reader::~Reader() = default;

void Reader::fail(std::uint64_t offset, std::uint8_t opcode, const std::string& what) const {
  throw core::InputError({path_.string()}, "byte " + std::to_string(offset) + " (" + opcode_name(opcode) + "): " + what);
}

Bytes Reader::read_bytes(std::uint64_t offset, std::uint64_t size) const {
  if (offset > file_size_ || size > file_size_ - offset)
    throw core::InputError({path_.string()}, "bytes " + std::to_string(offset) + "+" + std::to_string(size) +
                                                 " lie past the end of the file (" + std::to_string(file_size_) + " bytes)");
  Bytes out(static_cast<std::size_t>(size));
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size));
  if (!in_) throw std::runtime_error(path_.string() + ": read failed at byte " + std::to_string(offset));
  return out;
}

void Reader::read_summary() {
  const std::uint64_t footer_at = file_size_ - sizeof kMagic - kFooterRecord;
  if (footer_.summary_start < sizeof kMagic || footer_.summary_start > footer_at)
    fail(footer_at, op(Opcode::Footer), "summary_start " + std::to_string(footer_.summary_start) + " is outside the file");
  if (footer_.summary_offset_start != 0 &&
      (footer_.summary_offset_start < footer_.summary_start || footer_.summary_offset_start > footer_at))
    fail(footer_at, op(Opcode::Footer), "summary_offset_start " + std::to_string(footer_.summary_offset_start) +
                                            " is outside the summary");
  // The summary, the summary offsets and the footer up to its CRC field, in one read.
  const Bytes bytes = read_bytes(footer_.summary_start, footer_at + kRecordPrefix + 16 - footer_.summary_start);
  if (footer_.summary_crc != 0 && crc32(bytes) != footer_.summary_crc)
    fail(footer_at, op(Opcode::Footer), "summary CRC is " + hex(crc32(bytes)) + ", the footer says " + hex(footer_.summary_crc));
  const std::uint64_t summary_end = footer_.summary_offset_start ? footer_.summary_offset_start : footer_at;
  const std::span<const std::uint8_t> summary(bytes.data(), static_cast<std::size_t>(summary_end - footer_.summary_start));
  std::uint64_t at = footer_.summary_start;
  std::uint8_t opcode = 0;
  try {
    for_each_record(summary, [&](std::uint8_t o, std::span<const std::uint8_t> content, std::size_t offset) {
      opcode = o;
      at = footer_.summary_start + offset;
      Parser p(content);
      switch (static_cast<Opcode>(o)) {
        case Opcode::Schema: {
          Schema s = parse_schema(p);
          if (s.id != 0) schemas_[s.id] = std::move(s);
          break;
        }
        case Opcode::Channel: {
          Channel c = parse_channel(p);
          channels_[c.id] = std::move(c);
          break;
        }
        case Opcode::ChunkIndex: chunk_indexes_.push_back(parse_chunk_index(p)); break;
        case Opcode::Statistics: statistics_ = parse_statistics(p); break;
        default: break;  // attachment and metadata indexes: not needed here
      }
    });
  } catch (const Malformed& e) {
    fail(at, opcode, e.what());
  }
  for (const auto& [id, c] : channels_)
    if (c.schema_id != 0 && !schemas_.count(c.schema_id))
      fail(footer_.summary_start, op(Opcode::Channel), "channel " + std::to_string(id) + " (" + c.topic +
                                                           ") names schema " + std::to_string(c.schema_id) +
                                                           ", which the summary lacks");
  for (const ChunkIndex& c : chunk_indexes_)
    if (c.chunk_start_offset < sizeof kMagic || c.chunk_start_offset > footer_.summary_start ||
        c.chunk_length > footer_.summary_start - c.chunk_start_offset)
      fail(footer_.summary_start, op(Opcode::ChunkIndex),
           "a chunk index points at bytes " + std::to_string(c.chunk_start_offset) + "+" + std::to_string(c.chunk_length) +
               ", outside the data section");
}

Bytes Reader::chunk_records(const ChunkIndex& ci) const {
  const Bytes record = read_bytes(ci.chunk_start_offset, ci.chunk_length);
  try {
    Parser p(record);
    if (p.u8() != op(Opcode::Chunk)) throw Malformed("the chunk index points at a record that is not a Chunk");
    const std::uint64_t length = p.u64();
    if (length != ci.chunk_length - kRecordPrefix)
      throw Malformed("the record is " + std::to_string(length) + " bytes, its chunk index says " +
                      std::to_string(ci.chunk_length - kRecordPrefix));
    return chunk_records_of(parse_chunk(p));
  } catch (const Malformed& e) {
    fail(ci.chunk_start_offset, op(Opcode::Chunk), e.what());
  }
}

std::optional<std::uint16_t> Reader::channel_of(std::string_view topic) const {
  for (const auto& [id, c] : channels_)
    if (c.topic == topic) return id;
  return std::nullopt;
}

namespace {

// What a pass over the data section finds.
struct DataSection {
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunks;
  Statistics stats;
};

}  // namespace

// Reads the data section record by record (chunks decompressed, their CRCs checked) and checks the
// rules the specification gives a writer. With `full`, also the data section's CRC and the
// message indexes. Returns what it found.
static DataSection walk_data_section(const Reader& r, bool full,
                                     const std::function<void(std::uint64_t, std::uint8_t, const std::string&)>& fail) {
  DataSection d;
  const std::uint64_t file_size = r.file_size();
  const std::uint64_t end = file_size - sizeof kMagic - kFooterRecord;
  std::uint64_t at = sizeof kMagic;
  std::uint32_t crc = crc32(std::span<const std::uint8_t>(kMagic, sizeof kMagic));
  bool data_end = false;
  // The chunk whose MessageIndex records are expected next, and what they must list.
  std::optional<std::size_t> open_chunk;
  std::map<std::uint16_t, std::vector<std::pair<Timestamp, std::uint64_t>>> expected_index;
  const auto check_message = [&](const MessageRecord& m, std::uint64_t where, std::uint8_t opcode) {
    if (!d.channels.count(m.channel_id))
      fail(where, opcode, "a message on channel " + std::to_string(m.channel_id) + " before that channel's record");
    d.stats.message_start_time = d.stats.message_count == 0 ? m.log_time : std::min(d.stats.message_start_time, m.log_time);
    d.stats.message_end_time = std::max(d.stats.message_end_time, m.log_time);
    ++d.stats.message_count;
    ++d.stats.channel_message_counts[m.channel_id];
  };
  const auto add_schema = [&](Parser& p, std::uint64_t where, std::uint8_t opcode) {
    Schema s = parse_schema(p);
    if (s.id == 0) return;
    const auto it = d.schemas.find(s.id);
    if (it != d.schemas.end() && (it->second.name != s.name || it->second.encoding != s.encoding || it->second.data != s.data))
      fail(where, opcode, "schema " + std::to_string(s.id) + " is defined twice, differently");
    d.schemas[s.id] = std::move(s);
  };
  const auto add_channel = [&](Parser& p, std::uint64_t where, std::uint8_t opcode) {
    Channel c = parse_channel(p);
    if (c.schema_id != 0 && !d.schemas.count(c.schema_id))
      fail(where, opcode, "channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) +
                              " before that schema's record");
    const auto it = d.channels.find(c.id);
    if (it != d.channels.end() && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                                   it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata))
      fail(where, opcode, "channel " + std::to_string(c.id) + " is defined twice, differently");
    d.channels[c.id] = std::move(c);
  };
  const auto close_chunk_index = [&](std::uint64_t where) {
    if (!open_chunk) return;
    if (full)
      for (const auto& [channel, entries] : expected_index)
        if (!entries.empty())
          fail(where, op(Opcode::MessageIndex), "the chunk at byte " + std::to_string(d.chunks[*open_chunk].chunk_start_offset) +
                                                    " has no message index for channel " + std::to_string(channel));
    open_chunk.reset();
    expected_index.clear();
  };
  while (at < end && !data_end) {
    if (end - at < kRecordPrefix) fail(at, 0, "a record prefix runs past the data section");
    const Bytes prefix = r.read_bytes(at, kRecordPrefix);
    Parser pp(prefix);
    const std::uint8_t opcode = pp.u8();
    const std::uint64_t length = pp.u64();
    if (opcode == 0) fail(at, opcode, "opcode 0 is not valid");
    if (length > end - at - kRecordPrefix) fail(at, opcode, "its length " + std::to_string(length) + " runs past the data section");
    if (opcode == op(Opcode::DataEnd)) {
      const Bytes content = r.read_bytes(at + kRecordPrefix, length);
      Parser p(content);
      std::uint32_t stored = 0;
      try {
        stored = p.u32();
      } catch (const Malformed& e) {
        fail(at, opcode, e.what());
      }
      if (full && stored != 0 && stored != crc)
        fail(at, opcode, "data section CRC is " + hex(crc) + ", DataEnd says " + hex(stored));
      close_chunk_index(at);
      data_end = true;
      break;
    }
    const Bytes record = r.read_bytes(at, kRecordPrefix + length);
    if (full) crc = crc32(record, crc);
    const std::span<const std::uint8_t> content(record.data() + kRecordPrefix, static_cast<std::size_t>(length));
    try {
      Parser p(content);
      if (opcode != op(Opcode::MessageIndex)) close_chunk_index(at);
      switch (static_cast<Opcode>(opcode)) {
        case Opcode::Header:
          if (at != sizeof kMagic) fail(at, opcode, "may only follow the leading magic");
          break;
        case Opcode::Footer: fail(at, opcode, "may only end the file"); break;
        case Opcode::Schema: add_schema(p, at, opcode); break;
        case Opcode::Channel: add_channel(p, at, opcode); break;
        case Opcode::Message:
          fail(at, opcode, "messages outside chunks cannot be indexed, and this reader needs chunks");
          break;
        case Opcode::Chunk: {
          const ChunkHeader h = parse_chunk(p);
          const Bytes records = chunk_records_of(h);
          ChunkIndex ci;
          ci.message_start_time = std::numeric_limits<Timestamp>::max();
          ci.chunk_start_offset = at;
          ci.chunk_length = kRecordPrefix + length;
          ci.compression = h.compression;
          ci.compressed_size = h.records.size();
          ci.uncompressed_size = h.uncompressed_size;
          bool any = false;
          for_each_record(records, [&](std::uint8_t o, std::span<const std::uint8_t> c, std::size_t offset) {
            Parser q(c);
            if (o == op(Opcode::Schema)) add_schema(q, at, opcode);
            else if (o == op(Opcode::Channel)) add_channel(q, at, opcode);
            else if (o == op(Opcode::Message)) {
              const MessageRecord m = parse_message(q);
              check_message(m, at, opcode);
              ci.message_start_time = std::min(ci.message_start_time, m.log_time);
              ci.message_end_time = std::max(ci.message_end_time, m.log_time);
              expected_index[m.channel_id].emplace_back(m.log_time, offset);
              any = true;
            } else {
              throw Malformed(std::string("a chunk may hold Schema, Channel and Message records, not ") + opcode_name(o));
            }
          });
          if (!any) ci.message_start_time = 0;
          if (any && (h.message_start_time != ci.message_start_time || h.message_end_time != ci.message_end_time))
            throw Malformed("its message start/end times " + std::to_string(h.message_start_time) + "/" +
                            std::to_string(h.message_end_time) + " are not its messages' " +
                            std::to_string(ci.message_start_time) + "/" + std::to_string(ci.message_end_time));
          d.chunks.push_back(std::move(ci));
          ++d.stats.chunk_count;
          open_chunk = d.chunks.size() - 1;
          break;
        }
        case Opcode::MessageIndex: {
          if (!open_chunk) fail(at, opcode, "a message index that follows no chunk");
          const std::uint16_t channel = p.u16();
          const std::uint32_t bytes = p.u32();
          Parser entries(p.bytes(bytes, "MessageIndex.records"));
          std::vector<std::pair<Timestamp, std::uint64_t>> got;
          while (!entries.done()) {
            const Timestamp t = entries.u64();
            got.emplace_back(t, entries.u64());
          }
          ChunkIndex& ci = d.chunks[*open_chunk];
          ci.message_index_offsets[channel] = at;
          ci.message_index_length += kRecordPrefix + length;
          if (full) {
            auto want = expected_index[channel];
            std::sort(got.begin(), got.end());
            std::sort(want.begin(), want.end());
            if (got != want)
              fail(at, opcode, "lists " + std::to_string(got.size()) + " messages of channel " + std::to_string(channel) +
                                   ", the chunk holds " + std::to_string(want.size()) + " (or their times or offsets differ)");
          }
          expected_index.erase(channel);
          break;
        }
        case Opcode::Attachment: ++d.stats.attachment_count; break;
        case Opcode::Metadata: ++d.stats.metadata_count; break;
        case Opcode::ChunkIndex:
        case Opcode::AttachmentIndex:
        case Opcode::Statistics:
        case Opcode::MetadataIndex:
        case Opcode::SummaryOffset: fail(at, opcode, "belongs in the summary, not the data section");
        default: break;  // opcodes 0x80-0xFF are for extensions: skipped, as the specification says
      }
    } catch (const Malformed& e) {
      fail(at, opcode, e.what());
    }
    at += kRecordPrefix + length;
  }
  if (!data_end && r.has_summary()) fail(at, op(Opcode::DataEnd), "the data section does not end with a DataEnd record");
  close_chunk_index(at);
  d.stats.schema_count = static_cast<std::uint16_t>(d.schemas.size());
  d.stats.channel_count = static_cast<std::uint32_t>(d.channels.size());
  return d;
}

void Reader::scan_data_section() {
  DataSection d = walk_data_section(*this, false, [this](std::uint64_t at, std::uint8_t o, const std::string& w) { fail(at, o, w); });
  schemas_ = std::move(d.schemas);
  channels_ = std::move(d.channels);
  chunk_indexes_ = std::move(d.chunks);
  statistics_ = std::move(d.stats);
}

void Reader::verify() const {
  const auto failure = [this](std::uint64_t at, std::uint8_t o, const std::string& w) { fail(at, o, w); };
  const DataSection d = walk_data_section(*this, true, failure);
  if (!has_summary()) return;
  const std::uint64_t s = footer_.summary_start;
  for (const auto& [id, schema] : d.schemas) {
    const auto it = schemas_.find(id);
    if (it == schemas_.end() || it->second.name != schema.name || it->second.encoding != schema.encoding ||
        it->second.data != schema.data)
      fail(s, op(Opcode::Schema), "the summary does not repeat schema " + std::to_string(id) + " (" + schema.name + ")");
  }
  for (const auto& [id, channel] : d.channels) {
    const auto it = channels_.find(id);
    if (it == channels_.end() || it->second.topic != channel.topic || it->second.schema_id != channel.schema_id ||
        it->second.message_encoding != channel.message_encoding || it->second.metadata != channel.metadata)
      fail(s, op(Opcode::Channel), "the summary does not repeat channel " + std::to_string(id) + " (" + channel.topic + ")");
  }
  if (schemas_.size() != d.schemas.size() || channels_.size() != d.channels.size())
    fail(s, op(Opcode::Channel), "the summary lists schemas or channels the data section lacks");
  if (!chunk_indexes_.empty() || !d.chunks.empty()) {
    if (chunk_indexes_.size() != d.chunks.size())
      fail(s, op(Opcode::ChunkIndex), "the summary indexes " + std::to_string(chunk_indexes_.size()) + " chunks, the data section holds " +
                                          std::to_string(d.chunks.size()));
    for (std::size_t i = 0; i < d.chunks.size(); ++i) {
      const ChunkIndex& a = chunk_indexes_[i];
      const ChunkIndex& b = d.chunks[i];
      if (a.chunk_start_offset != b.chunk_start_offset || a.chunk_length != b.chunk_length ||
          a.message_start_time != b.message_start_time || a.message_end_time != b.message_end_time ||
          a.message_index_offsets != b.message_index_offsets || a.message_index_length != b.message_index_length ||
          a.compression != b.compression || a.compressed_size != b.compressed_size || a.uncompressed_size != b.uncompressed_size)
        fail(s, op(Opcode::ChunkIndex), "chunk index " + std::to_string(i) + " does not describe the chunk at byte " +
                                            std::to_string(b.chunk_start_offset));
    }
  }
  const Statistics& a = statistics_;
  const Statistics& b = d.stats;
  std::map<std::uint16_t, std::uint64_t> counts_a, counts_b;
  for (const auto& [k, v] : a.channel_message_counts) if (v) counts_a[k] = v;
  for (const auto& [k, v] : b.channel_message_counts) if (v) counts_b[k] = v;
  if (a.message_count != b.message_count || a.schema_count != b.schema_count || a.channel_count != b.channel_count ||
      a.chunk_count != b.chunk_count || a.attachment_count != b.attachment_count || a.metadata_count != b.metadata_count ||
      a.message_start_time != b.message_start_time || a.message_end_time != b.message_end_time ||
      (!a.channel_message_counts.empty() && counts_a != counts_b))
    fail(s, op(Opcode::Statistics), "the statistics count " + std::to_string(a.message_count) + " messages in " +
                                        std::to_string(a.chunk_count) + " chunks, the data section holds " +
                                        std::to_string(b.message_count) + " in " + std::to_string(b.chunk_count) +
                                        " (or their channels, times or other counts differ)");
}

// ---- MessageCursor -----------------------------------------------------------------------------

struct MessageCursor::Impl {
  const Reader* reader = nullptr;
  std::set<std::uint16_t> channels;
  std::vector<const ChunkIndex*> pending;  // by start time, then file offset
  std::size_t next_pending = 0;
  struct Loaded {
    const ChunkIndex* chunk;
    Bytes records;
    std::vector<std::pair<Timestamp, std::size_t>> order;  // (log time, record offset), sorted
    std::size_t at = 0;
  };
  std::vector<Loaded> loaded;
  MessageView current;

  void load(const ChunkIndex& ci) {
    Loaded l{&ci, reader->chunk_records(ci), {}, 0};
    try {
      for_each_record(l.records, [&](std::uint8_t o, std::span<const std::uint8_t> c, std::size_t offset) {
        if (o != op(Opcode::Message)) return;
        Parser p(c);
        const std::uint16_t channel = p.u16();
        p.u32();
        const Timestamp t = p.u64();
        if (!reader->channels().count(channel))
          throw Malformed("a message on channel " + std::to_string(channel) + ", which the file does not define");
        if (channels.empty() || channels.count(channel)) l.order.emplace_back(t, offset);
      });
    } catch (const Malformed& e) {
      reader->fail(ci.chunk_start_offset, op(Opcode::Chunk), e.what());
    }
    std::stable_sort(l.order.begin(), l.order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (!l.order.empty()) loaded.push_back(std::move(l));
  }
};

MessageCursor::MessageCursor(const Reader& reader, std::set<std::uint16_t> channels) : impl_(std::make_unique<Impl>()) {
  impl_->reader = &reader;
  impl_->channels = std::move(channels);
  for (const ChunkIndex& ci : reader.chunk_indexes()) {
    bool wanted = impl_->channels.empty() || ci.message_index_offsets.empty();
    for (const auto& [channel, offset] : ci.message_index_offsets) wanted = wanted || impl_->channels.count(channel);
    if (wanted) impl_->pending.push_back(&ci);
  }
  std::stable_sort(impl_->pending.begin(), impl_->pending.end(), [](const ChunkIndex* a, const ChunkIndex* b) {
    return a->message_start_time != b->message_start_time ? a->message_start_time < b->message_start_time
                                                          : a->chunk_start_offset < b->chunk_start_offset;
  });
}

MessageCursor::~MessageCursor() = default;
MessageCursor::MessageCursor(MessageCursor&&) noexcept = default;
MessageCursor& MessageCursor::operator=(MessageCursor&&) noexcept = default;

bool MessageCursor::next() {
  Impl& m = *impl_;
  for (;;) {
    // The earliest message among the loaded chunks (ties: the chunk earlier in the file).
    Impl::Loaded* best = nullptr;
    for (Impl::Loaded& l : m.loaded) {
      if (l.at >= l.order.size()) continue;
      if (!best || l.order[l.at].first < best->order[best->at].first ||
          (l.order[l.at].first == best->order[best->at].first && l.chunk->chunk_start_offset < best->chunk->chunk_start_offset))
        best = &l;
    }
    // A chunk not yet loaded may hold an earlier (or equal) message: load it first.
    if (m.next_pending < m.pending.size() &&
        (!best || m.pending[m.next_pending]->message_start_time <= best->order[best->at].first)) {
      m.load(*m.pending[m.next_pending++]);
      continue;
    }
    if (!best) return false;
    const std::size_t offset = best->order[best->at++].second;
    Parser p(std::span<const std::uint8_t>(best->records).subspan(offset));
    p.u8();
    const std::uint64_t length = p.u64();
    Parser content(p.bytes(length, "Message"));
    const MessageRecord r = parse_message(content);
    m.current = {r.channel_id, r.sequence, r.log_time, r.publish_time, r.data, best->chunk->chunk_start_offset, offset};
    // Chunks that are used up are released (their records may be a view's backing: keep the best).
    std::erase_if(m.loaded, [&](const Impl::Loaded& l) { return l.at >= l.order.size() && &l != best; });
    return true;
  }
}

const MessageView& MessageCursor::message() const { return impl_->current; }

}  // namespace mvskel::network::mcap

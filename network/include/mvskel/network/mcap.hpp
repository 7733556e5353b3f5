#pragma once
// MCAP, the container of Foxglove and of ROS 2's rosbag2 (https://mcap.dev/spec): a writer and a
// reader written from the published specification, for recordings of the camera network.
//
// A file is  <magic><Header><data section><DataEnd><summary><summary offsets><Footer><magic>.
// The writer streams: messages are gathered into Chunk records of about `chunk_size` bytes, each
// followed by one MessageIndex per channel (log time and offset of every message in the chunk);
// the summary holds a copy of every Schema and Channel, a ChunkIndex per chunk and the
// Statistics, and SummaryOffset records point at each group. Memory stays bounded over an
// hour-long recording: one chunk of records plus ~100 bytes of index per chunk written. CRCs: of
// each chunk's uncompressed records, of the data section (DataEnd) and of the summary (Footer),
// all CRC-32 as zlib computes it (0 would mean "not computed"; this writer always computes them).
//
// Files are written atomically: to core::io::atomic_temp_path(path), renamed over `path` by
// close(). A writer destroyed before close() (an exception, an interrupt that unwinds) removes its
// temporary, so an interrupted recording leaves either nothing or a complete file.
//
// The reader validates the magic, the footer and the summary's CRC on opening, each chunk's CRC
// when it decompresses it, and (verify()) everything else: the data section's CRC, every record's
// framing, the message indexes and the statistics against the messages. A file that is not valid
// MCAP is an InputError naming the file, the record's byte offset and opcode, and what is wrong;
// failures of the machine (a read error) are std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mvskel::network::mcap {

// The 8 bytes a file begins and ends with: 0x89 "MCAP" '0' (the major version) "\r\n".
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};
const char* opcode_name(std::uint8_t opcode);

// CRC-32 (ISO-HDLC, the polynomial 0xEDB88320 reflected, as zlib's crc32()), continued from `crc`
// (0 to start): crc32(b, crc32(a)) == crc32(a + b).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

// Times are nanoseconds since an epoch the recorder chose (mvskel: the Unix epoch, wall clock).
using Timestamp = std::uint64_t;

// ---- records (plain data; field names and order as in the specification) ---------------------

struct Header {
  std::string profile;  // "ros2": channels are CDR with offered_qos_profiles, schemas ros2msg
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;  // 1..65535; 0 means "no schema" in a channel
  std::string name;      // "sensor_msgs/msg/Image"
  std::string encoding;  // "ros2msg"
  std::string data;      // the definition's bytes
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;             // "/mvskel/tracks" (the ROS name)
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
};

// A message as the reader hands it over: `data` points into the reader's buffer and is valid
// until the cursor moves on.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  Timestamp log_time = 0;      // when it was recorded
  Timestamp publish_time = 0;  // when it was sent
  std::span<const std::uint8_t> data;
  std::uint64_t chunk_offset = 0;   // file offset of the Chunk record holding it
  std::uint64_t record_offset = 0;  // offset of its Message record inside the chunk's records
};

struct ChunkIndex {
  Timestamp message_start_time = 0, message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // of the Chunk record, from the start of the file
  std::uint64_t chunk_length = 0;        // of the record, opcode and length included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> file offset
  std::uint64_t message_index_length = 0;  // bytes of the MessageIndex records after the chunk
  std::string compression;                 // "", "zstd", "lz4"
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  Timestamp message_start_time = 0, message_end_time = 0;  // 0 and 0 without messages
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0, group_length = 0;
};

struct Footer {
  std::uint64_t summary_start = 0, summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

// ---- writing -----------------------------------------------------------------------------------

// Chunk compression: none, or Zstandard (libzstd), which every MCAP reader supports.
enum class Compression { None, Zstd };

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "mvskel";
  // A chunk is closed once its records reach this many bytes (a larger message makes a chunk of
  // its own). 4 MiB: a few hundred skeleton messages, or one image.
  std::size_t chunk_size = 4u << 20;
  Compression compression = Compression::None;
  int zstd_level = 1;  // fast: a recorder must keep up with the network
};

class Writer {
 public:
  // Creates the temporary next to `path` (its folder is created) and writes the magic and the
  // Header. InputError naming `path` when it cannot be created.
  Writer(const std::filesystem::path& path, const WriterOptions& options);
  ~Writer();  // without close(): the temporary is removed and `path` is left as it was
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Registers a schema or a channel and returns its id (1, 2, ... in order). Written to the data
  // section at once, before any message that refers to it. std::invalid_argument for a channel
  // of an unknown schema id (0 is allowed: no schema), or after close().
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);

  // Appends one message to the current chunk (log times need not be in order). The bytes are
  // copied. std::invalid_argument for an unknown channel; InputError naming the file when the
  // disk refuses a chunk.
  void write(std::uint16_t channel_id, std::uint32_t sequence, Timestamp log_time, Timestamp publish_time,
             std::span<const std::uint8_t> data);

  // Writes the last chunk, DataEnd, the summary, the summary offsets, the footer and the magic,
  // and renames the file into place. InputError naming the file on a write or rename failure.
  void close();

  const Statistics& statistics() const { return stats_; }
  std::uint64_t bytes_written() const;  // so far, including what is buffered in the open chunk
  const std::filesystem::path& path() const { return path_; }

 private:
  struct OpenChunk;
  void put(std::span<const std::uint8_t> bytes);
  void flush_chunk();

  std::filesystem::path path_, temp_;
  WriterOptions options_;
  std::ofstream out_;
  std::uint64_t position_ = 0;     // bytes written to the file
  std::uint32_t data_crc_ = 0;     // of everything written so far (the data section until DataEnd)
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics stats_;
  std::unique_ptr<OpenChunk> chunk_;
  bool closed_ = false;
};

// ---- reading -----------------------------------------------------------------------------------

class Reader;

// Messages in log-time order (ties in file order) over the chunks that hold the chosen channels:
// chunks are opened as the merge reaches their start time, so memory holds only the chunks whose
// time ranges overlap (one at a time for a file written in log-time order, as mvskel's are).
class MessageCursor {
 public:
  MessageCursor(const Reader& reader, std::set<std::uint16_t> channels);  // empty: every channel
  ~MessageCursor();
  MessageCursor(MessageCursor&&) noexcept;
  MessageCursor& operator=(MessageCursor&&) noexcept;

  // Advances to the next message; false at the end. InputError naming the file and the chunk when
  // a chunk is damaged (its CRC, its framing, its decompression).
  bool next();
  const MessageView& message() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class Reader {
 public:
  // Opens `path` and reads its header and summary (the footer, the summary's CRC, every Schema,
  // Channel, ChunkIndex and the Statistics). A file without a summary is scanned once from the
  // start to rebuild it. InputError naming the file when it is missing or not valid MCAP.
  explicit Reader(const std::filesystem::path& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const Header& header() const { return header_; }
  const Footer& footer() const { return footer_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const Statistics& statistics() const { return statistics_; }
  bool has_summary() const { return footer_.summary_start != 0; }
  std::uint64_t file_size() const { return file_size_; }

  // The channel of a topic, if the file has one.
  std::optional<std::uint16_t> channel_of(std::string_view topic) const;

  MessageCursor messages(std::set<std::uint16_t> channels = {}) const { return MessageCursor(*this, std::move(channels)); }

  // Reads the whole file front to back and checks it against the specification: framing, the data
  // section's CRC, every chunk's CRC, that each message's channel (and each channel's schema) came
  // before it, that the message indexes list every message of their chunk, that the summary
  // repeats the data section's schemas and channels and its chunk indexes point at the chunks, and
  // that the statistics count what is there. InputError naming the file and the first problem.
  void verify() const;

  // The bytes [offset, offset + size) of the file (std::runtime_error on a read failure).
  std::vector<std::uint8_t> read_bytes(std::uint64_t offset, std::uint64_t size) const;
  // The uncompressed records of the chunk at `chunk_offset`, its CRC checked.
  std::vector<std::uint8_t> chunk_records(const ChunkIndex& chunk) const;

 private:
  void read_summary();
  void scan_data_section();
  [[noreturn]] void fail(std::uint64_t offset, std::uint8_t opcode, const std::string& what) const;

  std::filesystem::path path_;
  mutable std::ifstream in_;
  std::uint64_t file_size_ = 0;
  Header header_;
  Footer footer_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics statistics_;

  friend class MessageCursor;
};

}  // namespace mvskel::network::mcap

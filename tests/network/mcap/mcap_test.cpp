// The MCAP writer and reader (network/include/mvskel/network/mcap.hpp): the bytes the writer lays
// down, checked against the specification's layouts (https://mcap.dev/spec) written out by hand
// here; round trips through the reader (log-time order, channel filters, several chunks, zstd);
// and the reader's refusal of damaged files, each an InputError naming the file and the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "mvskel/core/error.hpp"
#include "mvskel/network/mcap.hpp"

namespace mvskel::network::mcap {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mvskel_mcap_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Bytes read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void write_all(const fs::path& p, const Bytes& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

std::uint64_t le(const Bytes& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b.at(at + static_cast<std::size_t>(i))) << (8 * i);
  return v;
}

Bytes payload(const std::string& s) { return Bytes(s.begin(), s.end()); }

// The message an InputError carries, or "" when `f` does not throw one.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Mcap, Crc32IsZlibs) {
  // The check value of CRC-32/ISO-HDLC (zlib's crc32) over "123456789".
  const Bytes nine = payload("123456789");
  EXPECT_EQ(crc32(nine), 0xCBF43926u);
  // Continued in two pieces it gives the same value.
  EXPECT_EQ(crc32(std::span(nine).subspan(4), crc32(std::span(nine).first(4))), 0xCBF43926u);
  EXPECT_EQ(crc32(Bytes{}), 0u);
}

TEST(Mcap, WritesTheSpecificationsByteLayout) {
  const fs::path file = temp_dir("layout") / "one.mcap";
  WriterOptions options;
  options.profile = "ros2";
  options.library = "t";
  {
    Writer w(file, options);
    const std::uint16_t s = w.add_schema("p/msg/A", "ros2msg", "int8 x");
    const std::uint16_t c = w.add_channel(s, "/a", "cdr", {{"k", "v"}});
    EXPECT_EQ(s, 1);
    EXPECT_EQ(c, 1);
    w.write(c, 7, 1000, 999, Bytes{0x00, 0x01, 0x00, 0x00, 0x2a});
    w.close();
  }
  const Bytes b = read_all(file);
  // Magic, then the Header: opcode 0x01, uint64 length 13, profile "ros2", library "t".
  const Bytes head = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n',                    //
                      0x01, 13, 0, 0, 0, 0, 0, 0, 0,                                  //
                      4, 0, 0, 0, 'r', 'o', 's', '2', 1, 0, 0, 0, 't',                //
                      // Schema: id 1, name, encoding, data (each uint32-length-prefixed).
                      0x03, 34, 0, 0, 0, 0, 0, 0, 0, 1, 0,                           //
                      7, 0, 0, 0, 'p', '/', 'm', 's', 'g', '/', 'A',                 //
                      7, 0, 0, 0, 'r', 'o', 's', '2', 'm', 's', 'g',                 //
                      6, 0, 0, 0, 'i', 'n', 't', '8', ' ', 'x',                      //
                      // Channel: id 1, schema 1, topic "/a", encoding "cdr", metadata {k: v}
                      // (a map: uint32 byte length, then key and value strings).
                      0x04, 31, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0,                     //
                      2, 0, 0, 0, '/', 'a', 3, 0, 0, 0, 'c', 'd', 'r',               //
                      10, 0, 0, 0, 1, 0, 0, 0, 'k', 1, 0, 0, 0, 'v'};
  ASSERT_GE(b.size(), head.size());
  EXPECT_EQ(Bytes(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(head.size())), head);
  // The one message's record, as the chunk holds it: channel, sequence, log and publish times, data.
  const Bytes message = {0x05, 27, 0, 0, 0, 0, 0, 0, 0, 1, 0, 7, 0, 0, 0,
                         0xE8, 3, 0, 0, 0, 0, 0, 0, 0xE7, 3, 0, 0, 0, 0, 0, 0, 0x00, 0x01, 0x00, 0x00, 0x2a};
  // Chunk: opcode 0x06, then start and end times (1000), uncompressed size (36), the records'
  // CRC, compression "" and the records with a uint64 length.
  std::size_t at = head.size();
  ASSERT_EQ(b.at(at), 0x06);
  EXPECT_EQ(le(b, at + 1, 8), 8u + 8 + 8 + 4 + 4 + 0 + 8 + message.size());
  EXPECT_EQ(le(b, at + 9, 8), 1000u);
  EXPECT_EQ(le(b, at + 17, 8), 1000u);
  EXPECT_EQ(le(b, at + 25, 8), message.size());
  EXPECT_EQ(le(b, at + 33, 4), crc32(message));
  EXPECT_EQ(le(b, at + 37, 4), 0u);  // compression ""
  EXPECT_EQ(le(b, at + 41, 8), message.size());
  EXPECT_EQ(Bytes(b.begin() + static_cast<std::ptrdiff_t>(at + 49), b.begin() + static_cast<std::ptrdiff_t>(at + 49 + message.size())),
            message);
  const std::size_t chunk_start = at;
  at += 49 + message.size();
  // MessageIndex for channel 1: one (log time, offset 0) entry.
  const Bytes index = {0x07, 22, 0, 0, 0, 0, 0, 0, 0, 1, 0, 16, 0, 0, 0, 0xE8, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(Bytes(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + index.size())), index);
  at += index.size();
  // DataEnd: the CRC of every byte before it.
  ASSERT_EQ(b.at(at), 0x0F);
  EXPECT_EQ(le(b, at + 1, 8), 4u);
  EXPECT_EQ(le(b, at + 9, 4), crc32(std::span(b).first(at)));
  const std::size_t summary_start = at + 13;
  // The end: Footer (summary start, summary offset start, CRC of the summary through the footer's
  // second field) and the magic.
  const std::size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b.at(footer), 0x02);
  EXPECT_EQ(le(b, footer + 1, 8), 20u);
  EXPECT_EQ(le(b, footer + 9, 8), summary_start);
  const std::size_t summary_offset_start = le(b, footer + 17, 8);
  EXPECT_EQ(le(b, footer + 25, 4), crc32(std::span(b).subspan(summary_start, footer + 25 - summary_start)));
  EXPECT_TRUE(std::equal(b.end() - 8, b.end(), std::begin(kMagic)));
  // The summary offsets: one per group (Schema, Channel, ChunkIndex, Statistics), each pointing
  // at a run of records of its opcode.
  std::vector<std::uint8_t> groups;
  for (std::size_t o = summary_offset_start; o < footer; o += 9 + le(b, o + 1, 8)) {
    ASSERT_EQ(b.at(o), 0x0E);
    const std::uint8_t group = b.at(o + 9);
    groups.push_back(group);
    EXPECT_EQ(b.at(le(b, o + 10, 8)), group);
  }
  EXPECT_EQ(groups, (std::vector<std::uint8_t>{0x03, 0x04, 0x08, 0x0B}));

  Reader r(file);
  EXPECT_EQ(r.header().profile, "ros2");
  EXPECT_EQ(r.header().library, "t");
  ASSERT_EQ(r.chunk_indexes().size(), 1u);
  EXPECT_EQ(r.chunk_indexes()[0].chunk_start_offset, chunk_start);
  EXPECT_EQ(r.chunk_indexes()[0].chunk_length, 49 + message.size());
  EXPECT_EQ(r.chunk_indexes()[0].message_index_offsets.at(1), chunk_start + 49 + message.size());
  EXPECT_EQ(r.chunk_indexes()[0].message_index_length, index.size());
  EXPECT_EQ(r.statistics().message_count, 1u);
  EXPECT_EQ(r.channels().at(1).metadata.at("k"), "v");
  r.verify();
}

struct Sent {
  std::uint16_t channel;
  std::uint32_t sequence;
  Timestamp log_time;
  Bytes data;
};

// Writes `count` messages on three channels with log times that wander back and forth, in chunks
// of `chunk_size` bytes, and returns what it wrote.
std::vector<Sent> write_wandering(const fs::path& file, int count, std::size_t chunk_size, Compression compression) {
  WriterOptions options;
  options.chunk_size = chunk_size;
  options.compression = compression;
  Writer w(file, options);
  const std::uint16_t s1 = w.add_schema("a/msg/X", "ros2msg", "string s");
  const std::uint16_t s2 = w.add_schema("a/msg/Y", "ros2msg", "float64 y");
  const std::uint16_t c[3] = {w.add_channel(s1, "/x", "cdr", {}), w.add_channel(s2, "/y", "cdr", {{"q", "1"}}),
                              w.add_channel(0, "/raw", "cdr", {})};
  std::mt19937 rng(5);
  std::vector<Sent> sent;
  for (int k = 0; k < count; ++k) {
    const std::uint16_t ch = c[static_cast<std::size_t>(k % 3)];
    // Mostly increasing, sometimes 0-4 steps back; a few equal times.
    const Timestamp t = 1'000'000u + static_cast<Timestamp>(k / 2) * 1000u - (rng() % 5u) * 1000u;
    Bytes data(static_cast<std::size_t>(rng() % 300u));
    for (auto& v : data) v = static_cast<std::uint8_t>(rng());
    w.write(ch, static_cast<std::uint32_t>(k), t, t + 1, data);
    sent.push_back({ch, static_cast<std::uint32_t>(k), t, data});
  }
  w.close();
  return sent;
}

void expect_read_back_in_time_order(const fs::path& file, const std::vector<Sent>& sent) {
  Reader r(file);
  r.verify();
  std::vector<Sent> want = sent;
  std::stable_sort(want.begin(), want.end(), [](const Sent& a, const Sent& b) { return a.log_time < b.log_time; });
  MessageCursor cursor = r.messages();
  std::size_t i = 0;
  while (cursor.next()) {
    ASSERT_LT(i, want.size());
    const MessageView& m = cursor.message();
    EXPECT_EQ(m.log_time, want[i].log_time) << i;
    EXPECT_EQ(m.publish_time, want[i].log_time + 1);
    EXPECT_EQ(m.channel_id, want[i].channel);
    EXPECT_EQ(m.sequence, want[i].sequence);
    EXPECT_EQ(Bytes(m.data.begin(), m.data.end()), want[i].data);
    ++i;
  }
  EXPECT_EQ(i, want.size());
  EXPECT_EQ(r.statistics().message_count, sent.size());
  EXPECT_EQ(r.statistics().channel_count, 3u);
  EXPECT_EQ(r.statistics().schema_count, 2u);
  EXPECT_EQ(r.statistics().chunk_count, r.chunk_indexes().size());
}

TEST(Mcap, RoundTripOverManyChunksInLogTimeOrder) {
  const fs::path file = temp_dir("many") / "run.mcap";
  const auto sent = write_wandering(file, 3000, 4096, Compression::None);
  Reader r(file);
  EXPECT_GT(r.chunk_indexes().size(), 50u);
  expect_read_back_in_time_order(file, sent);
}

TEST(Mcap, RoundTripWithZstdChunks) {
  const fs::path file = temp_dir("zstd") / "run.mcap";
  const auto sent = write_wandering(file, 2000, 16384, Compression::Zstd);
  Reader r(file);
  ASSERT_FALSE(r.chunk_indexes().empty());
  for (const ChunkIndex& c : r.chunk_indexes()) EXPECT_EQ(c.compression, "zstd");
  expect_read_back_in_time_order(file, sent);
}

TEST(Mcap, CursorFiltersChannels) {
  const fs::path file = temp_dir("filter") / "run.mcap";
  const auto sent = write_wandering(file, 900, 2048, Compression::None);
  Reader r(file);
  const std::uint16_t y = r.channel_of("/y").value();
  EXPECT_FALSE(r.channel_of("/nothing").has_value());
  MessageCursor cursor = r.messages({y});
  std::size_t n = 0;
  Timestamp last = 0;
  while (cursor.next()) {
    EXPECT_EQ(cursor.message().channel_id, y);
    EXPECT_GE(cursor.message().log_time, last);
    last = cursor.message().log_time;
    ++n;
  }
  EXPECT_EQ(n, static_cast<std::size_t>(std::count_if(sent.begin(), sent.end(), [&](const Sent& s) { return s.channel == y; })));
  EXPECT_EQ(r.statistics().channel_message_counts.at(y), n);
}

TEST(Mcap, AnEmptyRecordingIsValid) {
  const fs::path file = temp_dir("empty") / "empty.mcap";
  {
    Writer w(file, {});
    w.close();
  }
  Reader r(file);
  r.verify();
  EXPECT_EQ(r.statistics().message_count, 0u);
  EXPECT_TRUE(r.chunk_indexes().empty());
  EXPECT_FALSE(r.messages().next());
}

TEST(Mcap, AnUnclosedWriterLeavesNothingAndKeepsTheOldFile) {
  const fs::path dir = temp_dir("atomic");
  const fs::path file = dir / "run.mcap";
  {
    WriterOptions options;
    options.chunk_size = 256;
    Writer w(file, options);
    const std::uint16_t c = w.add_channel(0, "/a", "cdr", {});
    for (int k = 0; k < 2000; ++k) w.write(c, 0, static_cast<Timestamp>(k), 0, payload("0123456789abcdef"));
    // Streaming: the closed chunks are on disk (in the temporary); what is held back is at most
    // the open chunk and the stream's buffer.
    std::uintmax_t on_disk = 0;
    for (const auto& e : fs::directory_iterator(dir)) on_disk += e.file_size();
    EXPECT_GT(on_disk, 0u);
    EXPECT_LT(w.bytes_written() - on_disk, 64u * 1024u);
    EXPECT_GT(w.bytes_written(), 2000u * 16u);
    EXPECT_FALSE(fs::exists(file));
  }  // destroyed without close()
  EXPECT_TRUE(fs::is_empty(dir));
  // A finished file stays as it was when a new recording over it is abandoned.
  {
    Writer w(file, {});
    w.close();
  }
  const Bytes before = read_all(file);
  {
    Writer w(file, {});
    w.add_channel(0, "/a", "cdr", {});
  }
  EXPECT_EQ(read_all(file), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Mcap, WriterRefusesUnknownIdsAsBugs) {
  const fs::path file = temp_dir("bugs") / "run.mcap";
  Writer w(file, {});
  EXPECT_THROW(w.add_channel(3, "/a", "cdr", {}), std::invalid_argument);
  EXPECT_THROW(w.write(1, 0, 0, 0, Bytes{}), std::invalid_argument);
}

class Damaged : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = temp_dir("damaged") / "run.mcap";
    write_wandering(file_, 300, 2048, Compression::None);
    bytes_ = read_all(file_);
    Reader r(file_);
    chunk_ = r.chunk_indexes().at(1);
    summary_start_ = r.footer().summary_start;
  }
  fs::path file_;
  Bytes bytes_;
  ChunkIndex chunk_;
  std::uint64_t summary_start_ = 0;
};

TEST_F(Damaged, AFlippedByteInAChunkFailsItsCrc) {
  bytes_.at(chunk_.chunk_start_offset + chunk_.chunk_length - 3) ^= 0x40;
  write_all(file_, bytes_);
  Reader r(file_);  // the summary is intact
  const std::string e = input_error_of([&] {
    MessageCursor c = r.messages();
    while (c.next()) {
    }
  });
  EXPECT_NE(e.find(file_.string()), std::string::npos) << e;
  EXPECT_NE(e.find("byte " + std::to_string(chunk_.chunk_start_offset) + " (Chunk)"), std::string::npos) << e;
  EXPECT_NE(e.find("CRC"), std::string::npos) << e;
  EXPECT_NE(input_error_of([&] { r.verify(); }), "");
}

TEST_F(Damaged, AFlippedByteInTheSummaryFailsTheFootersCrc) {
  bytes_.at(summary_start_ + 20) ^= 0x01;
  write_all(file_, bytes_);
  const std::string e = input_error_of([&] { Reader r(file_); });
  EXPECT_NE(e.find("(Footer)"), std::string::npos) << e;
  EXPECT_NE(e.find("summary CRC"), std::string::npos) << e;
}

TEST_F(Damaged, AFlippedByteInAMessageIndexIsFoundByVerify) {
  // The message indexes are not read on the way to messages (the chunks are); verify() checks
  // each against the messages of its chunk.
  const std::uint64_t index = chunk_.message_index_offsets.begin()->second;
  bytes_.at(index + 9 + 2 + 4 + 3) ^= 0x10;  // inside the first entry's log time
  write_all(file_, bytes_);
  Reader r(file_);
  const std::string e = input_error_of([&] { r.verify(); });
  EXPECT_NE(e.find("byte " + std::to_string(index) + " (MessageIndex)"), std::string::npos) << e;
}

TEST_F(Damaged, AWrongDataSectionCrcIsFoundByVerify) {
  // DataEnd is the 13 bytes before the summary; its CRC field the last 4 of them.
  bytes_.at(summary_start_ - 2) ^= 0x01;
  write_all(file_, bytes_);
  Reader r(file_);
  const std::string e = input_error_of([&] { r.verify(); });
  EXPECT_NE(e.find("byte " + std::to_string(summary_start_ - 13) + " (DataEnd)"), std::string::npos) << e;
  EXPECT_NE(e.find("data section CRC"), std::string::npos) << e;
}

TEST_F(Damaged, ATruncatedFileIsRefused) {
  bytes_.resize(bytes_.size() / 2);
  write_all(file_, bytes_);
  const std::string e = input_error_of([&] { Reader r(file_); });
  EXPECT_NE(e.find(file_.string()), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(Damaged, NotMcapAtAll) {
  write_all(file_, payload(std::string(200, 'x')));
  EXPECT_NE(input_error_of([&] { Reader r(file_); }).find("not an MCAP file"), std::string::npos);
  EXPECT_NE(input_error_of([&] { Reader r(file_.string() + ".missing"); }).find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace mvskel::network::mcap

#pragma once
// MCAP's serialization (specification, "Serialization"): little-endian integers, strings and byte
// arrays with a uint32 length, maps and arrays with a uint32 byte length, records as an opcode
// byte and a uint64 content length. The appender builds records; the parser reads them back and
// throws Malformed (with what is wrong) when a field runs past its record.
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mvskel::network::mcap::detail {

// A record or field that cannot be read as the specification lays it out.
struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Appender {
 public:
  explicit Appender(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void bytes(std::string_view s) {
    out_.insert(out_.end(), reinterpret_cast<const std::uint8_t*>(s.data()),
                reinterpret_cast<const std::uint8_t*>(s.data()) + s.size());
  }
  void string(std::string_view s) {  // also "uint32 length-prefixed Bytes"
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s);
  }
  void string_map(const std::map<std::string, std::string>& m) {
    const std::size_t at = begin_length32();
    for (const auto& [k, v] : m) {
      string(k);
      string(v);
    }
    end_length32(at);
  }
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m) {
    const std::size_t at = begin_length32();
    for (const auto& [k, v] : m) {
      u16(k);
      u64(v);
    }
    end_length32(at);
  }
  // A record: opcode, then a uint64 length patched in by end_record().
  std::size_t begin_record(std::uint8_t opcode) {
    u8(opcode);
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) { patch(at, out_.size() - at - 8, 8); }
  std::size_t begin_length32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_length32(std::size_t at) { patch(at, out_.size() - at - 4, 4); }
  std::size_t size() const { return out_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void patch(std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::vector<std::uint8_t>& out_;
};

class Parser {
 public:
  explicit Parser(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1, "uint8")); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2, "uint16")); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4, "uint32")); }
  std::uint64_t u64() { return le(8, "uint64"); }
  std::span<const std::uint8_t> bytes(std::uint64_t n, const char* what) {
    need(n, what);
    const auto b = in_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return b;
  }
  std::string string(const char* what) {
    const std::uint32_t n = u32();
    const auto b = bytes(n, what);
    return std::string(reinterpret_cast<const char*>(b.data()), b.size());
  }
  std::map<std::string, std::string> string_map(const char* what) {
    Parser m(bytes(u32(), what));
    std::map<std::string, std::string> out;
    while (!m.done()) {
      std::string k = m.string(what);
      out[k] = m.string(what);
    }
    return out;
  }
  std::map<std::uint16_t, std::uint64_t> u16_u64_map(const char* what) {
    Parser m(bytes(u32(), what));
    std::map<std::uint16_t, std::uint64_t> out;
    while (!m.done()) {
      const std::uint16_t k = m.u16();
      out[k] = m.u64();
    }
    return out;
  }
  bool done() const { return pos_ == in_.size(); }
  std::size_t position() const { return pos_; }
  std::span<const std::uint8_t> rest() const { return in_.subspan(pos_); }

 private:
  void need(std::uint64_t n, const char* what) {
    if (n > in_.size() - pos_)
      throw Malformed(std::string(what) + " runs past the end of its record (" + std::to_string(n) + " bytes wanted, " +
                      std::to_string(in_.size() - pos_) + " left)");
  }
  std::uint64_t le(int n, const char* what) {
    need(static_cast<std::uint64_t>(n), what);
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(in_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
};

}  // namespace mvskel::network::mcap::detail

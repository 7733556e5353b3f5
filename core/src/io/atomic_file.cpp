#include "mvskel/core/io/atomic_file.hpp"

#include <atomic>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "mvskel/core/error.hpp"
#include "png_encode.hpp"

namespace mvskel::core::io {
namespace {

namespace fs = std::filesystem;

InputError write_error(const fs::path& path, const std::string& what) { return InputError({path.string()}, what); }

void ensure_parent(const fs::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw write_error(path, "cannot create the folder " + path.parent_path().string() + ": " + ec.message());
}

void rename_into_place(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw write_error(path, "cannot move the finished file into place: " + ec.message());
}

void write_encoded(const fs::path& path, const cv::Mat& image, const std::string& extension,
                   const std::vector<int>& params) {
  std::vector<uchar> bytes;
  if (image.empty() || !cv::imencode(extension, image, bytes, params))
    throw write_error(path, "cannot encode the image as " + extension.substr(1));
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// The list of pending temporaries: fixed slots, so that a signal handler can walk it without a
// lock or an allocation. A slot is Free, being Filled by a writer, Listed (its path complete), or
// Claimed by the handler (which then owns it until the process ends).
enum SlotState : int { kFree = 0, kFilling = 1, kListed = 2, kClaimed = 3 };
constexpr std::size_t kSlots = 256, kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};
Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// Lists a temporary for its lifetime.
class PendingTemporary {
 public:
  explicit PendingTemporary(const fs::path& tmp) {
    const std::string& name = tmp.native();
    if (name.size() >= kPathBytes) return;
    for (std::size_t i = 0; i < kSlots; ++i) {
      int expected = kFree;
      if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
      std::memcpy(g_slots[i].path, name.c_str(), name.size() + 1);
      g_slots[i].state.store(kListed, std::memory_order_release);
      slot_ = static_cast<int>(i);
      return;
    }
  }
  ~PendingTemporary() {
    if (slot_ < 0) return;
    int expected = kListed;  // a slot the handler claimed stays claimed: the process is ending
    if (g_slots[slot_].state.compare_exchange_strong(expected, kFilling)) g_slots[slot_].state.store(kFree);
  }
  PendingTemporary(const PendingTemporary&) = delete;
  PendingTemporary& operator=(const PendingTemporary&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace

void remove_pending_temporaries() noexcept {
  for (Slot& slot : g_slots) {
    int expected = kListed;
    if (slot.state.compare_exchange_strong(expected, kClaimed)) ::unlink(slot.path);
  }
}

std::size_t pending_temporaries() noexcept {
  std::size_t n = 0;
  for (const Slot& slot : g_slots) n += slot.state.load() == kListed ? 1 : 0;
  return n;
}

fs::path atomic_temp_path(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += '_';
  name += std::to_string(counter++);
  name += path.extension().string();
  fs::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

void write_via_temp(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  ensure_parent(path);
  const fs::path tmp = atomic_temp_path(path);
  const PendingTemporary listed(tmp);
  try {
    write(tmp);
    if (!fs::exists(tmp)) throw write_error(path, "the writer produced no file");
    rename_into_place(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  write_via_temp(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw write_error(path, "cannot create " + tmp.string());
    writer(out);
    out.flush();
    if (!out) throw write_error(path, "write failed");
  });
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void write_png(const fs::path& path, const cv::Mat& image, int compression, PngStrategy strategy, PngFilter filter) {
  if (compression < 0 || compression > 9)
    throw std::invalid_argument("write_png: compression = " + std::to_string(compression) + ": must be in 0-9");
  const int depth = image.depth(), channels = image.channels();
  if (image.empty() || (depth != CV_8U && depth != CV_16U) || (channels != 1 && channels != 3 && channels != 4))
    throw write_error(path, "cannot encode the image as png (an 8- or 16-bit image of 1, 3 or 4 channels)");
  write_file_atomic(path, detail::encode_png(image, compression, strategy, filter));
}

void write_jpeg(const fs::path& path, const cv::Mat& bgr, int quality) {
  write_encoded(path, bgr, ".jpg", {cv::IMWRITE_JPEG_QUALITY, quality});
}

struct AtomicLineWriter::Impl {
  Impl(const fs::path& target) : path(target), temp(atomic_temp_path(target)), listed(temp) {}
  fs::path path, temp;  // temp: unique, so two writers of one target cannot collide
  PendingTemporary listed;
  std::ofstream out;
  bool committed = false;
};

AtomicLineWriter::AtomicLineWriter(const fs::path& path) {
  ensure_parent(path);
  impl_ = std::make_unique<Impl>(path);
  impl_->out.open(impl_->temp, std::ios::binary | std::ios::trunc);
  if (!impl_->out) throw write_error(path, "cannot open for writing");
}

AtomicLineWriter::~AtomicLineWriter() {
  if (impl_->committed) return;
  impl_->out.close();
  std::error_code ec;
  fs::remove(impl_->temp, ec);
}

void AtomicLineWriter::write_line(std::string_view line) {
  impl_->out.write(line.data(), static_cast<std::streamsize>(line.size()));
  impl_->out.put('\n');
}

void AtomicLineWriter::commit() {
  impl_->out.close();
  if (!impl_->out) throw write_error(impl_->path, "write failed");
  rename_into_place(impl_->temp, impl_->path);
  impl_->committed = true;
}

}  // namespace mvskel::core::io

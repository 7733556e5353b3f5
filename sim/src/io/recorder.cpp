#include "mvskel/sim/io/recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/io/image_io.hpp"
#include "mvskel/sim/io/truth_jsonl.hpp"
#include "thread_counts.hpp"

namespace mvskel::sim::io {
namespace fs = std::filesystem;
namespace {

std::string frame_stem(std::uint64_t frame_index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06llu", static_cast<unsigned long long>(frame_index));
  return buf;
}

void append_line(std::ofstream& out, const std::string& line, const fs::path& path) {
  // One write per line, flushed: a crash can at worst cut the last line, which readers reject.
  out.write(line.data(), static_cast<std::streamsize>(line.size()));
  out.flush();
  if (!out) throw core::InputError({path.string()}, "cannot append to the file (disk full, or no permission?)");
}

}  // namespace

Recorder::Recorder(fs::path dir, std::vector<std::string> cameras, nlohmann::json scene_info, RecorderOptions options)
    : dir_(std::move(dir)), cameras_(std::move(cameras)), scene_info_(std::move(scene_info)), options_(options),
      per_camera_(cameras_.size(), 0) {
  if (options_.png_level < 0 || options_.png_level > 9)
    throw std::invalid_argument("Recorder: png_level = " + std::to_string(options_.png_level) + ": must be in 0-9");
  if (options_.exr_zip_level < 0 || options_.exr_zip_level > 9)
    throw std::invalid_argument("Recorder: exr_zip_level = " + std::to_string(options_.exr_zip_level) + ": must be in 0-9");
  if (options_.writer_threads < 0)
    throw std::invalid_argument("Recorder: writer_threads = " + std::to_string(options_.writer_threads) + ": must be >= 0");
  fs::create_directories(dir_);
  // A folder from an earlier run is replaced index-first, so stale frames are never listed.
  fs::remove(dir_ / "manifest.json");
  frames_index_.open(dir_ / "frames.jsonl", std::ios::trunc);
  truth_lines_.open(dir_ / "ground_truth.jsonl", std::ios::trunc);
  if (!frames_index_ || !truth_lines_)
    throw core::InputError({dir_.string()}, "cannot create the index files in this folder");
  const int threads = detail::resolve_thread_count(options_.writer_threads);
  if (threads > 1)
    for (int i = 0; i < threads; ++i) writers_.emplace_back([this] { writer_loop(); });
}

Recorder::~Recorder() {
  try {
    flush();
  } catch (...) {
    // A destructor cannot report it; the folder lists only the captures completed before it.
  }
  stop_writers();
}

Recorder::Encoded Recorder::encode(const SimulatedCapture& c) const {
  const core::RgbdFrame& f = c.frame;
  const fs::path cam = cameras_[static_cast<std::size_t>(f.camera_index)];
  const std::string stem = frame_stem(f.frame_index);
  nlohmann::json files;

  const bool fast = options_.files == FileEncoding::Fast;
  const auto png = [&](const fs::path& p, const cv::Mat& img, int level, PngEncoding e) {
    core::io::write_png(dir_ / p, img, level, e.strategy, e.filter);
  };
  const ExrCompression exr = fast ? ExrCompression::Rle : ExrCompression::Zip;

  const fs::path colour = cam / "colour" / (stem + (options_.jpeg_colour ? ".jpg" : ".png"));
  if (options_.jpeg_colour) core::io::write_jpeg(dir_ / colour, f.colour_bgr);
  else png(colour, f.colour_bgr, fast ? 0 : options_.png_level, kColourPng);
  files["colour"] = colour.string();

  const fs::path depth = cam / "depth" / (stem + ".exr");
  write_depth_exr(dir_ / depth, f.depth_m, options_.exr_zip_level, exr);
  files["depth"] = depth.string();
  if (options_.depth_png) {
    const fs::path mm = cam / "depth_mm" / (stem + ".png");
    png(mm, depth_to_mm16(f.depth_m), options_.png_level, kDepthMmPng);
    files["depth_mm"] = mm.string();
  }
  if (options_.registered && !f.registered_depth_m.empty()) {
    const fs::path reg = cam / "registered" / (stem + ".exr");
    write_depth_exr(dir_ / reg, f.registered_depth_m, options_.exr_zip_level, exr);
    files["registered"] = reg.string();
  }
  if (options_.labels) {
    const auto label = [&](const char* name, const cv::Mat& img) {
      if (img.empty()) return;
      const fs::path p = cam / "labels" / (stem + "_" + name + ".png");
      png(p, img, options_.png_level, kLabelPng);
      files[name] = p.string();
    };
    label("colour_instance", c.truth.instance_colour);
    label("colour_part", c.truth.part_colour);
    label("depth_instance", c.depth_instance);
    label("depth_part", c.depth_part);
  }

  Encoded e;
  e.camera_index = f.camera_index;
  e.truth_line = truth_to_json(c.truth, cam.string()).dump() + "\n";
  e.index_line = nlohmann::json{{"camera_index", f.camera_index}, {"camera_name", cam.string()},
                                {"frame_index", f.frame_index}, {"stamp_s", f.stamp_s},
                                {"colour_stamp_s", f.colour_stamp_s}, {"files", files}}
                     .dump() +
                 "\n";
  return e;
}

void Recorder::commit(std::size_t sequence, Encoded encoded) {
  done_.emplace_back(sequence, std::move(encoded));
  // Append every capture that is next in write() order: an index line only after all its files.
  for (;;) {
    auto it = std::find_if(done_.begin(), done_.end(), [&](const auto& d) { return d.first == written_; });
    if (it == done_.end()) return;
    append_line(truth_lines_, it->second.truth_line, dir_ / "ground_truth.jsonl");
    append_line(frames_index_, it->second.index_line, dir_ / "frames.jsonl");
    ++per_camera_[static_cast<std::size_t>(it->second.camera_index)];
    ++written_;
    done_.erase(it);
  }
}

void Recorder::write(SimulatedCapture&& c) {
  const int camera = c.frame.camera_index;
  if (camera < 0 || static_cast<std::size_t>(camera) >= cameras_.size())
    throw std::invalid_argument("Recorder::write: camera index out of range");
  if (writers_.empty()) {
    {
      std::lock_guard lock(mutex_);
      if (error_) std::rethrow_exception(error_);
    }
    Encoded e = encode(c);
    std::lock_guard lock(mutex_);
    commit(submitted_++, std::move(e));
    return;
  }
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return error_ || queue_.size() < detail::kCapturesQueuedPerWriter * writers_.size(); });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(Job{submitted_++, std::move(c)});
  changed_.notify_all();
}

void Recorder::writer_loop() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
      ++in_flight_;
    }
    std::exception_ptr error;
    Encoded e;
    try {
      e = encode(job.capture);
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard lock(mutex_);
    --in_flight_;
    try {
      if (!error && !error_) commit(job.sequence, std::move(e));
    } catch (...) {
      error = std::current_exception();
    }
    if (error && !error_) {
      error_ = error;
      queue_.clear();  // nothing after a failed capture is listed
    }
    changed_.notify_all();
  }
}

void Recorder::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.empty() && in_flight_ == 0); });
  if (error_) std::rethrow_exception(error_);
}

void Recorder::stop_writers() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : writers_) t.join();
  writers_.clear();
}

std::size_t Recorder::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void Recorder::finish() {
  flush();
  std::lock_guard lock(mutex_);
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t i = 0; i < cameras_.size(); ++i) counts[cameras_[i]] = per_camera_[i];
  nlohmann::json manifest = {{"format", "mvskel-render/1"}, {"complete", true}, {"captures", written_},
                             {"captures_per_camera", counts}, {"cameras", cameras_}, {"scene", scene_info_}};
  core::io::write_file_atomic(dir_ / "manifest.json", manifest.dump(2) + "\n");
}

std::vector<RecordedCaptureEntry> read_frame_index(const fs::path& dir) {
  const fs::path index = dir / "frames.jsonl";
  // Any readable file will do (a pipe too); LineReader names what it cannot read.
  if (!fs::exists(index)) throw core::InputError({index.string(), 0, 0}, "not a rendered folder (no frames.jsonl)");
  core::io::LineReader in(index, kMaxFrameIndexLineBytes);
  std::vector<RecordedCaptureEntry> entries;
  std::string line;
  while (in.next(line)) {
    if (line.empty()) continue;
    const core::SourceMark where{index.string(), in.line_number(), 0};
    const nlohmann::json j = core::io::parse_json_line(line, where);
    try {
      RecordedCaptureEntry e;
      e.camera_index = j.at("camera_index").get<int>();
      e.camera_name = j.at("camera_name").get<std::string>();
      e.frame_index = j.at("frame_index").get<std::uint64_t>();
      e.stamp_s = j.at("stamp_s").get<double>();
      e.colour_stamp_s = j.at("colour_stamp_s").get<double>();
      const auto& files = j.at("files");
      const auto file = [&](const char* key) { return files.contains(key) ? dir / files[key].get<std::string>() : fs::path(); };
      e.colour = file("colour");
      e.depth = file("depth");
      e.registered = file("registered");
      e.colour_instance = file("colour_instance");
      e.colour_part = file("colour_part");
      entries.push_back(std::move(e));
    } catch (const nlohmann::json::exception& ex) {
      throw core::InputError(where, std::string("bad frame record: ") + ex.what());
    }
  }
  return entries;
}

core::RgbdFrame load_recorded_frame(const RecordedCaptureEntry& e) {
  core::RgbdFrame f;
  f.camera_index = e.camera_index;
  f.camera_name = e.camera_name;
  f.frame_index = e.frame_index;
  f.stamp_s = e.stamp_s;
  f.colour_stamp_s = e.colour_stamp_s;
  f.colour_bgr = read_image(e.colour, cv::IMREAD_COLOR);
  f.depth_m = read_depth_exr(e.depth);
  if (!e.registered.empty()) f.registered_depth_m = read_depth_exr(e.registered);
  return f;
}

RecordedTruthReader::RecordedTruthReader(const fs::path& dir) : file_(dir / "ground_truth.jsonl") {
  if (!fs::exists(file_))
    throw core::InputError({file_.string(), 0, 0},
                           "cannot open the ground truth (rendered folder without ground_truth.jsonl?)");
  in_ = std::make_unique<core::io::LineReader>(file_, kMaxTruthLineBytes);
}

RecordedTruthReader::~RecordedTruthReader() = default;
RecordedTruthReader::RecordedTruthReader(RecordedTruthReader&&) noexcept = default;
RecordedTruthReader& RecordedTruthReader::operator=(RecordedTruthReader&&) noexcept = default;

core::FrameTruth RecordedTruthReader::next(const RecordedCaptureEntry& e) {
  std::string line;
  do {
    if (!in_->next(line))
      throw core::InputError({file_.string(), in_->line_number(), 0}, "ends before the capture of camera '" + e.camera_name +
                                                                     "' frame " + std::to_string(e.frame_index) +
                                                                     " listed in frames.jsonl");
  } while (line.empty());
  const core::SourceMark where{file_.string(), in_->line_number(), 0};
  const nlohmann::json j = core::io::parse_json_line(line, where);
  core::FrameTruth t = truth_from_json(j, where);
  if (t.camera_index != e.camera_index || t.frame_index != e.frame_index)
    throw core::InputError(where, "camera " + std::to_string(t.camera_index) + " frame " +
                                      std::to_string(t.frame_index) + " but frames.jsonl lists camera " +
                                      std::to_string(e.camera_index) + " frame " + std::to_string(e.frame_index) +
                                      " here (the two files must be in the same order)");

  const auto label = [&](const fs::path& path, const char* name, int type) {
    if (path.empty())
      throw core::InputError(where, "frames.jsonl lists no " + std::string(name) + " label image for camera '" +
                                  e.camera_name + "' frame " + std::to_string(e.frame_index) +
                                  " (render with label images)");
    cv::Mat img = read_image(path, cv::IMREAD_UNCHANGED);
    if (img.type() != type)
      throw core::InputError({path.string(), 0, 0}, std::string(name) + " label image has OpenCV type " +
                                                  std::to_string(img.type()) + ", expected " +
                                                  (type == CV_16UC1 ? "CV_16UC1" : "CV_8UC1"));
    return img;
  };
  t.instance_colour = label(e.colour_instance, "colour_instance", CV_16UC1);
  t.part_colour = label(e.colour_part, "colour_part", CV_8UC1);
  if (t.instance_colour.size() != t.part_colour.size())
    throw core::InputError({e.colour_part.string(), 0, 0},
                           "colour_part label image is not the size of colour_instance");
  return t;
}

}  // namespace mvskel::sim::io

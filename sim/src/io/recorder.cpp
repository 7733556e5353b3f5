#include "mvskel/sim/io/recorder.hpp"

#include <cstdio>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/sim/io/image_io.hpp"
#include "mvskel/sim/io/truth_jsonl.hpp"

namespace mvskel::sim::io {
namespace fs = std::filesystem;
namespace {

std::string frame_stem(std::uint64_t frame_index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06llu", static_cast<unsigned long long>(frame_index));
  return buf;
}

void append_line(std::ofstream& out, const nlohmann::json& j, const fs::path& path) {
  // One write per line, flushed: a crash can at worst cut the last line, which readers reject.
  const std::string line = j.dump() + "\n";
  out.write(line.data(), static_cast<std::streamsize>(line.size()));
  out.flush();
  if (!out) throw core::InputError({path.string()}, "cannot append to the file (disk full, or no permission?)");
}

}  // namespace

Recorder::Recorder(fs::path dir, std::vector<std::string> cameras, nlohmann::json scene_info, RecorderOptions options)
    : dir_(std::move(dir)), cameras_(std::move(cameras)), scene_info_(std::move(scene_info)), options_(options),
      per_camera_(cameras_.size(), 0) {
  fs::create_directories(dir_);
  // A folder from an earlier run is replaced index-first, so stale frames are never listed.
  fs::remove(dir_ / "manifest.json");
  frames_index_.open(dir_ / "frames.jsonl", std::ios::trunc);
  truth_lines_.open(dir_ / "ground_truth.jsonl", std::ios::trunc);
  if (!frames_index_ || !truth_lines_)
    throw core::InputError({dir_.string()}, "cannot create the index files in this folder");
}

void Recorder::write(const SimulatedCapture& c) {
  const core::RgbdFrame& f = c.frame;
  if (f.camera_index < 0 || static_cast<std::size_t>(f.camera_index) >= cameras_.size())
    throw std::invalid_argument("Recorder::write: camera index out of range");
  const fs::path cam = cameras_[static_cast<std::size_t>(f.camera_index)];
  const std::string stem = frame_stem(f.frame_index);
  nlohmann::json files;

  const fs::path colour = cam / "colour" / (stem + (options_.jpeg_colour ? ".jpg" : ".png"));
  if (options_.jpeg_colour) core::io::write_jpeg(dir_ / colour, f.colour_bgr);
  else core::io::write_png(dir_ / colour, f.colour_bgr);
  files["colour"] = colour.string();

  const fs::path depth = cam / "depth" / (stem + ".exr");
  write_depth_exr(dir_ / depth, f.depth_m);
  files["depth"] = depth.string();
  if (options_.depth_png) {
    const fs::path mm = cam / "depth_mm" / (stem + ".png");
    core::io::write_png(dir_ / mm, depth_to_mm16(f.depth_m));
    files["depth_mm"] = mm.string();
  }
  if (options_.registered && !f.registered_depth_m.empty()) {
    const fs::path reg = cam / "registered" / (stem + ".exr");
    write_depth_exr(dir_ / reg, f.registered_depth_m);
    files["registered"] = reg.string();
  }
  if (options_.labels) {
    const auto label = [&](const char* name, const cv::Mat& img) {
      if (img.empty()) return;
      const fs::path p = cam / "labels" / (stem + "_" + name + ".png");
      core::io::write_png(dir_ / p, img);
      files[name] = p.string();
    };
    label("colour_instance", c.truth.instance_colour);
    label("colour_part", c.truth.part_colour);
    label("depth_instance", c.depth_instance);
    label("depth_part", c.depth_part);
  }

  append_line(truth_lines_, truth_to_json(c.truth, cam.string()), dir_ / "ground_truth.jsonl");
  append_line(frames_index_,
              {{"camera_index", f.camera_index}, {"camera_name", cam.string()}, {"frame_index", f.frame_index},
               {"stamp_s", f.stamp_s}, {"colour_stamp_s", f.colour_stamp_s}, {"files", files}},
              dir_ / "frames.jsonl");
  ++per_camera_[static_cast<std::size_t>(f.camera_index)];
  ++written_;
}

void Recorder::finish() {
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t i = 0; i < cameras_.size(); ++i) counts[cameras_[i]] = per_camera_[i];
  nlohmann::json manifest = {{"format", "mvskel-render/1"}, {"complete", true}, {"captures", written_},
                             {"captures_per_camera", counts}, {"cameras", cameras_}, {"scene", scene_info_}};
  core::io::write_file_atomic(dir_ / "manifest.json", manifest.dump(2) + "\n");
}

std::vector<RecordedCaptureEntry> read_frame_index(const fs::path& dir) {
  const fs::path index = dir / "frames.jsonl";
  std::ifstream in(index);
  if (!in) throw core::InputError({index.string(), 0, 0}, "not a rendered folder (no frames.jsonl)");
  std::vector<RecordedCaptureEntry> entries;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const core::SourceMark where{index.string(), line_no, 0};
    try {
      const auto j = nlohmann::json::parse(line);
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

RecordedTruthReader::RecordedTruthReader(const fs::path& dir) : file_(dir / "ground_truth.jsonl"), in_(file_) {
  if (!in_)
    throw core::InputError({file_.string(), 0, 0},
                           "cannot open the ground truth (rendered folder without ground_truth.jsonl?)");
}

core::FrameTruth RecordedTruthReader::next(const RecordedCaptureEntry& e) {
  std::string line;
  do {
    if (!std::getline(in_, line))
      throw core::InputError({file_.string(), line_no_, 0}, "ends before the capture of camera '" + e.camera_name +
                                                           "' frame " + std::to_string(e.frame_index) +
                                                           " listed in frames.jsonl");
    ++line_no_;
  } while (line.empty());
  const core::SourceMark where{file_.string(), line_no_, 0};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& ex) {
    throw core::InputError(where, std::string("bad ground-truth record: ") + ex.what());
  }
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

// The output folder of `mvskel render` (render_folder.hpp).
#include "render_folder.hpp"

#include <array>
#include <regex>
#include <string>
#include <system_error>
#include <vector>

#include "mvskel/core/error.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;

// The names a render gives its files in each per-camera subfolder (frame stems: the camera's
// frame_index, zero-padded to six digits or longer).
struct SubfolderNames {
  const char* folder;
  const char* pattern;  // ECMAScript regex of the file name
};
constexpr std::array<SubfolderNames, 6> kCameraSubfolders{{
    {"calib", R"(calib_(color|ir|pose|depth)\.yaml)"},
    {"colour", R"(\d{6,}\.(png|jpg))"},
    {"depth", R"(\d{6,}\.exr)"},
    {"depth_mm", R"(\d{6,}\.png)"},
    {"registered", R"(\d{6,}\.exr)"},
    {"labels", R"(\d{6,}_(colour|depth)_(instance|part)\.png)"},
}};
constexpr const char* kTopLevelPattern = R"((manifest\.json|frames\.jsonl|ground_truth\.jsonl|rig\.yaml))";

// `name`, or a hidden temporary of it: ".<stem>.tmp<pid>_<n><ext>" (atomic_temp_path).
bool is_render_file(const std::string& name, const std::regex& pattern) {
  if (std::regex_match(name, pattern)) return true;
  static const std::regex temp(R"(\.(.+)\.tmp\d+_\d+(\.[A-Za-z0-9]+)?)");
  std::smatch m;
  return std::regex_match(name, m, temp) && std::regex_match(m[1].str() + m[2].str(), pattern);
}

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) out.push_back(it->path());
  return out;
}

void remove_file(const fs::path& file, std::size_t& removed) {
  std::error_code ec;
  if (fs::remove(file, ec)) ++removed;
  if (ec) throw core::InputError({file.string()}, "cannot remove the earlier render's file: " + ec.message());
}

void remove_if_empty(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec) && fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

bool is_camera_folder(const fs::path& dir) {
  std::error_code ec;
  for (const SubfolderNames& s : kCameraSubfolders)
    if (fs::is_directory(dir / s.folder, ec)) return true;
  return false;
}

}  // namespace

std::size_t remove_render_files(const fs::path& dir) {
  std::size_t removed = 0;
  const std::regex top(kTopLevelPattern);
  std::error_code ec;
  for (const fs::path& p : entries(dir)) {
    const std::string name = p.filename().string();
    if (fs::is_regular_file(p, ec) && is_render_file(name, top)) {
      remove_file(p, removed);
    } else if (fs::is_directory(p, ec) && !fs::is_symlink(p, ec) && is_camera_folder(p)) {
      for (const SubfolderNames& s : kCameraSubfolders) {
        const fs::path sub = p / s.folder;
        if (!fs::is_directory(sub, ec) || fs::is_symlink(sub, ec)) continue;
        const std::regex pattern(s.pattern);
        for (const fs::path& f : entries(sub))
          if (fs::is_regular_file(f, ec) && is_render_file(f.filename().string(), pattern)) remove_file(f, removed);
        remove_if_empty(sub);
      }
      remove_if_empty(p);
    }
  }
  return removed;
}

RenderFolder::RenderFolder(const fs::path& dir, bool overwrite) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw core::InputError({dir_.string()}, "is a file, not a folder (the render's output folder)");
  if (!fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec) throw core::InputError({dir_.string()}, "cannot create the output folder: " + ec.message());
    created_ = true;
    return;
  }
  const std::vector<fs::path> held = entries(dir_);
  if (held.empty()) return;
  if (!overwrite) {
    std::string names;
    for (std::size_t i = 0; i < held.size() && i < 3; ++i) names += (i ? ", " : "") + held[i].filename().string();
    if (held.size() > 3) names += ", ...";
    throw core::InputError({dir_.string()}, "the output folder is not empty (it holds " + names +
                                                "): give --overwrite to replace an earlier render there, or another folder");
  }
  remove_render_files(dir_);
}

RenderFolder::~RenderFolder() {
  if (keep_) return;
  try {
    remove_render_files(dir_);
  } catch (const std::exception&) {
    // Already unwinding from the render's own error, which is the one to report.
  }
  if (created_) remove_if_empty(dir_);
}

}  // namespace mvskel::cli

#pragma once
// Atomic output: a file is written to a temporary name in the same folder and renamed over the
// target only once complete, so an interrupted run never leaves a half-written file behind.
#include <filesystem>
#include <functional>
#include <string_view>

namespace mvskel::core::io {

// Writes `bytes` to `path` atomically (creates the parent folder). Throws std::runtime_error
// naming the path on failure; the target is untouched then.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// The temporary name write_via_temp uses for `path`: hidden, unique per process and call, in the
// target's folder (so the final rename stays on one file system), with the target's extension.
// For writers that stream into the file over a long run (tracker/jsonl.hpp AtomicLineWriter).
std::filesystem::path atomic_temp_path(const std::filesystem::path& path);

// Calls `write(tmp_path)` to produce the file under a temporary name, then renames it to `path`.
// For writers that want a file name (cv::imwrite, OpenEXR). If `write` throws or leaves no file,
// the temporary is removed and the exception propagates.
void write_via_temp(const std::filesystem::path& path,
                    const std::function<void(const std::filesystem::path& tmp_path)>& write);

}  // namespace mvskel::core::io

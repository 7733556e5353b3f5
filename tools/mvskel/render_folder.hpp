#pragma once
// The output folder of `mvskel render`: refusing to mix a new render with an earlier one, removing
// an earlier render's files on --overwrite, and removing what a failing render wrote. What counts
// as a render's file is the layout of docs/formats.md, "Rendered folders" (sim/io/recorder.hpp):
//   manifest.json, frames.jsonl, ground_truth.jsonl, rig.yaml
//   <camera>/calib/calib_{color,ir,pose,depth}.yaml
//   <camera>/{colour,depth,depth_mm,registered}/NNNNNN.{png,jpg,exr}
//   <camera>/labels/NNNNNN_{colour,depth}_{instance,part}.png
// and the hidden temporaries of those names (core/io/atomic_file.hpp) that a killed run leaves.
// A <camera> folder is any subfolder holding one of calib, colour, depth, depth_mm, registered
// or labels. Nothing else in the folder is touched.
#include <cstddef>
#include <filesystem>

namespace mvskel::cli {

// Removes the render's files under `dir` (above), then the folders they were in once empty.
// Returns how many files were removed. Failures to remove are an InputError naming the file.
std::size_t remove_render_files(const std::filesystem::path& dir);

// Makes `dir` ready for a render and removes, on failure, what that render wrote.
//
// The constructor: an absent `dir` is created; an empty one is used as it is; one that holds
// anything is refused (InputError naming the folder and what it holds) unless `overwrite`, which
// first removes the earlier render's files (remove_render_files) and keeps everything else.
// Destroyed without keep() (the render threw), it removes the render's files, and `dir` itself
// when it created it and nothing else is in it: a failing render leaves nothing partial.
class RenderFolder {
 public:
  RenderFolder(const std::filesystem::path& dir, bool overwrite);
  ~RenderFolder();
  RenderFolder(const RenderFolder&) = delete;
  RenderFolder& operator=(const RenderFolder&) = delete;

  // The render finished, or stopped at a safe point: its files stay.
  void keep() { keep_ = true; }

 private:
  std::filesystem::path dir_;
  bool created_ = false;
  bool keep_ = false;
};

}  // namespace mvskel::cli

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"

namespace mvskel::core {
namespace fs = std::filesystem;

namespace {
std::string read_all(const fs::path& p) {
  return io::read_file(p).value_or("");
}
fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("mvskel_atomic_" + name);
  fs::remove_all(d);
  return d;
}
std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}
}  // namespace

TEST(AtomicFile, WritesContentAndCreatesFolders) {
  const fs::path dir = fresh_dir("write");
  io::write_file_atomic(dir / "a" / "b.txt", "hello");
  EXPECT_EQ(read_all(dir / "a" / "b.txt"), "hello");
}

TEST(AtomicFile, FailedWriterKeepsOldContentAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("fail");
  io::write_file_atomic(dir / "out.txt", "old");
  EXPECT_THROW(io::write_via_temp(dir / "out.txt",
                              [](const fs::path& tmp) {
                                std::ofstream(tmp) << "half";
                                throw std::runtime_error("interrupted");
                              }),
               std::runtime_error);
  EXPECT_EQ(read_all(dir / "out.txt"), "old");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

// The temporaries a signal handler removes are exactly those open now: listed while written,
// unlisted once renamed into place, and removed (file and listing) by remove_pending_temporaries.
TEST(AtomicFile, PendingTemporariesAreListedWhileWrittenAndRemovedOnRequest) {
  const fs::path dir = fresh_dir("pending");
  EXPECT_EQ(io::pending_temporaries(), 0u);
  std::size_t while_written = 0;
  io::write_via_temp(dir / "a.txt", [&](const fs::path& tmp) {
    std::ofstream(tmp) << "a";
    while_written = io::pending_temporaries();
  });
  EXPECT_EQ(while_written, 1u);
  EXPECT_EQ(io::pending_temporaries(), 0u);
  {
    io::AtomicLineWriter w(dir / "lines.jsonl");
    w.write_line("{}");
    EXPECT_EQ(io::pending_temporaries(), 1u);
    EXPECT_EQ(names_in(dir).size(), 2u) << "a.txt and the writer's temporary";
    io::remove_pending_temporaries();
    EXPECT_EQ(io::pending_temporaries(), 0u);
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt"}));
  }
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt"}));
}

TEST(AtomicFile, TemporaryKeepsTheExtension) {
  const fs::path dir = fresh_dir("ext");
  fs::path seen;
  io::write_via_temp(dir / "img.png", [&](const fs::path& tmp) {
    seen = tmp;
    std::ofstream(tmp) << "x";
  });
  EXPECT_EQ(seen.extension(), ".png");
  EXPECT_TRUE(fs::exists(dir / "img.png"));
}

TEST(AtomicFile, ReplacesAnEarlierFileWhole) {
  const fs::path d = fresh_dir("replace");
  io::write_file_atomic(d / "a.txt", "first");
  io::write_file_atomic(d / "a.txt", "second");
  EXPECT_EQ(read_all(d / "a.txt"), "second");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, ThrowingStreamWriterLeavesNoPartialFileAndKeepsTheOldOne) {
  const fs::path d = fresh_dir("stream_throw");
  auto failing = [](std::ostream& out) {
    out << "half of the content";
    throw std::runtime_error("writer failed midway");
  };
  EXPECT_THROW(io::write_file_atomic(d / "new.json", failing), std::runtime_error);
  EXPECT_FALSE(fs::exists(d / "new.json"));
  io::write_file_atomic(d / "old.json", "complete");
  EXPECT_THROW(io::write_file_atomic(d / "old.json", failing), std::runtime_error);
  EXPECT_EQ(read_all(d / "old.json"), "complete");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"old.json"});
}

TEST(AtomicFile, FolderThatCannotBeMadeIsAnInputErrorNamingTheFile) {
  const fs::path d = fresh_dir("blocked");
  io::write_file_atomic(d / "not_a_folder", "a file where a folder should be");
  const fs::path target = d / "not_a_folder" / "x.csv";
  try {
    io::write_file_atomic(target, "x");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, target.string());
  }
  try {
    io::AtomicLineWriter w(target);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, target.string());
  }
}

TEST(AtomicLineWriter, UncommittedWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path d = fresh_dir("lines");
  {
    io::AtomicLineWriter w(d / "t.jsonl");
    w.write_line("one");
    w.write_line("two");
    w.commit();
  }
  EXPECT_EQ(read_all(d / "t.jsonl"), "one\ntwo\n");
  {
    io::AtomicLineWriter w(d / "t.jsonl");
    w.write_line("partial");
  }
  EXPECT_EQ(read_all(d / "t.jsonl"), "one\ntwo\n");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"t.jsonl"});
}

TEST(ImageFile, SamePixelsGiveTheSameBytesAndEmptyImagesAreRefused) {
  const fs::path d = fresh_dir("png");
  cv::Mat img(20, 30, CV_16UC1);
  cv::randu(img, 0, 5000);
  io::write_png(d / "a.png", img);
  io::write_png(d / "b.png", img.clone());
  EXPECT_EQ(read_all(d / "a.png"), read_all(d / "b.png"));
  EXPECT_NE(read_all(d / "a.png"), "");
  EXPECT_THROW(io::write_png(d / "c.png", cv::Mat()), InputError);
  EXPECT_FALSE(fs::exists(d / "c.png"));
  cv::Mat bgr(8, 8, CV_8UC3, cv::Scalar(10, 200, 30));
  io::write_jpeg(d / "d.jpg", bgr, 90);
  EXPECT_EQ(read_all(d / "d.jpg").substr(0, 2), "\xff\xd8");
}

// PNG is lossless whatever the level, zlib strategy and row filter: every combination reads back,
// through OpenCV's decoder (what docs/formats.md tells users to read them with), as the pixels
// written, for every sample type the writers use and a view into a larger image (rows not
// contiguous). The images are noise and runs, so each filter has something to predict.
TEST(ImageFile, PngReadsBackExactlyForEveryLevelStrategyAndFilter) {
  const fs::path d = fresh_dir("png_modes");
  cv::RNG rng(7);
  std::vector<cv::Mat> images;
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3}) {
    cv::Mat img(37, 53, type, cv::Scalar::all(0));
    rng.fill(img(cv::Rect(0, 0, 53, 20)), cv::RNG::UNIFORM, 0, type == CV_16UC1 || type == CV_16UC3 ? 65536 : 256);
    img(cv::Rect(10, 25, 30, 8)).setTo(cv::Scalar(3, 700, 9, 255));
    images.push_back(img);
  }
  cv::Mat wide(40, 80, CV_16UC1);
  rng.fill(wide, cv::RNG::UNIFORM, 0, 65536);
  images.push_back(wide(cv::Rect(5, 3, 61, 30)));
  for (const cv::Mat& img : images)
    for (const int level : {0, 1, 6})
      for (const auto strategy : {io::PngStrategy::Default, io::PngStrategy::HuffmanOnly, io::PngStrategy::Rle})
        for (const auto filter : {io::PngFilter::None, io::PngFilter::Sub, io::PngFilter::Up, io::PngFilter::Adaptive}) {
          io::write_png(d / "x.png", img, level, strategy, filter);
          const cv::Mat back = cv::imread((d / "x.png").string(), cv::IMREAD_UNCHANGED);
          ASSERT_EQ(back.type(), img.type()) << "level " << level;
          ASSERT_EQ(back.size(), img.size());
          EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0)
              << "type " << img.type() << " level " << level << " strategy " << static_cast<int>(strategy)
              << " filter " << static_cast<int>(filter);
        }
}

// The settings decide the bytes: a different filter gives another file, and the same settings
// the same one; level 0 stores the rows, so its file is larger than the raw samples.
TEST(ImageFile, PngSettingsAreTheCallersAndTypesBeyondPngAreRefused) {
  const fs::path d = fresh_dir("png_settings");
  cv::Mat img(30, 40, CV_8UC3);
  cv::RNG(3).fill(img, cv::RNG::NORMAL, 128, 4);
  io::write_png(d / "sub.png", img, 1, io::PngStrategy::HuffmanOnly, io::PngFilter::Sub);
  io::write_png(d / "up.png", img, 1, io::PngStrategy::HuffmanOnly, io::PngFilter::Up);
  io::write_png(d / "sub2.png", img, 1, io::PngStrategy::HuffmanOnly, io::PngFilter::Sub);
  EXPECT_NE(read_all(d / "sub.png"), read_all(d / "up.png"));
  EXPECT_EQ(read_all(d / "sub.png"), read_all(d / "sub2.png"));
  io::write_png(d / "stored.png", img, 0, io::PngStrategy::Default, io::PngFilter::None);
  EXPECT_GT(read_all(d / "stored.png").size(), img.total() * img.elemSize());
  EXPECT_THROW(io::write_png(d / "f.png", cv::Mat(4, 4, CV_32FC1, cv::Scalar(1))), InputError);
  EXPECT_THROW(io::write_png(d / "c2.png", cv::Mat(4, 4, CV_8UC2, cv::Scalar(1))), InputError);
  EXPECT_THROW(io::write_png(d / "l.png", img, 10), std::invalid_argument);
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"stored.png", "sub.png", "sub2.png", "up.png"}));
}

}  // namespace mvskel::core

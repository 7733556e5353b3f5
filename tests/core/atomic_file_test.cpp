#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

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

}  // namespace mvskel::core

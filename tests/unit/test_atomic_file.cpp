// AtomicFile: a regular destination is replaced only by commit(); a
// non-regular one (a FIFO here, /dev/null in practice) is written through and
// stays what it was (renaming over it would turn /dev/null into a plain file
// when the tools run as root).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;
using namespace foldkit;

namespace {
fs::path temp_dir() {
  char tmpl[] = "/tmp/foldkit-atomic-XXXXXX";
  const char* d = ::mkdtemp(tmpl);
  EXPECT_NE(d, nullptr);
  return d ? fs::path(d) : fs::path("/tmp");
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST(AtomicFile, RegularFileReplacedOnlyByCommit) {
  const fs::path dir = temp_dir(), p = dir / "out.txt";
  write_file_atomic(p.string(), "old\n");
  {
    AtomicFile f(p.string());
    f.stream() << "half";
    EXPECT_EQ(slurp(p), "old\n");  // not yet visible
  }                                // destroyed without commit
  EXPECT_EQ(slurp(p), "old\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
  write_file_atomic(p.string(), "new\n");
  EXPECT_EQ(slurp(p), "new\n");
  fs::remove_all(dir);
}

// SIGKILL runs no destructor, so a named temporary written beside the
// destination would stay behind as a partial file; while the data is being
// written the folder must hold nothing but what was there before.
TEST(AtomicFile, NothingNamedInTheFolderUntilCommit) {
  const fs::path dir = temp_dir(), p = dir / "out.txt";
  write_file_atomic(p.string(), "old\n");
  {
    AtomicFile f(p.string());
    f.stream() << std::string(1 << 20, 'x') << std::flush;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    ASSERT_EQ(names.size(), 1u) << "a named temporary exists while writing: " << names.back();
    EXPECT_EQ(names[0], "out.txt");
    f.commit();
  }
  EXPECT_EQ(slurp(p).size(), std::size_t{1} << 20);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, FifoIsWrittenThroughAndStaysAFifo) {
  const fs::path dir = temp_dir(), p = dir / "pipe";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(p); });
  write_file_atomic(p.string(), "through the pipe\n");
  reader.join();
  EXPECT_EQ(got, "through the pipe\n");
  struct stat st;
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a regular file";
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderNamesThePath) {
  try {
    write_file_atomic("/nonexistent-foldkit-dir/x.txt", "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-foldkit-dir/x.txt"), std::string::npos);
  }
}

// core/io/atomic_file.h: an output is either the complete new content or the old file, never a
// half-written one; no temporary `.part` survives a failure; a device or FIFO is never replaced.
#include "core/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_paths.h"

namespace flexdyn::io {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh scratch directory for one test.
fs::path FreshDir(const std::string& name) {
  const fs::path dir = test::ScratchPath("atomic_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Names in `dir` ending in ".part".
int NumPartFiles(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".part") ++n;
  return n;
}

bool IsCharDevice(const char* path) {
  struct stat s {};
  return ::stat(path, &s) == 0 && S_ISCHR(s.st_mode);
}

TEST(AtomicFileTest, ReplacesTheTargetAndKeepsItsPermissions) {
  const fs::path dir = FreshDir("replace");
  const std::string path = (dir / "out.csv").string();
  std::ofstream(path) << "old content\n";
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path, "new content\n", &error)) << error;
  EXPECT_EQ(ReadText(path), "new content\n");
  struct stat s {};
  ASSERT_EQ(::stat(path.c_str(), &s), 0);
  EXPECT_EQ(s.st_mode & 07777, 0640u);
  EXPECT_EQ(NumPartFiles(dir), 0);
}

TEST(AtomicFileTest, ContentGoesToAPartFileUntilCommit) {
  const fs::path dir = FreshDir("part");
  const std::string path = (dir / "out.csv").string();
  std::ofstream(path) << "old\n";
  AtomicFile file;
  std::string error;
  ASSERT_TRUE(file.Open(path, &error)) << error;
  EXPECT_EQ(NumPartFiles(dir), 1);
  EXPECT_EQ(fs::path(file.temp_path()).parent_path(), dir);
  ASSERT_TRUE(file.Write(std::string(200000, 'x')));  // more than the buffer: partly written
  EXPECT_EQ(ReadText(path), "old\n");                 // the target is untouched until Commit
  ASSERT_TRUE(file.Commit(&error)) << error;
  EXPECT_EQ(ReadText(path), std::string(200000, 'x'));
  EXPECT_EQ(NumPartFiles(dir), 0);
}

TEST(AtomicFileTest, AbortAndDestructionRemoveThePartAndKeepTheTarget) {
  const fs::path dir = FreshDir("abort");
  const std::string path = (dir / "out.csv").string();
  std::ofstream(path) << "old\n";
  {
    AtomicFile file;
    std::string error;
    ASSERT_TRUE(file.Open(path, &error)) << error;
    file.Write("half");
    EXPECT_EQ(NumPartFiles(dir), 1);
  }  // no Commit
  EXPECT_EQ(NumPartFiles(dir), 0);
  EXPECT_EQ(ReadText(path), "old\n");
  AtomicFile file;
  std::string error;
  ASSERT_TRUE(file.Open(path, &error)) << error;
  file.Abort();
  file.Abort();  // idempotent
  EXPECT_EQ(NumPartFiles(dir), 0);
}

TEST(AtomicFileTest, UnwritableTargetsAreErrorsWithTheirName) {
  const fs::path dir = FreshDir("unwritable");
  std::string error;
  // A missing directory (not created by the helper).
  const std::string missing = (dir / "no_such_dir" / "out.csv").string();
  EXPECT_FALSE(WriteFileAtomically(missing, "x", &error));
  EXPECT_NE(error.find("cannot write '" + missing + "'"), std::string::npos) << error;
  EXPECT_NE(error.find("temporary"), std::string::npos) << error;
  // A directory is not replaced.
  EXPECT_FALSE(WriteFileAtomically(dir.string(), "x", &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(dir));
  // Under a regular file.
  const std::string file = (dir / "plain").string();
  std::ofstream(file) << "x";
  EXPECT_FALSE(WriteFileAtomically(file + "/out.csv", "x", &error));
  EXPECT_NE(error.find("Not a directory"), std::string::npos) << error;
  EXPECT_EQ(NumPartFiles(dir), 0);
}

TEST(AtomicFileTest, SymbolicLinkIsFollowedAndKept) {
  const fs::path dir = FreshDir("symlink");
  const std::string real = (dir / "real.csv").string();
  const std::string link = (dir / "link.csv").string();
  std::ofstream(real) << "old\n";
  fs::create_symlink(real, link);
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(link, "new\n", &error)) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadText(real), "new\n");
}

TEST(AtomicFileTest, DevicesAreWrittenInPlaceAndChecked) {
  if (!IsCharDevice("/dev/null") || !IsCharDevice("/dev/full"))
    GTEST_SKIP() << "/dev/null or /dev/full is missing";
  std::string error;
  EXPECT_TRUE(WriteFileAtomically("/dev/null", "anything\n", &error)) << error;
  EXPECT_FALSE(WriteFileAtomically("/dev/full", "anything\n", &error));
  EXPECT_NE(error.find("cannot write '/dev/full': No space left on device"), std::string::npos)
      << error;
  // Never replaced by a regular file, no .part next to them.
  EXPECT_TRUE(IsCharDevice("/dev/null"));
  EXPECT_TRUE(IsCharDevice("/dev/full"));
  for (const auto& entry : fs::directory_iterator("/dev"))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  // The writer variant too (a writer that needs a file name, e.g. a MAT-file writer).
  auto writer = [](const std::string& temp, std::string*) {
    std::ofstream(temp) << "content\n";
    return true;
  };
  EXPECT_TRUE(WriteFileAtomicallyWith("/dev/null", writer, &error)) << error;
  EXPECT_FALSE(WriteFileAtomicallyWith("/dev/full", writer, &error));
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_TRUE(IsCharDevice("/dev/full"));
}

TEST(AtomicFileTest, WriterVariantRemovesThePartOnFailure) {
  const fs::path dir = FreshDir("writer");
  const std::string path = (dir / "plant.mat").string();
  std::ofstream(path) << "old\n";
  std::string error;
  // A writer that throws after writing half a file.
  EXPECT_FALSE(WriteFileAtomicallyWith(
      path,
      [](const std::string& temp, std::string*) -> bool {
        std::ofstream(temp) << "half";
        throw std::runtime_error("error writing the MAT-file");
      },
      &error));
  EXPECT_EQ(error, "error writing the MAT-file");
  EXPECT_EQ(ReadText(path), "old\n");
  EXPECT_EQ(NumPartFiles(dir), 0);
  // One that reports failure.
  EXPECT_FALSE(WriteFileAtomicallyWith(
      path,
      [](const std::string&, std::string* e) {
        *e = "no";
        return false;
      },
      &error));
  EXPECT_EQ(error, "no");
  EXPECT_EQ(NumPartFiles(dir), 0);
  // And one that succeeds.
  ASSERT_TRUE(WriteFileAtomicallyWith(
      path,
      [](const std::string& temp, std::string*) {
        std::ofstream(temp) << "new\n";
        return true;
      },
      &error))
      << error;
  EXPECT_EQ(ReadText(path), "new\n");
  EXPECT_EQ(NumPartFiles(dir), 0);
}

}  // namespace
}  // namespace flexdyn::io

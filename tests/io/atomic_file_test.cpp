#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "common/error.h"

namespace coverbal::io {
namespace {

std::filesystem::path scratch(const char* name) {
  auto dir = std::filesystem::temp_directory_path() / ("coverbal-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  const auto path = scratch("a.txt");
  write_file_atomically(path, "hello\n");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "hello\n");
  write_file_atomically(path, "replaced");
  std::ifstream in2(path);
  std::stringstream ss2;
  ss2 << in2.rdbuf();
  EXPECT_EQ(ss2.str(), "replaced");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path.parent_path())) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(path.parent_path());
}

TEST(AtomicFile, TheUmaskDecidesTheMode) {
  const auto path = scratch("mode.txt");
  for (const mode_t mask : {022, 002, 077, 0}) {
    const mode_t old = ::umask(mask);
    write_file_atomically(path, "x");
    ::umask(old);
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask) << std::oct << mask;
  }
  std::filesystem::remove_all(path.parent_path());
}

TEST(AtomicFile, NamesOfTheFilesystemsFullLengthWork) {
  const auto dir = scratch("long");
  std::filesystem::create_directories(dir);
  const std::string name(255, 'n');
  write_file_atomically(dir / name, "long");
  write_file_atomically(dir / name, "longer");
  std::ifstream in(dir / name);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "longer");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(AtomicFile, FailureNamesThePathAndLeavesNothing) {
  const auto path = std::filesystem::path("/nonexistent-dir-of-coverbal/x.bvh");
  try {
    write_file_atomically(path, "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-of-coverbal/x.bvh"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace coverbal::io

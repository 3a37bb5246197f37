// OutputFolder (render/output_folder.h): where a render stages its files, how it puts them into OUTDIR, and
// how the staging folders of dead renders are cleaned while those of live ones are left alone.
#include "render/output_folder.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.h"
#include "io/atomic_file.h"
#include "run.h"
#include "tmpfs.h"

namespace coverbal::render {
namespace {

namespace fs = std::filesystem;
using Files = std::map<std::string, std::string>;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> staging_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& n : listing(dir)) {
    if (n.rfind(".coverbal-", 0) == 0) names.push_back(n);
  }
  return names;
}

Files contents(const fs::path& dir) {
  Files files;
  for (const auto& n : listing(dir)) {
    if (fs::is_regular_file(fs::symlink_status(dir / n))) files[n] = slurp(dir / n);
  }
  return files;
}

void stage(const OutputFolder& out, const Files& files) {
  for (const auto& [name, bytes] : files) io::write_file_atomically(out.files() / name, bytes);
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_ino;
}

dev_t device(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_dev;
}

const Files kOld = {{"speech.wav", "old wav"}, {"timeline.json", "old json"}};
const Files kNew = {{"speech.wav", "new wav"}, {"timeline.json", "new json"}, {"timeline.svg", "new svg"}};

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coverbal-output-folder-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    dir_ = fs::canonical(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Puts kOld into `out` as a render would.
  void render_old(const fs::path& out) {
    OutputFolder first(out);
    stage(first, kOld);
    first.commit();
  }
  fs::path dir_;
};

TEST_F(OutputFolderTest, AMissingOutdirIsCreatedByOneRename) {
  const fs::path out = dir_ / "a" / "b" / "out";
  OutputFolder folder(out);
  EXPECT_EQ(folder.target(), out);
  EXPECT_EQ(folder.staging().parent_path(), dir_ / "a" / "b");
  // Short and fixed-length: ".coverbal-" and 16 hex digits, whatever OUTDIR's name.
  EXPECT_EQ(folder.staging().filename().string().size(), 26u);
  stage(folder, kNew);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(folder.commit(), (std::vector<std::string>{"speech.wav", "timeline.json", "timeline.svg"}));
  EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kCreate);
  EXPECT_EQ(contents(out), kNew);
  EXPECT_EQ(listing(dir_ / "a" / "b"), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, AnExistingOutdirIsExchangedWholeKeepingItsOtherEntries) {
  const fs::path out = dir_ / "out";
  render_old(out);
  std::ofstream(out / "notes.txt") << "mine";
  fs::create_symlink("notes.txt", out / "link");
  ::chmod(out.c_str(), 0750);
  const ino_t notes = inode(out / "notes.txt");
  const ino_t before = inode(out);
  OutputFolder folder(dir_ / "out/");  // a trailing slash names the folder itself
  stage(folder, kNew);
  EXPECT_EQ(contents(out).at("timeline.json"), "old json");
  folder.commit();
  EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kExchange);
  EXPECT_NE(inode(out), before);
  Files expected = kNew;
  expected["notes.txt"] = "mine";
  EXPECT_EQ(contents(out), expected);
  EXPECT_EQ(inode(out / "notes.txt"), notes) << "the same file, not a copy";
  EXPECT_TRUE(fs::is_symlink(out / "link"));
  EXPECT_EQ(fs::read_symlink(out / "link"), "notes.txt");
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::mask, fs::perms(0750));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, OldRenderFilesTheNewRenderDoesNotWriteStay) {
  const fs::path out = dir_ / "out";
  {
    OutputFolder first(out);
    stage(first, {{"index.html", "viewer"}, {"speech.wav", "old"}});
    first.commit();
  }
  OutputFolder folder(out);
  stage(folder, {{"speech.wav", "new"}});
  folder.commit();
  EXPECT_EQ(contents(out), (Files{{"index.html", "viewer"}, {"speech.wav", "new"}}));
}

TEST_F(OutputFolderTest, EntriesThatCannotBeLinkedAreKeptByRollingForward) {
  const fs::path out = dir_ / "out";
  render_old(out);
  fs::create_directories(out / "sub");
  std::ofstream(out / "sub" / "kept.txt") << "kept";
  const ino_t before = inode(out);
  OutputFolder folder(out);
  stage(folder, kNew);
  folder.commit();
  EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kRollForward);
  EXPECT_EQ(inode(out), before) << "rolled forward in place";
  EXPECT_EQ(contents(out), kNew);
  EXPECT_EQ(slurp(out / "sub" / "kept.txt"), "kept");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
  EXPECT_TRUE(staging_in(out).empty());
}

TEST_F(OutputFolderTest, AFolderWhereARenderFileGoesIsRefusedBeforeAnythingChanges) {
  const fs::path out = dir_ / "out";
  render_old(out);
  fs::create_directories(out / "timeline.svg");
  OutputFolder folder(out);
  stage(folder, kNew);
  EXPECT_THROW(folder.commit(), Error);
  EXPECT_EQ(contents(out), kOld);
  EXPECT_TRUE(fs::is_directory(out / "timeline.svg"));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
  EXPECT_TRUE(staging_in(out).empty());
}

TEST_F(OutputFolderTest, ASymlinkedOutdirStaysASymlink) {
  fs::create_directories(dir_ / "elsewhere" / "real");
  fs::create_directories(dir_ / "here");
  fs::create_symlink("../elsewhere/real", dir_ / "here" / "out");
  {
    OutputFolder folder(dir_ / "here" / "out");
    EXPECT_EQ(folder.target(), dir_ / "elsewhere" / "real");
    EXPECT_EQ(folder.staging().parent_path(), dir_ / "elsewhere");
    stage(folder, kNew);
    folder.commit();
    EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kExchange);
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "here" / "out"));
  EXPECT_EQ(contents(dir_ / "elsewhere" / "real"), kNew);
  EXPECT_EQ(listing(dir_ / "elsewhere"), std::vector<std::string>{"real"});
  // A symlink to a folder not yet made: the folder is made where it points.
  fs::create_symlink(dir_ / "elsewhere" / "later", dir_ / "here" / "dangling");
  OutputFolder folder(dir_ / "here" / "dangling");
  stage(folder, kNew);
  folder.commit();
  EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kCreate);
  EXPECT_TRUE(fs::is_symlink(dir_ / "here" / "dangling"));
  EXPECT_EQ(contents(dir_ / "elsewhere" / "later"), kNew);
}

TEST_F(OutputFolderTest, AMountPointIsStagedInsideAndASymlinkToAnotherFilesystemOnIt) {
  const fs::path mnt = dir_ / "mnt";
  const test::Tmpfs tmpfs(mnt);
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  ASSERT_NE(device(mnt), device(dir_));
  std::ofstream(mnt / "keep") << "keep";
  {
    OutputFolder folder(mnt);
    EXPECT_EQ(folder.staging().parent_path(), mnt);
    stage(folder, kNew);
    folder.commit();
    EXPECT_EQ(folder.scheme(), OutputFolder::Scheme::kRollForward);
  }
  Files expected = kNew;
  expected["keep"] = "keep";
  EXPECT_EQ(contents(mnt), expected);
  EXPECT_TRUE(staging_in(mnt).empty());
  // OUTDIR a symlink on this filesystem to a folder on the tmpfs: staged there, so no rename crosses devices.
  fs::create_symlink(mnt / "vol", dir_ / "volume");
  for (const auto scheme : {OutputFolder::Scheme::kCreate, OutputFolder::Scheme::kExchange}) {
    OutputFolder folder(dir_ / "volume");
    EXPECT_EQ(device(folder.staging()), device(mnt));
    stage(folder, kNew);
    folder.commit();
    EXPECT_EQ(folder.scheme(), scheme);
    EXPECT_EQ(contents(mnt / "vol"), kNew);
  }
  EXPECT_TRUE(staging_in(mnt).empty());
  EXPECT_TRUE(staging_in(dir_).empty());
}

TEST_F(OutputFolderTest, OutdirNamesUpToTheFilesystemsLimit) {
  for (const std::size_t length : {230u, 255u}) {
    const fs::path out = dir_ / std::string(length, 'o');
    for (const auto scheme : {OutputFolder::Scheme::kCreate, OutputFolder::Scheme::kExchange}) {
      OutputFolder folder(out);
      stage(folder, kNew);
      folder.commit();
      EXPECT_EQ(folder.scheme(), scheme) << length;
      EXPECT_EQ(contents(out), kNew) << length;
    }
  }
  EXPECT_TRUE(staging_in(dir_).empty());
}

TEST_F(OutputFolderTest, AnUncommittedStagingFolderIsRemoved) {
  const fs::path out = dir_ / "out";
  render_old(out);
  {
    OutputFolder folder(out);
    stage(folder, kNew);
    EXPECT_EQ(staging_in(dir_).size(), 1u);
  }
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
  EXPECT_EQ(contents(out), kOld);
  OutputFolder folder(out);
  stage(folder, kNew);
  folder.discard();
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, TheStagingOfADeadRenderIsRemovedByTheNext) {
  const fs::path out = dir_ / "out";
  render_old(out);
  // A render killed while it wrote its files.
  const pid_t child = ::fork();
  if (child == 0) {
    OutputFolder folder(out);
    stage(folder, kNew);
    ::raise(SIGKILL);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto stale = staging_in(dir_);
  ASSERT_EQ(stale.size(), 1u);
  // One that died before it made its lock file, and a folder that only looks like one.
  fs::create_directories(dir_ / ".coverbal-0123456789abcdef" / "new");
  fs::create_directories(dir_ / ".coverbal-notes");
  OutputFolder folder(out);
  std::vector<std::string> expected = {".coverbal-notes", folder.staging().filename().string()};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(staging_in(dir_), expected);
  EXPECT_EQ(contents(out), kOld);
}

TEST_F(OutputFolderTest, ACommittedRollForwardOfADeadRenderIsCompletedByTheNext) {
  const fs::path out = dir_ / "out";
  render_old(out);
  // As a render leaves it when killed after its commit point, one file moved, one not.
  const fs::path dead = out / ".coverbal-00000000000000aa";
  fs::create_directories(dead / "commit");
  std::ofstream(dead / "lock") << "";
  std::ofstream(dead / "commit" / "timeline.json") << "new json";
  std::ofstream(out / "speech.wav") << "new wav";
  OutputFolder folder(out);
  EXPECT_EQ(contents(out), (Files{{"speech.wav", "new wav"}, {"timeline.json", "new json"}}));
  EXPECT_FALSE(fs::exists(dead));
}

TEST_F(OutputFolderTest, ALiveRendersStagingIsNeverRemoved) {
  const fs::path out = dir_ / "out";
  render_old(out);
  OutputFolder live(out);
  stage(live, {{"mine.txt", "mine"}});
  {
    // Another OutputFolder, locked independently of this one: the same as another process.
    OutputFolder other(out);
    stage(other, kNew);
    other.commit();
  }
  ASSERT_TRUE(fs::exists(live.files() / "mine.txt"));
  // And another process: coverbal render into the same OUTDIR.
  const std::string figure2 = std::string(COVERBAL_SOURCE_DIR) + "/examples/figure2.xml";
  const auto r = test::run_coverbal("render " + figure2 + " -o " + out.string() + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_TRUE(fs::exists(live.files() / "mine.txt"));
  live.commit();
  EXPECT_EQ(slurp(out / "mine.txt"), "mine");
  EXPECT_TRUE(fs::exists(out / "animation.bvh"));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, WhatIsNotAFolderIsRefused) {
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(OutputFolder(dir_ / "file"), Error);
  EXPECT_THROW(OutputFolder(dir_ / "file" / "out"), Error);
  EXPECT_THROW(OutputFolder(""), Error);
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace coverbal::render

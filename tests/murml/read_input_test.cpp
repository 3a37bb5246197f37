// The one input reader (common/read_input.h) on every kind of input, and parse_file's diagnostics from it.
#include "common/read_input.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "../support/builtin.h"
#include "murml/reader.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class ReadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coverbal-read-input-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path fifo(const std::string& name) {
    fs::path p = dir_ / name;
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
    return p;
  }
  fs::path dir_;
};

// A child process writing `bytes` into a pipe; the path names the pipe's reading end.
class PipeFrom {
 public:
  explicit PipeFrom(const std::string& bytes) {
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    child_ = ::fork();
    if (child_ == 0) {
      ::close(fds[0]);
      std::signal(SIGPIPE, SIG_DFL);
      std::size_t done = 0;
      while (done < bytes.size()) {
        const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
        if (n <= 0) ::_exit(1);
        done += static_cast<std::size_t>(n);
      }
      ::_exit(0);
    }
    ::close(fds[1]);
    read_end_ = fds[0];
  }
  PipeFrom(const PipeFrom&) = delete;
  PipeFrom& operator=(const PipeFrom&) = delete;
  ~PipeFrom() {
    ::close(read_end_);
    int status = 0;
    ::waitpid(child_, &status, 0);
  }
  fs::path path() const { return "/dev/fd/" + std::to_string(read_end_); }

 private:
  pid_t child_ = -1;
  int read_end_ = -1;
};

TEST_F(ReadInput, ARegularFileWhole) {
  const std::string text = "<murml-description/>\n";
  const Input in = read_input(write("a.xml", text));
  ASSERT_TRUE(in.ok()) << in.message;
  EXPECT_EQ(in.bytes, text);
  EXPECT_EQ(in.name, (dir_ / "a.xml").string());
  EXPECT_TRUE(read_input(write("empty.xml", "")).ok());
}

TEST_F(ReadInput, ARegularFileOverTheLimitIsRefusedBySize) {
  InputOptions o;
  o.max_bytes = 100;
  EXPECT_TRUE(read_input(write("at.xml", std::string(100, 'x')), o).ok());
  const Input in = read_input(write("over.xml", std::string(101, 'x')), o);
  EXPECT_EQ(in.error, InputError::kTooLarge);
  EXPECT_EQ(in.message, "the input is 101 bytes, more than the limit of 100 bytes");
  EXPECT_TRUE(in.bytes.empty());
}

TEST_F(ReadInput, EndlessDevicesAreRefusedAtTheLimit) {
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    const Input in = read_input(device);
    EXPECT_EQ(in.error, InputError::kTooLarge) << device;
    EXPECT_EQ(in.message, "the input is more than the limit of 4194304 bytes") << device;
    EXPECT_LE(in.bytes.capacity(), kMaxInputBytes + 1) << device;
  }
  const Input null = read_input("/dev/null");
  EXPECT_TRUE(null.ok()) << null.message;
  EXPECT_EQ(null.bytes, "");
}

TEST_F(ReadInput, APipeWithinAndOverTheLimit) {
  InputOptions o;
  o.max_bytes = 200000;  // more than a pipe's buffer: the writer must be drained while it writes
  std::string text(o.max_bytes, 'a');
  for (std::size_t k = 0; k < text.size(); k += 7) text[k] = static_cast<char>('a' + k % 26);
  {
    const PipeFrom pipe(text);
    const Input in = read_input(pipe.path(), o);
    ASSERT_TRUE(in.ok()) << in.message;
    EXPECT_EQ(in.bytes, text);
  }
  {
    const PipeFrom pipe(text + "!");
    const Input in = read_input(pipe.path(), o);
    EXPECT_EQ(in.error, InputError::kTooLarge);
    EXPECT_EQ(in.message, "the input is more than the limit of 200000 bytes");
  }
}

TEST_F(ReadInput, AFifoWithNoWriterGivesUpAfterTheWait) {
  const fs::path f = fifo("silent");
  InputOptions o;
  o.wait = 200ms;
  const Input in = read_input(f, o);
  EXPECT_EQ(in.error, InputError::kSilent);
  EXPECT_EQ(in.message, "nothing arrived within 0.2 s (is anything writing to this pipe or FIFO?)");
}

TEST_F(ReadInput, AFifoWhoseWriterComesLater) {
  const fs::path f = fifo("late");
  std::thread writer([&] {
    std::this_thread::sleep_for(300ms);
    std::ofstream(f, std::ios::binary) << "<murml-description/>";
  });
  InputOptions o;
  o.wait = 20s;  // far more than the writer needs: the result must not depend on the machine's speed
  const Input in = read_input(f, o);
  writer.join();
  ASSERT_TRUE(in.ok()) << in.message;
  EXPECT_EQ(in.bytes, "<murml-description/>");
}

TEST_F(ReadInput, AWaitIsCancelled) {
  const fs::path f = fifo("cancelled");
  InputOptions o;
  o.wait = 600s;
  int asked = 0;
  o.cancelled = [&] { return ++asked > 2; };
  const Input in = read_input(f, o);
  EXPECT_EQ(in.error, InputError::kCancelled);
  EXPECT_EQ(asked, 3);
}

TEST_F(ReadInput, StandardInputIsDash) {
  const std::string text = "<murml-description/>";
  const PipeFrom pipe(text);
  const int saved = ::dup(STDIN_FILENO);
  const int source = ::open(pipe.path().c_str(), O_RDONLY);
  ASSERT_GE(source, 0);
  ::dup2(source, STDIN_FILENO);
  ::close(source);
  const Input in = read_input("-");
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  ASSERT_TRUE(in.ok()) << in.message;
  EXPECT_EQ(in.bytes, text);
  EXPECT_EQ(in.name, "<stdin>");
  EXPECT_EQ(input_name("-"), "<stdin>");
  EXPECT_EQ(input_name("a/b.xml"), "a/b.xml");
}

TEST_F(ReadInput, WhatIsNoFileIsSaidSo) {
  const Input directory = read_input(dir_);
  EXPECT_EQ(directory.error, InputError::kDirectory);
  EXPECT_EQ(directory.message, "is a directory, not a file");
  const Input missing = read_input(dir_ / "missing.xml");
  EXPECT_EQ(missing.error, InputError::kCannotOpen);
  EXPECT_EQ(missing.message, "cannot open the file: No such file or directory");
  EXPECT_EQ(read_input("").error, InputError::kEmptyName);
  // A file the system cannot read: /proc/self/mem has nothing mapped at offset 0.
  const Input unreadable = read_input("/proc/self/mem");
  EXPECT_EQ(unreadable.error, InputError::kReadFailed);
  EXPECT_EQ(unreadable.message, "cannot read the file: Input/output error");
}

TEST_F(ReadInput, AFileWithoutReadPermission) {
  const fs::path p = write("secret.xml", "<murml-description/>");
  ::chmod(p.c_str(), 0);
  auto refused = [&] {
    const Input in = read_input(p);
    return in.error == InputError::kCannotOpen && in.message == "cannot open the file: Permission denied";
  };
  if (::geteuid() != 0) {
    EXPECT_TRUE(refused());
    return;
  }
  // Root reads any file: the reading is done by a child that has given up root.
  const pid_t child = ::fork();
  if (child == 0) {
    const bool dropped = ::setgid(65534) == 0 && ::setuid(65534) == 0;
    ::_exit(!dropped ? 2 : refused() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 2) GTEST_SKIP() << "cannot give up root here (setuid failed)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the unreadable file was not refused with 'Permission denied'";
}

// parse_file reports what read_input refuses as diagnostics: the limit at 1:1 (where the text begins), the
// rest at the file.
TEST_F(ReadInput, ParseFileDiagnostics) {
  murml::ReadOptions o;
  o.max_bytes = 10;
  const auto big = murml::parse_file(write("big.xml", std::string(11, ' ')), builtin::vocabulary(), o);
  ASSERT_EQ(big.diagnostics.size(), 1u);
  EXPECT_EQ(
      spec::to_string(big.diagnostics[0]),
      (dir_ / "big.xml").string() + ":1:1: error: the input is 11 bytes, more than the limit of 10 bytes");
  const auto zero = murml::parse_file("/dev/zero", builtin::vocabulary(), o);
  ASSERT_EQ(zero.diagnostics.size(), 1u);
  EXPECT_EQ(spec::to_string(zero.diagnostics[0]),
            "/dev/zero:1:1: error: the input is more than the limit of 10 bytes");
  const auto directory = murml::parse_file(dir_, builtin::vocabulary());
  ASSERT_EQ(directory.diagnostics.size(), 1u);
  EXPECT_EQ(spec::to_string(directory.diagnostics[0]), dir_.string() + ": error: is a directory, not a file");
  murml::ReadOptions quick;
  quick.input_wait = 100ms;
  const auto silent = murml::parse_file(fifo("silent"), builtin::vocabulary(), quick);
  ASSERT_EQ(silent.diagnostics.size(), 1u);
  EXPECT_NE(spec::to_string(silent.diagnostics[0]).find("silent: error: nothing arrived within 0.1 s"),
            std::string::npos)
      << spec::to_string(silent.diagnostics[0]);
  const auto good = murml::parse_file(write("good.xml",
                                            "<murml-description><static slot=\"HandShape\" "
                                            "value=\"ASL5\"/></murml-description>"),
                                      builtin::vocabulary());
  EXPECT_TRUE(good.ok());
}

}  // namespace
}  // namespace coverbal

// coverbal check: prints every problem as FILE:LINE:COLUMN: severity: message; exit 0 valid, 1 invalid.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "test_util.h"

namespace coverbal::murml {
namespace {

struct Outcome {
  int status = -1;
  std::string output;
};

// Runs coverbal with `args` in bash (process substitution and redirections allowed), stderr merged into the
// output.
Outcome run(const std::string& args) {
  std::string script = std::string(COVERBAL_BINARY_DIR) + "/coverbal " + args;
  std::string quoted;
  for (const char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string command = "bash -c '" + quoted + "' 2>&1";
  Outcome r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Check : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(std::string(COVERBAL_BINARY_DIR) + "/coverbal"))
      GTEST_SKIP() << "no coverbal binary";
    dir_ = std::filesystem::temp_directory_path() / ("coverbal_check_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

// The exit statuses docs/murml.md's "Errors" section documents.
TEST_F(Check, ExitStatusesAreTheDocumentedOnes) {
  EXPECT_EQ(run("check --help").status, 0);
  EXPECT_EQ(run("check").status, 2);                         // no file
  EXPECT_EQ(run("check --no-such-option x.xml").status, 2);  // wrong usage
  const Outcome missing = run("check " + (dir_ / "missing.xml").string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("error: cannot open the file"), std::string::npos) << missing.output;
  EXPECT_EQ(run("check " + dir_.string()).status, 1);  // a directory
  const Outcome dollar =
      run("check " + write("dollar.xml",
                           "<murml-description>\n<static slot=\"HandLocation\" value=\"$\"/>\n"
                           "</murml-description>\n"));
  EXPECT_EQ(dollar.status, 1);
  EXPECT_NE(dollar.output.find("dollar.xml:2:36: error: expected a parameter name after '$'"),
            std::string::npos)
      << dollar.output;
}

TEST_F(Check, ValidFilesExitZero) {
  const std::string figure2 = (test::test_dir() / "data" / "figure2.xml").string();
  const Outcome r = run("check " + figure2);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  const Outcome v = run("check -v " + figure2);
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("valid, 13 tokens, 1 gestures"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("right_arm (4 constraints, 0 strokes) left_arm (4 constraints, 0 strokes)"),
            std::string::npos)
      << v.output;
}

TEST_F(Check, EveryProblemIsPrintedAndTheExitIsOne) {
  const std::string bad = write("bad.xml",
                                "<murml-description>\n<parallel>\n"
                                "<static slot=\"HandShape\" value=\"BSfalt\"/>\n"
                                "<static slot=\"HandLocation\" value=\"LocChest LocCCenter LocNorn\"/>\n"
                                "</parallel>\n</murml-description>\n");
  const std::string good = write("good.xml",
                                 "<murml-description><static slot=\"HandShape\" value=\"ASL5\"/>"
                                 "</murml-description>");
  const std::string empty = write("empty.xml", "");
  const Outcome r = run("check " + good + " " + bad + " " + empty + " " + (dir_ / "missing.xml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(bad + ":3:33: error: HandShape: unknown hand shape 'BSfalt'; did you mean BSflat"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(
                bad + ":4:56: error: HandLocation: unknown location symbol 'LocNorn'; did you mean LocNorm"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(empty + ":1:1: error: empty file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing.xml: error: cannot open the file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 of 4 files valid"), std::string::npos) << r.output;
  // Warnings alone keep a file valid; --quiet hides them.
  const std::string warned = write("warned.xml",
                                   "<murml-description><static slot=\"HandLocation\" "
                                   "value=\"LocChest LocCCenter LocStretched\"/></murml-description>");
  const Outcome w = run("check " + warned);
  EXPECT_EQ(w.status, 0);
  EXPECT_NE(w.output.find(":1:75: warning: LocStretched is read as LocStreched"), std::string::npos)
      << w.output;
  EXPECT_EQ(run("check -q " + warned).output, "");
}

TEST_F(Check, UsageErrorsExitTwo) {
  EXPECT_EQ(run("check").status, 2);
  EXPECT_EQ(run("check --no-such-flag x.xml").status, 2);
  const Outcome empty = run("check ''");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.output.find("an empty name names nothing"), std::string::npos) << empty.output;
}

// Every kind of input goes through the one reader: regular files, pipes, FIFOs, devices, standard input,
// each read up to the 4 MiB limit and no further, none waited for forever.
TEST_F(Check, EveryKindOfInputIsReadUpToTheLimit) {
  const std::string figure2 = (test::test_dir() / "data" / "figure2.xml").string();
  const std::string big = write("big.xml", std::string((std::size_t{4} << 20) + 1, ' '));
  const Outcome over = run("check " + big);
  EXPECT_EQ(over.status, 1);
  EXPECT_NE(
      over.output.find(big + ":1:1: error: the input is 4194305 bytes, more than the limit of 4194304 bytes"),
      std::string::npos)
      << over.output;
  for (const std::string device : {"/dev/zero", "/dev/urandom"}) {
    const Outcome r = run("check " + device);
    EXPECT_EQ(r.status, 1) << device;
    EXPECT_EQ(r.output, device + ":1:1: error: the input is more than the limit of 4194304 bytes\n");
  }
  // A pipe: bash's process substitution (a /dev/fd path), and standard input.
  const Outcome substituted = run("check <(cat " + figure2 + ")");
  EXPECT_EQ(substituted.status, 0) << substituted.output;
  const Outcome stdin_file = run("check - < " + figure2);
  EXPECT_EQ(stdin_file.status, 0) << stdin_file.output;
  const Outcome stdin_pipe = run("check - < <(cat " + figure2 + ")");
  EXPECT_EQ(stdin_pipe.status, 0) << stdin_pipe.output;
  const Outcome endless = run("check - < /dev/zero");
  EXPECT_EQ(endless.status, 1);
  EXPECT_EQ(endless.output, "<stdin>:1:1: error: the input is more than the limit of 4194304 bytes\n");
  const Outcome over_pipe = run("check <(head -c 5000000 /dev/zero | tr '\\0' ' ')");
  EXPECT_EQ(over_pipe.status, 1);
  EXPECT_NE(over_pipe.output.find(":1:1: error: the input is more than the limit of 4194304 bytes"),
            std::string::npos)
      << over_pipe.output;
  const Outcome bad_stdin = run("check - < " + write("bad.xml",
                                                     "<murml-description><static slot=\"HandShape\" "
                                                     "value=\"BSfalt\"/></murml-description>"));
  EXPECT_EQ(bad_stdin.status, 1);
  EXPECT_NE(bad_stdin.output.find("<stdin>:1:52: error: HandShape: unknown hand shape 'BSfalt'"),
            std::string::npos)
      << bad_stdin.output;
  // A FIFO whose writer comes a little later is read whole.
  const std::string fifo = (dir_ / "later.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Outcome later = run("check " + fifo + " & (sleep 0.3; cat " + figure2 + " > " + fifo + "); wait $!");
  EXPECT_EQ(later.status, 0) << later.output;
  EXPECT_EQ(later.output, "");
}

}  // namespace
}  // namespace coverbal::murml

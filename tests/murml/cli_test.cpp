// coverbal check: prints every problem as FILE:LINE:COLUMN: severity: message; exit 0 valid, 1 invalid.
#include <gtest/gtest.h>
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

Outcome run(const std::string& args) {
  const std::string command = std::string(COVERBAL_BINARY_DIR) + "/coverbal " + args + " 2>&1";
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
}

}  // namespace
}  // namespace coverbal::murml

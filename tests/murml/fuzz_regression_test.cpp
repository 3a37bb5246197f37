// Inputs the fuzzer (fuzz/fuzz_murml.cpp) once found troublesome, and hostile inputs written by hand: each
// must read (and resolve) to a result or to diagnostics, never crash. Runs under the sanitizers in CI.
#include <gtest/gtest.h>

#include "test_util.h"

namespace coverbal::murml {
namespace {

TEST(FuzzRegressions, EveryCaseReadsWithoutCrashing) {
  const auto dir = test::test_dir() / "fuzz_regressions";
  int cases = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    SCOPED_TRACE(e.path().string());
    const std::string bytes = test::read_text(e.path());
    const auto c = test::check(bytes, e.path().filename().string());
    // Every input is either valid or says why not: diagnostics with a location in the file.
    if (!c.read.ok() || !c.resolved.ok()) {
      ASSERT_FALSE(c.all.empty());
      for (const auto& d : c.all) EXPECT_FALSE(d.message.empty());
    }
    ++cases;
  }
  EXPECT_GE(cases, 1);
}

}  // namespace
}  // namespace coverbal::murml

// The helpers include/coverbal/spec.h declares: diagnostics as text, and which planes a symmetry mirrors.
#include <coverbal/spec.h>
#include <gtest/gtest.h>

#include <array>

namespace coverbal::spec {
namespace {

TEST(Spec, ADiagnosticReadsFileLineColumnSeverityMessage) {
  EXPECT_EQ(to_string({Severity::kError, {"a.xml", 3, 7}, "unknown slot"}), "a.xml:3:7: error: unknown slot");
  EXPECT_EQ(to_string({Severity::kWarning, {"a.xml", 3, 0}, "w"}), "a.xml:3: warning: w");
  EXPECT_EQ(to_string({Severity::kNote, {"a.xml", 0, 5}, "n"}), "a.xml: note: n");
  EXPECT_EQ(to_string({Severity::kError, {"", 2, 1}, "built in code"}), "<input>:2:1: error: built in code");
}

TEST(Spec, SeverityNames) {
  EXPECT_EQ(severity_name(Severity::kError), "error");
  EXPECT_EQ(severity_name(Severity::kWarning), "warning");
  EXPECT_EQ(severity_name(Severity::kNote), "note");
}

TEST(Spec, OnlyAnErrorIsAnError) {
  std::vector<Diagnostic> ds;
  EXPECT_FALSE(has_errors(ds));
  ds.push_back({Severity::kWarning, {}, "w"});
  ds.push_back({Severity::kNote, {}, "n"});
  EXPECT_FALSE(has_errors(ds));
  ds.push_back({Severity::kError, {}, "e"});
  EXPECT_TRUE(has_errors(ds));
}

TEST(Spec, EachSymmetryMirrorsThePlanesItsLettersName) {
  struct Planes {
    Symmetry symmetry;
    bool left_right, up_down, front_back;
  };
  constexpr std::array<Planes, 8> kTable = {{
      {Symmetry::kSym, false, false, false},
      {Symmetry::kSymMS, true, false, false},
      {Symmetry::kSymMT, false, true, false},
      {Symmetry::kSymMF, false, false, true},
      {Symmetry::kSymMST, true, true, false},
      {Symmetry::kSymMSF, true, false, true},
      {Symmetry::kSymMTF, false, true, true},
      {Symmetry::kSymMSTF, true, true, true},
  }};
  for (const Planes& p : kTable) {
    SCOPED_TRACE(static_cast<int>(p.symmetry));
    EXPECT_EQ(mirrors_left_right(p.symmetry), p.left_right);
    EXPECT_EQ(mirrors_up_down(p.symmetry), p.up_down);
    EXPECT_EQ(mirrors_front_back(p.symmetry), p.front_back);
  }
}

}  // namespace
}  // namespace coverbal::spec

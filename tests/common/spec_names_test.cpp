#include <coverbal/spec.h>
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>

namespace coverbal::spec {
namespace {

// Every value of E from 0 to `last` either round-trips through its MURML name or is one of `nameless`;
// names are unique and case-sensitive, and the table lists each named value once.
template <class E>
void expect_round_trips(E last, std::set<E> nameless = {}) {
  std::set<std::string_view> names;
  std::size_t named = 0;
  for (int i = 0; i <= static_cast<int>(last); ++i) {
    const E e = static_cast<E>(i);
    const std::string_view name = to_string(e);
    if (nameless.count(e) != 0) {
      EXPECT_EQ(name, "") << i;
      continue;
    }
    ASSERT_FALSE(name.empty()) << i;
    EXPECT_EQ(from_string<E>(name), e) << name;
    EXPECT_TRUE(names.insert(name).second) << name << " names two values";
    std::string upper(name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (upper != name) {
      EXPECT_EQ(from_string<E>(upper), std::nullopt) << upper;
    }
    ++named;
  }
  EXPECT_EQ(spellings<E>().size(), named);
  for (const auto& s : spellings<E>()) EXPECT_EQ(to_string(s.value), s.name);
  EXPECT_EQ(from_string<E>(""), std::nullopt);
  EXPECT_EQ(from_string<E>("no such name"), std::nullopt);
}

TEST(SpecNames, EveryValueRoundTripsThroughItsMurmlName) {
  expect_round_trips(Scope::kUndef, {Scope::kNone});
  expect_round_trips(Slot::kNeck, {Slot::kNone});
  expect_round_trips(Arm::kLeft);
  expect_round_trips(Symmetry::kSymMSTF);
  expect_round_trips(ElementType::kVia);
  expect_round_trips(ValueType::kSkewedness);
  expect_round_trips(StaticMode::kPointTo, {StaticMode::kDefault});
  expect_round_trips(KeyframeMode::kLinear);
  expect_round_trips(NodeKind::kDynamic);
}

TEST(SpecNames, MurmlSpellings) {
  // As the MURML files of the corpus write them.
  EXPECT_EQ(to_string(Scope::kRightArm), "right_arm");
  EXPECT_EQ(to_string(Slot::kExtFingerOrientation), "ExtFingerOrientation");
  EXPECT_EQ(to_string(Symmetry::kSymMST), "SymMST");
  EXPECT_EQ(to_string(ValueType::kSkewedness), "skewedness");
  EXPECT_EQ(to_string(StaticMode::kPointTo), "pointTo");
  EXPECT_EQ(to_string(NodeKind::kSymmetrical), "symmetrical");
  // An arm is named as its scope.
  for (const Arm a : {Arm::kRight, Arm::kLeft}) EXPECT_TRUE(from_string<Scope>(to_string(a)).has_value());
  EXPECT_EQ(from_string<Scope>(to_string(Arm::kLeft)), Scope::kLeftArm);
}

}  // namespace
}  // namespace coverbal::spec

// A parametervaluechange read as coverbal performs it (bml/change.h).
#include "bml/change.h"

#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "bml/reader.h"

namespace coverbal::bml {
namespace {

Block read_block(const char* body) {
  const std::string text = std::string(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0"
    xmlns:bmla="http://www.asap-project.org/bmla" id="b"><speech id="s"><text>Hi there.</text></speech>)") +
                           body + "</bml>";
  ReadResult r = read(text, "c.xml", builtin::vocabulary());
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : spec::to_string(r.diagnostics.front()));
  return r.block;
}

TEST(ParameterChange, ALinearChangeGoesFromItsInitialToItsTargetValueAndStays) {
  const Block b = read_block(R"(<bmla:parametervaluechange id="p" target="s" paramId="volume">
    <bmla:trajectory type="linear" initialValue="20" targetValue="60"/></bmla:parametervaluechange>)");
  std::vector<ScheduleWarning> w;
  std::optional<ParameterChange> c = parameter_change(b, 1, w);
  ASSERT_TRUE(c);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(c->block, "b");
  EXPECT_EQ(c->speech, "s");
  EXPECT_EQ(c->parameter, ParameterChange::Parameter::kVolume);
  c->start = 1.0;
  c->end = 3.0;
  EXPECT_FALSE(c->value(0.5));
  EXPECT_DOUBLE_EQ(*c->value(1.0), 20.0);
  EXPECT_DOUBLE_EQ(*c->value(2.0), 40.0);
  EXPECT_DOUBLE_EQ(*c->value(9.0), 60.0);
  EXPECT_DOUBLE_EQ(c->mean(), 40.0);
}

TEST(ParameterChange, AnInstantRateChangeOfAnotherBlocksSpeech) {
  const Block b = read_block(R"(<bmla:parametervaluechange id="p" target="other:speech1" paramId="rate">
    <bmla:trajectory type="instant" targetValue="220"/></bmla:parametervaluechange>)");
  std::vector<ScheduleWarning> w;
  const std::optional<ParameterChange> c = parameter_change(b, 1, w);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->block, "other");
  EXPECT_EQ(c->speech, "speech1");
  EXPECT_EQ(c->parameter, ParameterChange::Parameter::kRate);
  EXPECT_DOUBLE_EQ(*c->value(0.0), 220.0);  // the target value from the start
  EXPECT_DOUBLE_EQ(c->mean(), 220.0);
}

TEST(ParameterChange, WhatCoverbalDoesNotChangeIsAWarningAtItsPlace) {
  const Block b = read_block(R"(<bmla:parametervaluechange id="p1" target="s" paramId="pitch">
    <bmla:trajectory targetValue="1"/></bmla:parametervaluechange>
    <bmla:parametervaluechange id="p2" target="nope" paramId="volume"><bmla:trajectory targetValue="1"/>
    </bmla:parametervaluechange>
    <bmla:parametervaluechange id="p3" target="s" paramId="volume"/>)");
  for (std::size_t i = 1; i <= 3; ++i) {
    std::vector<ScheduleWarning> w;
    EXPECT_FALSE(parameter_change(b, i, w)) << i;
    ASSERT_EQ(w.size(), 1u) << i;
    EXPECT_EQ(w[0].type, WarningType::kCannotCreateBehavior);
    EXPECT_GT(w[0].where.line, 0) << i;
  }
}

}  // namespace
}  // namespace coverbal::bml

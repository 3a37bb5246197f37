// The BML gestuary (data/bml/gestuary.xml): every lexeme in every mode instantiated and validated on the
// builtin model, some performed by an engine; parameters, diagnostics and a malformed gestuary.
#include "bml/gestuary.h"

#include <coverbal/engine.h>
#include <coverbal/error.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bml/reader.h"
#include "production/model_parts.h"
#include "production/validation.h"

namespace coverbal::bml {
namespace {

using ::testing::HasSubstr;

const Model::Parts& model() { return Model::builtin()->parts(); }

const Gestuary& gestuary() {
  static const Gestuary g = Gestuary::builtin(model().vocabulary);
  return g;
}

// The first behaviour of a block holding `body`.
Behavior behavior(const std::string& body) {
  const std::string text =
      "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"bml1\">\n" + body + "\n</bml>";
  const ReadResult r = read(text, "b.xml", model().vocabulary);
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : spec::to_string(r.diagnostics.front()));
  EXPECT_FALSE(r.block.behaviors.empty());
  return r.block.behaviors.empty() ? Behavior{} : r.block.behaviors.front();
}

// A BML utterance of the one gesture, timed 0.5 .. 1.5 s.
spec::Utterance utterance(spec::Gesture g) {
  spec::Utterance u;
  u.file = "b.xml";
  u.kind = spec::DocumentKind::kBml;
  g.timing = spec::Timing{0.5, 1.5, {}};
  u.gestures.push_back(std::move(g));
  return u;
}

std::string errors(const std::vector<spec::Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (d.severity == spec::Severity::kError) out += spec::to_string(d) + "\n";
  }
  return out;
}

TEST(Gestuary, HoldsTheLexemesTheBriefAsksFor) {
  for (const char* name : {"BEAT", "POINT", "CONTRAST", "OFFER", "STOP", "CUP", "WAVE", "ENUMERATE"}) {
    EXPECT_NE(gestuary().find(LexemeKind::kGesture, name), nullptr) << name;
  }
  for (const char* name : {"NOD", "SHAKE"})
    EXPECT_NE(gestuary().find(LexemeKind::kHead, name), nullptr) << name;
  for (const char* name : {"RAISE_BROWS", "RAISE_LEFT_BROW", "RAISE_RIGHT_BROW", "SMILE", "FROWN"}) {
    EXPECT_NE(gestuary().find(LexemeKind::kFace, name), nullptr) << name;
  }
}

TEST(Gestuary, EveryLexemeInEveryModeIsValidOnTheBuiltinModel) {
  for (const Lexeme& l : gestuary().lexemes()) {
    std::vector<std::string> variants;
    if (l.kind == LexemeKind::kGesture) {
      for (const char* mode : {"", "RIGHT_HAND", "LEFT_HAND", "BOTH_HANDS"}) {
        variants.push_back(std::string(" mode=\"") + mode + "\"");
      }
      variants.front() = "";
    } else if (l.kind == LexemeKind::kHead) {
      variants = {"", " repetition=\"3\" amount=\"0.5\"", " amount=\"0\""};
    } else {
      variants = {"", " amount=\"0.4\""};
    }
    for (const std::string& v : variants) {
      SCOPED_TRACE(l.name + v);
      const Behavior b =
          behavior("<" + std::string(to_string(l.kind)) + " id=\"x1\" lexeme=\"" + l.name + "\"" + v + "/>");
      const Instance in = gestuary().instantiate(b);
      ASSERT_TRUE(in.ok());
      EXPECT_TRUE(in.diagnostics.empty());
      EXPECT_EQ(in.gesture->id, "x1");
      EXPECT_EQ(in.gesture->behavior_id, "x1");
      EXPECT_EQ(in.gesture->form, spec::GestureForm::kBml);
      EXPECT_FALSE(in.gesture->affiliate || in.gesture->timing);
      const production::Validation val = production::validate(utterance(*in.gesture), model(), {});
      EXPECT_TRUE(val.ok()) << errors(val.diagnostics);
      EXPECT_EQ(errors(val.diagnostics), "");
      if (val.ok()) {
        EXPECT_NE(val.utterance->by_gesture.front(), nullptr);
      }
    }
  }
}

TEST(Gestuary, ModesChooseTheArms) {
  const auto arms = [](const std::string& body) {
    const Instance in = gestuary().instantiate(behavior(body));
    EXPECT_TRUE(in.ok());
    const production::Validation v = production::validate(utterance(*in.gesture), model(), {});
    EXPECT_TRUE(v.ok()) << errors(v.diagnostics);
    const auto* g = v.utterance->by_gesture.front();
    return std::pair(g->uses(murml::Part::kLeftArm), g->uses(murml::Part::kRightArm));
  };
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="BEAT"/>)"), std::pair(false, true));
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="BEAT" mode="LEFT_HAND"/>)"), std::pair(true, false));
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="BEAT" mode="BOTH_HANDS"/>)"), std::pair(true, true));
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="CONTRAST"/>)"), std::pair(true, true));
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="CONTRAST" mode="RIGHT_HAND"/>)"), std::pair(false, true));
  EXPECT_EQ(arms(R"(<gesture id="g1" lexeme="CONTRAST" mode="LEFT_HAND"/>)"), std::pair(true, false));
}

TEST(Gestuary, TheLeftHandIsTheRightHandsMirrorImage) {
  const auto wrist = [](const std::string& mode, murml::Part part) {
    const Instance in =
        gestuary().instantiate(behavior("<gesture id=\"g1\" lexeme=\"OFFER\" mode=\"" + mode + "\"/>"));
    const production::Validation v = production::validate(utterance(*in.gesture), model(), {});
    EXPECT_TRUE(v.ok()) << errors(v.diagnostics);
    for (const auto& c : v.utterance->by_gesture.front()->constraints) {
      if (c.part == part && !c.locations.empty()) return c.locations.back().end;
    }
    ADD_FAILURE() << "no location";
    return body::Vec3(body::Vec3::Zero());
  };
  const body::Vec3 right = wrist("RIGHT_HAND", murml::Part::kRightArm);
  const body::Vec3 left = wrist("LEFT_HAND", murml::Part::kLeftArm);
  EXPECT_LT(right.x(), 0.0f);  // x to the agent's left
  EXPECT_NEAR(left.x(), -right.x(), 1e-4);
  EXPECT_NEAR(left.y(), right.y(), 1e-4);
  EXPECT_NEAR(left.z(), right.z(), 1e-4);
  spec::Constraint c;
  c.kind = spec::NodeKind::kStatic;
  c.slot = spec::Slot::kPalmOrientation;
  c.value = "DirLU";
  EXPECT_EQ(mirrored(c).value, "DirRU");
  c.slot = spec::Slot::kHandLocation;
  c.value = "LocChest LocCenterRRight LocNorm";
  EXPECT_EQ(mirrored(c).value, "LocChest LocCenterLLeft LocNorm");
  c.value = "10 20 30";
  EXPECT_EQ(mirrored(c).value, "-10 20 30");
}

TEST(Gestuary, HeadRepetitionRepeatsTheStrokeAndAmountScalesIt) {
  const Instance one = gestuary().instantiate(behavior(R"(<head id="h1" lexeme="NOD"/>)"));
  const Instance two = gestuary().instantiate(behavior(R"(<head id="h1" lexeme="NOD" repetition="2"/>)"));
  const Instance none = gestuary().instantiate(behavior(R"(<head id="h1" lexeme="NOD" amount="0"/>)"));
  ASSERT_TRUE(one.ok() && two.ok() && none.ok());
  const auto& e1 = one.gesture->constraints->elements;
  const auto& e2 = two.gesture->constraints->elements;
  EXPECT_EQ(e2.size(), 2 * e1.size());
  EXPECT_EQ(e1[0].values[1].name, "0 -0.364 1");  // amount 1: the template as written (20 degrees)
  for (const auto& e : none.gesture->constraints->elements) {
    for (const auto& v : e.values) EXPECT_EQ(v.name, "0 0 1");
  }
  const Instance face =
      gestuary().instantiate(behavior(R"(<faceLexeme id="f1" lexeme="SMILE" amount="0.5"/>)"));
  ASSERT_TRUE(face.ok());
  EXPECT_DOUBLE_EQ(face.gesture->constraints->keyframing->phases[0].frames[1].posture[0].values[0], 0.5);
}

TEST(Gestuary, ValuesOutOfRangeAreWarningsAndClamped) {
  const Instance in =
      gestuary().instantiate(behavior("<head id=\"h1\" lexeme=\"NOD\"\n  repetition=\"20\" amount=\"3\"/>"));
  ASSERT_TRUE(in.ok());
  ASSERT_EQ(in.diagnostics.size(), 2u);
  EXPECT_EQ(spec::to_string(in.diagnostics[0]),
            "b.xml:3:15: warning: <head> repetition 20 is outside 1..10: 10 is used");
  EXPECT_EQ(spec::to_string(in.diagnostics[1]),
            "b.xml:3:27: warning: <head> amount 3 is outside 0..1: 1 is used");
  EXPECT_EQ(in.gesture->constraints->elements.size(), 20u);
  spec::SourceLocation where{"b.xml", 2, 1};
  Behavior b;
  b.kind = BehaviorKind::kGesture;
  b.id = "g1";
  b.attributes = {{"lexeme", "BEAT", where}, {"mode", "BOTH", {"b.xml", 2, 30}}};
  const Instance m = gestuary().instantiate(b);
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.diagnostics.size(), 1u);
  EXPECT_THAT(spec::to_string(m.diagnostics[0]),
              HasSubstr("b.xml:2:30: warning: unknown <gesture> mode 'BOTH'"));
}

TEST(Gestuary, AnUnknownLexemeIsAWarningAtItsValueListingTheKnownOnes) {
  const Instance in = gestuary().instantiate(behavior("<gesture id=\"g1\"\n   lexeme=\"BAET\"/>"));
  EXPECT_FALSE(in.ok());
  ASSERT_EQ(in.diagnostics.size(), 1u);
  const spec::Diagnostic& d = in.diagnostics[0];
  EXPECT_EQ(d.severity, spec::Severity::kWarning);
  EXPECT_EQ(d.where.line, 3);
  EXPECT_EQ(d.where.column, 12);
  EXPECT_THAT(d.message, HasSubstr("unknown <gesture> lexeme 'BAET'; did you mean BEAT?"));
  EXPECT_THAT(d.message, HasSubstr("BEAT, POINT, CONTRAST"));
  // A head lexeme is not a gesture one.
  EXPECT_FALSE(gestuary().instantiate(behavior(R"(<gesture id="g1" lexeme="NOD"/>)")).ok());
}

TEST(Gestuary, AMalformedGestuaryIsAnErrorWithItsLocation) {
  const auto message = [](std::string_view text) {
    try {
      Gestuary::from_xml(text, "g.xml", model().vocabulary);
    } catch (const coverbal::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("<gestures>\n  <gesture id=\"A\" scope=\"hand\">\n<constraints>\n</gestures>"),
              HasSubstr("g.xml:"));
  EXPECT_THAT(
      message("<gestures>\n  <gesture id=\"A\" scope=\"body\"><constraints><static slot=\"HandShape\" "
              "value=\"BSflat\"/></constraints></gesture></gestures>"),
      HasSubstr("g.xml:2:3: error: gestuary lexeme 'A' needs scope hand, head or face"));
  EXPECT_THAT(
      message("<gestures>\n<gesture id=\"A\" scope=\"hand\"><constraints><static slot=\"HandShape\" "
              "value=\"BSflat\"/></constraints></gesture>\n<gesture id=\"A\" scope=\"hand\"><constraints>"
              "<static slot=\"HandShape\" value=\"BSflat\"/></constraints></gesture></gestures>"),
      HasSubstr("g.xml:3:1: error: lexeme 'A' is defined twice"));
  EXPECT_THAT(message("<gestures>\n<gesture id=\"N\" scope=\"head\"><constraints><dynamic slot=\"Neck\">"
                      "<dynamicElement><value type=\"end\" name=\"DirAD\"/></dynamicElement></dynamic>"
                      "</constraints></gesture></gestures>"),
              HasSubstr("g.xml:2:"));
  EXPECT_THAT(message("<definition/>"), HasSubstr("g.xml:1:1: error:"));
}

TEST(Gestuary, TheDocsListTheShippedLexemes) {
  // COVERBAL_PRINT_LEXEMES=1 prints the table to paste into docs/bml.md.
  if (std::getenv("COVERBAL_PRINT_LEXEMES") != nullptr) std::fputs(gestuary().markdown().c_str(), stdout);
  std::ifstream in(std::filesystem::path(COVERBAL_SOURCE_DIR) / "docs" / "bml.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- lexemes:begin -->\n", end = "<!-- lexemes:end -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), gestuary().markdown())
      << "docs/bml.md is out of date: replace its lexeme table with bml::Gestuary::markdown()";
}

// Performing: the engine on the simulated clock until idle.
struct Performance {
  std::vector<Event> events;
  std::vector<std::vector<JointRotation>> frames;  // every 10 ms
  std::vector<std::string> joint_names;
};

Performance perform(const std::string& body) {
  const Instance in = gestuary().instantiate(behavior(body));
  EXPECT_TRUE(in.ok());
  Engine engine(Model::builtin(), {.clock = Clock::kSimulated});
  const SubmitResult s = engine.submit(utterance(*in.gesture));
  EXPECT_TRUE(s.ok()) << errors(s.diagnostics);
  Performance p;
  p.joint_names.assign(engine.joint_names().begin(), engine.joint_names().end());
  for (int i = 0; i < 1000 && (i < 10 || !engine.idle()); ++i) {
    engine.advance(0.01);
    for (auto& e : engine.poll_events()) p.events.push_back(std::move(e));
    p.frames.emplace_back(engine.joint_rotations().begin(), engine.joint_rotations().end());
  }
  EXPECT_TRUE(engine.idle());
  if (std::getenv("GESTUARY_TRACE") != nullptr) {
    for (const auto& e : p.events) {
      std::fprintf(stderr, "%.2f kind %d %s %s %s\n", e.time, static_cast<int>(e.kind), e.gesture.c_str(),
                   e.arm.c_str(), e.text.c_str());
    }
    std::fprintf(stderr, "%zu frames\n", p.frames.size());
  }
  return p;
}

int joint(const Performance& p, std::string_view name) {
  for (std::size_t i = 0; i < p.joint_names.size(); ++i) {
    if (p.joint_names[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

// The joint's angle from its first frame's rotation, frame by frame (radians).
std::vector<double> angles(const Performance& p, std::string_view name) {
  const int j = joint(p, name);
  const JointRotation r0 = p.frames.front()[static_cast<std::size_t>(j)];
  std::vector<double> out;
  for (const auto& f : p.frames) {
    const JointRotation& r = f[static_cast<std::size_t>(j)];
    const double dot = std::abs(r0.w * r.w + r0.x * r.x + r0.y * r.y + r0.z * r.z);
    out.push_back(2.0 * std::acos(std::min(1.0, dot)));
  }
  return out;
}

double largest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// Local maxima above half the largest value, with a dip below it between them.
int maxima(const std::vector<double>& v) {
  const double half = 0.5 * largest(v);
  int count = 0;
  bool above = false;
  for (double x : v) {
    if (!above && x > half) {
      ++count;
      above = true;
    } else if (above && x < half) {
      above = false;
    }
  }
  return count;
}

bool no_errors(const Performance& p) {
  for (const auto& e : p.events) {
    if (e.kind == Event::Kind::kError) {
      ADD_FAILURE() << e.text;
      return false;
    }
  }
  return true;
}

TEST(GestuaryPerformed, ABeatHasItsPhasesAndNoError) {
  const Performance p = perform(R"(<gesture id="g1" lexeme="BEAT"/>)");
  EXPECT_TRUE(no_errors(p));
  int starts = 0;
  for (const auto& e : p.events) starts += (e.kind == Event::Kind::kPhaseStart && e.gesture == "g1") ? 1 : 0;
  EXPECT_GE(starts, 3);  // preparation, stroke, retraction at least
}

TEST(GestuaryPerformed, ALeftHandBeatMovesTheLeftArmNotTheRight) {
  const Performance p = perform(R"(<gesture id="g1" lexeme="BEAT" mode="LEFT_HAND"/>)");
  EXPECT_TRUE(no_errors(p));
  EXPECT_GT(largest(angles(p, "l_shoulder")), 0.2);
  EXPECT_LT(largest(angles(p, "r_shoulder")), 0.02);
}

TEST(GestuaryPerformed, ANodWithRepetitionTwoMovesTheHeadTwice) {
  const Performance twice = perform(R"(<head id="h1" lexeme="NOD" repetition="2"/>)");
  EXPECT_TRUE(no_errors(twice));
  const auto head = angles(twice, "skullbase");
  EXPECT_GT(largest(head), 0.05);
  EXPECT_EQ(maxima(head), 2);
  const Performance once = perform(R"(<head id="h1" lexeme="NOD"/>)");
  EXPECT_EQ(maxima(angles(once, "skullbase")), 1);
  const Performance still = perform(R"(<head id="h1" lexeme="NOD" amount="0"/>)");
  EXPECT_LT(largest(angles(still, "skullbase")), 0.2 * largest(angles(once, "skullbase")));
}

}  // namespace
}  // namespace coverbal::bml

// The BML reader's rules, each with input that follows it and input that breaks it, and the exact
// diagnostics (FILE:LINE:COLUMN; the column of an attribute's value where the value is wrong).
#include "bml/reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_util.h"

namespace coverbal::bml {
namespace {

using test::block;
using test::messages;
using test::messages_of;
using test::read_bml;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(BmlReader, ReadsTheBlockAndItsBmlaAttributes) {
  const auto r =
      read_bml(block("",
                     "id=\"bml2\" characterId=\"max\" composition=\"APPEND\" bmla:chunkAfter=\"bml1\" "
                     "bmla:appendAfter=\"a, b c\" bmla:onStart=\"x\" bmla:interrupt=\"y z\" "
                     "bmla:preplan=\"true\""));
  EXPECT_THAT(messages(r), IsEmpty());
  EXPECT_EQ(r.block.id, "bml2");
  EXPECT_EQ(r.block.character, "max");
  EXPECT_EQ(r.block.composition, Composition::kAppend);
  EXPECT_EQ(r.block.chunk_after, "bml1");
  EXPECT_EQ(r.block.append_after, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r.block.on_start, (std::vector<std::string>{"x"}));
  EXPECT_EQ(r.block.interrupt, (std::vector<std::string>{"y", "z"}));
  EXPECT_TRUE(r.block.preplan);
  EXPECT_EQ(r.block.file, "t.xml");
  EXPECT_EQ(r.block.where.line, 1);
  EXPECT_EQ(read_bml(block("")).block.composition, Composition::kMerge);
  EXPECT_EQ(read_bml(block("", "id=\"b\" composition=\"REPLACE\"")).block.composition, Composition::kReplace);
  EXPECT_FALSE(read_bml(block("", "id=\"b\" bmla:preplan=\"false\"")).block.preplan);
}

TEST(BmlReader, ABlockNeedsAnId) {
  const auto r =
      read("<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\"/>", "t.xml", builtin::vocabulary());
  EXPECT_THAT(messages(r), ElementsAre("t.xml:1:1: error: block has no id"));
  EXPECT_FALSE(r.ok());
}

TEST(BmlReader, CompositionIsWrittenAsTheStandardDoes) {
  const auto r = read_bml(block("", "id=\"b\" composition=\"merge\""));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:1:122: error: unknown composition 'merge': expected MERGE, APPEND or REPLACE; "
                  "did you mean MERGE?"));
}

TEST(BmlReader, TheDraftsAppendAfterCompositionIsReadAsBmlaAppendAfter) {
  const auto r = read_bml(block("", "id=\"b\" composition=\"APPEND-AFTER(bml1, bml2)\""));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:1:122: warning: composition 'APPEND-AFTER(bml1, bml2)' is the BML "
                          "drafts' form: read as bmla:appendAfter=\"bml1 bml2\""));
  EXPECT_EQ(r.block.composition, Composition::kMerge);
  EXPECT_EQ(r.block.append_after, (std::vector<std::string>{"bml1", "bml2"}));
  EXPECT_FALSE(read_bml(block("", "id=\"b\" composition=\"APPEND-AFTER(bml1\"")).ok());
}

TEST(BmlReader, PreplanIsTrueOrFalse) {
  const auto r = read_bml(block("", "id=\"b\" bmla:preplan=\"yes\""));
  EXPECT_THAT(messages(r), ElementsAre("t.xml:1:123: error: bmla:preplan is 'yes': expected true or false"));
}

TEST(BmlReader, UnknownBlockAttributesAreWarnings) {
  const auto r = read_bml(block("", "id=\"b\" compositon=\"MERGE\" bmla:chunkAftr=\"a\""));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:1:109: warning: unknown attribute compositon on <bml> is ignored; did you mean "
                  "composition?",
                  "t.xml:1:128: warning: unknown BMLA attribute bmla:chunkAftr on <bml> is ignored; did "
                  "you mean chunkAfter?"));
  EXPECT_TRUE(r.ok());
}

TEST(BmlReader, AMissingNamespaceIsAWarning) {
  const auto r = read_bml("<bml id=\"b\">\n<head id=\"h\" lexeme=\"NOD\"/></bml>");
  EXPECT_THAT(messages(r), ElementsAre("t.xml:1:1: warning: <bml> has no namespace: read as BML 1.0 "
                                       "(xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\")"));
  ASSERT_EQ(r.block.behaviors.size(), 1u);
  EXPECT_EQ(r.block.behaviors[0].kind, BehaviorKind::kHead);
}

TEST(BmlReader, TheRootMustBeBml) {
  EXPECT_THAT(messages(read_bml("<utterance/>")),
              ElementsAre("t.xml:1:1: error: expected a <bml> block, found <utterance>"));
  EXPECT_THAT(messages(read_bml("<bml id=\"b\"")), ElementsAre(::testing::StartsWith("t.xml:1:")));
  EXPECT_FALSE(read_bml("").ok());
}

TEST(BmlReader, ReadsEveryCoreBehaviour) {
  const auto r = read_bml(block(R"(<speech id="s"><text>Hi</text></speech>
<gesture id="g" lexeme="BEAT" mode="BOTH_HANDS"/>
<pointing id="p" target="listener" mode="RIGHT_HAND"/>
<head id="h" lexeme="NOD" repetition="2" amount="0.5"/>
<headDirectionShift id="hd" target="listener"/>
<gaze id="z" target="listener" influence="WAIST" offsetAngle="10" offsetDirection="UPLEFT"/>
<gazeShift id="zs" target="listener" influence="EYES"/>
<faceLexeme id="f" lexeme="SMILE" amount="1"/>
<faceFacs id="ff" au="12" side="LEFT"/>
<faceShift id="fs" lexeme="FROWN"/>
<posture id="po"><stance type="STANDING"/><pose part="ARMS" lexeme="ARMS_CROSSED"/></posture>
<postureShift id="ps"><stance type="SITTING"/></postureShift>
<locomotion id="l" target="door" manner="WALK"/>
<wait id="w" start="1" end="2"/>
<bmla:activate id="a" target="bml2"/>
<bmla:interrupt id="i" target="bml2" include="s g"/>)"));
  EXPECT_THAT(messages(r), IsEmpty());
  std::vector<BehaviorKind> kinds;
  for (const auto& b : r.block.behaviors) kinds.push_back(b.kind);
  using K = BehaviorKind;
  EXPECT_EQ(kinds,
            (std::vector<K>{K::kSpeech, K::kGesture, K::kPointing, K::kHead, K::kHeadDirectionShift, K::kGaze,
                            K::kGazeShift, K::kFaceLexeme, K::kFaceFacs, K::kFaceShift, K::kPosture,
                            K::kPostureShift, K::kLocomotion, K::kWait, K::kActivate, K::kInterrupt}));
  const Behavior& gaze = r.block.behaviors[5];
  EXPECT_EQ(gaze.id, "z");
  ASSERT_NE(gaze.attribute("influence"), nullptr);
  EXPECT_EQ(gaze.attribute("influence")->value, "WAIST");
  EXPECT_EQ(gaze.attribute("influence")->where.line, 7);
  EXPECT_EQ(gaze.attribute("influence")->where.column, 43);
  EXPECT_EQ(gaze.where.line, 7);
  EXPECT_EQ(gaze.where.column, 1);
  EXPECT_EQ(r.block.behaviors[10].attribute("stance.type")->value, "STANDING");
  EXPECT_EQ(r.block.behaviors[10].attribute("pose.lexeme")->value, "ARMS_CROSSED");
  EXPECT_EQ(r.block.behaviors[11].attribute("stance.type")->value, "SITTING");
  EXPECT_EQ(r.block.behaviors[15].attribute("include")->value, "s g");
}

TEST(BmlReader, ReadsTimingAttributes) {
  const auto r = read_bml(block(R"(<gesture id="g1" lexeme="BEAT" start="2" ready="-1" stroke="1.5"/>
<gesture id="g2" lexeme="BEAT" start="g1:end+0.5" stroke="g1:stroke - 1" end="bml2:x:start"/>
<gesture id="g3" lexeme="BEAT" relax="bml1:g1:relax+2" strokeEnd="g2:end"/>)"));
  EXPECT_THAT(messages(r), IsEmpty());
  const auto& g1 = r.block.behaviors[0].timing;
  ASSERT_EQ(g1.size(), 3u);
  EXPECT_EQ(g1[0].sync, "start");
  EXPECT_TRUE(g1[0].ref.is_time());
  EXPECT_EQ(g1[0].ref.offset, 2.0);
  EXPECT_EQ(g1[1].ref.offset, -1.0);
  EXPECT_EQ(g1[2].sync, "stroke");
  EXPECT_EQ(g1[2].ref.offset, 1.5);
  const auto& g2 = r.block.behaviors[1].timing;
  ASSERT_EQ(g2.size(), 3u);
  EXPECT_EQ(g2[0].ref.behavior, "g1");
  EXPECT_EQ(g2[0].ref.sync, "end");
  EXPECT_EQ(g2[0].ref.offset, 0.5);
  EXPECT_TRUE(g2[0].ref.block.empty());
  EXPECT_EQ(g2[0].ref.where.line, 3);
  EXPECT_EQ(g2[0].ref.where.column, 39);
  EXPECT_EQ(g2[1].ref.sync, "stroke");
  EXPECT_EQ(g2[1].ref.offset, -1.0);
  EXPECT_EQ(g2[2].ref.block, "bml2");
  EXPECT_EQ(g2[2].ref.behavior, "x");
  EXPECT_EQ(g2[2].ref.offset, 0.0);
  const auto& g3 = r.block.behaviors[2].timing;
  EXPECT_EQ(g3[0].ref.block, "bml1");
  EXPECT_EQ(g3[0].ref.offset, 2.0);
}

TEST(BmlReader, AMalformedTimeIsAnErrorAtItsValue) {
  const auto r = read_bml(block(R"(<gesture id="g1" lexeme="BEAT" start="g1:"/>
<gesture id="g2" lexeme="BEAT" end="soon"/>
<gesture id="g3" lexeme="BEAT" stroke="a:b:c:d"/>
<gesture id="g4" lexeme="BEAT" stroke="g1:end+x"/>)"));
  const std::string expected =
      ": expected seconds (\"2\", \"-1.5\") or [block:]behaviour:sync with an optional offset "
      "(\"g1:end+0.5\")";
  EXPECT_THAT(
      messages(r),
      ElementsAre(
          "t.xml:2:39: error: malformed time 'g1:' in start of <gesture id=\"g1\">" + expected,
          "t.xml:3:37: error: malformed time 'soon' in end of <gesture id=\"g2\">" + expected,
          "t.xml:4:40: error: malformed time 'a:b:c:d' in stroke of <gesture id=\"g3\">" + expected,
          "t.xml:5:40: error: malformed time 'g1:end+x' in stroke of <gesture id=\"g4\">" + expected));
}

TEST(BmlReader, ATimingAttributeMustNameASyncPointOfItsKind) {
  const auto r = read_bml(block(R"(<gaze id="z" target="listener" stroke="1" ready="0.5"/>
<faceLexeme id="f" lexeme="SMILE" attackPeak="1" ready="2"/>)"));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:2:32: error: <gaze id=\"z\"> has no sync point stroke (its sync "
                          "points: start, ready, relax, end)",
                          "t.xml:3:50: error: <faceLexeme id=\"f\"> has no sync point ready (its "
                          "sync points: start, attackPeak, relax, end)"));
  EXPECT_EQ(r.block.behaviors[0].timing.size(), 1u);
  EXPECT_EQ(r.block.behaviors[1].timing.size(), 1u);
}

TEST(BmlReader, ValidatesAttributesByTheKindsTable) {
  const auto r = read_bml(block(R"(<gesture id="g" lexeme="BEAT" mode="LEFT_HANDS"/>
<gaze id="z" target="listener" influence="TORSO"/>
<head id="h" lexeme="NOD" repetition="1.5" amount="much"/>
<faceFacs id="f" au="x"/>)"));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:2:37: error: unknown mode 'LEFT_HANDS' on <gesture id=\"g\">: expected "
                  "LEFT_HAND, RIGHT_HAND or BOTH_HANDS; did you mean LEFT_HAND?",
                  "t.xml:3:43: error: unknown influence 'TORSO' on <gaze id=\"z\">: expected EYES, HEAD, "
                  "NECK, SHOULDER, WAIST or WHOLE",
                  "t.xml:4:39: error: repetition of <head id=\"h\">: expected a whole number, found '1.5'",
                  "t.xml:4:52: error: amount of <head id=\"h\">: expected a number, found 'much'",
                  "t.xml:5:22: error: au of <faceFacs id=\"f\">: expected a whole number, found 'x'"));
}

TEST(BmlReader, LexemesAreKeptNotValidated) {
  const auto r = read_bml(block(R"(<head id="h" lexeme="WIGGLE"/>)"));
  EXPECT_THAT(messages(r), IsEmpty());
  EXPECT_EQ(r.block.behaviors[0].attribute("lexeme")->value, "WIGGLE");
}

TEST(BmlReader, RequiredAttributesAreErrors) {
  const auto r = read_bml(block(R"(<gaze id="z"/>
<bmla:activate id="a"/>)"));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:2:1: error: <gaze id=\"z\"> needs the attribute target (what is "
                          "looked at: a name of the scene's targets)",
                          "t.xml:3:1: error: <activate id=\"a\"> needs the attribute target (the "
                          "preplanned block to start)"));
}

TEST(BmlReader, UnknownAttributesAreWarnings) {
  const auto r = read_bml(block(R"(<head id="h" lexeme="NOD" repetitions="2"/>)"));
  EXPECT_THAT(messages(r), ElementsAre("t.xml:2:27: warning: unknown attribute repetitions on <head> is "
                                       "ignored; did you mean repetition?"));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.block.behaviors[0].attribute("repetitions"), nullptr);
}

TEST(BmlReader, ChildElementsAttributesAreNamedByTheChild) {
  const auto r = read_bml(block(R"(<postureShift id="p" start="5"><stance type="FLYING"/>
<stanse type="SITTING"/></postureShift>)"));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:2:46: error: unknown type 'FLYING' on <postureShift id=\"p\">: "
                          "expected STANDING, SITTING, CROUCHING or LYING; did you mean LYING?",
                          "t.xml:3:1: warning: unknown element <stanse> in <postureShift id=\"p\"> "
                          "is ignored; did you mean stance?"));
}

TEST(BmlReader, ReadsParameterValueChangeWithItsTrajectory) {
  const auto r = read_bml(block(
      R"(<bmla:parametervaluechange id="pvc1" target="bml1:speech1" paramId="volume" start="bml1:speech1:start">
<bmla:trajectory type="linear" initialValue="0" targetValue="100"/>
</bmla:parametervaluechange>)",
      "id=\"bml2\""));
  EXPECT_THAT(messages(r), IsEmpty());
  const Behavior& b = r.block.behaviors.at(0);
  EXPECT_EQ(b.kind, BehaviorKind::kParameterValueChange);
  EXPECT_EQ(b.attribute("paramId")->value, "volume");
  EXPECT_EQ(b.attribute("trajectory.type")->value, "linear");
  EXPECT_EQ(b.attribute("trajectory.targetValue")->value, "100");
  EXPECT_EQ(b.timing.at(0).ref.block, "bml1");
}

TEST(BmlReader, OtherNamespacesAreExtensions) {
  const auto r = read_bml(
      R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" xmlns:x="http://example.org/x">
<head id="nod1" start="1" lexeme="NOD"/>
<x:wave class="Big" id="t1" start="0" end="nod1:start">
  <x:parameter name="joints" value="skullbase vc4"/>
</x:wave>
</bml>)");
  EXPECT_THAT(messages(r), ElementsAre("t.xml:3:1: note: <x:wave> (namespace 'http://example.org/x') is not "
                                       "core BML: kept as an extension behaviour with start and end"));
  const Behavior& t = r.block.behaviors.at(1);
  EXPECT_EQ(t.kind, BehaviorKind::kExtension);
  EXPECT_EQ(t.element, "x:wave");
  EXPECT_EQ(t.id, "t1");
  EXPECT_EQ(t.attribute("class")->value, "Big");
  ASSERT_EQ(t.timing.size(), 2u);
  EXPECT_EQ(t.timing[1].ref.behavior, "nod1");
}

TEST(BmlReader, ABmltTransitionIsReadWithItsJoints) {
  const auto r = read_bml(
      R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" xmlns:bmlt="http://hmi.ewi.utwente.nl/bmlt">
<head id="nod1" start="1" lexeme="NOD"/>
<bmlt:transition class="SlerpTransition" id="t1" start="0" end="nod1:start">
  <bmlt:parameter name="joints" value="skullbase vc4"/>
</bmlt:transition>
</bml>)");
  EXPECT_TRUE(messages(r).empty());
  const Behavior& t = r.block.behaviors.at(1);
  EXPECT_EQ(t.kind, BehaviorKind::kTransition);
  EXPECT_EQ(t.attribute("class")->value, "SlerpTransition");
  EXPECT_EQ(t.attribute("parameter.name")->value, "joints");
  EXPECT_EQ(t.attribute("parameter.value")->value, "skullbase vc4");
}

TEST(BmlReader, AnUnknownBmlElementIsAnError) {
  const auto r = read_bml(block(R"(<gestur id="g" lexeme="BEAT"/>)"));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:2:1: error: unknown BML behaviour <gestur>; did you mean gesture?"));
  EXPECT_TRUE(r.block.behaviors.empty());
}

TEST(BmlReader, ReadsSpeechWordsAndSyncs) {
  const auto r = read_bml(block(R"(<speech id="speech1" start="0.5">
  <text>Hello, <sync id="s1"/>world!  <sync id="s2"/></text>
  <description priority="1" type="application/ssml+xml"><speak>Hello</speak></description>
</speech>)"));
  EXPECT_THAT(messages(r), ElementsAre("t.xml:4:3: note: the <description> alternative of <speech "
                                       "id=\"speech1\"> is ignored: coverbal speaks its <text>"));
  const Behavior& s = r.block.behaviors.at(0);
  ASSERT_EQ(s.text.size(), 4u);
  EXPECT_EQ(s.text[0].kind, TextItem::Kind::kWord);
  EXPECT_EQ(s.text[0].text, "Hello,");
  EXPECT_EQ(s.text[0].where.line, 3);
  EXPECT_EQ(s.text[0].where.column, 9);
  EXPECT_EQ(s.text[1].kind, TextItem::Kind::kSync);
  EXPECT_EQ(s.text[1].text, "s1");
  EXPECT_EQ(s.text[2].text, "world!");
  EXPECT_EQ(s.text[2].where.column, 31);
  EXPECT_EQ(s.sync_points(), (std::vector<std::string>{"start", "s1", "s2", "end"}));
}

TEST(BmlReader, SpeechMistakes) {
  const auto r = read_bml(block(R"(<speech id="a"><text>One <sync id="x"/> two <sync id="x"/></text></speech>
<speech id="b"/>
<speech id="c"><text> <sync id="y"/> </text></speech>)"));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:2:55: error: sync id 'x' is used twice in <speech id=\"a\"> (first at line 2)",
                  "t.xml:3:1: error: <speech id=\"b\"> has no <text>",
                  "t.xml:4:1: error: <speech id=\"c\"> has no words in its <text>"));
}

TEST(BmlReader, BehaviourIdsAreRequiredAndUnique) {
  const auto r = read_bml(block(R"(<head id="h" lexeme="NOD"/>
<head lexeme="SHAKE"/>
<gesture id="h" lexeme="BEAT"/>)"));
  EXPECT_THAT(messages(r),
              ElementsAre("t.xml:3:1: error: behaviour <head> has no id",
                          "t.xml:4:14: error: behaviour id 'h' is used twice in the block (first at "
                          "line 2)"));
  EXPECT_EQ(r.block.behaviors.size(), 3u);
}

TEST(BmlReader, ReferencesToNothingInTheBlockAreWarnings) {
  const auto r = read_bml(block(R"(<speech id="s"><text>Hi <sync id="here"/> you</text></speech>
<gesture id="g1" lexeme="BEAT" stroke="s:here" start="g2:end" end="s:there"/>
<gesture id="g3" lexeme="BEAT" stroke="bml1:s:nowhere" start="bml9:s:nowhere"/>
<constraint><synchronize ref="g1:peak"><sync ref="s:here"/></synchronize></constraint>)"));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:3:55: warning: reference 'g2:end': the block has no behaviour 'g2'; did you mean "
                  "g1 or g3?",
                  "t.xml:3:68: warning: reference 's:there': <speech id=\"s\"> has no sync point 'there' "
                  "(its sync points: start, here, end); did you mean here?",
                  "t.xml:4:40: warning: reference 'bml1:s:nowhere': <speech id=\"s\"> has no sync point "
                  "'nowhere' (its sync points: start, here, end); did you mean here?",
                  "t.xml:5:31: warning: reference 'g1:peak': <gesture id=\"g1\"> has no sync point 'peak' "
                  "(its sync points: start, ready, strokeStart, stroke, strokeEnd, relax, end)"));
  EXPECT_TRUE(r.ok());
}

TEST(BmlReader, ReadsConstraints) {
  const auto r = read_bml(block(R"(<speech id="s"><text>Hi <sync id="s1"/> you</text></speech>
<head id="h" lexeme="NOD"/>
<constraint id="c1">
  <synchronize><sync ref="s:s1"/><sync ref="1"/></synchronize>
  <synchronize ref="h:stroke"><sync ref="s:s1 + 0.2"/></synchronize>
  <before ref="s:end"><sync ref="h:end"/></before>
  <after ref="s:start"><sync ref="h:start"/><sync ref="h:ready"/></after>
</constraint>)"));
  EXPECT_THAT(messages(r), IsEmpty());
  ASSERT_EQ(r.block.constraints.size(), 2u);
  ASSERT_EQ(r.block.constraints[0].refs.size(), 2u);
  EXPECT_EQ(r.block.constraints[0].refs[0].sync, "s1");
  EXPECT_TRUE(r.block.constraints[0].refs[1].is_time());
  EXPECT_EQ(r.block.constraints[0].refs[1].offset, 1.0);
  EXPECT_EQ(r.block.constraints[0].where.line, 5);
  ASSERT_EQ(r.block.constraints[1].refs.size(), 2u);
  EXPECT_EQ(r.block.constraints[1].refs[0].sync, "stroke");
  EXPECT_EQ(r.block.constraints[1].refs[1].offset, 0.2);
  ASSERT_EQ(r.block.orders.size(), 2u);
  EXPECT_EQ(r.block.orders[0].kind, Order::Kind::kBefore);
  EXPECT_EQ(r.block.orders[0].ref.sync, "end");
  EXPECT_EQ(r.block.orders[1].kind, Order::Kind::kAfter);
  EXPECT_EQ(r.block.orders[1].refs.size(), 2u);
}

TEST(BmlReader, ConstraintMistakes) {
  const auto r =
      read_bml(block(R"(<constraint><synchronise/><synchronize><sync/><sync ref="x:"/></synchronize>
<before><sync ref="1"/></before></constraint>)"));
  EXPECT_THAT(
      messages(r),
      ElementsAre("t.xml:2:13: error: unexpected element <synchronise> in <constraint>: expected "
                  "synchronize, before or after; did you mean synchronize?",
                  "t.xml:2:40: error: <sync> needs the attribute ref (a sync point such as g1:stroke, or "
                  "seconds)",
                  "t.xml:2:58: error: malformed reference 'x:' in ref of <sync>: expected seconds or "
                  "[block:]behaviour:sync with an optional offset",
                  "t.xml:2:27: warning: <synchronize> with fewer than two sync points aligns nothing",
                  "t.xml:3:1: error: <before> needs the attribute ref (a sync point such as g1:stroke, or "
                  "seconds)"));
}

constexpr std::string_view kDescription =
    R"(<murml-description><dynamic slot="HandLocation" scope="right_arm">
<dynamicElement type="curve"><value type="start" name="LocShoulder LocCenterRight LocNorm"/>
<value type="end" name="LocShoulder LocCenterRight LocFar"/></dynamicElement></dynamic></murml-description>)";

TEST(BmlReader, ReadsMurmlInsideBml) {
  const std::string body =
      "<murmlgesture xmlns=\"http://www.techfak.uni-bielefeld.de/ags/soa/murml\" id=\"m1\" "
      "start=\"1\" stroke=\"2\">\n" +
      std::string(kDescription) + "\n</murmlgesture>\n<murmlgesture id=\"m2\">" + std::string(kDescription) +
      "</murmlgesture>";
  const auto r = read_bml(block(body));
  EXPECT_THAT(messages(r), IsEmpty());
  ASSERT_EQ(r.block.behaviors.size(), 2u);
  for (const Behavior& b : r.block.behaviors) {
    EXPECT_EQ(b.kind, BehaviorKind::kMurmlGesture);
    ASSERT_TRUE(b.murml.has_value());
    EXPECT_EQ(b.murml->behavior_id, b.id);
    EXPECT_EQ(b.murml->form, spec::GestureForm::kBml);
    ASSERT_TRUE(b.murml->constraints.has_value());
    EXPECT_EQ(b.murml->constraints->kind, spec::NodeKind::kDynamic);
  }
  EXPECT_EQ(r.block.behaviors[0].murml->bml_start, "1");
  EXPECT_EQ(r.block.behaviors[0].timing.size(), 2u);
}

TEST(BmlReader, MurmlMistakesAreTheMurmlReadersMessages) {
  const auto r = read_bml(block(R"(<murmlgesture id="m1"/>
<murmlface id="m2"><murml-description><static slot="HandShap" value="BSfist"/></murml-description></murmlface>)"));
  const auto errors = messages_of(r, spec::Severity::kError);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "t.xml:2:1: error: <murmlgesture> holds no <murml-description>");
  EXPECT_THAT(errors[1], ::testing::StartsWith("t.xml:3:53: error: unknown slot 'HandShap'"));
}

TEST(BmlReader, ForeignAttributesAreKeptWithANote) {
  const auto r = read_bml(block(
      R"(<speech id="s" xmlns:bmlis="http://www.asap-project.org/bmlis" bmlis:generatefiller="true"><text>Hi</text></speech>)"));
  EXPECT_THAT(messages(r), ElementsAre("t.xml:2:64: note: attribute bmlis:generatefiller (namespace "
                                       "'http://www.asap-project.org/bmlis') is kept but not interpreted"));
  EXPECT_EQ(r.block.behaviors[0].attribute("bmlis:generatefiller")->value, "true");
}

TEST(BmlReader, ReadsFilesAsTheMurmlReaderDoes) {
  const auto missing = read_file("/nonexistent/b.xml", builtin::vocabulary());
  EXPECT_FALSE(missing.ok());
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  const auto path = std::filesystem::temp_directory_path() / "coverbal_bml_reader_test.xml";
  {
    std::ofstream out(path);
    out << block("<head id=\"h\" lexeme=\"NOD\"/>");
  }
  const auto r = read_file(path, builtin::vocabulary());
  EXPECT_THAT(messages(r), IsEmpty());
  EXPECT_EQ(r.block.file, path.string());
  EXPECT_EQ(r.block.behaviors.size(), 1u);
  ReadOptions small;
  small.max_bytes = 10;
  EXPECT_THAT(
      messages(read_file(path, builtin::vocabulary(), small)),
      ElementsAre(path.string() + ":1:1: error: the input is 146 bytes, more than the limit of 10 bytes"));
  EXPECT_THAT(messages(read(block(""), "t.xml", builtin::vocabulary(), small)),
              ElementsAre(::testing::StartsWith("t.xml:1:1: error: the input is ")));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace coverbal::bml

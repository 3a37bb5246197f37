// The reader: every form of MURML the issue names, read into the spec types with their locations.
#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

using test::find;

TEST(Reader, ReadsFigure2Utterance) {
  const auto r = parse_file(test::test_dir() / "data" / "figure2.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  EXPECT_TRUE(r.diagnostics.empty()) << test::dump(r.diagnostics);
  const spec::Utterance& u = r.utterance;
  EXPECT_EQ(u.kind, spec::DocumentKind::kUtterance);

  // Words and time tags in order; t1 is a chunk border.
  std::vector<std::string> texts;
  for (const auto& t : u.tokens)
    texts.push_back(t.kind == spec::Token::Kind::kTimeTag ? "<" + t.text + ">" : t.text);
  const std::vector<std::string> expected = {"And",  "now", "take", "the",  "bar",  "<t1>", "and",
                                             "make", "it",  "<t2>", "this", "big.", "<t3>"};
  EXPECT_EQ(texts, expected);
  EXPECT_TRUE(u.tokens[5].chunkborder);
  EXPECT_FALSE(u.tokens[9].chunkborder);
  // "And" is on line 6 after six spaces; the time tag t1 on the same line at its '<'.
  EXPECT_EQ(u.tokens[0].where.line, 6);
  EXPECT_EQ(u.tokens[0].where.column, 7);
  EXPECT_EQ(u.tokens[5].where.line, 6);
  EXPECT_EQ(u.tokens[5].where.column, 28);
  EXPECT_EQ(u.tokens[10].where.line, 7);
  EXPECT_EQ(u.tokens[10].where.column, 35);

  ASSERT_EQ(u.gestures.size(), 1u);
  const spec::Gesture& g = u.gestures[0];
  EXPECT_EQ(g.behavior_id, "gesture_1");
  ASSERT_TRUE(g.affiliate.has_value());
  EXPECT_EQ(g.affiliate->onset, "t2");
  EXPECT_EQ(g.affiliate->end, "t3");
  EXPECT_EQ(g.affiliate->focus, "this");
  EXPECT_EQ(g.affiliate->where.line, 11);
  ASSERT_TRUE(g.constraints.has_value());
  const spec::Constraint& sym = *g.constraints;
  EXPECT_EQ(sym.kind, spec::NodeKind::kSymmetrical);
  EXPECT_EQ(sym.dominant, spec::Arm::kRight);
  EXPECT_EQ(sym.symmetry, spec::Symmetry::kSymMS);
  EXPECT_EQ(sym.where.line, 13);
  EXPECT_EQ(sym.where.column, 11);
  ASSERT_EQ(sym.children.size(), 1u);
  const spec::Constraint& par = sym.children[0];
  EXPECT_EQ(par.kind, spec::NodeKind::kParallel);
  ASSERT_EQ(par.children.size(), 4u);
  const spec::Slot slots[] = {spec::Slot::kHandShape, spec::Slot::kPalmOrientation,
                              spec::Slot::kExtFingerOrientation, spec::Slot::kHandLocation};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(par.children[i].kind, spec::NodeKind::kStatic);
    EXPECT_EQ(par.children[i].slot, slots[i]);
    EXPECT_EQ(par.children[i].where.line, 15 + i);
    EXPECT_EQ(par.children[i].where.column, 15);
    EXPECT_EQ(par.children[i].where.file, r.utterance.file);
  }
  EXPECT_EQ(par.children[0].value, "BSflat(FBround all o)(ThCpart o)");
  // The value's location is its first character (after value=").
  EXPECT_EQ(par.children[3].value_where.line, 18);
  EXPECT_EQ(par.children[3].value_where.column, 50);
}

TEST(Reader, NamespacesPrefixesAndDoctypeReadTheSame) {
  const std::string plain = R"(<murml-description scope="hand"><parallel>
<static slot="HandShape" value="ASL5"/><dynamic slot="HandLocation"><dynamicElement type="linear">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
</dynamicElement></dynamic></parallel></murml-description>)";
  const std::string with_ns = R"(<?xml version="1.0" standalone="no"?>
<!DOCTYPE murml-description SYSTEM "./murml.dtd">
<m:murml-description xmlns:m="http://www.techfak.uni-bielefeld.de/ags/soa/murml" scope="hand"><m:parallel>
<m:static slot="HandShape" value="ASL5"/><m:dynamic slot="HandLocation"><m:dynamicElement type="linear">
<m:value type="start" name="LocChest LocCCenter LocNear"/><m:value type="end" name="LocChest LocCCenter LocFar"/>
</m:dynamicElement></m:dynamic></m:parallel></m:murml-description>)";
  const std::string default_ns =
      "<murml-description xmlns=\"http://www.techfak.uni-bielefeld.de/ags/soa/murml\"" + plain.substr(18);
  for (const std::string& text : {plain, with_ns, default_ns}) {
    const auto r = parse(text, "ns.xml", builtin::vocabulary());
    ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
    EXPECT_TRUE(r.diagnostics.empty()) << test::dump(r.diagnostics);
    ASSERT_EQ(r.utterance.gestures.size(), 1u);
    const auto& c = *r.utterance.gestures[0].constraints;
    ASSERT_EQ(c.children.size(), 2u);
    EXPECT_EQ(c.children[1].kind, spec::NodeKind::kDynamic);
    ASSERT_EQ(c.children[1].elements.size(), 1u);
    EXPECT_EQ(c.children[1].elements[0].values[1].name, "LocChest LocCCenter LocFar");
  }
}

TEST(Reader, ConvertsIso88591ToUtf8) {
  const auto r = parse_file(test::test_dir() / "data" / "latin1.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  ASSERT_GE(r.utterance.tokens.size(), 6u);
  EXPECT_EQ(r.utterance.tokens[0].text, "Sch\xc3\xb6ne");
  EXPECT_EQ(r.utterance.tokens[1].text,
            "Gr\xc3\xbc\xc3\x9f"
            "e");
  EXPECT_EQ(r.utterance.gestures[0].id, "gr\xc3\xbc\xc3\x9f");
  EXPECT_EQ(r.utterance.gestures[0].affiliate->focus, "K\xc3\xb6ln");
  // Columns count characters (ö is one): "aus" is the 44th character of line 3.
  EXPECT_EQ(r.utterance.tokens[3].text, "aus");
  EXPECT_EQ(r.utterance.tokens[3].where.column, 44);

  // Undeclared ISO-8859-1: read as such, with a warning at the first non-UTF-8 byte.
  const std::string undeclared =
      "<murml-description>\n<static slot=\"HandShape\" value=\"ASL5\"/><!-- \xe4 -->"
      "\n</murml-description>";
  const auto u = parse(undeclared, "u.xml", builtin::vocabulary());
  EXPECT_TRUE(u.ok()) << test::dump(u.diagnostics);
  const auto* w = find(u.diagnostics, "ISO-8859-1", spec::Severity::kWarning);
  ASSERT_NE(w, nullptr) << test::dump(u.diagnostics);
  EXPECT_EQ(w->where.line, 2);
  EXPECT_EQ(w->where.column, 45);
}

TEST(Reader, ReadsMurmlInsideBml) {
  const auto r = parse(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
<murmlgesture xmlns="http://www.techfak.uni-bielefeld.de/ags/soa/murml" id="gesture1" start="2">
<murml-description><dynamic slot="PalmOrientation" scope="right_arm"><dynamicElement>
<value type="start" name="DirLU"/><value type="end" name="DirU"/></dynamicElement></dynamic></murml-description>
</murmlgesture>
<speech id="s1"><text>Hello</text></speech>
</bml>)",
                       "bml.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  EXPECT_EQ(r.utterance.kind, spec::DocumentKind::kBml);
  ASSERT_EQ(r.utterance.gestures.size(), 1u);
  const auto& g = r.utterance.gestures[0];
  EXPECT_EQ(g.form, spec::GestureForm::kBml);
  EXPECT_EQ(g.id, "gesture1");
  EXPECT_EQ(g.bml_start, "2");
  EXPECT_FALSE(g.affiliate.has_value());
  EXPECT_EQ(g.constraints->elements[0].type, spec::ElementType::kLinear);  // the default type
  // The BML speech behaviour is not MURML: a warning says it is ignored.
  const auto* w = find(r.diagnostics, "<speech>", spec::Severity::kWarning);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->where.line, 6);
}

TEST(Reader, ReadsConcatenatedDescriptionsAndLexicons) {
  const auto r = parse(R"(<?xml version="1.0"?>
<murml-description scope="hand"><static slot="HandShape" value="ASLa"/></murml-description>
<?xml version="1.0"?>
<murml-description scope="head" pointStroke="true"><static slot="GazeDirection" value="0 0 100"/></murml-description>)",
                       "two.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  ASSERT_EQ(r.utterance.gestures.size(), 2u);
  EXPECT_EQ(r.utterance.gestures[1].scope, spec::Scope::kHead);
  EXPECT_TRUE(r.utterance.gestures[1].point_stroke);
  EXPECT_EQ(r.utterance.gestures[1].where.line, 4);

  const auto lex = parse(R"(<gestures><gesture id="wave" scope="hand"><function name="greet"/>
<constraints stroke="point"><static slot="HandShape" value="ASL5"/></constraints></gesture></gestures>)",
                         "lex.xml", builtin::vocabulary());
  ASSERT_TRUE(lex.ok()) << test::dump(lex.diagnostics);
  EXPECT_EQ(lex.utterance.kind, spec::DocumentKind::kLexicon);
  ASSERT_EQ(lex.utterance.gestures.size(), 1u);
  EXPECT_EQ(lex.utterance.gestures[0].functions, std::vector<std::string>{"greet"});
  EXPECT_TRUE(lex.utterance.gestures[0].point_stroke);
}

TEST(Reader, ReadsEveryConstraintElementAndAttribute) {
  const auto r = parse(test::description(R"(<sequence scope="right_arm" start="0.5" end="2">
<symmetrical dominant="left_arm" symmetry="SymMSTF" center="0 10 0 0 -25 0" scope="undef">
<static slot="HandShape" value="ASL5" mode="pointTo"/></symmetrical>
<dynamic slot="HandLocation"><dynamicElement type="curve" scope="left_arm">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
<value type="normal" name="DirU"/><value type="shape" name="RightS"/><value type="extent" name="Large"/>
<value type="roundness" name="-0.5"/><value type="skewedness" name="FunnelE"/></dynamicElement>
<dynamicElement type="via"><value type="via" name="LocHead LocCCenter LocNear"/></dynamicElement>
<dynamicElement type="chop"><value type="start" name="DirU"/><value type="end" name="DirD"/></dynamicElement>
<dynamicElement type="linear"><value type="direction" name="DirA"/><value type="distance" name="DistShort"/>
</dynamicElement></dynamic>
<dynamic slot="Neck" scope="neck"><keyframing mode="linear" applymode="absolute" easescale="7" easeturningpoint="0.4"
 priority="25" name="nod" scope="head"><phase><frame ftime="0.3"><posture>Humanoid (vc4 3 0 5 0)</posture></frame>
<frame ftime="0.6"><posture>(vc4 3 0 0 0) (MUSCLE_BRAUE_LINKS 0.5)</posture></frame></phase></keyframing></dynamic>
</sequence>)"),
                       "all.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  EXPECT_TRUE(r.diagnostics.empty()) << test::dump(r.diagnostics);
  const auto& seq = *r.utterance.gestures[0].constraints;
  EXPECT_EQ(seq.kind, spec::NodeKind::kSequence);
  EXPECT_EQ(seq.scope, spec::Scope::kRightArm);
  EXPECT_DOUBLE_EQ(*seq.start, 0.5);
  EXPECT_DOUBLE_EQ(*seq.end, 2.0);
  ASSERT_EQ(seq.children.size(), 3u);
  const auto& sym = seq.children[0];
  EXPECT_EQ(sym.dominant, spec::Arm::kLeft);
  EXPECT_EQ(sym.symmetry, spec::Symmetry::kSymMSTF);
  EXPECT_EQ(sym.scope, spec::Scope::kUndef);
  EXPECT_EQ(sym.center, (std::vector<double>{0, 10, 0, 0, -25, 0}));
  EXPECT_EQ(sym.children[0].mode, spec::StaticMode::kPointTo);
  const auto& dyn = seq.children[1];
  ASSERT_EQ(dyn.elements.size(), 4u);
  EXPECT_EQ(dyn.elements[0].type, spec::ElementType::kCurve);
  EXPECT_EQ(dyn.elements[0].scope, spec::Scope::kLeftArm);
  ASSERT_EQ(dyn.elements[0].values.size(), 7u);
  const spec::ValueType types[] = {spec::ValueType::kStart,     spec::ValueType::kEnd,
                                   spec::ValueType::kNormal,    spec::ValueType::kShape,
                                   spec::ValueType::kExtent,    spec::ValueType::kRoundness,
                                   spec::ValueType::kSkewedness};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(dyn.elements[0].values[i].type, types[i]);
  EXPECT_EQ(dyn.elements[1].type, spec::ElementType::kVia);
  EXPECT_EQ(dyn.elements[1].values[0].type, spec::ValueType::kVia);
  EXPECT_EQ(dyn.elements[2].type, spec::ElementType::kChop);
  EXPECT_EQ(dyn.elements[3].values[1].type, spec::ValueType::kDistance);
  const auto& neck = seq.children[2];
  EXPECT_EQ(neck.slot, spec::Slot::kNeck);
  ASSERT_TRUE(neck.keyframing.has_value());
  const spec::Keyframing& k = *neck.keyframing;
  EXPECT_EQ(k.mode, spec::KeyframeMode::kLinear);
  EXPECT_EQ(k.applymode, "absolute");
  EXPECT_EQ(k.name, "nod");
  EXPECT_EQ(k.scope, spec::Scope::kHead);
  EXPECT_DOUBLE_EQ(*k.easescale, 7.0);
  EXPECT_DOUBLE_EQ(*k.easeturningpoint, 0.4);
  EXPECT_EQ(*k.priority, 25);
  ASSERT_EQ(k.phases.size(), 1u);
  ASSERT_EQ(k.phases[0].frames.size(), 2u);
  EXPECT_DOUBLE_EQ(k.phases[0].frames[1].time, 0.6);
  const auto& posture = k.phases[0].frames[1].posture;
  ASSERT_EQ(posture.size(), 2u);
  EXPECT_EQ(posture[0].name, "vc4");
  EXPECT_EQ(posture[0].values, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(posture[1].name, "MUSCLE_BRAUE_LINKS");
  EXPECT_EQ(posture[1].values, (std::vector<double>{0.5}));
  EXPECT_EQ(posture[1].where.line, 15);
}

TEST(Reader, ReadsCorpusAliasesWithAWarning) {
  const auto r = parse(test::description(R"(<parallel>
<dynamic scope="right_arm" slot="PalmOrientation" value="DirAL"/>
<dynamic slot="HandLocation"><dynamicElement type="curve">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
<value type="shape" name="LeftC"/><value type="extension" name="0.6"/></dynamicElement></dynamic>
</parallel>)"),
                       "alias.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  const auto& p = *r.utterance.gestures[0].constraints;
  EXPECT_EQ(p.children[0].kind, spec::NodeKind::kStatic);
  EXPECT_EQ(p.children[0].value, "DirAL");
  EXPECT_EQ(p.children[1].elements[0].values[3].type, spec::ValueType::kExtent);
  const auto* dynamic = find(r.diagnostics, "is read as a <static>", spec::Severity::kWarning);
  ASSERT_NE(dynamic, nullptr);
  EXPECT_EQ(dynamic->where.line, 3);
  EXPECT_EQ(dynamic->where.column, 1);
  const auto* extension =
      find(r.diagnostics, "type=\"extension\" is read as type=\"extent\"", spec::Severity::kWarning);
  ASSERT_NE(extension, nullptr);
  EXPECT_EQ(extension->where.line, 6);
  EXPECT_EQ(extension->where.column, 48);
}

TEST(Reader, CrlfLineEndingsKeepLinesAndColumns) {
  const auto r = parse(
      "<murml-description>\r\n<parallel>\r\n  <static slot=\"HandShape\" value=\"ASL5\"/>\r\n"
      "</parallel>\r\n</murml-description>\r\n",
      "crlf.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
  const auto& s = r.utterance.gestures[0].constraints->children[0];
  EXPECT_EQ(s.where.line, 3);
  EXPECT_EQ(s.where.column, 3);
}

}  // namespace
}  // namespace coverbal::murml

namespace coverbal::murml {
namespace {

TEST(Reader, BmlWithoutMurmlSaysSo) {
  const auto r = parse("<bml id=\"b\"><speech id=\"s\"><text>hi</text></speech></bml>", "speech.xml",
                       builtin::vocabulary());
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.utterance.gestures.empty());
  EXPECT_NE(test::find(r.diagnostics, "holds no <murmlgesture> or <murmlface>", spec::Severity::kWarning),
            nullptr);
}

}  // namespace
}  // namespace coverbal::murml

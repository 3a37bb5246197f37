// One test per kind of bad input: each is a clear error at the right line and column, never a crash, a hang,
// unbounded memory or a silent misreading.
#include <gtest/gtest.h>

#include <chrono>

#include "../support/builtin.h"
#include "murml/body_vocabulary.h"
#include "murml/text.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

using test::check;
using test::description;
using test::find;

// Line and column (1-based, in characters) of the `occurrence`th `needle` in `text`.
std::pair<int, int> where_of(const std::string& text, const std::string& needle, int occurrence = 1) {
  std::size_t i = std::string::npos;
  for (int k = 0; k < occurrence; ++k) i = text.find(needle, i == std::string::npos ? 0 : i + 1);
  EXPECT_NE(i, std::string::npos) << needle;
  int line = 1, column = 1;
  for (std::size_t k = 0; k < i; ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) {
      ++column;
    }
  }
  return {line, column};
}

// Expects an error containing `message` at the position of `needle` in `text`.
void expect_error_at(const std::vector<spec::Diagnostic>& ds, const std::string& message,
                     const std::string& text, const std::string& needle, int occurrence = 1) {
  const spec::Diagnostic* d = find(ds, message);
  ASSERT_NE(d, nullptr) << "no error '" << message << "' among:\n" << test::dump(ds);
  const auto [line, column] = where_of(text, needle, occurrence);
  EXPECT_EQ(d->where.line, line) << spec::to_string(*d);
  EXPECT_EQ(d->where.column, column) << spec::to_string(*d);
  EXPECT_EQ(spec::to_string(*d).rfind(
                d->where.file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: ", 0),
            0u);
}

TEST(Errors, MalformedXmlNamesTheTag) {
  const std::string text =
      "<murml-description>\n  <parallel>\n    <static slot=\"HandShape\" value=\"ASL5\"/>\n"
      "  </sequence>\n</murml-description>\n";
  const auto c = check(text, "bad.xml");
  expect_error_at(c.all, "closing tag </sequence> does not match", text, "</sequence>");
  EXPECT_EQ(find(c.all, "closing tag")->message,
            "malformed XML: closing tag </sequence> does not match the open element <parallel>");
  // The innermost element still open, not the last one started (<b/> is closed).
  const auto abc = check("<a><b/></c>");
  ASSERT_FALSE(abc.all.empty());
  EXPECT_EQ(abc.all[0].message, "malformed XML: closing tag </c> does not match the open element <a>");
  // Comments, CDATA, declarations and quoted '>' do not confuse the open elements.
  const auto tricky = check(
      "<?xml version=\"1.0\"?><!DOCTYPE m [<!ELEMENT m ANY>]><m:murml-description><!-- <x> -->"
      "<parallel a=\"/>\"><![CDATA[<y>]]><static slot=\"HandShape\" value=\"ASL5\"/></sequence>");
  ASSERT_FALSE(tricky.all.empty());
  EXPECT_EQ(tricky.all[0].message,
            "malformed XML: closing tag </sequence> does not match the open element <parallel>");
  const std::string unclosed =
      "<murml-description>\n<parallel>\n<static slot=\"HandShape\" value=\"ASL5\"/>\n";
  const auto u = check(unclosed);
  ASSERT_NE(find(u.all, "ends before all elements are closed"), nullptr) << test::dump(u.all);
  EXPECT_EQ(find(u.all, "ends before")->message,
            "malformed XML: the file ends before all elements are closed (<parallel> is open)");
  const std::string attribute =
      "<murml-description>\n<static slot=HandShape value=\"ASL5\"/>\n</murml-description>";
  EXPECT_NE(find(check(attribute).all, "bad attribute"), nullptr);
}

TEST(Errors, UnknownElementListsTheExpectedOnes) {
  const std::string text =
      description("<parallel>\n  <statik slot=\"HandShape\" value=\"ASL5\"/>\n</parallel>");
  const auto c = check(text);
  expect_error_at(c.all,
                  "unknown constraint <statik>: expected parallel, sequence, symmetrical, static or dynamic; "
                  "did you mean static?",
                  text, "<statik");
}

TEST(Errors, UnknownSymbolListsTheClosest) {
  const std::string text = description(
      "<static slot=\"HandLocation\" value=\"LocChest LocCentreRight LocNorm\" scope=\"right_arm\"/>");
  const auto c = check(text);
  expect_error_at(c.all, "unknown location symbol 'LocCentreRight'; did you mean LocCenterRight", text,
                  "LocCentreRight");
  const std::string shape = description("<static slot=\"HandShape\" value=\"BSflat (FBrund all o)\"/>");
  expect_error_at(check(shape).all, "unknown hand shape modifier 'FBrund'; did you mean FBround", shape,
                  "FBrund");
  const std::string base = description("<static slot=\"HandShape\" value=\"ASLcsmal\"/>");
  expect_error_at(check(base).all, "unknown hand shape 'ASLcsmal'; did you mean ASLcsmall", base, "ASLcsmal");
  const std::string dir = description("<static slot=\"PalmOrientation\" value=\"DirAX\"/>");
  expect_error_at(check(dir).all, "unknown direction letter 'X' in DirAX", dir, "DirAX");
  const std::string slot = description("<static slot=\"HandLocaton\" value=\"DirA\"/>");
  expect_error_at(check(slot).all,
                  "unknown slot 'HandLocaton' on <static>: expected HandShape, HandLocation, ", slot,
                  "HandLocaton");
  EXPECT_NE(find(check(slot).all, "did you mean HandLocation?"), nullptr);
}

TEST(Errors, TimeTagReferencedButNotDefined) {
  const std::string text = R"(<definition><utterance>
<specification>now <time id="t1"/> this big <time id="t2"/></specification>
<behaviorspec><gesture><affiliate onset="t1" end="t3"/>
<constraints><static slot="HandShape" value="ASL5"/></constraints></gesture></behaviorspec>
</utterance></definition>)";
  const auto c = check(text);
  expect_error_at(c.all, "time tag 't3' is referenced by the affiliate but not defined (defined: t1, t2)",
                  text, "<affiliate");
  EXPECT_TRUE(c.read.utterance.gestures.empty());
}

TEST(Errors, AffiliateEndingBeforeItStarts) {
  const std::string text = R"(<definition><utterance>
<specification>now <time id="t1"/> this big <time id="t2"/></specification>
<behaviorspec><gesture>
  <affiliate onset="t2" end="t1"/>
<constraints><static slot="HandShape" value="ASL5"/></constraints></gesture></behaviorspec>
</utterance></definition>)";
  expect_error_at(check(text).all, "the affiliate ends (t1) before it starts (t2)", text, "<affiliate");
  const std::string empty = R"(<definition><utterance>
<specification>now <time id="t1"/><time id="t2"/> big</specification>
<behaviorspec><gesture><affiliate onset="t1" end="t2"/>
<constraints><static slot="HandShape" value="ASL5"/></constraints></gesture></behaviorspec>
</utterance></definition>)";
  expect_error_at(check(empty).all, "spans no words", empty, "<affiliate");
  const std::string focus = R"(<definition><utterance>
<specification>now <time id="t1"/> this big <time id="t2"/></specification>
<behaviorspec><gesture><affiliate onset="t1" end="t2" focus="now"/>
<constraints><static slot="HandShape" value="ASL5"/></constraints></gesture></behaviorspec>
</utterance></definition>)";
  expect_error_at(check(focus).all, "the focus word 'now' is not among the affiliate's words (this, big)",
                  focus, "<affiliate");
  const std::string timing = R"(<definition><utterance><behaviorspec><gesture>
<timing onset="3.0" end="1.0"/><constraints><static slot="HandShape" value="ASL5"/></constraints>
</gesture></behaviorspec></utterance></definition>)";
  expect_error_at(check(timing).all, "the timing ends (1 s) before it starts (3 s)", timing, "1.0");
}

TEST(Errors, AbsurdNumbers) {
  const std::string text = description(R"(<dynamic slot="HandLocation"><dynamicElement type="linear">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="direction" name="DirU"/>
<value type="distance" name="1e308"/></dynamicElement></dynamic>)");
  expect_error_at(check(text).all, "distance: distance 1e308 cm is out of range: expected 0 to 300 cm", text,
                  "1e308");
  const std::string vector = description(R"(<static slot="HandLocation" value="0 1e308 20"/>)");
  expect_error_at(check(vector).all, "1e308 cm is out of range (at most 100000 cm)", vector, "1e308");
  const std::string overflow = description(R"(<static slot="GazeDirection" value="1e999 0 0"/>)");
  expect_error_at(check(overflow).all, "expected a number, found '1e999'", overflow, "1e999");
  const std::string seconds = R"(<definition><utterance><behaviorspec><gesture>
<timing onset="0" end="1e308"/><constraints><static slot="HandShape" value="ASL5"/></constraints>
</gesture></behaviorspec></utterance></definition>)";
  expect_error_at(check(seconds).all, "end of <timing> is 1e308 seconds: expected 0 to 3600", seconds,
                  "1e308");
  // One sign at most: "+-1" is not -1.
  const std::string signs = description(R"(<static slot="GazeDirection" value="+-1 0 +1"/>)");
  expect_error_at(check(signs).all, "expected a number, found '+-1'", signs, "+-1");
  double parsed = 0.0;
  EXPECT_FALSE(parse_number("+-1", parsed));
  EXPECT_FALSE(parse_number("++1", parsed));
  EXPECT_FALSE(parse_number("+", parsed));
  EXPECT_TRUE(parse_number("+1.5", parsed));
  EXPECT_EQ(parsed, 1.5);
  EXPECT_TRUE(parse_number("-2", parsed));
  EXPECT_EQ(parsed, -2.0);
  const std::string nan = description(R"(<static slot="HandLocation" value="nan 0 0"/>)");
  EXPECT_NE(find(check(nan).all, "unknown location symbol 'nan'"), nullptr);
  const std::string angle = description(R"(<dynamic><keyframing><phase><frame ftime="0">
<posture>(r_elbow 3 0 1e9 0)</posture></frame></phase></keyframing></dynamic>)");
  expect_error_at(check(angle).all, "posture entry r_elbow: 1e9 is out of range", angle, "1e9");
}

TEST(Errors, EmptyAndBinaryFiles) {
  const auto empty = parse("", "empty.xml", builtin::vocabulary());
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(spec::to_string(empty.diagnostics[0]),
            "empty.xml:1:1: error: empty file: expected a MURML document");
  EXPECT_NE(find(parse(" \n\t\n", "ws.xml", builtin::vocabulary()).diagnostics, "only white space"), nullptr);
  const std::string binary("<murml-description>\n<static\0slot/>", 34);
  const auto b = parse(binary, "bin.xml", builtin::vocabulary());
  const spec::Diagnostic* d = find(b.diagnostics, "binary data (byte 0x00)");
  ASSERT_NE(d, nullptr) << test::dump(b.diagnostics);
  EXPECT_EQ(d->where.line, 2);
  EXPECT_EQ(d->where.column, 8);
  EXPECT_NE(find(parse("\xff\xfe<\0m\0", "utf16.xml", builtin::vocabulary()).diagnostics, "UTF-16"), nullptr);
  EXPECT_NE(find(parse("\x89PNG\r\n\x1a\n", "png.xml", builtin::vocabulary()).diagnostics, "binary data"),
            nullptr);
  const auto bad_utf8 =
      parse("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a>\xe4</a>", "u.xml", builtin::vocabulary());
  d = find(bad_utf8.diagnostics, "is not valid UTF-8");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->where.line, 2);
  EXPECT_EQ(d->where.column, 4);
  EXPECT_NE(find(parse("<?xml version='1.0' encoding='Shift_JIS'?><a/>", "sj.xml", builtin::vocabulary())
                     .diagnostics,
                 "unsupported encoding 'shift_jis'"),
            nullptr);
  EXPECT_NE(find(parse("<html><body/></html>", "h.xml", builtin::vocabulary()).diagnostics,
                 "unknown document element <html>"),
            nullptr);
  EXPECT_NE(find(parse_file(test::test_dir() / "no_such_file.xml", builtin::vocabulary()).diagnostics,
                 "cannot open"),
            nullptr);
  EXPECT_NE(find(parse_file(test::test_dir(), builtin::vocabulary()).diagnostics, "is a directory"), nullptr);
}

TEST(Errors, DeepNestingIsRejectedWithoutRecursingAway) {
  constexpr int kDepth = 100000;
  std::string text = "<murml-description>";
  for (int i = 0; i < kDepth; ++i) text += "<parallel>";
  for (int i = 0; i < kDepth; ++i) text += "</parallel>";
  text += "</murml-description>";
  const auto c = check(text, "deep.xml");
  const spec::Diagnostic* d = find(c.all, "constraints nested deeper than 64 levels");
  ASSERT_NE(d, nullptr) << test::dump(c.all);
  EXPECT_EQ(d->where.column, static_cast<int>(std::string("<murml-description>").size() + 64 * 10 + 1));
  // Deep nesting of elements that are not constraints is harmless too.
  std::string other = "<murml-description><static slot=\"HandShape\" value=\"ASL5\">";
  for (int i = 0; i < kDepth; ++i) other += "<x>";
  for (int i = 0; i < kDepth; ++i) other += "</x>";
  other += "</static></murml-description>";
  EXPECT_NE(find(check(other).all, "unexpected element <x> in <static>: it holds no elements"), nullptr);
}

TEST(Errors, EntityTricksAreNotExpanded) {
  const std::string laughs = R"(<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>
<murml-description><static slot="HandShape" value="&lol3;"/></murml-description>)";
  const auto c = check(laughs, "lol.xml");
  expect_error_at(c.all, "undefined entity &lol3;: coverbal does not expand entities declared in a DTD",
                  laughs, "&lol3;");
  const std::string external = R"(<?xml version="1.0"?>
<!DOCTYPE d [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>
<definition><utterance><specification>&xxe; <time id="a"/> x <time id="b"/></specification></utterance></definition>)";
  const auto e = check(external, "xxe.xml");
  EXPECT_NE(find(e.all, "undefined entity &xxe;"), nullptr) << test::dump(e.all);
  for (const auto& t : e.read.utterance.tokens) EXPECT_EQ(t.text.find("root:"), std::string::npos);
  // Predefined and numeric entities are text, not tricks.
  const auto ok = check(description("<static slot=\"HandShape\" value=\"&#65;SL5\"/>"));
  EXPECT_TRUE(spec::has_errors(ok.all) == false) << test::dump(ok.all);
}

TEST(Errors, BoundedInputAndDiagnostics) {
  ReadOptions small;
  small.max_bytes = 1000;
  const auto big =
      parse(std::string(2000, ' ') + "<murml-description/>", "big.xml", builtin::vocabulary(), small);
  EXPECT_NE(find(big.diagnostics, "more than the limit of 1000 bytes"), nullptr);
  // Thousands of bad constraints: the list of problems stays bounded and says it stopped.
  std::string many = "<murml-description><parallel>";
  for (int i = 0; i < 5000; ++i) many += "<static slot=\"Bad\" value=\"x\"/>\n";
  many += "</parallel></murml-description>";
  const auto start = std::chrono::steady_clock::now();
  const auto r = parse(many, "many.xml", builtin::vocabulary());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(test::errors(r.diagnostics), 101);
  EXPECT_NE(find(r.diagnostics, "too many errors; stopping here"), nullptr);
  EXPECT_LT(seconds, 30.0);  // a hang guard only (it takes milliseconds)
  // Warnings alone never stop the reading: 100000 unknown attributes on one long line give a valid result
  // with a bounded list, read in linear time.
  std::string warned = "<murml-description><parallel>";
  for (int i = 0; i < 60000; ++i) warned += "<static slot=\"HandShape\" value=\"ASL5\" bogus=\"1\"/>";
  warned += "</parallel></murml-description>";
  const auto w = check(warned, "warned.xml");
  EXPECT_TRUE(w.read.ok());
  EXPECT_TRUE(w.resolved.ok());
  EXPECT_EQ(w.read.utterance.gestures.at(0).constraints->children.size(), 60000u);
  EXPECT_LE(w.read.diagnostics.size(), 301u);
  EXPECT_NE(find(w.read.diagnostics, "more warnings follow", spec::Severity::kNote), nullptr);
}

TEST(Errors, ParameterWithoutName) {
  const std::string text = description(
      "<parallel>\n<static slot=\"HandLocation\" value=\"$\"/>\n"
      "<static slot=\"PalmOrientation\" value=\"$$$\"/>\n</parallel>");
  const auto c = check(text, "param.xml");
  const spec::Diagnostic* d = find(c.all, "expected a parameter name after '$'");
  ASSERT_NE(d, nullptr) << test::dump(c.all);
  const auto [line, column] = where_of(text, "$");
  EXPECT_EQ(spec::to_string(*d), "param.xml:" + std::to_string(line) + ":" + std::to_string(column) +
                                     ": error: expected a parameter name after '$'");
  EXPECT_EQ(test::errors(c.all), 2) << test::dump(c.all);
}

TEST(Errors, ValuesOfManyBadWordsAreReportedInLinearTime) {
  // Nearly 4 MiB (the input limit) of unknown words in one location, over many lines: the first
  // kMaxProblemsPerValue are reported at their own line and column, the rest counted in one note.
  std::string words;
  std::size_t count = 0;
  while (words.size() < (std::size_t{4} << 20) - 4096) {
    words += (count % 10 == 9) ? "LocBogus\n" : "LocBogus ";
    ++count;
  }
  const std::string text = description("<static slot=\"HandLocation\" value=\"" + words + "\"/>");
  const auto start = std::chrono::steady_clock::now();
  const auto c = check(text, "many_words.xml");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(c.read.ok()) << test::dump(c.all);
  EXPECT_EQ(test::errors(c.all), static_cast<int>(kMaxProblemsPerValue)) << test::dump(c.all);
  int unknown = 0;
  for (const auto& d : c.all) {
    if (d.severity != spec::Severity::kError) continue;
    EXPECT_NE(d.message.find("HandLocation: unknown location symbol 'LocBogus'"), std::string::npos)
        << d.message;
    // Words 1..9 are on line 2 (the value's line), 9 characters apart; then line 3.
    const int word = unknown++;
    EXPECT_EQ(d.where.line, 2 + word / 10) << spec::to_string(d);
    EXPECT_EQ(d.where.column, static_cast<int>(where_of(text, "LocBogus").second + 9 * (word % 10)))
        << spec::to_string(d);
  }
  const std::string more = "... and " + std::to_string(count - kMaxProblemsPerValue) + " more problems";
  const spec::Diagnostic* note = find(c.all, more, spec::Severity::kNote);
  ASSERT_NE(note, nullptr) << test::dump(c.all);
  EXPECT_EQ(note->where.line, static_cast<int>(2 + (count - 1) / 10));  // at the value's last word
  EXPECT_LT(seconds, 30.0);                                             // a hang guard only
}

TEST(Errors, LinesAndColumnsInsideMultiLineValuesAndAfterUtf8) {
  // Symbols on the second and third line of a value: pugixml turns the line breaks into spaces, the reported
  // position is still where the symbol is written (LF and CR LF alike).
  for (const std::string eol : {"\n", "\r\n"}) {
    const std::string text = "<murml-description scope=\"hand\">" + eol +
                             "<dynamic slot=\"HandLocation\"><dynamicElement type=\"linear\">" + eol +
                             "<value type=\"start\" name=\"LocChest" + eol + "  LocBogus LocNorm\"/>" + eol +
                             "<value type=\"end\" name=\"" + eol + "  LocChest LocCCenter" + eol +
                             "    LocFarr\"/></dynamicElement></dynamic>" + eol + "</murml-description>" +
                             eol;
    const auto c = check(text);
    const spec::Diagnostic* bogus = find(c.all, "unknown location symbol 'LocBogus'");
    ASSERT_NE(bogus, nullptr) << test::dump(c.all);
    EXPECT_EQ(bogus->where.line, 4);
    EXPECT_EQ(bogus->where.column, 3);
    const auto s = check(description("<static slot=\"HandLocation\" value=\"LocChest" + eol + "\tLocCCenter" +
                                     eol + "   LocNorn\"/>"));
    const spec::Diagnostic* norn = find(s.all, "unknown location symbol 'LocNorn'");
    ASSERT_NE(norn, nullptr) << test::dump(s.all);
    EXPECT_EQ(norn->where.line, 4);
    EXPECT_EQ(norn->where.column, 4);
  }
  // A byte that is not UTF-8 after multi-byte characters: the column counts characters.
  const std::string utf8 =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a b=\"\xc3\xa4\xc3\xa4\xe2\x82\xac\">\xff</a>";
  const auto r = parse(utf8, "utf8.xml", builtin::vocabulary());
  const spec::Diagnostic* bad = find(r.diagnostics, "is not valid UTF-8");
  ASSERT_NE(bad, nullptr) << test::dump(r.diagnostics);
  EXPECT_EQ(bad->where.line, 2);
  EXPECT_EQ(bad->where.column, 12);  // <a b="ää€"> is 11 characters
}

TEST(Errors, StructuralProblems) {
  const std::string dup = R"(<definition><utterance>
<specification>a <time id="t1"/> b <time id="t1"/></specification></utterance></definition>)";
  expect_error_at(check(dup).all, "time tag 't1' is defined twice (first at line 2)", dup, "t1", 2);
  const std::string no_constraints =
      "<definition><utterance><behaviorspec>\n<gesture id=\"g\"><timing onset=\"0\" "
      "end=\"1\"/></gesture></behaviorspec></utterance></definition>";
  expect_error_at(check(no_constraints).all, "<gesture id=\"g\"> has no <constraints>", no_constraints,
                  "<gesture");
  const std::string empty_dynamic = description("<dynamic slot=\"HandLocation\"/>");
  expect_error_at(check(empty_dynamic).all, "empty <dynamic>: expected <dynamicElement> or <keyframing>",
                  empty_dynamic, "<dynamic");
  const std::string no_value = description("<static slot=\"HandShape\"/>");
  expect_error_at(check(no_value).all, "<static> needs the attribute value", no_value, "<static");
  const std::string symmetry = description(
      "<symmetrical dominant=\"right_arm\" symmetry=\"SymMX\">"
      "<static slot=\"HandShape\" value=\"ASL5\"/></symmetrical>");
  expect_error_at(check(symmetry).all, "unknown symmetry 'SymMX'", symmetry, "SymMX");
  const std::string center = description(
      "<symmetrical dominant=\"right_arm\" symmetry=\"SymMS\" center=\"0 0\">"
      "<static slot=\"HandShape\" value=\"ASL5\"/></symmetrical>");
  expect_error_at(check(center).all, "expected 3 numbers (x y z) or 6", center, "0 0");
  const std::string frames =
      description(R"(<dynamic><keyframing><phase><frame ftime="0.5"><posture>(vc4 3 0 1 0)</posture>
</frame><frame ftime="0.2"><posture>(vc4 3 0 0 0)</posture></frame></phase></keyframing></dynamic>)");
  expect_error_at(check(frames).all, "frame at 0.2 s is not after the previous frame of its phase (0.5 s)",
                  frames, "0.2");
  const std::string count = description(R"(<dynamic><keyframing><phase><frame ftime="0">
<posture>Humanoid (r_shoulder 3 10 20)</posture></frame></phase></keyframing></dynamic>)");
  expect_error_at(check(count).all, "posture entry r_shoulder declares 3 values but gives 2", count,
                  "(r_shoulder");
  const std::string joint = description(R"(<dynamic><keyframing><phase><frame ftime="0">
<posture>(r_sholder 3 10 20 0)</posture></frame></phase></keyframing></dynamic>)");
  expect_error_at(check(joint).all,
                  "unknown joint or face control 'r_sholder' in the posture; did you mean r_shoulder", joint,
                  "(r_sholder");
  const std::string hand_on_head = description("<static slot=\"HandShape\" value=\"ASL5\" scope=\"head\"/>");
  expect_error_at(check(hand_on_head).all, "HandShape is a slot of an arm", hand_on_head, "<static");
}

TEST(Errors, MovementProblems) {
  const std::string both = description(R"(<dynamic slot="HandLocation"><dynamicElement>
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
<value type="direction" name="DirU"/><value type="distance" name="10"/></dynamicElement></dynamic>)");
  expect_error_at(check(both).all, "give either an end or a direction with a distance, not both", both,
                  "<value type=\"direction\"");
  const std::string no_distance = description(R"(<dynamic slot="HandLocation"><dynamicElement>
<value type="start" name="LocChest LocCCenter LocNear"/><value type="direction" name="DirU"/></dynamicElement></dynamic>)");
  expect_error_at(check(no_distance).all, "a direction needs a distance value", no_distance,
                  "<value type=\"direction\"");
  const std::string no_shape = description(R"(<dynamic slot="HandLocation"><dynamicElement type="curve">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
</dynamicElement></dynamic>)");
  expect_error_at(check(no_shape).all, "a curve element needs a shape value", no_shape, "<dynamicElement");
  const std::string parallel = description(R"(<dynamic slot="HandLocation"><dynamicElement type="curve">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
<value type="shape" name="LeftC"/><value type="normal" name="DirA"/></dynamicElement></dynamic>)");
  expect_error_at(check(parallel).all, "the curve's normal is parallel to its chord", parallel, "DirA");
  const std::string extent = description(R"(<dynamic slot="HandLocation"><dynamicElement type="curve">
<value type="start" name="LocChest LocCCenter LocNear"/><value type="end" name="LocChest LocCCenter LocFar"/>
<value type="shape" name="LeftC"/><value type="extent" name="2.5"/></dynamicElement></dynamic>)");
  expect_error_at(check(extent).all, "curve extent 2.5 is out of range: expected 0 to 1", extent, "2.5");
  const std::string cancel = description(R"(<static slot="PalmOrientation" value="DirLR"/>)");
  expect_error_at(check(cancel).all, "the letters of DirLR cancel out", cancel, "DirLR");
  const std::string missing = description(R"(<static slot="HandLocation" value="LocChest LocNorm"/>)");
  expect_error_at(check(missing).all, "the location lacks a lateral position (LocLeft, ", missing,
                  "LocChest");
  const std::string twice =
      description(R"(<static slot="HandLocation" value="LocChest LocHip LocCCenter LocNorm"/>)");
  expect_error_at(check(twice).all, "two heights: LocChest and LocHip", twice, "LocHip");
}

}  // namespace
}  // namespace coverbal::murml

namespace coverbal::murml {
namespace {

TEST(Errors, EscapedAmpersandsAreText) {
  // "&amp;lol;" is the text "&lol;", not a reference; a reference in text is reported at its '&'.
  const std::string text =
      "<definition><utterance><specification>a &amp;lol; b</specification></utterance></definition>";
  const auto c = test::check(text);
  EXPECT_TRUE(c.read.ok()) << test::dump(c.all);
  EXPECT_EQ(c.read.utterance.tokens.at(1).text, "&lol;");
  const std::string bad =
      "<definition><utterance><specification>\n  a &lol; b</specification></utterance></definition>";
  const auto checked = test::check(bad);
  const spec::Diagnostic* d = test::find(checked.all, "undefined entity &lol;");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->where.line, 2);
  EXPECT_EQ(d->where.column, 5);
}

}  // namespace
}  // namespace coverbal::murml

// The judge passes hand-written correct feedback and fails hand-written wrong feedback, for every rule.
#include <gtest/gtest.h>

#include "test_util.h"

namespace coverbal::bml_judge {
namespace {

using test::Ev;
using test::has_failure;
using test::judge_xml;

Scenario corpus(const char* name) { return scenario_of(test::corpus_root() / name); }

// core/testspeech.xml: speech1:start = 0.
std::vector<Ev> speech_ok() {
  return {{"bml1:start", 0, 0},
          {"bml1:speech1:start", 0, 0},
          {"bml1:speech1:end", 1.8, 1.8},
          {"bml1:end", 0, 1.8}};
}

TEST(Judge, SpeechCorrectFeedbackPasses) {
  const Verdict v = judge_xml(corpus("core/testspeech.xml"), speech_ok());
  EXPECT_TRUE(v.passed()) << v.to_string();
  // Within 0.1 s, and on another clock origin (time is in the block).
  std::vector<Ev> late{{"bml1:start", 0, 5},
                       {"bml1:speech1:start", 0.08, 5.08},
                       {"bml1:speech1:end", 1.8, 6.8},
                       {"bml1:end", 0, 6.8}};
  EXPECT_TRUE(judge_xml(corpus("core/testspeech.xml"), late).passed());
}

TEST(Judge, EveryFeedbackRuleCanFail) {
  const Scenario s = corpus("core/testspeech.xml");
  auto with = [&](auto change) {
    std::vector<Ev> e = speech_ok();
    change(e);
    return judge_xml(s, e);
  };
  EXPECT_TRUE(has_failure(with([](auto& e) { e.pop_back(); }), "never ended"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e.erase(e.begin()); }), "never started"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e.insert(e.begin() + 1, {"bml1:start", 0, 0});
                          }),
                          "exactly one start"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e.push_back({"bml1:end", 0, 1.8});
                          }),
                          "exactly one start and one end"));
  EXPECT_TRUE(has_failure(with([](auto& e) { std::swap(e[0], e[3]); }), "ends"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e.erase(e.begin() + 2); }), "misses sync point(s) end"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e.insert(e.begin() + 2, {"bml1:speech1:start", 0, 0});
                          }),
                          "second time"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e[1].time = e[1].global = 0.2; }), "off by 0.2"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e.insert(e.begin() + 1, {"bml1:speech1:stroke", 0, 0});
                          }),
                          "not a sync point"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e.insert(e.begin() + 1, {"bml1:g9:start", 0, 0});
                          }),
                          "has not"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e.insert(e.begin(), {"bml7:start", 0, 0}); }), "no file of"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e[2].time = 2.5; }), "time should be globalTime"));
  // Stream order: the end sent before the start, at equal times (only the order is wrong).
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e[2].time = e[2].global = 0;
                            std::swap(e[1], e[2]);
                          }),
                          "the order is start, end"));
  EXPECT_TRUE(has_failure(with([](auto& e) { e[2].global = 3; }), "outside its block"));
  EXPECT_TRUE(has_failure(with([](auto& e) { std::swap(e[2], e[3]); }), "after its block ends"));
  EXPECT_TRUE(has_failure(with([](auto& e) {
                            e[2].global = 0.5;
                            e[2].time = 0.5;
                            e[1].global = 1.0;
                            e[1].time = 0.0;
                          }),
                          "globalTime order"));
  const Verdict warned =
      judge(s, parse_feedback(test::feedback_xml(
                   speech_ok(), "<warningFeedback id=\"bml1:speech1\" type=\"X\">x</warningFeedback>")));
  EXPECT_TRUE(has_failure(warned, "unexpected warningFeedback"));
  // An empty feedback fails every scenario of the corpus.
  for (const Scenario& sc : scenarios(test::corpus_root())) {
    EXPECT_FALSE(judge(sc, Feedback{}).passed()) << sc.name;
  }
}

TEST(Judge, OrderRelationsAreStrict) {
  // core/testspeechandnod_synctimed.xml: speech1:s1 = 10, speech1:start = nod1:start, start < 10, end > 10.
  const Scenario s = corpus("core/testspeechandnod_synctimed.xml");
  auto feedback = [](double start, double end) {
    return std::vector<Ev>{{"bml1:start", 0, 0},
                           {"bml1:speech1:start", start, start},
                           {"bml1:nod1:start", start, start},
                           {"bml1:nod1:ready", start + 0.2, start + 0.2},
                           {"bml1:nod1:strokeStart", start + 0.3, start + 0.3},
                           {"bml1:nod1:stroke", start + 0.4, start + 0.4},
                           {"bml1:nod1:strokeEnd", start + 0.5, start + 0.5},
                           {"bml1:nod1:relax", start + 0.6, start + 0.6},
                           {"bml1:nod1:end", start + 0.8, start + 0.8},
                           {"bml1:speech1:s1", 10, 10},
                           {"bml1:speech1:end", end, end},
                           {"bml1:end", 0, end}};
  };
  EXPECT_TRUE(judge_xml(s, feedback(9.0, 11)).passed()) << judge_xml(s, feedback(9.0, 11)).to_string();
  EXPECT_TRUE(has_failure(judge_xml(s, feedback(9.0, 10)), "'>' does not hold"));
}

// core/testspeechgestures.xml, the named exception: timed from the block (+2/-2, shifted to start at 0).
std::vector<Ev> gestures(double g1_end) {
  std::vector<Ev> e{{"bml1:start", 0, 0},
                    {"bml1:transleft:start", 0, 0},
                    {"bml1:transleft:ready", 0.5, 0.5},
                    {"bml1:transleft:strokeStart", 0.8, 0.8},
                    {"bml1:transleft:stroke", 1.0, 1.0},
                    {"bml1:transleft:strokeEnd", 1.2, 1.2},
                    {"bml1:transleft:relax", 1.5, 1.5},
                    {"bml1:welkom:start", 2, 2},
                    {"bml1:welkom:deicticheart1", 2, 2},
                    {"bml1:transleft:end", 2, 2},
                    {"bml1:g1:start", 2, 2},
                    {"bml1:g1:ready", 2.3, 2.3},
                    {"bml1:g1:strokeStart", 2.5, 2.5},
                    {"bml1:g1:stroke", 2.8, 2.8},
                    {"bml1:g1:strokeEnd", g1_end - 0.8, g1_end - 0.8},
                    {"bml1:g1:relax", g1_end - 0.5, g1_end - 0.5},
                    {"bml1:g1:end", g1_end, g1_end}};
  for (const char* sync : {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"}) {
    static double t = 0;
    t = std::string(sync) == "start" ? g1_end + 0.5 : std::string(sync) == "end" ? g1_end + 2.8 : t + 0.3;
    e.push_back({std::string("bml1:relaxleft:") + sync, t, t});
  }
  e.push_back({"bml1:welkom:beat1b1", 9, 9});
  e.push_back({"bml1:welkom:end", 14, 14});
  e.push_back({"bml1:end", 0, 14});
  return e;
}

TEST(Judge, GestureCaseJudgedOnItsBlock) {
  const Scenario s = corpus("core/testspeechgestures.xml");
  const Verdict ok = judge_xml(s, gestures(4));
  EXPECT_TRUE(ok.passed()) << ok.to_string();
  // Timed as the comment says (g1 ends at deicticheart1+1 = 3): fails.
  EXPECT_TRUE(has_failure(judge_xml(s, gestures(3)), "g1:end = welkom:deicticheart1+2 = 4"));
  // A gesture missing a phase, and phases out of order in time.
  auto e = gestures(4);
  e.erase(e.begin() + 12);  // bml1:g1:strokeStart
  EXPECT_TRUE(has_failure(judge_xml(s, e), "misses sync point(s) strokeStart"));
  e = gestures(4);
  e[13].time = 2.4;  // g1:stroke before g1:strokeStart in time, same stream position
  EXPECT_TRUE(has_failure(judge_xml(s, e), "must be non-decreasing"));
}

TEST(Judge, WarningsWhereTheCaseExpectsThem) {
  const Scenario noid = corpus("core/bmlnoid.xml");
  EXPECT_TRUE(has_failure(judge(noid, Feedback{}), "expects one"));
  // The block has no id to name; a warning naming what it can is attributed to it.
  const Verdict named =
      judge(noid, parse_feedback(test::feedback_xml(
                      {}, "<warningFeedback id=\"bml\" type=\"PARSING_FAILURE\">no id</warningFeedback>")));
  EXPECT_TRUE(named.passed()) << named.to_string();

  // Two fully overlapping gazes: one dropped with a warning.
  const Scenario overlap = corpus("core/testgazeoverlap.xml");
  std::vector<Ev> gaze1{{"bml1:start", 0, 0},           {"bml1:gaze1:start", 1, 1},
                        {"bml1:gaze1:ready", 1.5, 1.5}, {"bml1:gaze1:relax", 9, 9},
                        {"bml1:gaze1:end", 10, 10},     {"bml1:end", 0, 10}};
  const std::string drop =
      "<warningFeedback id=\"bml1:gaze2\" type=\"CANNOT_CREATE_BEHAVIOR\">overlap</warningFeedback>";
  const Verdict dropped = judge(overlap, parse_feedback(test::feedback_xml(gaze1, drop)));
  EXPECT_TRUE(dropped.passed()) << dropped.to_string();
  EXPECT_FALSE(dropped.notes.empty());
  EXPECT_TRUE(has_failure(judge_xml(overlap, gaze1), "expects one"));
  EXPECT_TRUE(has_failure(judge_xml(overlap, gaze1), "bml1:gaze2"));  // and gaze2 is simply missing
  auto partly = gaze1;
  partly.insert(partly.begin() + 2, {"bml1:gaze2:start", 1, 1});
  EXPECT_TRUE(
      has_failure(judge(overlap, parse_feedback(test::feedback_xml(partly, drop))), "misses sync point"));

  // Permitted, not required.
  const Scenario shortbeh = corpus("core/testshortbeh.xml");
  std::vector<Ev> nod{{"bml1:start", 0, 0}, {"bml1:nod1:start", 0, 0}};
  for (const char* sync : {"ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"}) {
    nod.push_back({std::string("bml1:nod1:") + sync, 0.00001, 0.00001});
  }
  nod.push_back({"bml1:end", 0, 0.00001});
  EXPECT_TRUE(judge_xml(shortbeh, nod).passed()) << judge_xml(shortbeh, nod).to_string();
  EXPECT_TRUE(judge_xml(shortbeh, nod,
                        "<warningFeedback id=\"bml1:nod1\" type=\"IMPOSSIBLE_TO_SCHEDULE\">short"
                        "</warningFeedback>")
                  .passed());
}

// asap/chunking: bml2 is chunked after bml1, so bml1:g1:relax = bml2:g1:start (globalTime).
std::vector<Ev> chunking(double first_relax) {
  return {{"bml1:start", 0, 0},
          {"bml1:speech1:start", 5, 5},
          {"bml1:g1:start", 5.8, 5.8},
          {"bml1:g1:ready", 6.0, 6.0},
          {"bml1:g1:strokeStart", 6.2, 6.2},
          {"bml1:speech1:chunk", 6.5, 6.5},
          {"bml1:g1:stroke", 6.5, 6.5},
          {"bml1:speech1:end", 6.5, 6.5},
          {"bml1:g1:strokeEnd", 6.55, 6.55},
          {"bml1:g1:relax", first_relax, first_relax},
          {"bml1:g1:end", 6.9, 6.9},
          {"bml1:end", 0, 6.9},
          {"bml2:start", 0, 6.9},
          {"bml2:g1:start", 0, 6.9},
          {"bml2:g1:ready", 0.2, 7.1},
          {"bml2:g1:strokeStart", 0.3, 7.2},
          {"bml2:speech1:start", 0.5, 7.4},
          {"bml2:speech1:this", 0.5, 7.4},
          {"bml2:g1:stroke", 0.5, 7.4},
          {"bml2:g1:strokeEnd", 0.7, 7.6},
          {"bml2:g1:relax", 1.0, 7.9},
          {"bml2:g1:end", 1.4, 8.3},
          {"bml2:speech1:end", 2.1, 9.0},
          {"bml2:end", 2.1, 9.0}};
}

TEST(Judge, ChunkingScenarioCrossBlockRelation) {
  const Scenario s = corpus("asap/chunking");
  ASSERT_EQ(s.files.size(), 2u);
  const Verdict ok = judge_xml(s, chunking(6.9));
  EXPECT_TRUE(ok.passed()) << ok.to_string();
  const Verdict late = judge_xml(s, chunking(6.6));
  EXPECT_FALSE(late.passed());
  EXPECT_TRUE(has_failure(late, "bml1:g1:relax = bml2:g1:start")) << late.to_string();
  EXPECT_EQ(late.failures.size(), 1u) << late.to_string();
  // The second chunk's block must start and end too.
  auto e = chunking(6.9);
  e.pop_back();
  EXPECT_TRUE(has_failure(judge_xml(s, e), "block bml2 never ended"));
}

TEST(Judge, CaseDefectsAreNotesNotFailures) {
  // asap/appendafter/testnodappendafter.xml expects speech1:start = 0 of a block that has only nod1.
  const Scenario s = corpus("asap/appendafter");
  std::vector<Ev> e;
  double t = 0;
  for (const char* b : {"bml1", "bml2", "bml3"}) {
    const std::string id = b;
    e.push_back({id + ":start", 0, t});
    e.push_back({id + ":speech1:start", 0, t});
    e.push_back({id + ":speech1:end", 1, t + 1});
    e.push_back({id + ":end", 0, t + 1});
    t += 1;
  }
  e.push_back({"bml4:start", 0, 3});
  double u = 0;
  for (const char* sync : {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"}) {
    e.push_back({std::string("bml4:nod1:") + sync, u, 3 + u});
    u += 0.1;
  }
  e.push_back({"bml4:end", 0, 3.6});
  const Verdict v = judge_xml(s, e);
  EXPECT_TRUE(v.passed()) << v.to_string();
  ASSERT_EQ(v.notes.size(), 1u);
  EXPECT_NE(v.notes[0].find("has no behaviour 'speech1'"), std::string::npos);
}

TEST(Judge, InterruptedBlocksMayStopEarly) {
  // asap/interruptblock: bml2 interrupts bml1; bml1's behaviours stop, bml1 still ends.
  const Scenario s = corpus("asap/interruptblock");
  std::vector<Ev> e{{"bml1:start", 0, 0},          {"bml1:speech1:start", 0, 0}, {"bml1:nod1:start", 0, 0},
                    {"bml1:nod1:ready", 0.3, 0.3}, {"bml2:start", 0, 0.4},       {"bml1:end", 0, 0.4},
                    {"bml2:end", 0, 0.4}};
  const Verdict v = judge_xml(s, e);
  EXPECT_TRUE(v.passed()) << v.to_string();
  EXPECT_FALSE(v.notes.empty());
  // Not a prefix: a gap.
  e.erase(e.begin() + 2);
  EXPECT_TRUE(has_failure(judge_xml(s, e), "misses sync point"));
}

}  // namespace
}  // namespace coverbal::bml_judge

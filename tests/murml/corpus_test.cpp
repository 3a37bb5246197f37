// The shared corpus (../shared/corpus): every file of the three sets the issue names reads and resolves
// without error, and what was read matches the file (counted independently from its text).
#include <gtest/gtest.h>

#include <regex>

#include "../support/builtin.h"
#include "body/skeleton.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

// Occurrences of an element's start tag in the text outside comments (with or without a namespace prefix).
int count_tags(const std::string& text, const std::string& element) {
  static const std::regex comments("<!--[\\s\\S]*?-->");
  const std::string stripped = std::regex_replace(text, comments, "");
  const std::regex tag("<(\\w+:)?" + element + "[\\s/>]");
  return static_cast<int>(
      std::distance(std::sregex_iterator(stripped.begin(), stripped.end(), tag), std::sregex_iterator()));
}

struct Counts {
  int statics = 0, dynamics = 0, elements = 0, values = 0, frames = 0, symmetricals = 0;
};
void count(const spec::Constraint& c, Counts& n) {
  n.statics += c.kind == spec::NodeKind::kStatic ? 1 : 0;
  n.dynamics += c.kind == spec::NodeKind::kDynamic ? 1 : 0;
  n.symmetricals += c.kind == spec::NodeKind::kSymmetrical ? 1 : 0;
  n.elements += static_cast<int>(c.elements.size());
  for (const auto& e : c.elements) n.values += static_cast<int>(e.values.size());
  if (c.keyframing) {
    for (const auto& p : c.keyframing->phases) n.frames += static_cast<int>(p.frames.size());
  }
  for (const auto& k : c.children) count(k, n);
}

TEST(Corpus, EveryFileReadsAndResolvesWithoutError) {
  const auto files = test::corpus_files();
  ASSERT_GE(files.size(), 150u) << "the corpus is expected in " << test::shared_dir();
  const body::Skeleton& s = builtin::skeleton();
  int gestures = 0, strokes = 0, hand_shapes = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = test::read_text(file);
    const auto r = parse(text, file.string(), builtin::vocabulary());
    ASSERT_TRUE(r.ok()) << test::dump(r.diagnostics);
    const auto res = resolve(r.utterance, builtin::body_vocabulary());
    ASSERT_TRUE(res.ok()) << test::dump(res.diagnostics);
    ASSERT_EQ(res.gestures.size(), r.utterance.gestures.size());
    gestures += static_cast<int>(res.gestures.size());

    // What was read is what the file holds (dynamic elements written as statics are counted as statics).
    Counts n;
    for (const auto& g : r.utterance.gestures) count(*g.constraints, n);
    const int static_dynamics = count_tags(text, "dynamic") - n.dynamics;
    EXPECT_EQ(n.statics, count_tags(text, "static") + static_dynamics);
    EXPECT_EQ(n.elements, count_tags(text, "dynamicElement"));
    EXPECT_EQ(n.values, count_tags(text, "value"));
    EXPECT_EQ(n.frames, count_tags(text, "frame"));
    EXPECT_EQ(n.symmetricals, count_tags(text, "symmetrical"));
    EXPECT_EQ(static_cast<int>(r.utterance.gestures.size()),
              count_tags(text, "gesture") +
                  (r.utterance.kind == spec::DocumentKind::kUtterance
                       ? 0
                       : count_tags(text, "murml-description") - count_tags(text, "gesture")));

    for (std::size_t i = 0; i < res.gestures.size(); ++i) {
      const ResolvedGesture& g = res.gestures[i];
      // A symmetrical gesture moves both arms.
      if (count_tags(text, "symmetrical") > 0 && n.symmetricals > 0 && g.uses(Part::kRightArm)) {
        bool has_symmetry = false;
        for (const auto& t : g.timing_tree) has_symmetry = has_symmetry || t.symmetric;
        if (has_symmetry) {
          EXPECT_TRUE(g.uses(Part::kLeftArm)) << g.id;
        }
      }
      for (const auto& c : g.constraints) {
        for (const auto& seg : c.locations) {
          if (seg.relative) continue;
          // Wrist targets lie within the arm's reach of its shoulder.
          const auto arm = c.part == Part::kLeftArm ? spec::Arm::kLeft : spec::Arm::kRight;
          const float reach = builtin::vocabulary().reach() * builtin::body_vocabulary().arm_length(arm);
          EXPECT_LE((seg.end - builtin::body_vocabulary().shoulder(arm)).norm(), reach + 1e-4f);
        }
        for (const auto& d : c.directions) {
          if (!c.point_to) {
            EXPECT_NEAR(d.end.norm(), 1.0f, 1e-5f);
          }
        }
        for (const auto& h : c.hand_shapes) {
          ++hand_shapes;
          for (const auto& j : h.end.joints)
            EXPECT_TRUE(s.within_limits(j.joint, j.rotation)) << h.end_symbol;
        }
        for (const auto& k : c.keyframes) {
          for (const auto& p : k.phases) {
            for (const auto& f : p.frames) {
              for (const auto& j : f.joints)
                EXPECT_TRUE(s.within_limits(j.joint, j.rotation)) << s.name(j.joint);
            }
          }
        }
      }
      strokes += g.stroke_count(Part::kRightArm) + g.stroke_count(Part::kLeftArm);
    }
  }
  EXPECT_GT(gestures, 200);
  EXPECT_GT(strokes, 200);
  EXPECT_GT(hand_shapes, 150);
}

const ResolvedGesture& only(const ResolveResult& r, std::size_t i = 0) {
  EXPECT_GT(r.gestures.size(), i);
  return r.gestures.at(i);
}

ResolveResult resolve_file(const std::string& relative) {
  const auto r = parse_file(test::shared_dir() / "corpus" / relative, builtin::vocabulary());
  EXPECT_TRUE(r.ok()) << test::dump(r.diagnostics);
  return resolve(r.utterance, builtin::body_vocabulary());
}

TEST(Corpus, ZipperMovesTheRightHandUpAndDownTwice) {
  const auto r = resolve_file("asap-murml/examples/01_fo_reissverschluss.us");
  const ResolvedGesture& g = only(r);
  EXPECT_EQ(g.stroke_count(Part::kRightArm), 4);
  EXPECT_EQ(g.stroke_count(Part::kLeftArm), 0);
  EXPECT_EQ(g.count(Part::kLeftArm, spec::Slot::kHandLocation), 1);  // the left hand holds still
  EXPECT_EQ(g.count(Part::kHead, spec::Slot::kGazeDirection), 2);
  ASSERT_TRUE(g.timing.has_value());
  EXPECT_DOUBLE_EQ(g.timing->onset, 1.0);
  EXPECT_DOUBLE_EQ(g.timing->end, 3.0);
  for (const auto& c : g.constraints) {
    if (c.slot == spec::Slot::kHandLocation && c.dynamic) {
      // Up 40 cm, down 40 cm, twice.
      ASSERT_EQ(c.locations.size(), 4u);
      EXPECT_NEAR(c.locations[0].end.y() - c.locations[0].start.y(), 0.40f, 1e-5f);
      EXPECT_NEAR(c.locations[1].end.y() - c.locations[1].start.y(), -0.40f, 1e-5f);
    }
  }
}

TEST(Corpus, PerfumeRepeatsItsHandShapesAndLooksAround) {
  const auto r = resolve_file("asap-murml/examples/34_koludi_parfuem.us");
  ASSERT_EQ(r.gestures.size(), 5u);  // one hand gesture and four gaze shifts
  const ResolvedGesture& g = r.gestures[0];
  EXPECT_EQ(g.count(Part::kRightArm, spec::Slot::kHandShape), 6);
  bool repeats = false;
  for (const auto& t : g.timing_tree) repeats = repeats || (t.period == 2 && t.repetitions == 3);
  EXPECT_TRUE(repeats);
  for (std::size_t i = 1; i < 5; ++i)
    EXPECT_EQ(r.gestures[i].count(Part::kHead, spec::Slot::kGazeDirection), 1);
}

TEST(Corpus, ShelfCopiesTheRightArmOntoTheLeftLower) {
  const auto r = resolve_file("asap-murml/examples/12_denule_regal.us");
  const ResolvedGesture& g = only(r);
  EXPECT_EQ(g.stroke_count(Part::kRightArm), 3);
  EXPECT_EQ(g.stroke_count(Part::kLeftArm), 3);
  EXPECT_EQ(g.count(Part::kLeftArm, spec::Slot::kHandShape),
            1);  // given for the left arm: not mirrored again
}

TEST(Corpus, BmlMurmlCurveAndFaceKeyframes) {
  const auto hand = resolve_file("bml-realizer-tester/testcases/bml-1/murml/murmlhandlocation.xml");
  const ResolvedGesture& g = only(hand);
  EXPECT_EQ(g.form, spec::GestureForm::kBml);
  EXPECT_EQ(g.stroke_count(Part::kRightArm), 1);
  const auto& seg = g.constraints.at(0).locations.at(0);
  EXPECT_EQ(seg.kind, SegmentKind::kCurve);
  EXPECT_FLOAT_EQ(seg.curve.extent, 0.6f);
  EXPECT_EQ(seg.curve.shape, CurveShape::kLeftC);
  const auto face = resolve_file("bml-realizer-tester/testcases/bml-1/murml/murmlfacekeyframe.xml");
  const auto& frames = only(face).constraints.at(0).keyframes.at(0).phases.at(0).frames;
  ASSERT_EQ(frames.size(), 5u);
  ASSERT_EQ(frames[1].face.size(), 1u);
  EXPECT_EQ(frames[1].face[0].channel, "blink");
  EXPECT_FLOAT_EQ(frames[1].face[0].weight, 1.0f);
  const auto body = resolve_file("bml-realizer-tester/testcases/bml-1/murml/murmlbodykeyframe.xml");
  EXPECT_EQ(only(body).constraints.at(0).keyframes.at(0).phases.at(0).frames.size(), 5u);
}

}  // namespace
}  // namespace coverbal::murml

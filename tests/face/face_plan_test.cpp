// The face plan: lips, jaw, brows, blinks and expressions sampled from real synthesized speech.
#include "face/face_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../support/alloc_counter.h"
#include "../support/builtin.h"
#include "body/skeleton.h"
#include "common/error.h"
#include "speech/synthesizer.h"

namespace coverbal::face {
namespace {

using ::testing::HasSubstr;

speech::Phrase say(std::initializer_list<const char*> words, std::string voice = "en",
                   std::optional<int> focus = {}) {
  speech::PhraseRequest r;
  r.voice = std::move(voice);
  r.focus = focus;
  for (const char* w : words) r.tokens.push_back(speech::Token::word(w));
  return speech::synthesize(r);
}

struct Sampled {
  std::vector<float> w;
  float jaw = 0.0f;
  float operator[](const char* channel) const { return w[builtin::face_model().find_channel(channel)]; }
};

Sampled at(const FacePlan& plan, double t) {
  Sampled s;
  s.w.resize(plan.channel_count());
  EXPECT_TRUE(plan.sample(t, s.w, &s.jaw));
  return s;
}

std::string strongest_viseme(const Sampled& s) {
  const auto& m = builtin::face_model();
  int best = 0;
  for (int v = 0; v < kVisemeCount; ++v) {
    if (s.w[m.viseme_channel(static_cast<Viseme>(v))] > s.w[m.viseme_channel(static_cast<Viseme>(best))])
      best = v;
  }
  return std::string(viseme_name(static_cast<Viseme>(best)));
}

double middle(const speech::Phrase& p, const speech::Phoneme& ph) {
  return p.seconds((ph.closure + ph.end) / 2);
}

TEST(FacePlan, LipsCloseForBilabialsAndOpenForVowels) {
  const speech::Phrase p = say({"papa", "mama", "baba"});
  const PlacedPhrase placed[] = {{&p, 0.0}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed);
  int checked = 0;
  for (const auto& ph : p.phonemes) {
    const Sampled s = at(plan, middle(p, ph));
    if (ph.symbol == "p" || ph.symbol == "m" || ph.symbol == "b") {
      EXPECT_EQ(strongest_viseme(s), "PP") << ph.symbol << " at " << middle(p, ph);
      EXPECT_GT(s["viseme_PP"], 0.5f);
      ++checked;
    } else if (ph.syllabic && ph.stress == speech::Stress::kPrimary) {
      EXPECT_EQ(strongest_viseme(s), "aa") << ph.symbol << " at " << middle(p, ph);
      ++checked;
    }
  }
  EXPECT_GE(checked, 9);
}

TEST(FacePlan, CoarticulationAnticipatesAndBlends) {
  // Lip rounding of "ou" starts before the rounded vowel: at the s of "soon" the lips already round, and
  // more than at the s of "seen".
  const speech::Phrase soon = say({"soon"}), seen = say({"seen"});
  const PlacedPhrase a[] = {{&soon, 0.0}}, b[] = {{&seen, 0.0}};
  const FacePlan pa = FacePlan::build(builtin::face_model(), builtin::skeleton(), a),
                 pb = FacePlan::build(builtin::face_model(), builtin::skeleton(), b);
  auto s_middle = [](const speech::Phrase& p) {
    for (const auto& ph : p.phonemes) {
      if (ph.symbol == "s") return middle(p, ph);
    }
    return -1.0;
  };
  const Sampled in_soon = at(pa, s_middle(soon)), in_seen = at(pb, s_middle(seen));
  EXPECT_GT(in_soon["viseme_ou"], 0.15f);
  EXPECT_GT(in_soon["viseme_ou"], in_seen["viseme_ou"] + 0.1f);
  EXPECT_GT(in_seen["viseme_ih"], in_soon["viseme_ih"] + 0.1f);
}

TEST(FacePlan, WeightsAreContinuousBoundedAndVisemesSumToOne) {
  const speech::Phrase p = say({"The", "quick", "brown", "fox", "jumps", "over", "the", "lazy", "dog."});
  const PlacedPhrase placed[] = {{&p, 0.5}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed);
  const auto& m = builtin::face_model();
  std::vector<float> prev;
  for (double t = 0.0; t < plan.duration(); t += 0.001) {
    const Sampled s = at(plan, t);
    float sum = 0.0f;
    for (int v = 0; v < kVisemeCount; ++v) sum += s.w[m.viseme_channel(static_cast<Viseme>(v))];
    ASSERT_NEAR(sum, 1.0f, 1e-4f) << t;
    for (float w : s.w) ASSERT_TRUE(w >= 0.0f && w <= 1.0f) << t;
    if (!prev.empty()) {
      for (int c = 0; c < kVisemeCount; ++c) {
        ASSERT_LT(std::abs(s.w[m.viseme_channel(static_cast<Viseme>(c))] - prev[c]), 0.12f) << "at " << t;
      }
    }
    prev.assign(kVisemeCount, 0.0f);
    for (int c = 0; c < kVisemeCount; ++c) prev[c] = s.w[m.viseme_channel(static_cast<Viseme>(c))];
  }
  // Before the phrase starts and long after it ends: the mouth is at rest.
  EXPECT_GT(at(plan, 0.1)["viseme_sil"], 0.99f);
  EXPECT_GT(at(plan, plan.duration() + 5.0)["viseme_sil"], 0.99f);
}

TEST(FacePlan, JawOpensForVowelsWithinTheHingeLimits) {
  const speech::Phrase p = say({"papa", "mama"});
  const PlacedPhrase placed[] = {{&p, 0.0}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed);
  const auto& sk = builtin::skeleton();
  const int jaw = sk.require("temporomandibular");
  const auto& hinge = sk.hinge(jaw);
  for (double t = -1.0; t < plan.duration() + 1.0; t += 0.002) {
    const float a = plan.jaw_angle(t);
    ASSERT_GE(a, hinge.range.min);
    ASSERT_LE(a, hinge.range.max);
    ASSERT_TRUE(sk.within_limits(jaw, jaw_rotation(sk.require_hinge("temporomandibular"), a))) << t;
    ASSERT_FLOAT_EQ(a, at(plan, t).jaw);
  }
  float open = 0.0f, closed = 1.0f;
  for (const auto& ph : p.phonemes) {
    if (ph.symbol == "p" || ph.symbol == "m") closed = std::min(closed, plan.jaw_angle(middle(p, ph)));
    if (ph.syllabic && ph.stress == speech::Stress::kPrimary)
      open = std::max(open, plan.jaw_angle(middle(p, ph)));
  }
  EXPECT_GT(open, closed + 4.0f * body::kDegToRad);
  // Out of range angles are clamped when turned into a rotation.
  EXPECT_TRUE(sk.within_limits(jaw, jaw_rotation(sk.require_hinge("temporomandibular"), 2.0f)));
  EXPECT_TRUE(sk.within_limits(jaw, jaw_rotation(sk.require_hinge("temporomandibular"), -2.0f)));
}

TEST(FacePlan, BrowsRiseOnAccentsMostOnTheNucleus) {
  const speech::Phrase p = say({"and", "make", "it", "this", "big."}, "en", 3);
  const PlacedPhrase placed[] = {{&p, 1.0}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed);
  ASSERT_EQ(plan.brow_raises().size(), p.accents.size());
  const auto* nucleus = p.nucleus_accent();
  ASSERT_NE(nucleus, nullptr);
  const auto& ns = p.syllables[nucleus->syllable];
  const double on = 1.0 + p.seconds(ns.start), off = 1.0 + p.seconds(ns.end);
  const auto& brow = builtin::face_model().brow();
  EXPECT_NEAR(at(plan, (on + off) / 2)["brow_up"], brow.nucleus, 1e-4f);
  // It rises before the syllable (attack), and is down well before and well after.
  EXPECT_GT(at(plan, on - brow.attack / 2)["brow_up"], 0.1f);
  EXPECT_LT(at(plan, on - brow.attack / 2)["brow_up"], brow.nucleus);
  EXPECT_EQ(at(plan, 0.5)["brow_up"], 0.0f);
  EXPECT_EQ(at(plan, 1.0 + p.duration() + 1.0)["brow_up"], 0.0f);
  // A non-nuclear accent gets the smaller raise.
  for (const auto& a : p.accents) {
    if (a.nucleus) continue;
    const auto& s = p.syllables[a.syllable];
    const double mid = 1.0 + p.seconds((s.start + s.end) / 2);
    EXPECT_LT(at(plan, mid)["brow_up"], brow.nucleus);
    EXPECT_GE(at(plan, mid)["brow_up"], brow.accent - 1e-4f);
  }
}

TEST(FacePlan, BlinksAreSeededAndNatural) {
  const speech::Phrase p = say({"hello"});
  const PlacedPhrase placed[] = {{&p, 0.0}};
  FacePlanOptions o;
  o.duration = 120.0;
  o.blink_seed = 7;
  const FacePlan a = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed, {}, o);
  const FacePlan b = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed, {}, o);
  o.blink_seed = 8;
  const FacePlan c = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed, {}, o);
  EXPECT_EQ(a.bake(60.0, 7200), b.bake(60.0, 7200));  // the same bytes
  EXPECT_NE(a.bake(60.0, 7200), c.bake(60.0, 7200));
  const auto& bp = builtin::face_model().blink();
  const auto blinks = a.blinks();
  // About one blink every mean interval; each gap within [min, max].
  EXPECT_GT(blinks.size(), 120.0 / bp.mean_interval * 0.6);
  EXPECT_LT(blinks.size(), 120.0 / bp.mean_interval * 1.4);
  for (std::size_t i = 1; i < blinks.size(); ++i) {
    EXPECT_GE(blinks[i].start - blinks[i - 1].start, bp.min_interval - 1e-9);
    EXPECT_LE(blinks[i].start - blinks[i - 1].start, bp.max_interval + 1e-9);
  }
  // Shut in the middle of a blink, open between blinks.
  const double s = blinks[0].start;
  EXPECT_FLOAT_EQ(at(a, s + bp.close + bp.closed / 2)["blink"], 1.0f);
  EXPECT_EQ(at(a, s + bp.close + bp.closed + bp.open + 0.01)["blink"], 0.0f);
  EXPECT_EQ(at(a, s - 0.01)["blink"], 0.0f);
}

TEST(FacePlan, ExpressionsWithIntensityOnsetAndOffset) {
  const Expression e[] = {{"happy", 0.6f, 1.0, 2.0, 0.2, 0.4}, {"angry", 0.5f, 3.0, 4.0, 0.1, 0.1}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), {}, e);
  EXPECT_EQ(at(plan, 0.9)["happy"], 0.0f);
  EXPECT_GT(at(plan, 1.1)["happy"], 0.0f);
  EXPECT_LT(at(plan, 1.1)["happy"], 0.6f);
  EXPECT_FLOAT_EQ(at(plan, 1.5)["happy"], 0.6f);
  EXPECT_GT(at(plan, 2.2)["happy"], 0.0f);
  EXPECT_EQ(at(plan, 2.5)["happy"], 0.0f);
  EXPECT_FLOAT_EQ(at(plan, 3.5)["angry"], 0.5f);
  EXPECT_FLOAT_EQ(at(plan, 3.5)["brow_down"], 0.5f * 0.7f);
  EXPECT_EQ(at(plan, 3.5)["happy"], 0.0f);
  for (const char* name : {"neutral", "sad", "surprised"}) {
    const Expression one[] = {{name, 1.0f, 0.0, 1.0}};
    const FacePlan p = FacePlan::build(builtin::face_model(), builtin::skeleton(), {}, one);
    if (std::string(name) != "neutral") {
      EXPECT_FLOAT_EQ(at(p, 0.5)[name], 1.0f);
    }
    EXPECT_EQ(at(p, 0.5)["happy"], 0.0f);
  }
}

TEST(FacePlan, PhrasesOnTheUtteranceClock) {
  const speech::Phrase a = say({"mama"}), b = say({"papa"});
  const PlacedPhrase placed[] = {{&a, 0.0}, {&b, 3.0}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed);
  EXPECT_NEAR(plan.duration(), 3.0 + b.duration() + 1.0, 1e-9);
  EXPECT_GT(at(plan, 2.5)["viseme_sil"], 0.99f);  // the pause between them
  const auto first_p =
      std::find_if(b.phonemes.begin(), b.phonemes.end(), [](const auto& ph) { return ph.symbol == "p"; });
  EXPECT_EQ(strongest_viseme(at(plan, 3.0 + middle(b, *first_p))), "PP");
  // The timeline's viseme spans are ordered and non-overlapping.
  const auto spans = plan.visemes();
  ASSERT_GT(spans.size(), 4u);
  for (std::size_t i = 1; i < spans.size(); ++i) EXPECT_LE(spans[i - 1].end, spans[i].start + 1e-12);
}

TEST(FacePlan, SamplingAllocatesNothing) {
  const speech::Phrase p = say({"The", "quick", "brown", "fox", "jumps."}, "en", 2);
  const PlacedPhrase placed[] = {{&p, 0.0}};
  const Expression e[] = {{"happy", 0.5f, 0.0, 1.0}};
  const FacePlan plan = FacePlan::build(builtin::face_model(), builtin::skeleton(), placed, e);
  std::vector<float> w(plan.channel_count());
  float jaw = 0.0f, sum = 0.0f;
  const coverbal::testing::AllocationCounter allocations;
  for (int f = 0; f < 600; ++f) {
    plan.sample(f / 60.0, w, &jaw);
    sum += w[0] + jaw;
  }
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_GT(sum, 0.0f);
}

TEST(FacePlanBadInput, RefusedWithClearErrors) {
  const auto& m = builtin::face_model();
  const PlacedPhrase null_phrase[] = {{nullptr, 0.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), null_phrase); },
              ::testing::ThrowsMessage<Error>(HasSubstr("null")));
  speech::Phrase fake;
  fake.sample_rate = 22050;
  fake.voice = "en";
  fake.samples.resize(100);
  fake.phonemes.push_back(speech::Phoneme{"QQ", 0, 100, 0, 0});
  const PlacedPhrase bad[] = {{&fake, 0.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), bad); },
              ::testing::ThrowsMessage<Error>(HasSubstr("phoneme 'QQ' of voice 'en'")));
  const PlacedPhrase negative[] = {{&fake, -1.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), negative); },
              ::testing::ThrowsMessage<Error>(HasSubstr("negative")));
  const Expression unknown[] = {{"bored", 1.0f, 0.0, 1.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), {}, unknown); },
              ::testing::ThrowsMessage<Error>(HasSubstr("unknown expression 'bored'")));
  const Expression strong[] = {{"happy", 1.5f, 0.0, 1.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), {}, strong); },
              ::testing::ThrowsMessage<Error>(HasSubstr("intensity")));
  const Expression backwards[] = {{"happy", 0.5f, 2.0, 1.0}};
  EXPECT_THAT([&] { FacePlan::build(m, builtin::skeleton(), {}, backwards); },
              ::testing::ThrowsMessage<Error>(HasSubstr("offset")));
  const FacePlan empty = FacePlan::build(m, builtin::skeleton(), {});
  std::vector<float> wrong(3);
  EXPECT_FALSE(empty.sample(0.0, wrong));
  EXPECT_THROW(empty.bake(0.0, 10), Error);
}

}  // namespace
}  // namespace coverbal::face

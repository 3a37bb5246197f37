// The face model's data: channels, viseme tables for every phoneme espeak-ng speaks, parameters.
#include "face/face_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "speech/inventory.h"
#include "speech/synthesizer.h"

namespace coverbal::face {
namespace {

using ::testing::HasSubstr;

TEST(FaceModel, ChannelsAreTheAvatarsMorphTargets) {
  const auto& m = builtin::face_model();
  EXPECT_THAT(m.channels(),
              ::testing::ElementsAre("viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD",
                                     "viseme_kk", "viseme_CH", "viseme_SS", "viseme_nn", "viseme_RR",
                                     "viseme_aa", "viseme_E", "viseme_ih", "viseme_oh", "viseme_ou",
                                     "brow_up", "brow_down", "blink", "happy", "sad", "angry", "surprised"));
  for (int v = 0; v < kVisemeCount; ++v) {
    EXPECT_EQ(m.channel(m.viseme_channel(static_cast<Viseme>(v))),
              "viseme_" + std::string(viseme_name(static_cast<Viseme>(v))));
  }
  for (const char* e : {"neutral", "happy", "sad", "angry", "surprised"})
    EXPECT_NE(m.expression(e), nullptr) << e;
  EXPECT_EQ(m.expression("bored"), nullptr);
}

// Text that makes espeak-ng use its phonemes widely: pangrams and words with rare sounds, per language.
const char* kEnglish[] = {
    "The quick brown fox jumps over the lazy dog.",
    "Pack my box with five dozen liquor jugs!",
    "Sphinx of black quartz, judge my vow.",
    "How vexingly quick daft zebras jump?",
    "The five boxing wizards jump quickly; the job requires extra pluck and zeal.",
    "Measure the pleasure of beige rouge; thin though thy thought, thou hast a thousand yachts.",
    "Bottle, button, rhythm, prism, little, kitten, often, hour, our, year, their, poor, tour, pure.",
    "Church judge ship vision hang singer finger anger orange choir genre lingerie restaurant.",
    "Father, bird, word, heard, cure, fire, power, player, lawyer, boy, coin, toy, near, square, start.",
    "What? Why! Who's there, Mrs Smith and Dr Jones at 42 Baker Street on 3rd May 1999, 7:30 pm.",
    "Naïve café résumé, fiancé, façade, déjà vu, Zürich, Ångström, Málaga.",
    "Uh-huh, hmm, oh, ah, eh, ouch, oops, yeah, nah, wow, hey, psst, shh."};
const char* kGerman[] = {
    "Victor jagt zwölf Boxkämpfer quer über den großen Sylter Deich.",
    "Falsches Üben von Xylophonmusik quält jeden größeren Zwerg.",
    "Zwölf Boxkämpfer jagen Viktor quer über den großen Sylter Deich.",
    "Franz jagt im komplett verwahrlosten Taxi quer durch Bayern.",
    "Ich möchte Brötchen, Käse und Äpfel; die Bäume blühen früh im Frühling.",
    "Pfeffer, Pferd, Zahn, Katze, Schach, Chemie, Bach, ich, acht, Nacht, Licht, Milch, Dolch.",
    "Heute Abend feiern neun Leute euphorisch im Theater; Eier, Mai, Haus, Maus, Häuser.",
    "Der Junge singt lange Lieder, jeder Ring klingt; Genie, Journal, Restaurant, Chance, Orange.",
    "Wer? Wie! Am 3. Mai 1999 um 7:30 Uhr in der Müllerstraße 42 bei Frau Dr. Schmidt.",
    "Rhythmus, Physik, Psychologie, Quelle, Qualität, Xaver, Yacht, Vase, Ypsilon, Typ.",
    "Sehr schöne Öfen, müde Hühner, böse Götter, Öl, Tür, über, Mühle, fühlen, Söhne, Töne.",
    "Erde, Vater, Mutter, besser, Lehrer, Uhr, Ohr, Haar, Meer, wir, mir, für, vor, der."};

std::set<std::string> phonemes_spoken(const char* const* texts, std::size_t n, const std::string& voice) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    speech::PhraseRequest r;
    r.voice = voice;
    std::string text = texts[i];
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t sp = text.find(' ', at);
      const std::string w = text.substr(at, sp == std::string::npos ? std::string::npos : sp - at);
      if (!w.empty()) r.tokens.push_back(speech::Token::word(w));
      if (sp == std::string::npos) break;
      at = sp + 1;
    }
    for (const auto& p : speech::synthesize(r).phonemes) out.insert(p.symbol);
  }
  return out;
}

TEST(FaceModel, EveryPhonemeEspeakSpeaksHasAViseme) {
  const auto& m = builtin::face_model();
  const auto en = phonemes_spoken(kEnglish, std::size(kEnglish), "en");
  const auto de = phonemes_spoken(kGerman, std::size(kGerman), "de");
  // The texts reach much of each inventory.
  EXPECT_GE(en.size(), 45u);
  EXPECT_GE(de.size(), 40u);
  for (const auto& p : en) EXPECT_TRUE(m.target("en", p)) << "en phoneme '" << p << "' has no viseme";
  for (const auto& p : de) EXPECT_TRUE(m.target("de", p)) << "de phoneme '" << p << "' has no viseme";
  // Languages differ where espeak-ng's tables do: "3" is the schwa of "bird" in English, the vocalised r
  // of "über" in German.
  EXPECT_EQ(m.target("en", "3")->viseme, Viseme::kE);
  EXPECT_EQ(m.target("de", "3")->viseme, Viseme::kAa);
}

TEST(FaceModel, EveryPhonemeOfTheInventoryHasAViseme) {
  // data/speech/phonemes.json lists every phoneme of espeak-ng's en and de tables.
  const auto& m = builtin::face_model();
  for (const auto& lang : speech::languages()) {
    for (const auto& [symbol, cls] : lang.phonemes) {
      EXPECT_TRUE(m.target(lang.code, symbol)) << lang.code << " phoneme '" << symbol << "'";
      if (cls == speech::PhonemeClass::kPause) {
        EXPECT_EQ(m.target(lang.code, symbol)->viseme, Viseme::kSil) << symbol;
      }
    }
  }
}

TEST(FaceModel, ObviousVisemes) {
  const auto& m = builtin::face_model();
  for (const char* v : {"en", "de"}) {
    EXPECT_EQ(m.target(v, "p")->viseme, Viseme::kPP);
    EXPECT_EQ(m.target(v, "m")->viseme, Viseme::kPP);
    EXPECT_EQ(m.target(v, "f")->viseme, Viseme::kFF);
    EXPECT_EQ(m.target(v, "s")->viseme, Viseme::kSS);
    EXPECT_EQ(m.target(v, "S")->viseme, Viseme::kCH);
    EXPECT_EQ(m.target(v, "u:")->viseme, Viseme::kOu);
    EXPECT_EQ(m.target(v, "_:")->viseme, Viseme::kSil);
  }
  EXPECT_EQ(m.target("en", "D")->viseme, Viseme::kTH);
  EXPECT_EQ(m.target("de", "y:")->viseme, Viseme::kOu);  // ü: rounded lips
  EXPECT_FALSE(m.target("en", "no-such-phoneme"));
  // h takes its shape from the vowel after it: a weak target.
  EXPECT_LT(m.target("en", "h")->alpha, 0.3f);
}

TEST(FaceModel, MalformedDataIsRefused) {
  const std::string channels = R"({"channels": ["viseme_sil"]})";
  EXPECT_THAT([&] { FaceModel::from_json(channels, "{}", "{}"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("channel 'viseme_PP' is missing")));
  EXPECT_THAT([&] { FaceModel::from_json(R"({"channels": ["a", "a"]})", "{}", "{}"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("appears twice")));
  EXPECT_THROW(FaceModel::from_json("not json", "{}", "{}"), Error);
}

// Unknown keys at every level of data/face/{channels,visemes,face}.json are errors (the phoneme tables, the
// weak phonemes and the expressions are tables whose keys are data); wrong types and numbers out of range
// are refused with their path.
TEST(FaceModel, EveryMistakeInTheFilesIsNamed) {
  const std::string channels(data::file("face/channels.json")), visemes(data::file("face/visemes.json")),
      face(data::file("face/face.json"));
  const FaceModel m = FaceModel::from_json(channels, visemes, face);
  EXPECT_EQ(m.channel_count(), 22);
  EXPECT_EQ(m.expression_names(),
            (std::vector<std::string>{"angry", "happy", "neutral", "sad", "surprised"}));
  coverbal::testing::expect_every_mistake_refused(
      channels, "face/channels.json", {},
      [&](const std::string& text) { FaceModel::from_json(text, visemes, face); });
  coverbal::testing::expect_every_mistake_refused(
      visemes, "face/visemes.json", {"weak_phonemes", "phonemes", "phonemes.*"},
      [&](const std::string& text) { FaceModel::from_json(channels, text, face); });
  coverbal::testing::expect_every_mistake_refused(
      face, "face/face.json", {"expressions", "expressions.*"},
      [&](const std::string& text) { FaceModel::from_json(channels, visemes, text); });
}

}  // namespace
}  // namespace coverbal::face

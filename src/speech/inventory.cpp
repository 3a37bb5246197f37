#include "speech/inventory.h"

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::speech {
namespace {

PhonemeClass parse_class(const data::JsonValue& v) {
  const std::string s = v.string();
  if (s == "pause") return PhonemeClass::kPause;
  if (s == "vowel") return PhonemeClass::kVowel;
  if (s == "liquid") return PhonemeClass::kLiquid;
  if (s == "stop") return PhonemeClass::kStop;
  if (s == "fricative") return PhonemeClass::kFricative;
  if (s == "nasal") return PhonemeClass::kNasal;
  v.fail("unknown phoneme class '" + s + "' (expected pause, vowel, liquid, stop, fricative or nasal)");
}

const Inventory& inventory() {
  static const Inventory inv =
      Inventory::from_json(data::file("speech/voices.json"), data::file("speech/phonemes.json"));
  return inv;
}

}  // namespace

Inventory Inventory::from_json(std::string_view voices_json, std::string_view phonemes_json) {
  Inventory inv = data::read_json(voices_json, "speech/voices.json", [](const data::JsonObject& root) {
    Inventory inv;
    root.comment("about");
    inv.package = root.string("package");
    inv.max_phrase_words = root.integer("max_phrase_words", 1, 100000);
    for (const data::JsonValue v : root.array("voices")) {
      const data::JsonObject voice = v.object();
      Language l;
      l.code = voice.string("code");
      l.espeak_voice = voice.string("espeak");
      l.name = voice.string("name");
      voice.finish();
      inv.languages.push_back(std::move(l));
    }
    return inv;
  });
  data::read_json(phonemes_json, "speech/phonemes.json", [&](const data::JsonObject& root) {
    root.comment("about");
    const data::JsonObject languages = root.object("languages");
    root.finish();
    // The table of each voice's language; a table no voice asks for is an unknown key.
    for (Language& l : inv.languages) {
      for (const auto& [symbol, cls] : languages.object(l.code).entries()) {
        l.phonemes.emplace(symbol, parse_class(cls));
      }
    }
  });
  return inv;
}

PhonemeClass Language::classify(std::string_view symbol) const {
  const auto it = phonemes.find(std::string(symbol));
  if (it != phonemes.end()) return it->second;
  return symbol.empty() || symbol[0] == '_' ? PhonemeClass::kPause : PhonemeClass::kStop;
}

const std::vector<Language>& languages() { return inventory().languages; }

const Language* find_language(std::string_view code) {
  for (const auto& l : languages()) {
    if (l.code == code) return &l;
  }
  return nullptr;
}

std::string language_codes() {
  std::string s;
  for (const auto& l : languages()) s += (s.empty() ? "" : ", ") + l.code;
  return s;
}

const std::string& voice_package() { return inventory().package; }

int max_phrase_words() { return inventory().max_phrase_words; }

}  // namespace coverbal::speech

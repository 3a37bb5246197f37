#include "speech/inventory.h"

#include <nlohmann/json.hpp>

#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::speech {
namespace {

struct Inventory {
  std::vector<Language> languages;
  std::string package;
  int max_phrase_words = 0;
};

PhonemeClass parse_class(const std::string& s, const std::string& symbol) {
  if (s == "pause") return PhonemeClass::kPause;
  if (s == "vowel") return PhonemeClass::kVowel;
  if (s == "liquid") return PhonemeClass::kLiquid;
  if (s == "stop") return PhonemeClass::kStop;
  if (s == "fricative") return PhonemeClass::kFricative;
  if (s == "nasal") return PhonemeClass::kNasal;
  throw Error("speech/phonemes.json: phoneme '" + symbol + "' has unknown class '" + s + "'");
}

Inventory load() {
  Inventory inv;
  try {
    const auto voices = nlohmann::json::parse(data::file("speech/voices.json"));
    const auto phonemes = nlohmann::json::parse(data::file("speech/phonemes.json")).at("languages");
    inv.package = voices.at("package").get<std::string>();
    inv.max_phrase_words = voices.at("max_phrase_words").get<int>();
    for (const auto& v : voices.at("voices")) {
      Language l;
      l.code = v.at("code").get<std::string>();
      l.espeak_voice = v.at("espeak").get<std::string>();
      l.name = v.at("name").get<std::string>();
      for (const auto& [symbol, cls] : phonemes.at(l.code).items()) {
        l.phonemes.emplace(symbol, parse_class(cls.get<std::string>(), symbol));
      }
      inv.languages.push_back(std::move(l));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("speech/voices.json or speech/phonemes.json: ") + e.what());
  }
  if (inv.max_phrase_words < 1) throw Error("speech/voices.json: max_phrase_words must be at least 1");
  return inv;
}

const Inventory& inventory() {
  static const Inventory inv = load();
  return inv;
}

}  // namespace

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

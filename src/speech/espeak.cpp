// The espeak-ng backend. espeak-ng is a C library with process-wide state (one voice, one callback), so
// every call takes one mutex; the events and audio of a call are collected there and turned into a
// Phrase after the lock is released.
#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include "speech/inventory.h"
#include "speech/phonology.h"
#include "speech/ssml.h"
#include "speech/synthesizer.h"
#include "speech/text.h"

namespace coverbal::speech {
namespace {

struct Event {
  espeak_EVENT_TYPE type;
  int text_position;  // 1-based, in code points of the SSML text
  std::int64_t sample;
  std::string name;  // mark name or phoneme mnemonic
};

// What one espeak_Synth call produced.
struct Collected {
  std::vector<std::int16_t> samples;
  std::vector<Event> events;
  std::string transcription;  // the clauses' phoneme strings, space separated
};

Collected* g_collect = nullptr;  // guarded by the engine mutex

int on_synth(short* wav, int count, espeak_EVENT* events) {
  Collected* c = g_collect;
  if (c == nullptr) return 1;  // not ours: stop
  if (wav != nullptr && count > 0) c->samples.insert(c->samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    Event ev{e->type, e->text_position, e->sample, {}};
    if (e->type == espeakEVENT_MARK && e->id.name != nullptr) {
      ev.name = e->id.name;
    } else if (e->type == espeakEVENT_PHONEME) {
      ev.name.assign(e->id.string, strnlen(e->id.string, sizeof e->id.string));
    } else if (e->type != espeakEVENT_WORD && e->type != espeakEVENT_END && e->type != espeakEVENT_SENTENCE &&
               e->type != espeakEVENT_MSG_TERMINATED) {
      continue;
    }
    c->events.push_back(std::move(ev));
  }
  return 0;
}

int on_phonemes(const char* clause) {
  if (g_collect != nullptr && clause != nullptr) {
    g_collect->transcription += clause;
    g_collect->transcription += ' ';
  }
  return 0;
}

std::string missing_voice_message(const Language& lang, const char* why) {
  const char* path = nullptr;
  espeak_Info(&path);
  return "voice '" + lang.code + "' (" + lang.name + ", espeak-ng voice '" + lang.espeak_voice + "') " + why +
         (path != nullptr ? std::string(" in ") + path : std::string()) + ": install the Debian package " +
         voice_package() + " (apt-get install " + voice_package() + ")";
}

class EspeakSynthesizer final : public Synthesizer {
 public:
  Phrase synthesize(const PhraseRequest& request) override;

 private:
  Collected run(const Language& lang, const PhraseRequest& request, const std::string& ssml);

  std::mutex mutex_;
  int sample_rate_ = 0;  // 0 before the first call; -1 when espeak-ng failed to initialise
};

Collected EspeakSynthesizer::run(const Language& lang, const PhraseRequest& request,
                                 const std::string& ssml) {
  std::lock_guard lock(mutex_);
  if (sample_rate_ == 0) {
    const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                       espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
    sample_rate_ = rate > 0 ? rate : -1;
    if (rate > 0) {
      espeak_SetSynthCallback(on_synth);
      espeak_SetPhonemeCallback(on_phonemes);
    }
  }
  if (sample_rate_ < 0)
    throw VoiceUnavailable(lang.code,
                           missing_voice_message(lang, "cannot be loaded: espeak-ng found no data"));
  if (espeak_SetVoiceByName(lang.espeak_voice.c_str()) != EE_OK) {
    throw VoiceUnavailable(lang.code, missing_voice_message(lang, "is not installed"));
  }
  espeak_SetParameter(espeakRATE, request.rate, 0);
  espeak_SetParameter(espeakWORDGAP, 0, 0);

  Collected c;
  c.samples.reserve(static_cast<std::size_t>(sample_rate_) * 4);
  g_collect = &c;
  unsigned int id = 0;
  const espeak_ERROR err = espeak_Synth(ssml.c_str(), ssml.size() + 1, 0, POS_CHARACTER, 0,
                                        espeakCHARS_UTF8 | espeakSSML, &id, nullptr);
  g_collect = nullptr;
  if (err != EE_OK)
    throw Error("espeak-ng failed to synthesize the phrase (error " + std::to_string(err) + ")");
  return c;
}

Phrase EspeakSynthesizer::synthesize(const PhraseRequest& request) {
  const SsmlPhrase ssml = build_ssml(request, max_phrase_words());
  const Language& lang = *find_language(request.voice);
  Collected c = run(lang, request, ssml.text);

  Phrase phrase;
  {
    std::lock_guard lock(mutex_);
    phrase.sample_rate = sample_rate_;
  }
  phrase.voice = request.voice;
  phrase.samples = std::move(c.samples);
  const auto total = static_cast<std::int64_t>(phrase.samples.size());

  // Phonemes: each runs from its event's sample to the next one's (the last to the end of the audio).
  std::int64_t latest = 0;
  std::int64_t word_event = -1;  // the sample of a WORD event not yet followed by a phoneme
  for (const Event& e : c.events) {
    latest = std::max(latest, e.sample);
    if (e.type == espeakEVENT_WORD) word_event = e.sample;
    if (e.type != espeakEVENT_PHONEME) continue;
    Phoneme p;
    p.symbol = e.name;
    const std::int64_t previous = phrase.phonemes.empty() ? 0 : phrase.phonemes.back().start;
    p.start = std::clamp<std::int64_t>(e.sample, previous, total);
    // A word opening with a stop: its WORD event marks the closure, before the release reported here.
    p.closure = word_event >= 0 ? std::clamp<std::int64_t>(word_event, previous, p.start) : p.start;
    word_event = -1;
    const PhonemeClass cls = lang.classify(p.symbol);
    p.pause = cls == PhonemeClass::kPause;
    p.syllabic = cls == PhonemeClass::kVowel;
    if (!p.pause) {
      // The word whose text holds the event's position (espeak-ng counts code points from 1).
      const int pos = e.text_position - 1;
      const auto it = std::upper_bound(ssml.word_begin.begin(), ssml.word_begin.end(), pos);
      p.word = it == ssml.word_begin.begin() ? 0 : static_cast<int>(it - ssml.word_begin.begin()) - 1;
    }
    phrase.phonemes.push_back(std::move(p));
  }
  phrase.last_event = latest;
  for (std::size_t i = 0; i < phrase.phonemes.size(); ++i) {
    phrase.phonemes[i].end = i + 1 < phrase.phonemes.size() ? phrase.phonemes[i + 1].closure : total;
  }

  // Words: from their first phoneme (espeak-ng's WORD event can come ~30 ms early) to their last.
  const int n_words = static_cast<int>(ssml.word_begin.size());
  phrase.words.resize(n_words);
  std::vector<bool> spoken(n_words, false);
  int w_index = 0;
  for (const Token& t : request.tokens) {
    if (t.is_word()) phrase.words[w_index++].text = t.text;
  }
  for (const Phoneme& p : phrase.phonemes) {
    if (p.word < 0) continue;
    Word& w = phrase.words[p.word];
    if (!spoken[p.word]) w.start = p.start;
    w.end = p.end;
    spoken[p.word] = true;
  }
  std::int64_t previous_end = 0;
  for (int i = 0; i < n_words; ++i) {
    Word& w = phrase.words[i];
    if (!spoken[i]) {
      if (has_letters(w.text)) {
        throw Error("word " + std::to_string(i) + " '" + w.text + "' cannot be spoken by voice '" +
                    lang.code + "': espeak-ng produced no phonemes for it");
      }
      w.start = w.end = previous_end;  // punctuation only: a zero-length word where it stands
    }
    previous_end = w.end;
  }

  // Marks: from the MARK events; one espeak-ng did not report is placed at its word boundary.
  for (const std::string& id : ssml.mark_ids) {
    const auto it = std::find_if(c.events.begin(), c.events.end(),
                                 [&](const Event& e) { return e.type == espeakEVENT_MARK && e.name == id; });
    if (it != c.events.end()) {
      phrase.marks.push_back(Mark{id, std::min(it->sample, total)});
      continue;
    }
    int words_before = 0;
    for (const Token& t : request.tokens) {
      if (!t.is_word() && t.text == id) break;
      words_before += t.is_word();
    }
    const std::int64_t at =
        words_before == 0 ? (n_words > 0 ? phrase.words[0].start : 0) : phrase.words[words_before - 1].end;
    phrase.marks.push_back(Mark{id, at});
    ++phrase.estimated_marks;
  }

  align_stress(c.transcription, phrase.phonemes);
  phrase.syllables = syllabify(phrase.phonemes);
  find_accents(phrase, request.focus);
  return phrase;
}

}  // namespace

Synthesizer& espeak() {
  static EspeakSynthesizer engine;
  return engine;
}

}  // namespace coverbal::speech

// The espeak-ng backend. espeak-ng is a C library with process-wide state (one voice, one callback), so
// every call takes one mutex; the events and audio of a call are collected there and turned into a
// Phrase after the lock is released.
#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "speech/closures.h"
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

// espeak-ng's dictionary speaks some word pairs as one ("this one" -> D'Isw,0n): the later words get no
// phoneme of their own. Their run of phonemes is shared out in proportion to the words' lengths, each word
// keeping at least one phoneme where the run is long enough.
void share_merged_words(const std::vector<Word>& words, std::vector<Phoneme>& phonemes) {
  const int n_words = static_cast<int>(words.size());
  std::vector<int> first(n_words, -1), last(n_words, -1);
  for (int i = 0; i < static_cast<int>(phonemes.size()); ++i) {
    const int w = phonemes[i].word;
    if (w < 0) continue;
    if (first[w] < 0) first[w] = i;
    last[w] = i;
  }
  for (int w = 0; w < n_words; ++w) {
    if (first[w] < 0) continue;
    int m = w + 1;  // words w+1 .. m-1 were spoken inside w
    while (m < n_words && first[m] < 0 && has_letters(words[m].text)) ++m;
    if (m == w + 1) continue;
    const int count = last[w] - first[w] + 1;
    if (count < m - w) continue;  // too short to share: the words stay unspoken and are reported
    std::size_t total = 0;
    for (int k = w; k < m; ++k) total += words[k].text.size();
    std::size_t sum = 0;
    int begin = first[w];
    for (int k = w; k < m; ++k) {
      sum += words[k].text.size();
      const int later = m - k - 1;  // words still to get phonemes
      int end = k + 1 == m ? last[w] + 1 : first[w] + static_cast<int>((count * sum + total / 2) / total);
      end = std::clamp(end, begin + 1, last[w] + 1 - later);
      for (int i = begin; i < end; ++i) {
        if (!phonemes[i].pause) phonemes[i].word = k;
      }
      begin = end;
    }
    w = m - 1;
  }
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
  phrase.samples.shrink_to_fit();  // collected into 4 s reserved: a phrase keeps only its own audio
  const auto total = static_cast<std::int64_t>(phrase.samples.size());

  // Phonemes: each runs from its event's sample to the next one's (the last to the end of the audio).
  std::int64_t latest = 0;
  std::int64_t word_event = -1;  // the sample of a WORD event not yet followed by a phoneme
  std::vector<bool> stops;
  for (const Event& e : c.events) {
    latest = std::max(latest, e.sample);
    if (e.type == espeakEVENT_WORD) word_event = e.sample;
    if (e.type != espeakEVENT_PHONEME) continue;
    Phoneme p;
    p.symbol = e.name;
    const std::int64_t previous = phrase.phonemes.empty() ? 0 : phrase.phonemes.back().start;
    p.start = std::clamp<std::int64_t>(e.sample, previous, total);
    const PhonemeClass cls = lang.classify(p.symbol);
    // A word opening with a stop: its WORD event marks the closure, before the release reported here.
    const bool closure = cls == PhonemeClass::kStop && word_event > previous && word_event < p.start;
    p.closure = closure ? word_event : p.start;
    word_event = -1;
    p.pause = cls == PhonemeClass::kPause;
    p.syllabic = cls == PhonemeClass::kVowel;
    if (!p.pause) {
      // The word whose text holds the event's position (espeak-ng counts code points from 1).
      const int pos = e.text_position - 1;
      const auto it = std::upper_bound(ssml.word_begin.begin(), ssml.word_begin.end(), pos);
      p.word = it == ssml.word_begin.begin() ? 0 : static_cast<int>(it - ssml.word_begin.begin()) - 1;
    }
    phrase.phonemes.push_back(std::move(p));
    stops.push_back(cls == PhonemeClass::kStop);
  }
  phrase.last_event = latest;
  find_closures(phrase.samples, phrase.sample_rate, stops, phrase.phonemes);
  if (!phrase.phonemes.empty()) phrase.phonemes.front().closure = 0;  // the audio before it is its silence
  for (std::size_t i = 0; i < phrase.phonemes.size(); ++i) {
    phrase.phonemes[i].end = i + 1 < phrase.phonemes.size() ? phrase.phonemes[i + 1].closure : total;
  }

  // Words: from their first phoneme (espeak-ng's WORD event can come ~30 ms early) to their last.
  const int n_words = static_cast<int>(ssml.word_begin.size());
  phrase.words.resize(n_words);
  int w_index = 0;
  for (const Token& t : request.tokens) {
    if (t.is_word()) phrase.words[w_index++].text = t.text;
  }
  share_merged_words(phrase.words, phrase.phonemes);
  std::vector<bool> spoken(n_words, false);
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

  // Marks: from the MARK events, kept between the words they stand between (espeak-ng places a mark up
  // to ~40 ms off the boundary of the phonemes around it); one it did not report goes to the boundary.
  int words_before = 0;
  for (const Token& t : request.tokens) {
    if (t.is_word()) {
      ++words_before;
      continue;
    }
    const std::int64_t lo = words_before == 0 ? 0 : phrase.words[words_before - 1].end;
    const std::int64_t hi = words_before == n_words ? total : phrase.words[words_before].start;
    const auto it = std::find_if(c.events.begin(), c.events.end(), [&](const Event& e) {
      return e.type == espeakEVENT_MARK && e.name == t.text;
    });
    if (it != c.events.end()) {
      phrase.marks.push_back(Mark{t.text, std::clamp(it->sample, lo, std::max(lo, hi))});
    } else {
      phrase.marks.push_back(Mark{t.text, lo});
      ++phrase.estimated_marks;
    }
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

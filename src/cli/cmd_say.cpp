// coverbal say TEXT -o out.wav [--voice en|de] [--rate WPM] [--words]: speaks text with espeak-ng into a WAV
// file, for trying voices and rates. Long text is split into intonation phrases (speech::split_phrases).
#include <iomanip>
#include <iostream>

#include "cli/command.h"
#include "io/wav.h"
#include "speech/inventory.h"
#include "speech/split.h"
#include "speech/synthesizer.h"

namespace coverbal::cli {
namespace {

std::string text, output;
std::string voice = "en";
int rate = speech::kDefaultRate;
bool list_words = false;

int say() {
  speech::PhraseRequest request;
  request.tokens = speech::words_of(text);
  request.voice = voice;
  request.rate = rate;
  std::vector<std::int16_t> audio;
  int sample_rate = 0;
  std::vector<std::pair<std::string, std::pair<double, double>>> words;
  try {
    for (const auto& phrase_request : speech::split_phrases(request, speech::max_phrase_words())) {
      const speech::Phrase phrase = speech::synthesize(phrase_request);
      const double offset = sample_rate == 0 ? 0.0 : static_cast<double>(audio.size()) / sample_rate;
      sample_rate = phrase.sample_rate;
      for (const auto& w : phrase.words) {
        words.push_back({w.text, {offset + phrase.seconds(w.start), offset + phrase.seconds(w.end)}});
      }
      audio.insert(audio.end(), phrase.samples.begin(), phrase.samples.end());
    }
  } catch (const speech::VoiceUnavailable& e) {
    std::cerr << "coverbal say: error: " << e.what() << "\n";
    return kEnvironment;
  } catch (const Error& e) {
    std::cerr << "coverbal say: error: " << e.what() << "\n";
    return kInvalidInput;
  }
  try {
    io::write_wav(output, audio, sample_rate);
  } catch (const Error& e) {
    std::cerr << "coverbal say: error: " << e.what() << "\n";
    return kEnvironment;
  }
  std::cout << std::fixed << std::setprecision(3);
  if (list_words) {
    for (const auto& [w, t] : words) std::cout << t.first << "\t" << t.second << "\t" << w << "\n";
  }
  std::cout << "wrote " << output << ": " << words.size() << " words, "
            << static_cast<double>(audio.size()) / sample_rate << " s at " << sample_rate << " Hz\n";
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand("say", "Speak text with espeak-ng into a WAV file (mono, 16-bit)");
          sub->add_option("text", text, "The words to speak")->required();
          sub->add_option("-o,--output", output, "The WAV file to write")->required()->check(non_empty());
          sub->add_option("--voice", voice, "en (English) or de (German)")
              ->check(CLI::IsMember({"en", "de"}))
              ->capture_default_str();
          sub->add_option("--rate", rate, "Speech rate in words per minute")
              ->check(CLI::Range(speech::kMinRate, speech::kMaxRate))
              ->capture_default_str();
          sub->add_flag("--words", list_words, "Print each word's start and end (seconds) and the word");
          return sub;
        },
    .run = say,
    .order = 40,
}};

}  // namespace
}  // namespace coverbal::cli

// The text-to-speech interface and its espeak-ng backend (libespeak-ng, synchronous output).
//
// In the paper's InPrep stage "the text-to-speech system synthesizes the intonation phrase and controls
// prosodic parameters like speech rate and intonation to create natural pitch accents": synthesize() turns
// one chunk's PhraseRequest into its audio and the exact sample of every word, phoneme, syllable, mark and
// accent. espeak-ng keeps global state, so the process has one engine behind a mutex; synthesize() may be
// called from any thread (a planning thread while the frame loop runs) and serialises the calls.
#pragma once

#include <string>

#include "common/error.h"
#include "speech/phrase.h"

namespace coverbal::speech {

// espeak-ng cannot load a voice (its data is not installed, or not where the library looks). The CLI maps
// it to exit status 3; what() names the voice and the Debian package that brings it.
class VoiceUnavailable : public Error {
 public:
  VoiceUnavailable(std::string voice, const std::string& message)
      : Error(message), voice_(std::move(voice)) {}
  const std::string& voice() const { return voice_; }

 private:
  std::string voice_;
};

class Synthesizer {
 public:
  virtual ~Synthesizer() = default;
  // Throws coverbal::Error for an invalid request (see validate() in speech/ssml.h, and a word the voice
  // turns into no speech at all), VoiceUnavailable when the voice cannot be loaded.
  virtual Phrase synthesize(const PhraseRequest& request) = 0;
};

// The espeak-ng engine of this process (initialised on first use).
Synthesizer& espeak();

// The phrase of `request` from espeak(), or the same phrase kept from a recent synthesis of the same request
// (speech/recent.h).
Phrase synthesize(const PhraseRequest& request);

}  // namespace coverbal::speech

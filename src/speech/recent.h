// The phrases synthesized last, kept for a request made again. A BML speech is synthesized when its block
// is submitted (its sync points' timing) and again when its chunk is planned, with the same request: the
// second is served from here, so each speech costs one synthesis. Bounded (a count and the bytes of audio),
// least recently used dropped first; a phrase is the synthesizer's own result, so what is served is exactly
// what synthesizing again would give. Thread-safe: a miss synthesizes outside the lock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "speech/synthesizer.h"

namespace coverbal::speech {

class RecentPhrases final : public Synthesizer {
 public:
  struct Limits {
    std::size_t phrases = 64;
    std::size_t bytes = std::size_t{8} << 20;  // of audio
  };
  struct Counts {
    std::uint64_t hits = 0, misses = 0;
    std::size_t phrases = 0, bytes = 0;
  };

  RecentPhrases(Synthesizer& synthesizer, Limits limits);
  // The phrase of `request`: one kept, or synthesized (and kept, if it fits). Throws as the synthesizer does
  // (what failed is not kept).
  Phrase synthesize(const PhraseRequest& request) override;
  Counts counts() const;
  void clear();

  // What identifies a request: every field that changes the synthesis.
  static std::string key(const PhraseRequest& request);

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const Phrase> phrase;
    std::size_t bytes;
  };
  Synthesizer& synthesizer_;
  const Limits limits_;
  mutable std::mutex mutex_;
  std::list<Entry> order_;  // most recently used first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  Counts counts_;
};

// The process's recent phrases in front of espeak() (what synthesize() uses).
RecentPhrases& recent_phrases();

}  // namespace coverbal::speech

#include "speech/recent.h"

namespace coverbal::speech {

RecentPhrases::RecentPhrases(Synthesizer& synthesizer, Limits limits)
    : synthesizer_(synthesizer), limits_(limits) {}

std::string RecentPhrases::key(const PhraseRequest& request) {
  // Each text with its length before it, so that no two requests share a key whatever their words hold.
  std::string k;
  const auto text = [&k](char kind, const std::string& t) {
    k += kind;
    k += std::to_string(t.size());
    k += ':';
    k += t;
  };
  text('v', request.voice);
  k += 'r' + std::to_string(request.rate) + (request.continues ? 'c' : '-');
  k += request.focus ? 'f' + std::to_string(*request.focus) : std::string("-");
  for (const Token& t : request.tokens) text(t.kind == Token::Kind::kWord ? 'w' : 'm', t.text);
  return k;
}

Phrase RecentPhrases::synthesize(const PhraseRequest& request) {
  std::string k = key(request);
  // The lock guards the table only: a kept phrase is shared, and copied (its audio) outside the lock.
  std::shared_ptr<const Phrase> kept;
  {
    std::lock_guard lock(mutex_);
    if (const auto it = index_.find(k); it != index_.end()) {
      order_.splice(order_.begin(), order_, it->second);
      ++counts_.hits;
      kept = it->second->phrase;
    } else {
      ++counts_.misses;
    }
  }
  if (kept) return *kept;
  Phrase phrase = synthesizer_.synthesize(request);
  const std::size_t bytes = phrase.samples.size() * sizeof(std::int16_t);
  if (limits_.phrases == 0 || bytes > limits_.bytes) return phrase;
  kept = std::make_shared<const Phrase>(phrase);
  std::lock_guard lock(mutex_);
  if (index_.contains(k)) return phrase;  // another thread kept it meanwhile
  order_.push_front({k, std::move(kept), bytes});
  index_.emplace(std::move(k), order_.begin());
  counts_.bytes += bytes;
  while (order_.size() > limits_.phrases || counts_.bytes > limits_.bytes) {
    counts_.bytes -= order_.back().bytes;
    index_.erase(order_.back().key);
    order_.pop_back();
  }
  return phrase;
}

RecentPhrases::Counts RecentPhrases::counts() const {
  std::lock_guard lock(mutex_);
  Counts c = counts_;
  c.phrases = order_.size();
  return c;
}

void RecentPhrases::clear() {
  std::lock_guard lock(mutex_);
  order_.clear();
  index_.clear();
  counts_ = {};
}

Phrase synthesize(const PhraseRequest& request) { return recent_phrases().synthesize(request); }

RecentPhrases& recent_phrases() {
  static RecentPhrases recent(espeak(), {});
  return recent;
}

}  // namespace coverbal::speech

#include "speech/phrase.h"

#include <algorithm>

namespace coverbal::speech {

std::optional<std::int64_t> Phrase::mark(const std::string& id) const {
  const auto it = std::find_if(marks.begin(), marks.end(), [&](const Mark& m) { return m.id == id; });
  if (it == marks.end()) return std::nullopt;
  return it->sample;
}

const Accent* Phrase::nucleus_accent() const {
  const auto it = std::find_if(accents.begin(), accents.end(), [](const Accent& a) { return a.nucleus; });
  return it == accents.end() ? nullptr : &*it;
}

}  // namespace coverbal::speech

// libFuzzer target: the MURML reader and resolver, and the BML reader built on the MURML reader's machinery,
// on arbitrary bytes. Whatever the input, parse, resolve and bml::read
// return (no crash, no hang, bounded memory: libFuzzer's -timeout and -rss_limit_mb catch the last two) and
// every problem is a located diagnostic with a message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "../tests/support/builtin.h"
#include "bml/reader.h"
#include "murml/reader.h"
#include "murml/resolver.h"

namespace {

void check(const std::vector<coverbal::spec::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.message.empty() || d.where.line < 0 || d.where.column < 0) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto read = coverbal::murml::parse(text, "fuzz.xml", coverbal::builtin::vocabulary());
  check(read.diagnostics);
  // The resolver also sees what was read from inputs with errors (it must cope with partial specs).
  const auto resolved = coverbal::murml::resolve(read.utterance, coverbal::builtin::body_vocabulary());
  check(resolved.diagnostics);
  if (read.ok() && resolved.ok() && resolved.gestures.size() != read.utterance.gestures.size()) std::abort();
  check(coverbal::bml::read(text, "fuzz.xml", coverbal::builtin::vocabulary()).diagnostics);
  return 0;
}

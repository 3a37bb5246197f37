// Helpers shared by the BML reader's tests: reading a string, the diagnostics as `FILE:LINE:COLUMN` lines.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "../support/builtin.h"
#include "bml/reader.h"

namespace coverbal::bml::test {

inline ReadResult read_bml(std::string_view text) { return read(text, "t.xml", builtin::vocabulary()); }

// A block with the BML and BMLA namespaces around `body`, on lines 2.. of the text.
inline std::string block(std::string_view body, std::string_view attributes = "id=\"bml1\"") {
  return "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" "
         "xmlns:bmla=\"http://www.asap-project.org/bmla\" " +
         std::string(attributes) + ">\n" + std::string(body) + "\n</bml>";
}

inline std::vector<std::string> messages(const ReadResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics) out.push_back(spec::to_string(d));
  return out;
}

inline std::vector<std::string> messages_of(const ReadResult& r, spec::Severity severity) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics) {
    if (d.severity == severity) out.push_back(spec::to_string(d));
  }
  return out;
}

}  // namespace coverbal::bml::test

// Runs the built coverbal binary for end-to-end tests.
#pragma once

#include <array>
#include <cstdio>
#include <string>

namespace coverbal::test {

struct Run {
  int status = -1;
  std::string out;  // stdout and stderr, merged
};

inline Run run_coverbal(const std::string& args) {
  const std::string cmd = std::string(COVERBAL_BINARY_DIR) + "/coverbal " + args + " 2>&1";
  Run r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace coverbal::test

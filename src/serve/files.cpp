#include "serve/files.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace coverbal::serve {

namespace fs = std::filesystem;

namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool number(std::string_view s, std::uint64_t& v) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::optional<fs::path> resolve_in(const fs::path& folder, std::string_view target) {
  target = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] == '%') {
      if (i + 2 >= target.size() || hex(target[i + 1]) < 0 || hex(target[i + 2]) < 0) return std::nullopt;
      decoded += static_cast<char>(hex(target[i + 1]) * 16 + hex(target[i + 2]));
      i += 2;
    } else {
      decoded += target[i];
    }
  }
  if (decoded.empty() || decoded[0] != '/' || decoded.find('\0') != std::string::npos ||
      decoded.find('\\') != std::string::npos) {
    return std::nullopt;
  }
  if (decoded.back() == '/') decoded += "index.html";
  fs::path relative;
  for (std::size_t at = 1; at <= decoded.size();) {
    const std::size_t slash = std::min(decoded.find('/', at), decoded.size());
    const std::string part = decoded.substr(at, slash - at);
    at = slash + 1;
    if (part.empty()) continue;               // a doubled slash
    if (part[0] == '.') return std::nullopt;  // "..", "." and every dotfile (.git, .env)
    relative /= part;
  }
  if (relative.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) return std::nullopt;
  const fs::path full = fs::weakly_canonical(root / relative, ec);
  if (ec) return std::nullopt;
  const auto [r, f] = std::mismatch(root.begin(), root.end(), full.begin(), full.end());
  if (r != root.end()) return std::nullopt;  // a symbolic link out of the folder
  if (!fs::is_regular_file(full, ec)) return std::nullopt;
  return full;
}

std::string_view content_type(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  const std::string_view e = dot == std::string_view::npos ? std::string_view() : name.substr(dot);
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js") return "text/javascript; charset=utf-8";
  if (e == ".json") return "application/json";
  if (e == ".glb") return "model/gltf-binary";
  if (e == ".wav") return "audio/wav";
  if (e == ".svg") return "image/svg+xml";
  if (e == ".png") return "image/png";
  if (e == ".css") return "text/css";
  if (e == ".xml") return "application/xml";
  if (e == ".bvh" || e == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

RangeAnswer parse_range(std::string_view header, std::uint64_t size, ByteRange& range) {
  // RFC 9110 §14.2: a server may ignore a Range header; this one does for another unit, for several ranges
  // (browsers ask for one) and for one it cannot read — the whole file then. A range wholly past the end is
  // unsatisfiable (416).
  constexpr std::string_view kBytes = "bytes=";
  if (!header.starts_with(kBytes)) return RangeAnswer::kWhole;
  const std::string_view spec = header.substr(kBytes.size());
  const std::size_t dash = spec.find('-');
  if (dash == std::string_view::npos || spec.find(',') != std::string_view::npos) return RangeAnswer::kWhole;
  const std::string_view a = spec.substr(0, dash), b = spec.substr(dash + 1);
  std::uint64_t first = 0, last = size == 0 ? 0 : size - 1, n = 0;
  if (a.empty()) {  // the last n bytes
    if (!number(b, n)) return RangeAnswer::kWhole;
    if (n == 0 || size == 0) return RangeAnswer::kUnsatisfiable;
    first = n >= size ? 0 : size - n;
  } else {
    if (!number(a, first)) return RangeAnswer::kWhole;
    if (!b.empty()) {
      if (!number(b, n) || n < first) return RangeAnswer::kWhole;
      last = std::min(n, last);
    }
    if (first >= size) return RangeAnswer::kUnsatisfiable;
  }
  range = {first, last};
  return RangeAnswer::kRange;
}

}  // namespace coverbal::serve

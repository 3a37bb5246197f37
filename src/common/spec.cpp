// The spec's helpers (include/coverbal/spec.h): diagnostics as text and the planes a symmetry mirrors.
#include <coverbal/spec.h>

namespace coverbal::spec {

std::string_view severity_name(Severity s) {
  return s == Severity::kError ? "error" : (s == Severity::kWarning ? "warning" : "note");
}

std::string to_string(const Diagnostic& d) {
  std::string out = d.where.file.empty() ? std::string("<input>") : d.where.file;
  if (d.where.line > 0) {
    out += ':' + std::to_string(d.where.line);
    if (d.where.column > 0) out += ':' + std::to_string(d.where.column);
  }
  out += ": ";
  out += severity_name(d.severity);
  out += ": ";
  out += d.message;
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::kError) return true;
  }
  return false;
}

bool mirrors_left_right(Symmetry s) {
  return s == Symmetry::kSymMS || s == Symmetry::kSymMST || s == Symmetry::kSymMSF || s == Symmetry::kSymMSTF;
}

bool mirrors_up_down(Symmetry s) {
  return s == Symmetry::kSymMT || s == Symmetry::kSymMST || s == Symmetry::kSymMTF || s == Symmetry::kSymMSTF;
}

bool mirrors_front_back(Symmetry s) {
  return s == Symmetry::kSymMF || s == Symmetry::kSymMSF || s == Symmetry::kSymMTF || s == Symmetry::kSymMSTF;
}

}  // namespace coverbal::spec

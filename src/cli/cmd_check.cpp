// coverbal check FILE...: reads, segments into chunks and resolves each MURML file as render does, and
// prints every problem as
// FILE:LINE:COLUMN: severity: message. Exit 0 when all files are valid, 1 otherwise.
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "murml/reader.h"
#include "murml/resolver.h"
#include "production/segmentation.h"

namespace coverbal::cli {
namespace {

std::vector<std::string> files;
bool quiet = false;
bool verbose = false;

// One line per gesture: what was read, for -v.
void describe(const murml::ResolvedGesture& g) {
  std::cout << "  gesture " << (g.id.empty() ? std::string("(no id)") : g.id) << ":";
  for (int p = 0; p < murml::kPartCount; ++p) {
    const auto part = static_cast<murml::Part>(p);
    if (!g.uses(part)) continue;
    int n = 0;
    for (const auto& c : g.constraints) n += c.part == part ? 1 : 0;
    std::cout << " " << murml::part_name(part) << " (" << n << " constraints";
    if (part == murml::Part::kRightArm || part == murml::Part::kLeftArm) {
      std::cout << ", " << g.stroke_count(part) << " strokes";
    }
    std::cout << ")";
  }
  std::cout << "\n";
}

int run() {
  int invalid = 0;
  for (const auto& file : files) {
    std::vector<spec::Diagnostic> diagnostics;
    auto read = murml::parse_file(file);
    diagnostics = std::move(read.diagnostics);
    murml::ResolveResult resolved;
    if (!spec::has_errors(diagnostics)) {
      // What render checks before performing: chunks, affiliates within a chunk, foci, timings.
      const production::Segmentation seg = production::segment(read.utterance);
      diagnostics.insert(diagnostics.end(), seg.diagnostics.begin(), seg.diagnostics.end());
      resolved = murml::resolve(read.utterance);
      diagnostics.insert(diagnostics.end(), resolved.diagnostics.begin(), resolved.diagnostics.end());
    }
    const bool ok = !spec::has_errors(diagnostics);
    invalid += ok ? 0 : 1;
    for (const auto& d : diagnostics) {
      if (quiet && d.severity != spec::Severity::kError) continue;
      std::cerr << spec::to_string(d) << "\n";
    }
    if (verbose) {
      std::cout << file << ": " << (ok ? "valid" : "invalid") << ", " << read.utterance.tokens.size()
                << " tokens, " << read.utterance.gestures.size() << " gestures\n";
      for (const auto& g : resolved.gestures) describe(g);
    }
  }
  if (verbose || files.size() > 1) {
    std::cout << files.size() - invalid << " of " << files.size() << " file" << (files.size() == 1 ? "" : "s")
              << " valid\n";
  }
  return invalid == 0 ? kOk : kInvalidInput;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand("check",
                                         "Read and resolve MURML files; print every problem as "
                                         "FILE:LINE:COLUMN: severity: message");
          sub->add_option("files", files,
                          "MURML files (utterances, murml-descriptions, BML, gesture lexicons; -: standard "
                          "input)")
              ->required()
              ->check(non_empty());
          sub->add_flag("-q,--quiet", quiet, "Print errors only (no warnings or notes)");
          sub->add_flag("-v,--verbose", verbose,
                        "Also print what each file holds: gestures, body parts, strokes");
          return sub;
        },
    .run = run,
    .order = 20,
}};

}  // namespace
}  // namespace coverbal::cli

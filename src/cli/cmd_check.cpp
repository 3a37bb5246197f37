// coverbal check FILE... [--rate WPM]: reads each MURML file and checks it with the engine's own validation
// (production/validation.h: chunks, affiliates, foci, timings, symbols on the body, speakable words,
// markable time tags, the length of the speech), so that check accepts exactly what render can perform, and
// prints every problem as FILE:LINE:COLUMN: severity: message. Exit 0 when all files are valid, 1 otherwise.
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "murml/reader.h"
#include "production/model_parts.h"
#include "production/validation.h"

namespace coverbal::cli {
namespace {

std::vector<std::string> files;
bool quiet = false;
bool verbose = false;
int rate = 160;
std::string model_folder;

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
  const auto model = model_from(model_folder);
  if (!model) return kInvalidInput;
  for (const auto& file : files) {
    std::vector<spec::Diagnostic> diagnostics;
    auto read = murml::parse_file(file, model->parts().vocabulary);
    diagnostics = std::move(read.diagnostics);
    const std::size_t tokens = read.utterance.tokens.size(), gestures = read.utterance.gestures.size();
    production::Validation validation;
    if (!spec::has_errors(diagnostics)) {
      validation = production::validate(std::move(read.utterance), model->parts(), {.rate = rate});
      diagnostics.insert(diagnostics.end(), validation.diagnostics.begin(), validation.diagnostics.end());
    }
    const bool ok = !spec::has_errors(diagnostics);
    invalid += ok ? 0 : 1;
    for (const auto& d : diagnostics) {
      if (quiet && d.severity != spec::Severity::kError) continue;
      std::cerr << spec::to_string(d) << "\n";
    }
    if (verbose) {
      std::cout << file << ": " << (ok ? "valid" : "invalid") << ", " << tokens << " tokens, " << gestures
                << " gestures\n";
      if (validation.ok()) {
        for (const auto& g : validation.utterance->resolved) describe(g);
      }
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
          sub->add_option("--rate", rate,
                          "Speech rate the length is checked at, words per minute (as render)")
              ->check(CLI::Range(80, 450));
          add_model_option(*sub, model_folder);
          return sub;
        },
    .run = run,
    .order = 20,
}};

}  // namespace
}  // namespace coverbal::cli

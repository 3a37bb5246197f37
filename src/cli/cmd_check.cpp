// coverbal check FILE... [--rate WPM] [--voice en|de]: reads each MURML or BML file (a <bml> root is BML)
// and checks it with the engine's own validation (production/validation.h: chunks, affiliates, foci,
// timings, symbols on the body, speakable words, markable time tags, the length of the speech; for BML
// first the block read, scheduled and translated as Engine::submit_bml does: unknown behaviours, references
// to nothing, impossible constraints, what coverbal does not perform yet), so that check accepts exactly
// what render can perform, and prints every problem as FILE:LINE:COLUMN: severity: message. Exit 0 when all
// files are valid, 1 otherwise.
#include <iostream>
#include <string>
#include <vector>

#include "bml/reader.h"
#include "cli/command.h"
#include "motor/agent.h"
#include "murml/reader.h"
#include "murml/xml_reader.h"
#include "production/bml_blocks.h"
#include "production/model_parts.h"
#include "production/validation.h"

namespace coverbal::cli {
namespace {

std::vector<std::string> files;
bool quiet = false;
bool verbose = false;
int rate = 160;
std::string voice = "en";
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
    const Input input = murml::detail::read_source(file, {}, diagnostics);
    std::size_t tokens = 0, gestures = 0;
    production::Validation validation;
    if (input.ok() && bml::is_bml(input.bytes)) {
      // BML: read, scheduled and translated as the engine does (production/bml_blocks.h), then validated.
      // An agent at rest, as a new engine's (the movements' phases are estimated from where its hands are).
      const Model::Parts& parts = model->parts();
      const motor::Agent agent(parts.skeleton, parts.motor, parts.trajectory, parts.arm, &parts.torso_hull);
      production::PreparedBlock block =
          production::BmlBlocks(parts).prepare(input.bytes, input.name, voice, rate, agent);
      diagnostics.insert(diagnostics.end(), block.diagnostics.begin(), block.diagnostics.end());
      if (block.utterance) {
        tokens = block.utterance->tokens.size();
        gestures = block.utterance->gestures.size();
        validation =
            production::validate(std::move(*block.utterance), model->parts(), block.validation(rate));
      }
    } else if (input.ok()) {
      auto read = murml::parse(input.bytes, input.name, model->parts().vocabulary);
      diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
      tokens = read.utterance.tokens.size();
      gestures = read.utterance.gestures.size();
      if (!spec::has_errors(diagnostics)) {
        validation = production::validate(std::move(read.utterance), model->parts(), {.rate = rate});
      }
    }
    diagnostics.insert(diagnostics.end(), validation.diagnostics.begin(), validation.diagnostics.end());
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
                                         "Read and resolve MURML or BML files; print every problem as "
                                         "FILE:LINE:COLUMN: severity: message");
          sub->add_option("files", files,
                          "MURML files (utterances, murml-descriptions, gesture lexicons) or BML blocks (-: "
                          "standard input)")
              ->required()
              ->check(non_empty());
          sub->add_flag("-q,--quiet", quiet, "Print errors only (no warnings or notes)");
          sub->add_flag("-v,--verbose", verbose,
                        "Also print what each file holds: gestures, body parts, strokes");
          sub->add_option("--rate", rate,
                          "Speech rate the length is checked at, words per minute (as render)")
              ->check(CLI::Range(80, 450));
          sub->add_option("--voice", voice, "Voice a BML block's speech is timed with: en or de (as render)")
              ->check(CLI::IsMember({"en", "de"}));
          add_model_option(*sub, model_folder);
          return sub;
        },
    .run = run,
    .order = 20,
}};

}  // namespace
}  // namespace coverbal::cli

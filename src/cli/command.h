// Subcommands of the coverbal command register themselves here: each cmd_<name>.cpp defines a static
// `Command` whose setup adds a CLI11 subcommand and whose run is called when it was chosen.
#pragma once

#include <coverbal/model.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace coverbal::cli {

// Exit status of every subcommand (../shared/DESIGN.md).
enum Exit : int { kOk = 0, kInvalidInput = 1, kUsage = 2, kEnvironment = 3 };

struct Command {
  // Adds the subcommand to `app`; returns it so main can tell which one ran.
  std::function<CLI::App*(CLI::App& app)> setup;
  // Runs it; returns the exit status.
  std::function<int()> run;
  int order = 100;  // position in --help
};

std::vector<Command>& commands();

// Checks of option values shared by the subcommands (a failed check is wrong usage: exit kUsage).
// A finite number within [lo, hi] (hi may be infinity); unlike CLI::Range it refuses NaN, which passes
// every comparison-based check.
CLI::Validator finite_range(double lo, double hi);
// Any text but the empty one (an empty file or folder name names nothing).
CLI::Validator non_empty();
// An input file: "-" (standard input) or an existing file (a FIFO or device counts).
CLI::Validator input_file();

// The model a subcommand performs with: Model::builtin(), or the model files of `folder` (laid out as data/)
// in place of the built-in ones. Null, with the reason printed (`coverbal: error: FILE: ...`), when the
// folder or one of its files is bad: the command then exits kInvalidInput.
std::shared_ptr<const Model> model_from(const std::string& folder);
// Adds `--model DIR` to a subcommand.
void add_model_option(CLI::App& sub, std::string& folder);

struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace coverbal::cli

// Reading what a user hands coverbal as input (MURML files now, BML files later): a regular file, a pipe, a
// FIFO, a character device, or standard input ("-"), up to a byte limit. Memory stays bounded whatever the
// source (at most limit + 1 bytes are read, so /dev/zero is refused at once), and no read waits forever: a
// FIFO is opened without blocking, and a pipe, FIFO or device that stays silent for `wait` fails. Bad input
// is a result, never an exception.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace coverbal {

// Inputs above 4 MiB are refused: MURML and BML files are kilobytes.
inline constexpr std::size_t kMaxInputBytes = std::size_t{4} << 20;
// How long a pipe, FIFO or device may stay silent (before its first byte, and between bytes).
inline constexpr std::chrono::milliseconds kInputWait{10000};

struct InputOptions {
  std::size_t max_bytes = kMaxInputBytes;
  std::chrono::milliseconds wait = kInputWait;
  // Asked while waiting for a silent source (every 100 ms at most): true gives up with kCancelled.
  std::function<bool()> cancelled;
};

enum class InputError {
  kNone,
  kEmptyName,   // "" names no file
  kCannotOpen,  // missing, unreadable, ...
  kDirectory,
  kTooLarge,  // more than max_bytes
  kSilent,    // nothing arrived within `wait`
  kCancelled,
  kReadFailed,
};

struct Input {
  std::string name;  // as diagnostics name the input: the path, or <stdin>
  std::string bytes;
  InputError error = InputError::kNone;
  std::string message;  // what went wrong, for "NAME: error: MESSAGE"
  bool ok() const { return error == InputError::kNone; }
};

// The name diagnostics give `path`: "<stdin>" for "-", else the path as given.
std::string input_name(const std::filesystem::path& path);

// Reads the whole input at `path` ("-": standard input, which is left open).
Input read_input(const std::filesystem::path& path, const InputOptions& options = {});
// The same with a byte limit of its own (a data file's, for instance).
Input read_input(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace coverbal

#include "common/read_input.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

namespace coverbal {

namespace {

namespace chrono = std::chrono;

// A silent source is asked this often whether the caller gave up.
constexpr chrono::milliseconds kCancelSlice{100};
constexpr std::size_t kChunk = std::size_t{64} << 10;

Input& fail(Input& in, InputError error, std::string message) {
  in.error = error;
  in.message = std::move(message);
  in.bytes.clear();
  in.bytes.shrink_to_fit();
  return in;
}

std::string seconds(chrono::milliseconds wait) {
  std::string s = std::to_string(wait.count() / 1000);
  if (const auto ms = wait.count() % 1000; ms != 0) {
    std::string frac = std::to_string(1000 + ms).substr(1);
    while (frac.back() == '0') frac.pop_back();
    s += "." + frac;
  }
  return s + " s";
}

// Closes the descriptor it opened (standard input stays open).
class Descriptor {
 public:
  Descriptor(int fd, bool owned) : fd_(fd), owned_(owned) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (owned_) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
  bool owned_;
};

enum class Wait { kReady, kSilent, kCancelled, kFailed };

// Waits until `fd` has data, end of file or an error for the next read to report. A FIFO without a writer
// reads as end of file at once but polls as not ready, so waiting here is what lets its writer come later.
Wait wait_readable(int fd, const InputOptions& options, int& error) {
  const auto deadline = chrono::steady_clock::now() + options.wait;
  for (;;) {
    if (options.cancelled && options.cancelled()) return Wait::kCancelled;
    const auto left = chrono::ceil<chrono::milliseconds>(deadline - chrono::steady_clock::now());
    if (left.count() <= 0) return Wait::kSilent;
    const auto slice = options.cancelled ? std::min(left, kCancelSlice) : left;
    pollfd p{fd, POLLIN, 0};
    const int timeout = static_cast<int>(std::min<long long>(slice.count(), std::numeric_limits<int>::max()));
    const int r = ::poll(&p, 1, timeout);
    if (r > 0) return Wait::kReady;
    if (r < 0 && errno != EINTR) {
      error = errno;
      return Wait::kFailed;
    }
  }
}

}  // namespace

std::string input_name(const std::filesystem::path& path) { return path == "-" ? "<stdin>" : path.string(); }

Input read_input(const std::filesystem::path& path, const InputOptions& options) {
  Input in;
  in.name = input_name(path);
  if (path.empty()) return fail(in, InputError::kEmptyName, "no file name given");
  const bool standard_input = path == "-";
  const char* what = standard_input ? "standard input" : "the file";
  int fd = STDIN_FILENO;
  if (!standard_input) {
    // O_NONBLOCK: opening a FIFO that has no writer returns at once; the bounded wait happens in poll.
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
      return fail(in, InputError::kCannotOpen, std::string("cannot open the file: ") + std::strerror(errno));
  }
  const Descriptor descriptor(fd, !standard_input);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    return fail(in, InputError::kReadFailed,
                std::string("cannot read ") + what + ": " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) return fail(in, InputError::kDirectory, "is a directory, not a file");
  const std::string limit = "more than the limit of " + std::to_string(options.max_bytes) + " bytes";
  const bool regular = S_ISREG(st.st_mode);
  if (regular) {
    // What is left from the current offset (standard input may have been read from already).
    const off_t at = std::max<off_t>(::lseek(fd, 0, SEEK_CUR), 0);
    const auto size = static_cast<std::uintmax_t>(std::max<off_t>(st.st_size - at, 0));
    if (size > options.max_bytes) {
      return fail(in, InputError::kTooLarge, "the input is " + std::to_string(size) + " bytes, " + limit);
    }
    in.bytes.reserve(static_cast<std::size_t>(size));
  }
  const std::size_t cap = options.max_bytes == std::numeric_limits<std::size_t>::max()
                              ? options.max_bytes
                              : options.max_bytes + 1;
  std::size_t done = 0;
  for (;;) {
    // A regular file never blocks; anything else is polled first, so that no read waits unbounded.
    if (!regular) {
      int error = 0;
      switch (wait_readable(fd, options, error)) {
        case Wait::kReady:
          break;
        case Wait::kSilent:
          return fail(in, InputError::kSilent,
                      "nothing arrived within " + seconds(options.wait) +
                          " (is anything writing to this pipe or FIFO?)");
        case Wait::kCancelled:
          return fail(in, InputError::kCancelled, "reading was interrupted");
        case Wait::kFailed:
          return fail(in, InputError::kReadFailed,
                      std::string("cannot read ") + what + ": " + std::strerror(error));
      }
    }
    const std::size_t want = std::min(kChunk, cap - done);
    in.bytes.resize(done + want);
    const ssize_t n = ::read(fd, in.bytes.data() + done, want);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) {
        in.bytes.resize(done);
        continue;
      }
      return fail(in, InputError::kReadFailed,
                  std::string("cannot read ") + what + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
    in.bytes.resize(done);
    if (n == 0) break;
    if (done > options.max_bytes) return fail(in, InputError::kTooLarge, "the input is " + limit);
  }
  return in;
}

Input read_input(const std::filesystem::path& path, std::size_t max_bytes) {
  InputOptions options;
  options.max_bytes = max_bytes;
  return read_input(path, options);
}

}  // namespace coverbal
